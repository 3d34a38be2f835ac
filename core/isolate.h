/* Process isolation for untrusted work: each task runs in a forked child,
 * so a crash or a hang, even one inside Mesa, costs that task only.
 *
 * fork() after an OSMesa context exists hangs while llvmpipe's rasterizer
 * threads run, so the host sets LP_NUM_THREADS=0 before the first context
 * of a process that will fork (see main.c); a forked child then renders
 * single-threaded, which is also the right use of the cores when --jobs
 * children run side by side. */
#ifndef GLSANDBOX_ISOLATE_H
#define GLSANDBOX_ISOLATE_H

#include <lua.h>

#define ISOLATE_MAX_JOBS 64
#define ISOLATE_MAX_OUTPUT ((size_t)64 << 20)

void isolate_open(lua_State *L);

#endif
