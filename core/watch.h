/* Watching a script and the files it required, for hot reload. inotify on
 * each file's folder (so an editor's rename-over-the-file save, and a
 * delete then re-create, are seen), with a polling fallback where inotify
 * is missing. A change is reported only when a file's content differs from
 * what was last loaded, after a burst of writes has gone quiet. A missing or
 * empty file is never a change: an editor's save passes through both states
 * (rename away, then create, then write). */
#ifndef GLSANDBOX_WATCH_H
#define GLSANDBOX_WATCH_H

#include <lua.h>
#include <stdint.h>

#define WATCH_MAX_FILES 16
#define WATCH_QUIET_MS 12      /* a burst of writes ends after this much quiet */
#define WATCH_POLL_MS 20       /* the fallback's stat interval */
/* A file modified less than this long ago is hashed on every poll, not only
 * when its stat changes: a same-size rewrite within the file system's mtime
 * granularity leaves stat as it was (git's "racy clean" problem). */
#define WATCH_RACY_SECONDS 2.0

typedef struct Watcher Watcher;

typedef struct {
  int index;             /* the file, or -1 (timeout, interruption) */
  int changed;           /* 1: new content; 0: saved with the same content */
  int interrupted;       /* SIGINT or SIGTERM arrived (watcher_catch_signals) */
  double since_mtime;    /* seconds from the file's last modification to when
                            the change was seen, by the real-time clock */
} WatchEvent;

Watcher *watcher_new(int force_polling);
void watcher_free(Watcher *w);
/* Replaces the watched set. A path already watched keeps the content it was
 * last loaded with, so a save made while the reload ran is still seen; a new
 * path takes its current content as loaded. */
int watcher_set(Watcher *w, const char *const *paths, int n);
/* Waits up to timeout_ms (<0: forever). Returns the index of a changed
 * file, -1 on timeout or interruption. */
int watcher_wait(Watcher *w, int timeout_ms);
/* Like watcher_wait, and also returns (ev->changed = 0) when a watched file
 * was saved with the content it already had. */
int watcher_next(Watcher *w, int timeout_ms, WatchEvent *ev);
/* From now on SIGINT and SIGTERM end a wait (ev->interrupted) instead of the
 * process; a second signal ends the process as usual. Until watcher_free. */
int watcher_catch_signals(Watcher *w);
const char *watcher_mode(const Watcher *w);
const char *watcher_path(const Watcher *w, int index);
void watch_open(lua_State *L);

#endif
