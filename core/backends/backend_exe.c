#include "backend_exe.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#ifndef GLSANDBOX_BACKENDS
#error "GLSANDBOX_BACKENDS must name the backends built in (the Makefile sets it)"
#endif
#ifndef GLSANDBOX_LIBEXEC
#define GLSANDBOX_LIBEXEC "/usr/local/libexec/glsandbox"
#endif

const char *backend_exe_list(void)
{
  return GLSANDBOX_BACKENDS;
}

int backend_exe_built_in(const char *name)
{
  size_t len = strlen(name);
  for (const char *p = GLSANDBOX_BACKENDS; *p;) {
    size_t n = strcspn(p, " ");
    if (n == len && n > 0 && strncmp(p, name, n) == 0) return 1;
    p += n;
    p += strspn(p, " ");
  }
  return 0;
}

void backend_exe_default(char *out, size_t n)
{
  const char *p = GLSANDBOX_BACKENDS + strspn(GLSANDBOX_BACKENDS, " ");
  snprintf(out, n, "%.*s", (int)strcspn(p, " "), p);
}

int backend_exe_path(const char *name, char *out, size_t n)
{
  char self[PATH_MAX];
  ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len > 0) {
    self[len] = '\0';
    char *slash = strrchr(self, '/');
    if (slash) *slash = '\0';
    const char *const places[] = {"%s/glsandbox-%s", "%s/../libexec/glsandbox/glsandbox-%s"};
    for (size_t i = 0; i < sizeof places / sizeof places[0]; i++) {
      snprintf(out, n, places[i], self, name);
      if (access(out, X_OK) == 0) return 0;
    }
  }
  snprintf(out, n, "%s/glsandbox-%s", GLSANDBOX_LIBEXEC, name);
  return access(out, X_OK) == 0 ? 0 : -1;
}
