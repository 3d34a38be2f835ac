/* The headless backends built in and their executables: build/glsandbox
 * (core/launcher.c) picks one and execs build/glsandbox-NAME, installed in
 * the libexec folder. One executable per backend because each needs the
 * gl* symbols of its own library: libOSMesa's reach only Mesa's own
 * dispatch, libOpenGL's (glvnd) reach no OSMesa context. */
#ifndef GLSANDBOX_BACKEND_EXE_H
#define GLSANDBOX_BACKEND_EXE_H

#include <stddef.h>

/* The names built in, space-separated, the default first. */
const char *backend_exe_list(void);
/* Whether name is one of them. */
int backend_exe_built_in(const char *name);
/* The first built in, into out. */
void backend_exe_default(char *out, size_t n);
/* The path of glsandbox-NAME: beside the running executable (the build
 * tree, or libexec for one of them), else in the install's libexec
 * folder, found from the running one or the prefix compiled in. Returns 0,
 * or -1 with the last path tried in out. */
int backend_exe_path(const char *name, char *out, size_t n);

#endif
