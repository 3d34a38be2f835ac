/* Choosing the headless backend inside one backend's executable (see
 * backend_exe.h): build/glsandbox has chosen already, so this only records
 * the choice and, for an executable started directly with another
 * backend's name, execs that one.
 *
 * gs.backends()              names built in, the default first
 * gs.use_backend(name, args) records the choice in GLSANDBOX_BACKEND for
 *                            child processes, and execs the executable of
 *                            another backend with args; returns nil and a
 *                            message when that one isn't there
 * gs.backend_info()          {name =, where =, renderer =, version =} from a
 *                            1x1 surface, or nil and a message */
#include "backend_choice.h"
#include "backend.h"
#include "backend_exe.h"

#include <GL/gl.h>
#include <errno.h>
#include <lauxlib.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int l_backends(lua_State *L)
{
  lua_newtable(L);
  const char *p = backend_exe_list();
  int n = 0;
  while (*p) {
    size_t len = strcspn(p, " ");
    if (len) {
      lua_pushlstring(L, p, len);
      lua_rawseti(L, -2, ++n);
    }
    p += len;
    p += strspn(p, " ");
  }
  return 1;
}

static int l_use_backend(lua_State *L)
{
  const char *name = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  if (setenv("GLSANDBOX_BACKEND", name, 1) != 0) return luaL_error(L, "setenv: %s", strerror(errno));
  if (strcmp(name, surface_backend_name()) == 0) return 0;
  char path[PATH_MAX + 96];
  if (backend_exe_path(name, path, sizeof path) != 0) {
    lua_pushnil(L);
    lua_pushfstring(L, "the %s backend is built in but its executable is missing (last looked for %s); "
                    "rebuild with 'make'", name, path);
    return 2;
  }
  lua_Integer argc = luaL_len(L, 2);
  if (argc < 0 || argc > 100000) return luaL_error(L, "use_backend: bad argument count");
  char **argv = lua_newuserdatauv(L, sizeof(char *) * (size_t)(argc + 2), 0);
  argv[0] = path;
  for (lua_Integer i = 1; i <= argc; i++) {
    lua_rawgeti(L, 2, i);
    argv[i] = (char *)luaL_checkstring(L, -1);
    lua_pop(L, 1); /* the string stays alive in the table */
  }
  argv[argc + 1] = NULL;
  fflush(NULL);
  execv(path, argv);
  lua_pushnil(L);
  lua_pushfstring(L, "cannot start the %s backend (%s): %s", name, path, strerror(errno));
  return 2;
}

static int l_backend_info(lua_State *L)
{
  SurfaceSpec spec = {.width = 1, .height = 1};
  char err[512];
  Surface *s = surface_open(&spec, err, sizeof err);
  if (!s) {
    lua_pushnil(L);
    lua_pushstring(L, err);
    return 2;
  }
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  const char *version = (const char *)glGetString(GL_VERSION);
  lua_createtable(L, 0, 4);
  lua_pushstring(L, surface_backend_name());
  lua_setfield(L, -2, "name");
  lua_pushstring(L, surface_backend_where());
  lua_setfield(L, -2, "where");
  lua_pushstring(L, renderer ? renderer : "(no GL_RENDERER)");
  lua_setfield(L, -2, "renderer");
  lua_pushstring(L, version ? version : "(no GL_VERSION)");
  lua_setfield(L, -2, "version");
  surface_close(s);
  return 1;
}

void backend_choice_open(lua_State *L)
{
  static const luaL_Reg funcs[] = {
    {"backends", l_backends}, {"use_backend", l_use_backend}, {"backend_info", l_backend_info},
    {NULL, NULL}
  };
  luaL_setfuncs(L, funcs, 0);
}
