/* glsandbox's headless executable: a trusted Lua host (lua.c's pattern) that
 * opens the `glsandbox` module and hands the command line to
 * scripts/glsandbox/cli.lua. `run` execs the window executable instead, so
 * this one links no window system at all. */
#include "module.h"

#include <errno.h>
#include <lauxlib.h>
#include <limits.h>
#include <malloc.h>
#include <lualib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef GLSANDBOX_SHARE
#define GLSANDBOX_SHARE "/usr/local/share/glsandbox"
#endif
#ifndef GLSANDBOX_LIBEXEC
#define GLSANDBOX_LIBEXEC "/usr/local/libexec/glsandbox"
#endif

static char exe_dir[PATH_MAX];

static void find_exe_dir(void)
{
  ssize_t n = readlink("/proc/self/exe", exe_dir, sizeof exe_dir - 1);
  if (n <= 0) {
    snprintf(exe_dir, sizeof exe_dir, ".");
    return;
  }
  exe_dir[n] = '\0';
  char *slash = strrchr(exe_dir, '/');
  if (slash) *slash = '\0';
}

static int exists(const char *path)
{
  return access(path, R_OK) == 0;
}

/* The shipped Lua: beside the build tree when run from it, else installed. */
static void scripts_dir(char *out, size_t n)
{
  const char *env = getenv("GLSANDBOX_SCRIPTS");
  if (env && *env) {
    snprintf(out, n, "%s", env);
    return;
  }
  /* The build tree, then an install under any prefix (found from the
   * executable in bin/ or libexec/glsandbox/, so `make install PREFIX=...`
   * needs no rebuild), then the prefix compiled in. */
  static const char *const beside[] = {"%s/../scripts", "%s/../share/glsandbox/scripts",
                                       "%s/../../share/glsandbox/scripts"};
  char probe[PATH_MAX + 96];
  for (size_t i = 0; i < sizeof beside / sizeof beside[0]; i++) {
    snprintf(out, n, beside[i], exe_dir);
    snprintf(probe, sizeof probe, "%s/glsandbox/cli.lua", out);
    if (exists(probe)) return;
  }
  snprintf(out, n, "%s/scripts", GLSANDBOX_SHARE);
}

static int exec_window(int argc, char **argv)
{
  char path[PATH_MAX + 64];
  snprintf(path, sizeof path, "%s/glsandbox-window", exe_dir);
  if (!exists(path)) snprintf(path, sizeof path, "%s/../libexec/glsandbox/glsandbox-window", exe_dir);
  if (!exists(path)) snprintf(path, sizeof path, "%s/glsandbox-window", GLSANDBOX_LIBEXEC);
  (void)argc;
  /* The window checks each save in this executable (check-server). */
  char self[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    setenv("GLSANDBOX_HEADLESS", self, 1);
  }
  argv[0] = path;
  execv(path, argv);
  fprintf(stderr, "glsandbox: cannot start the window (%s): %s\n"
          "  build it with 'make', or render headless with 'glsandbox render SCRIPT -o OUT.png'\n",
          path, strerror(errno));
  return 2;
}

static int traceback_handler(lua_State *L)
{
  const char *msg = lua_tostring(L, 1);
  luaL_traceback(L, L, msg ? msg : "(error object is not a string)", 1);
  return 1;
}

int main(int argc, char **argv)
{
  /* Mesa's immediate mode grows and frees its vertex storage many times a
   * frame; with glibc's default trim threshold each free hands the top of
   * the heap back to the kernel and the next growth faults it in again
   * (about 90 brk calls a frame for 10^5 points, 5x the frame time). Keep
   * freed heap for reuse instead. */
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  find_exe_dir();
  if (argc > 1 && strcmp(argv[1], "run") == 0 && !(argc > 2 && strcmp(argv[2], "--help") == 0))
    return exec_window(argc - 1, argv + 1);
  /* The grader forks workers after rendering the reference, and fork()
   * hangs while llvmpipe's rasterizer threads exist; single-threaded
   * children are also what --jobs wants. Must precede the first context. */
  if (argc > 1 && strcmp(argv[1], "grade") == 0) setenv("LP_NUM_THREADS", "0", 0);
  /* Every render allocates and frees frames of a few hundred KiB; with
   * glibc's defaults each comes from a fresh mmap and page-faults anew
   * (setting the trim threshold above turns off glibc's adaptive mmap
   * threshold). In forked grading workers that cost a quarter of grading,
   * and a fifth of each reload's render in watch and in the window's save
   * check. Those commands take them from the heap (kept, as above). */
  if (argc > 1 && (strcmp(argv[1], "grade") == 0 || strcmp(argv[1], "watch") == 0 ||
                   strcmp(argv[1], "check-server") == 0)) {
    mallopt(M_MMAP_THRESHOLD, 16 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
  }

  lua_State *L = luaL_newstate();
  if (!L) {
    fprintf(stderr, "glsandbox: out of memory\n");
    return 3;
  }
  luaL_openlibs(L);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_glsandbox);
  lua_setfield(L, -2, "glsandbox");
  lua_pop(L, 1);

  char dir[PATH_MAX + 64];
  scripts_dir(dir, sizeof dir);
  /* Our scripts first, then Lua 5.4's paths, then busted's (Debian ships
   * busted's pure-Lua files under the 5.1 tree only). */
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "path");
  lua_pushfstring(L, "%s/?.lua;%s/?/init.lua;%s;/usr/share/lua/5.1/?.lua;/usr/share/lua/5.1/?/init.lua",
                  dir, dir, lua_tostring(L, -1));
  lua_setfield(L, -3, "path");
  lua_pop(L, 2);

  lua_createtable(L, argc, 1);
  for (int i = 0; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i);
  }
  lua_setglobal(L, "arg");

  lua_pushcfunction(L, traceback_handler);
  char cli[PATH_MAX + 96];
  snprintf(cli, sizeof cli, "%s/glsandbox/cli.lua", dir);
  if (luaL_loadfilex(L, cli, "t") != LUA_OK) {
    fprintf(stderr, "glsandbox: cannot load its own scripts: %s\n", lua_tostring(L, -1));
    lua_close(L);
    return 3;
  }
  lua_createtable(L, argc, 0);
  for (int i = 1; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i);
  }
  int status = lua_pcall(L, 1, 1, 1);
  int code;
  if (status != LUA_OK) {
    /* A bug in glsandbox itself, not in the user's script. */
    fprintf(stderr, "glsandbox: internal error: %s\n", lua_tostring(L, -1));
    code = 3;
  } else {
    code = lua_isinteger(L, -1) ? (int)lua_tointeger(L, -1) : 0;
  }
  fflush(stdout);
  lua_close(L);
  return code;
}
