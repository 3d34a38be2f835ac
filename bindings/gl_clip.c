/* Clip planes: glClipPlane and glGetClipPlane, for every plane the context
 * has (GL_MAX_CLIP_PLANES, 8 in Mesa; GL 1.x names six, GL_CLIP_PLANE0 + i
 * reaches the rest, as in C). The planes are GL's state, kept by
 * glPushAttrib(GL_TRANSFORM_BIT). */
#include "check.h"

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

static GLenum clip_plane_arg(lua_State *L, int arg)
{
  GLint max = 6;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &max);
  lua_Integer v = luaL_checkinteger(L, arg);
  if (v < GL_CLIP_PLANE0 || v >= GL_CLIP_PLANE0 + max)
    luaL_argerror(L, arg, lua_pushfstring(L, "%I is no clip plane: pass GL_CLIP_PLANE0 .. GL_CLIP_PLANE0 + %d "
                                          "(GL_MAX_CLIP_PLANES is %d)", v, max - 1, max));
  return (GLenum)v;
}

static int l_glClipPlane(lua_State *L)
{
  CALL("glClipPlane", 2);
  GLenum plane = clip_plane_arg(L, 1);
  GLdouble eq[4];
  check_number_table(L, 2, 4, eq);
  glClipPlane(plane, eq);
  gl_check(L, "glClipPlane");
  return 0;
}

/* The plane's {a, b, c, d} in eye coordinates, as GL keeps it (C's out
 * array as a table). */
static int l_glGetClipPlane(lua_State *L)
{
  CALL("glGetClipPlane", 1);
  GLenum plane = clip_plane_arg(L, 1);
  GLdouble eq[4] = {0, 0, 0, 0};
  glGetClipPlane(plane, eq);
  gl_check(L, "glGetClipPlane");
  lua_createtable(L, 4, 0);
  for (int i = 0; i < 4; i++) {
    lua_pushnumber(L, eq[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

static const luaL_Reg clip_funcs[] = {
  {"glClipPlane", l_glClipPlane}, {"glGetClipPlane", l_glGetClipPlane},
  {NULL, NULL}
};

void open_gl_clip(lua_State *L)
{
  bind_register(L, clip_funcs);
}
