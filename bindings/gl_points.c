/* Point parameters (glPointParameter{f,i}{,v}: size limits, fade and
 * distance attenuation) and multisample coverage (glSampleCoverage). GL
 * keeps both (glPushAttrib(GL_POINT_BIT / GL_MULTISAMPLE_BIT)). Whether
 * there are sample buffers at all is the surface's: GLUT_MULTISAMPLE asks
 * for them, and GL_SAMPLE_BUFFERS says whether the backend gave them. */
#include "check.h"

#include <float.h>
#include <math.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

/* How many values pname takes: 0 when it is no point parameter. */
static int point_count(GLenum pname)
{
  switch (pname) {
  case GL_POINT_SIZE_MIN: case GL_POINT_SIZE_MAX: case GL_POINT_FADE_THRESHOLD_SIZE: return 1;
  case GL_POINT_DISTANCE_ATTENUATION: return 3;
  default: return 0;
  }
}

static GLenum point_pname(lua_State *L, int scalar, const char *vector_fn)
{
  lua_Integer v = luaL_checkinteger(L, 1);
  int n = v >= 0 && v <= 0xFFFF ? point_count((GLenum)v) : 0;
  if (n == 0)
    luaL_argerror(L, 1, "not a point parameter: pass GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, "
                        "GL_POINT_FADE_THRESHOLD_SIZE or GL_POINT_DISTANCE_ATTENUATION");
  if (scalar && n != 1)
    luaL_argerror(L, 1, lua_pushfstring(L, "GL_POINT_DISTANCE_ATTENUATION takes 3 values: use %s(pname, {a, b, c})",
                                        vector_fn));
  return (GLenum)v;
}

static GLfloat float_arg(lua_State *L, int arg)
{
  lua_Number v = check_finite(L, arg);
  if (fabs(v) > FLT_MAX) luaL_argerror(L, arg, "overflows a GLfloat");
  return (GLfloat)v;
}

static int l_glPointParameterf(lua_State *L)
{
  CALL("glPointParameterf", 2);
  GLenum pname = point_pname(L, 1, "glPointParameterfv");
  glPointParameterf(pname, float_arg(L, 2));
  gl_check(L, "glPointParameterf");
  return 0;
}

static int l_glPointParameteri(lua_State *L)
{
  CALL("glPointParameteri", 2);
  GLenum pname = point_pname(L, 1, "glPointParameteriv");
  glPointParameteri(pname, (GLint)check_range(L, 2, INT32_MIN, INT32_MAX));
  gl_check(L, "glPointParameteri");
  return 0;
}

static int l_glPointParameterfv(lua_State *L)
{
  CALL("glPointParameterfv", 2);
  GLenum pname = point_pname(L, 0, NULL);
  int n = point_count(pname);
  GLfloat v[3] = {0, 0, 0};
  if (n == 1 && lua_type(L, 2) == LUA_TNUMBER) {
    v[0] = float_arg(L, 2);
  } else {
    int count;
    check_float_table(L, 2, n, n, v, &count);
  }
  glPointParameterfv(pname, v);
  gl_check(L, "glPointParameterfv");
  return 0;
}

static int l_glPointParameteriv(lua_State *L)
{
  CALL("glPointParameteriv", 2);
  GLenum pname = point_pname(L, 0, NULL);
  int n = point_count(pname);
  GLint v[3] = {0, 0, 0};
  if (n == 1 && lua_type(L, 2) == LUA_TNUMBER) {
    v[0] = (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  } else {
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_Integer len = luaL_len(L, 2);
    if (len != n) luaL_argerror(L, 2, lua_pushfstring(L, "table of %d integers expected, got %I", n, len));
    for (int i = 0; i < n; i++) v[i] = (GLint)table_element(L, 2, i + 1, 1, INT32_MIN, INT32_MAX);
  }
  glPointParameteriv(pname, v);
  gl_check(L, "glPointParameteriv");
  return 0;
}

static int l_glSampleCoverage(lua_State *L)
{
  CALL("glSampleCoverage", 2);
  GLfloat value = float_arg(L, 1);
  GLboolean invert = check_glbool(L, 2);
  glSampleCoverage(value, invert);
  gl_check(L, "glSampleCoverage");
  return 0;
}

static const luaL_Reg point_funcs[] = {
  {"glPointParameterf", l_glPointParameterf}, {"glPointParameteri", l_glPointParameteri},
  {"glPointParameterfv", l_glPointParameterfv}, {"glPointParameteriv", l_glPointParameteriv},
  {"glSampleCoverage", l_glSampleCoverage},
  {NULL, NULL}
};

void open_gl_points(lua_State *L)
{
  bind_register(L, point_funcs);
}
