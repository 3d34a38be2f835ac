/* Watching a script and the files it required, for hot reload. inotify on
 * each file's folder (so an editor's rename-over-the-file save, and a
 * delete then re-create, are seen), with a polling fallback where inotify
 * is missing. A change is reported only when a file's content differs from
 * what was last loaded, after a burst of writes has gone quiet. */
#ifndef GLSANDBOX_WATCH_H
#define GLSANDBOX_WATCH_H

#include <lua.h>
#include <stdint.h>

#define WATCH_MAX_FILES 16
#define WATCH_QUIET_MS 12      /* a burst of writes ends after this much quiet */
#define WATCH_POLL_MS 20       /* the fallback's stat interval */

typedef struct Watcher Watcher;

Watcher *watcher_new(int force_polling);
void watcher_free(Watcher *w);
/* Replaces the watched set and takes their current content as loaded. */
int watcher_set(Watcher *w, const char *const *paths, int n);
/* Waits up to timeout_ms (<0: forever). Returns the index of a changed
 * file, -1 on timeout. */
int watcher_wait(Watcher *w, int timeout_ms);
const char *watcher_mode(const Watcher *w);
void watch_open(lua_State *L);

#endif
