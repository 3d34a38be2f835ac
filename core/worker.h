/* A persistent renderer process: the reload loops (watch, the window's
 * validator) render every save in a forked child that lives across
 * reloads, so a crash inside Mesa, an abort or a C call stuck past its
 * budget ends that child only. The child keeps its GL context between
 * requests (llvmpipe's compiled shaders with it); the caller starts a new
 * child after one dies.
 *
 *   local w = gs.worker(function(request) ... return reply end)
 *   local ok, reply_or_reason, position = w:call(request [, timeout_s])
 *   w:pid(), w:close()
 *
 * fork() is safe here because the parent never makes a GL context: the
 * child makes the first one (see isolate.h on fork after a context). */
#ifndef GLSANDBOX_WORKER_H
#define GLSANDBOX_WORKER_H

#include <lua.h>

#define WORKER_MT "glsandbox.Worker"
#define WORKER_MAX_MESSAGE ((size_t)16 << 20)

void worker_open(lua_State *L);

#endif
