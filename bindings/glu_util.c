#include "glu_util.h"

#include <lauxlib.h>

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
