/* The registry: the one entry point that gives a scene's Lua state its
 * OpenGL. It is the only file that knows the area files (areas.h). */
#include "bindings.h"
#include "names.h"

void bindings_open(lua_State *L)
{
  lua_pushglobaltable(L);
  enums_push_globals(L, lua_gettop(L));
  /* GL_TRUE and GL_FALSE are Lua booleans, not 1 and 0: in Lua 0 is true,
   * so `if glIsEnabled(GL_BLEND) then` and `== GL_TRUE` must both keep their
   * C meaning. Every boolean parameter also takes 0 and 1. */
  lua_pushboolean(L, 1);
  lua_setfield(L, -2, "GL_TRUE");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "GL_FALSE");
  lua_pop(L, 1);
#define AREA(name) open_##name(L);
#include "areas.h"
#undef AREA
  names_install(L);
}
