/* Watching a script and the files it required, for hot reload. inotify on
 * each file's folder (so an editor's rename-over-the-file save, and a
 * delete then re-create, are seen), with a polling fallback where inotify
 * is missing. A change is reported only when a file's content differs from
 * what was last loaded, once the save is done (see WATCH_QUIET_MS). A missing or
 * empty file is never a change: an editor's save passes through both states
 * (rename away, then create, then write). */
#ifndef GLSANDBOX_WATCH_H
#define GLSANDBOX_WATCH_H

#include <lua.h>
#include <stdint.h>

#define WATCH_MAX_FILES 16
/* After a file's last event, how long to wait for more before looking at
 * it, by what that event says of the save:
 *   a rename onto the name (VS Code, any write-then-rename save): the new
 *     file arrived whole, so nothing is waited for;
 *   a close after writing (in place, Vim, Emacs): the writer is done, but a
 *     formatter or a script may write again at once, and a burst must give
 *     one reload, so a short settle;
 *   anything else (a write still open, a delete, a create): a save under
 *     way, so the quiet time. */
#define WATCH_QUIET_MS 12
#define WATCH_SETTLE_MS 3
/* The polling fallback sees no events, only what a stat and the content
 * show at each look, every WATCH_POLL_MS (about 1% of a core; bench
 * reload.lua measures it). A look that finds new content waits
 * WATCH_SETTLE_MS for one more look, the close-after-write settle: a polled
 * save can't be told finished (VS Code's rename onto the name and Emacs's
 * new file written under it both show a new inode with ctime = mtime), so
 * every save gets the settle that keeps a burst to one reload. A look that
 * finds the file missing or empty has caught a save under way, and on ext4
 * that state lasts: Emacs renames the file to file~ over its last backup,
 * and the name stays missing while the old backup's blocks are freed; an
 * in-place save's open(O_TRUNC) leaves the file empty while its old blocks
 * are freed (2-3 ms, up to 8, on a loaded machine). Such a look is followed
 * by one every WATCH_UNDER_WAY_MS, for up to WATCH_QUIET_MS, so the new
 * content is seen as it lands rather than a whole settle and a poll later. */
#define WATCH_POLL_MS 4
#define WATCH_UNDER_WAY_MS 1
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
/* Waits up to timeout_ms (<0: forever; 0: one look, no sleep, beyond the
 * wait a save under way calls for). Returns the index of a changed file,
 * -1 on timeout or interruption. */
int watcher_wait(Watcher *w, int timeout_ms);
/* Like watcher_wait, and also returns (ev->changed = 0) when a watched file
 * was saved with the content it already had. */
int watcher_next(Watcher *w, int timeout_ms, WatchEvent *ev);
/* From now on SIGINT and SIGTERM end a wait (ev->interrupted) instead of the
 * process; a second signal ends the process as usual. Until watcher_free. */
int watcher_catch_signals(Watcher *w);
const char *watcher_mode(const Watcher *w);
/* The inotify descriptor, for a caller's own poll(); -1 when polling. */
int watcher_fd(const Watcher *w);
const char *watcher_path(const Watcher *w, int index);
void watch_open(lua_State *L);

#endif
