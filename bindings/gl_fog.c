/* Fog: glFog{f,i}{,v}. The fog coordinate calls (glFogCoord{f,d}{,v}) are
 * per-vertex calls, generated into gl_vertex.c. Every fog value is GL's
 * state, read back with glGet (GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START,
 * GL_FOG_END, GL_FOG_COLOR, GL_FOG_INDEX, GL_FOG_COORD_SRC) and kept by
 * glPushAttrib(GL_FOG_BIT); GL itself refuses a bad value (a negative
 * density, an unknown mode), reported at the line. */
#include "check.h"

#include <float.h>
#include <math.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

/* GL 1.4's GL_FOG_COORD_SRC is no FogParameter of gl.xml's GL 1.x groups. */
static GLenum fog_pname(lua_State *L)
{
  lua_Integer v = luaL_checkinteger(L, 1);
  if (v == GL_FOG_COORD_SRC) return GL_FOG_COORD_SRC;
  return enum_check(L, 1, K_FOG_PARAM);
}

static int fog_count(GLenum pname)
{
  return pname == GL_FOG_COLOR ? 4 : 1;
}

static void scalar_pname(lua_State *L, GLenum pname, const char *vector_fn)
{
  if (fog_count(pname) != 1)
    luaL_argerror(L, 1, lua_pushfstring(L, "GL_FOG_COLOR takes 4 values: use %s(GL_FOG_COLOR, {r, g, b, a})", vector_fn));
}

static int l_glFogf(lua_State *L)
{
  CALL("glFogf", 2);
  GLenum pname = fog_pname(L);
  scalar_pname(L, pname, "glFogfv");
  lua_Number v = check_finite(L, 2);
  if (fabs(v) > FLT_MAX) luaL_argerror(L, 2, "overflows a GLfloat");
  glFogf(pname, (GLfloat)v);
  gl_check(L, "glFogf");
  return 0;
}

static int l_glFogi(lua_State *L)
{
  CALL("glFogi", 2);
  GLenum pname = fog_pname(L);
  scalar_pname(L, pname, "glFogiv");
  GLint v = (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  glFogi(pname, v);
  gl_check(L, "glFogi");
  return 0;
}

/* The vector forms take a table of the pname's count; a scalar pname also
 * takes a plain number, as glLightfv does. */
static int l_glFogfv(lua_State *L)
{
  CALL("glFogfv", 2);
  GLenum pname = fog_pname(L);
  int n = fog_count(pname);
  GLfloat v[4] = {0, 0, 0, 0};
  if (n == 1 && lua_type(L, 2) == LUA_TNUMBER) {
    v[0] = (GLfloat)check_finite(L, 2);
  } else {
    int count;
    check_float_table(L, 2, n, n, v, &count);
  }
  glFogfv(pname, v);
  gl_check(L, "glFogfv");
  return 0;
}

static int l_glFogiv(lua_State *L)
{
  CALL("glFogiv", 2);
  GLenum pname = fog_pname(L);
  int n = fog_count(pname);
  GLint v[4] = {0, 0, 0, 0};
  if (n == 1 && lua_type(L, 2) == LUA_TNUMBER) {
    v[0] = (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  } else {
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_Integer len = luaL_len(L, 2);
    if (len != n) luaL_argerror(L, 2, lua_pushfstring(L, "table of %d integers expected, got %I", n, len));
    for (int i = 0; i < n; i++) v[i] = (GLint)table_element(L, 2, i + 1, 1, INT32_MIN, INT32_MAX);
  }
  glFogiv(pname, v);
  gl_check(L, "glFogiv");
  return 0;
}

static const luaL_Reg fog_funcs[] = {
  {"glFogf", l_glFogf}, {"glFogi", l_glFogi}, {"glFogfv", l_glFogfv}, {"glFogiv", l_glFogiv},
  {NULL, NULL}
};

void open_gl_fog(lua_State *L)
{
  bind_register(L, fog_funcs);
}
