#include "glu_util.h"
#include "bind_state.h"

#include <lauxlib.h>
#include <math.h>
#include <stdlib.h>

const char *glu_name_of(const GluName *names, GLenum value)
{
  for (int i = 0; names[i].name; i++)
    if (names[i].value == value) return names[i].name;
  return NULL;
}

GLenum glu_check_name(lua_State *L, int arg, const GluName *names, const char *fn)
{
  lua_Integer v = luaL_checkinteger(L, arg);
  for (int i = 0; names[i].name; i++)
    if ((lua_Integer)names[i].value == v) return names[i].value;
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (int i = 0; names[i].name; i++) {
    if (i) luaL_addstring(&b, names[i + 1].name ? ", " : " or ");
    luaL_addstring(&b, names[i].name);
  }
  luaL_pushresult(&b);
  return (GLenum)luaL_error(L, "%s: argument %d is %I, which this call does not take; pass %s", fn, arg, v,
                            lua_tostring(L, -1));
}

int glu_protected(lua_State *L, int *failed, lua_CFunction fn, void *arg)
{
  if (*failed) return 0;
  if (!lua_checkstack(L, 4)) {
    *failed = GLU_STACK_FULL;  /* nothing pushed: there is no room */
    return 0;
  }
  lua_pushcfunction(L, fn);
  lua_pushlightuserdata(L, arg);
  if (lua_pcall(L, 1, 0, 0) == LUA_OK) return 1;
  *failed = GLU_FAILED;
  return 0;
}

_Noreturn void glu_raise_failure(lua_State *L, int failed, const char *fn)
{
  if (failed == GLU_STACK_FULL) luaL_error(L, "%s: the Lua stack is full, so its callback could not run", fn);
  if (lua_type(L, -1) == LUA_TSTRING)
    lua_pushfstring(L, "%s (in a callback %s ran)", lua_tostring(L, -1), fn);
  lua_error(L);
  abort();  /* lua_error does not return; the compiler can't know */
}

void glu_close_begin(lua_State *L, int in_begin_before)
{
  BindState *B = bind_state(L);
  if (in_begin_before || !B->in_begin) return;
  B->in_begin = 0;
  if (B->skipping) {
    B->skipping = 0;
    return;
  }
  glEnd();
  while (glGetError() != GL_NO_ERROR) {}
}

void glu_check_coords(lua_State *L, int arg, int n, GLdouble *out)
{
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_Integer len = luaL_len(L, arg);
  if (len < n) luaL_argerror(L, arg, lua_pushfstring(L, "table of at least %d numbers expected, got %I", n, len));
  for (int i = 0; i < n; i++) {
    int t = lua_geti(L, arg, i + 1);
    int ok;
    lua_Number v = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (t != LUA_TNUMBER || !ok)
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s, number expected", i + 1, lua_typename(L, t)));
    if (!isfinite(v))
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s; pass finite numbers", i + 1, isnan(v) ? "NaN" : "infinite"));
    out[i] = v;
  }
}

void glu_object_metatable(lua_State *L, const char *meta, const char *name, lua_CFunction gc, lua_CFunction tostring)
{
  luaL_newmetatable(L, meta);
  lua_pushcfunction(L, gc);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pushstring(L, name);
  lua_setfield(L, -2, "__name");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 1);
}
