/* The accumulation buffer: glAccum and glClearAccum. It exists only when
 * the display mode asks for GLUT_ACCUM (16 bits a channel headless with
 * OSMesa, freeglut's in a window); GL_ACCUM_*_BITS say what there is, and
 * glAccum without one is GL's GL_INVALID_OPERATION at the line, with what
 * to do. glPushAttrib(GL_ACCUM_BUFFER_BIT) keeps the clear value. */
#include "check.h"

#include <float.h>
#include <math.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

static GLfloat float_arg(lua_State *L, int arg)
{
  lua_Number v = check_finite(L, arg);
  if (fabs(v) > FLT_MAX) luaL_argerror(L, arg, "overflows a GLfloat");
  return (GLfloat)v;
}

static int l_glAccum(lua_State *L)
{
  CALL("glAccum", 2);
  lua_Integer op = luaL_checkinteger(L, 1);
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    luaL_argerror(L, 1, "not an accumulation operation: pass GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT or GL_ADD");
  GLfloat value = float_arg(L, 2);
  glAccum((GLenum)op, value);
  GLenum e = glGetError();
  if (e == GL_INVALID_OPERATION && !bind_state(L)->in_list) {
    GLint bits = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    if (bits == 0 && (bind_state(L)->display_mode & 4u /* GLUT_ACCUM */))
      return luaL_error(L, "glAccum: GL_INVALID_OPERATION: this backend gave no accumulation buffer for GLUT_ACCUM; "
                        "render with --backend osmesa");
    if (bits == 0)
      return luaL_error(L, "glAccum: GL_INVALID_OPERATION: there is no accumulation buffer; add GLUT_ACCUM to "
                        "glutInitDisplayMode");
  }
  if (e != GL_NO_ERROR) return luaL_error(L, "glAccum: %s", gl_error_words(e));
  return 0;
}

static int l_glClearAccum(lua_State *L)
{
  CALL("glClearAccum", 4);
  GLfloat c[4];
  for (int i = 0; i < 4; i++) c[i] = float_arg(L, i + 1);
  glClearAccum(c[0], c[1], c[2], c[3]);
  gl_check(L, "glClearAccum");
  return 0;
}

static const luaL_Reg accum_funcs[] = {
  {"glAccum", l_glAccum}, {"glClearAccum", l_glClearAccum},
  {NULL, NULL}
};

void open_gl_accum(lua_State *L)
{
  bind_register(L, accum_funcs);
}
