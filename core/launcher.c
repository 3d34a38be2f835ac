/* build/glsandbox: picks the headless backend and execs its executable,
 * build/glsandbox-NAME, with the same arguments. It links no GL library, so
 * the backend not chosen is never loaded, and choosing costs an exec, not
 * the dynamic loading of the other backend's libraries (libOSMesa and
 * libLLVM: about 0.1 s of CPU).
 *
 * The choice: --backend NAME (or --backend=NAME) on render, watch, test,
 * grade, exec (before exec's FILE) and --version, else GLSANDBOX_BACKEND,
 * else the first backend built in. A name that is not built in goes to the
 * default backend's executable, whose command line (scripts/glsandbox/
 * backend.lua) says what is wrong. */
#include "backend_exe.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *asked_backend(int argc, char **argv)
{
  static const char *const commands[] = {"render", "watch", "test", "grade", "exec", "--version"};
  if (argc < 2) return NULL;
  int known = 0;
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) known |= strcmp(argv[1], commands[i]) == 0;
  if (!known) return NULL;
  int is_exec = strcmp(argv[1], "exec") == 0;
  const char *flag = NULL;
  for (int i = 2; i < argc; i++) {
    if (strncmp(argv[i], "--backend=", 10) == 0) flag = argv[i] + 10;
    else if (strcmp(argv[i], "--backend") == 0 && i + 1 < argc) flag = argv[++i];
    else if (is_exec && argv[i][0] != '-') break;  /* the program's own arguments */
  }
  return flag;
}

int main(int argc, char **argv)
{
  const char *name = asked_backend(argc, argv);
  if (!name) name = getenv("GLSANDBOX_BACKEND");
  char fallback[64];
  if (!name || !backend_exe_built_in(name)) {
    backend_exe_default(fallback, sizeof fallback);
    name = fallback;
  }
  char path[PATH_MAX + 96];
  if (backend_exe_path(name, path, sizeof path) != 0) {
    fprintf(stderr, "glsandbox: the %s backend's executable is missing (%s); rebuild with 'make'\n", name, path);
    return 3;
  }
  argv[0] = path;
  execv(path, argv);
  fprintf(stderr, "glsandbox: cannot start %s: %s\n", path, strerror(errno));
  return 3;
}
