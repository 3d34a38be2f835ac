/* Basic lighting and material. The "v" calls take a table where C takes an
 * array; the scalar forms take a number. glColorMaterial is a plain call,
 * generated into gl_plain.c. */
#include "check.h"

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

/* How many values a light or material parameter takes. */
static int param_size(GLenum pname)
{
  switch (pname) {
  case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION:
  case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT:
    return 4;
  case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES:
    return 3;
  default:
    return 1;
  }
}

static void values_arg(lua_State *L, int arg, GLenum pname, GLfloat *v)
{
  int n = param_size(pname), count;
  if (lua_type(L, arg) == LUA_TNUMBER && n == 1) {
    v[0] = (GLfloat)check_finite(L, arg);
    return;
  }
  check_float_table(L, arg, n, n, v, &count);
}

static void scalar_only(lua_State *L, GLenum pname, const char *fn)
{
  if (param_size(pname) != 1)
    luaL_argerror(L, 2, lua_pushfstring(L, "%s takes %d values: use %sv with a table",
                                        enum_name(pname, K_LIGHT_PARAM | K_MATERIAL_PARAM | K_LIGHT_MODEL),
                                        param_size(pname), fn));
}

static int l_glLightfv(lua_State *L)
{
  CALL("glLightfv", 3);
  GLenum light = enum_check(L, 1, K_LIGHT);
  GLenum pname = enum_check(L, 2, K_LIGHT_PARAM);
  GLfloat v[4];
  values_arg(L, 3, pname, v);
  glLightfv(light, pname, v);
  gl_check(L, "glLightfv");
  return 0;
}

static int l_glLightf(lua_State *L)
{
  CALL("glLightf", 3);
  GLenum light = enum_check(L, 1, K_LIGHT);
  GLenum pname = enum_check(L, 2, K_LIGHT_PARAM);
  scalar_only(L, pname, "glLightf");
  glLightf(light, pname, (GLfloat)check_finite(L, 3));
  gl_check(L, "glLightf");
  return 0;
}

static int l_glMaterialfv(lua_State *L)
{
  CALL("glMaterialfv", 3);
  GLenum face = enum_check(L, 1, K_FACE);
  GLenum pname = enum_check(L, 2, K_MATERIAL_PARAM);
  GLfloat v[4];
  values_arg(L, 3, pname, v);
  glMaterialfv(face, pname, v);
  gl_check(L, "glMaterialfv");
  silent_material(L, "glMaterialfv", face, pname);
  return 0;
}

static int l_glMaterialf(lua_State *L)
{
  CALL("glMaterialf", 3);
  GLenum face = enum_check(L, 1, K_FACE);
  GLenum pname = enum_check(L, 2, K_MATERIAL_PARAM);
  scalar_only(L, pname, "glMaterialf");
  glMaterialf(face, pname, (GLfloat)check_finite(L, 3));
  gl_check(L, "glMaterialf");
  silent_material(L, "glMaterialf", face, pname);
  return 0;
}

static int l_glLightModelfv(lua_State *L)
{
  CALL("glLightModelfv", 2);
  GLenum pname = enum_check(L, 1, K_LIGHT_MODEL);
  GLfloat v[4];
  if (lua_isboolean(L, 2) && param_size(pname) == 1) v[0] = check_glbool(L, 2);  /* GL_TRUE */
  else values_arg(L, 2, pname, v);
  glLightModelfv(pname, v);
  gl_check(L, "glLightModelfv");
  return 0;
}

static int l_glLightModeli(lua_State *L)
{
  CALL("glLightModeli", 2);
  GLenum pname = enum_check(L, 1, K_LIGHT_MODEL);
  GLint v = lua_isboolean(L, 2) ? check_glbool(L, 2) : (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  glLightModeli(pname, v);
  gl_check(L, "glLightModeli");
  return 0;
}

/* glGetLightfv(light, pname) and glGetMaterialfv(face, pname) return the
 * value, or a table for the vector parameters. */
static int push_params(lua_State *L, GLenum pname, const GLfloat *v)
{
  int n = param_size(pname);
  if (n == 1) {
    lua_pushnumber(L, v[0]);
    return 1;
  }
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

static int l_glGetLightfv(lua_State *L)
{
  CALL("glGetLightfv", 2);
  GLenum light = enum_check(L, 1, K_LIGHT);
  GLenum pname = enum_check(L, 2, K_LIGHT_PARAM);
  GLfloat v[4] = {0, 0, 0, 0};
  glGetLightfv(light, pname, v);
  gl_check(L, "glGetLightfv");
  return push_params(L, pname, v);
}

static int l_glGetMaterialfv(lua_State *L)
{
  CALL("glGetMaterialfv", 2);
  GLenum face = enum_check(L, 1, K_FACE);
  GLenum pname = enum_check(L, 2, K_MATERIAL_PARAM);
  luaL_argcheck(L, face != GL_FRONT_AND_BACK, 1, "read GL_FRONT or GL_BACK, one face at a time");
  luaL_argcheck(L, pname != GL_AMBIENT_AND_DIFFUSE, 2, "read GL_AMBIENT and GL_DIFFUSE separately");
  GLfloat v[4] = {0, 0, 0, 0};
  glGetMaterialfv(face, pname, v);
  gl_check(L, "glGetMaterialfv");
  return push_params(L, pname, v);
}

static const luaL_Reg light_funcs[] = {
  {"glGetLightfv", l_glGetLightfv}, {"glGetMaterialfv", l_glGetMaterialfv},
  {"glLightfv", l_glLightfv}, {"glLightf", l_glLightf},
  {"glMaterialfv", l_glMaterialfv}, {"glMaterialf", l_glMaterialf},
  {"glLightModelfv", l_glLightModelfv}, {"glLightModeli", l_glLightModeli},
  {NULL, NULL}
};

void open_gl_light(lua_State *L)
{
  bind_register(L, light_funcs);
}
