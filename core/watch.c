#include "watch.h"
#include "sandbox.h"

#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

typedef struct {
  char path[512];
  char dir[512];
  const char *base;
  int wd;                /* inotify watch on dir; -1: this file is polled */
  uint64_t loaded;       /* hash of the content last loaded; 0 = missing or empty */
  uint64_t seen;         /* polling: the hash at the last look */
  struct stat st;        /* polling: the stat at the last look */
  int active;            /* an event or a stat change in the current burst */
  int settle_ms;         /* the wait its last event or look calls for (watch.h) */
  double under_way;      /* polling: when a look first found it missing or
                            empty in this burst (monotonic s); 0: it didn't */
} Watched;

struct Watcher {
  int fd;                /* inotify, or -1 when polling */
  Watched files[WATCH_MAX_FILES];
  int n;
  int catches_signals;
  struct sigaction old_int, old_term;
};

/* FNV-1a over the file's bytes: 0 stands for "missing, unreadable or empty",
 * the states an editor's save passes through on its way to the new text. */
static uint64_t content_hash(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return 0;
  uint64_t h = 1469598103934665603ULL;
  unsigned char buf[65536];
  size_t n, total = 0;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
    for (size_t i = 0; i < n; i++) h = (h ^ buf[i]) * 1099511628211ULL;
    total += n;
  }
  fclose(f);
  if (total == 0) return 0;
  return h ? h : 1;
}

static double realtime_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double mtime_seconds(const struct stat *st)
{
  return (double)st->st_mtim.tv_sec + (double)st->st_mtim.tv_nsec * 1e-9;
}

/* {====== signals: SIGINT/SIGTERM end a wait, through a self-pipe so that a
 * signal arriving just before poll() still wakes it */

static volatile sig_atomic_t signals_seen;
static int signal_pipe[2] = {-1, -1};

static void on_signal(int sig)
{
  if (signals_seen++) {
    /* The second one: the caller did not stop, so end as the user asked. */
    signal(sig, SIG_DFL);
    raise(sig);
    return;
  }
  int saved = errno;
  if (write(signal_pipe[1], "x", 1) < 0) { /* the flag alone still ends the next wait */ }
  errno = saved;
}

int watcher_catch_signals(Watcher *w)
{
  if (w->catches_signals) return 0;
  if (signal_pipe[0] < 0) {
    if (pipe(signal_pipe) != 0) return -1;
    for (int i = 0; i < 2; i++) {
      fcntl(signal_pipe[i], F_SETFL, O_NONBLOCK);
      fcntl(signal_pipe[i], F_SETFD, FD_CLOEXEC);
    }
  }
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  /* No SA_RESTART: the wait's poll() returns EINTR at once. */
  if (sigaction(SIGINT, &sa, &w->old_int) != 0) return -1;
  if (sigaction(SIGTERM, &sa, &w->old_term) != 0) {
    sigaction(SIGINT, &w->old_int, NULL);
    return -1;
  }
  w->catches_signals = 1;
  return 0;
}

/* }====== */

Watcher *watcher_new(int force_polling)
{
  Watcher *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->fd = force_polling ? -1 : inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  return w;
}

void watcher_free(Watcher *w)
{
  if (!w) return;
  if (w->catches_signals) {
    sigaction(SIGINT, &w->old_int, NULL);
    sigaction(SIGTERM, &w->old_term, NULL);
  }
  if (w->fd >= 0) close(w->fd);
  free(w);
}

const char *watcher_mode(const Watcher *w)
{
  return w->fd >= 0 ? "inotify" : "polling";
}

int watcher_fd(const Watcher *w)
{
  return w->fd;
}

const char *watcher_path(const Watcher *w, int index)
{
  return index >= 0 && index < w->n ? w->files[index].path : NULL;
}

static void split_path(Watched *f, const char *path)
{
  snprintf(f->path, sizeof f->path, "%s", path);
  snprintf(f->dir, sizeof f->dir, "%s", path);
  char *slash = strrchr(f->dir, '/');
  if (slash) {
    f->base = f->path + (slash - f->dir) + 1;
    *slash = '\0';
    if (!f->dir[0]) snprintf(f->dir, sizeof f->dir, "/");
  } else {
    snprintf(f->dir, sizeof f->dir, ".");
    f->base = f->path;
  }
}

static void look_now(Watched *f)
{
  if (stat(f->path, &f->st) != 0) memset(&f->st, 0, sizeof f->st);
  f->seen = content_hash(f->path);
}

int watcher_set(Watcher *w, const char *const *paths, int n)
{
  if (n > WATCH_MAX_FILES) n = WATCH_MAX_FILES;
  Watched next[WATCH_MAX_FILES];
  for (int i = 0; i < n; i++) {
    Watched *f = &next[i];
    memset(f, 0, sizeof *f);
    int kept = 0;
    for (int j = 0; j < w->n && !kept; j++)
      if (strcmp(w->files[j].path, paths[i]) == 0) {
        *f = w->files[j];
        kept = 1;
      }
    split_path(f, paths[i]);  /* base points into f itself, not the old slot */
    /* Watching a folder already watched returns its existing descriptor, so
     * there is no moment in which a save goes unseen. */
    f->wd = w->fd >= 0 ? inotify_add_watch(w->fd, f->dir, IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_CREATE |
                                                              IN_DELETE | IN_MOVED_FROM)
                       : -1;
    if (!kept) {
      look_now(f);
      f->loaded = f->seen;
    }
    f->active = 0;
  }
  /* Then drop the folders no longer needed. */
  for (int j = 0; j < w->n; j++) {
    int wd = w->files[j].wd, used = 0;
    if (wd < 0) continue;
    for (int i = 0; i < n; i++) used |= next[i].wd == wd;
    for (int k = 0; k < j; k++) used |= w->files[k].wd == wd;  /* removed once */
    if (!used) inotify_rm_watch(w->fd, wd);
  }
  for (int i = 0; i < n; i++) {
    w->files[i] = next[i];
    split_path(&w->files[i], next[i].path);
  }
  w->n = n;
  return 0;
}

/* inotify events since the last call: marks the files they name. */
static int drain_events(Watcher *w)
{
  char buf[8192] __attribute__((aligned(__alignof__(struct inotify_event))));
  int relevant = 0;
  for (;;) {
    ssize_t len = read(w->fd, buf, sizeof buf);
    if (len <= 0) break;
    for (char *p = buf; p < buf + len;) {
      struct inotify_event *ev = (struct inotify_event *)p;
      for (int i = 0; i < w->n; i++) {
        Watched *f = &w->files[i];
        if (ev->mask & IN_Q_OVERFLOW) {
          f->active = relevant = 1;  /* events were lost: look at everything */
          f->settle_ms = WATCH_QUIET_MS;
        } else if (ev->wd == f->wd && (ev->mask & IN_IGNORED)) {
          f->wd = -1;                /* the folder went away: poll this file */
          look_now(f);
          f->active = relevant = 1;
          f->settle_ms = WATCH_SETTLE_MS;
        } else if (ev->wd == f->wd && ev->len && strcmp(ev->name, f->base) == 0) {
          f->active = relevant = 1;
          f->settle_ms = (ev->mask & IN_MOVED_TO) ? 0 : (ev->mask & IN_CLOSE_WRITE) ? WATCH_SETTLE_MS : WATCH_QUIET_MS;
        }
      }
      p += sizeof *ev + ev->len;
    }
  }
  return relevant;
}

/* The polled files (all of them without inotify): a stat change, or a new
 * hash while the mtime is recent enough to hide a rewrite. Each change sets
 * the file's next look (watch.h): soon while its save is under way, after
 * the settle once it has content. */
static int poll_files(Watcher *w)
{
  int any = 0;
  double now = -1;
  for (int i = 0; i < w->n; i++) {
    Watched *f = &w->files[i];
    if (f->wd >= 0) continue;
    struct stat st;
    if (stat(f->path, &st) != 0) memset(&st, 0, sizeof st);
    int moved = st.st_mtim.tv_sec != f->st.st_mtim.tv_sec || st.st_mtim.tv_nsec != f->st.st_mtim.tv_nsec ||
                st.st_size != f->st.st_size || st.st_ino != f->st.st_ino;
    if (now < 0) now = realtime_seconds();
    int racy = st.st_ino != 0 && now - mtime_seconds(&st) < WATCH_RACY_SECONDS;
    if (!moved && !racy) continue;
    /* Missing or empty (stat says so, no need to read): nothing to load. */
    uint64_t h = st.st_size > 0 ? content_hash(f->path) : 0;
    if (moved || h != f->seen) {
      f->st = st;
      f->seen = h;
      f->active = any = 1;
      if (h) {
        f->settle_ms = WATCH_SETTLE_MS;
        f->under_way = 0;
      } else {
        f->settle_ms = WATCH_UNDER_WAY_MS;
        if (f->under_way == 0) f->under_way = monotonic_seconds();
      }
    }
  }
  return any;
}

/* A polled file of the current burst last seen missing or empty, for less
 * than WATCH_QUIET_MS: its save is under way, so look again soon. After
 * that it is a deleted file, looked at on the usual poll. */
static int polled_under_way(const Watcher *w)
{
  double now = -1;
  for (int i = 0; i < w->n; i++) {
    const Watched *f = &w->files[i];
    if (f->wd >= 0 || !f->active || f->under_way == 0) continue;
    if (now < 0) now = monotonic_seconds();
    if (now - f->under_way < WATCH_QUIET_MS / 1000.0) return 1;
  }
  return 0;
}

static int any_polled(const Watcher *w)
{
  for (int i = 0; i < w->n; i++)
    if (w->files[i].wd < 0) return 1;
  return 0;
}

/* Sleeps up to ms on the inotify descriptor and the signal pipe: 1 when
 * inotify has events, 0 otherwise. */
static int wait_fds(Watcher *w, int ms)
{
  struct pollfd pfd[2];
  int n = 0, ino = -1;
  if (w->fd >= 0) {
    ino = n;
    pfd[n++] = (struct pollfd){w->fd, POLLIN, 0};
  }
  if (w->catches_signals) pfd[n++] = (struct pollfd){signal_pipe[0], POLLIN, 0};
  int r = poll(pfd, (nfds_t)n, ms);
  if (r <= 0) return 0;
  return ino >= 0 && (pfd[ino].revents & POLLIN);
}

/* The wait the files in the current burst call for: the longest of theirs. */
static int settle_ms(const Watcher *w)
{
  int ms = 0;
  for (int i = 0; i < w->n; i++)
    if (w->files[i].active && w->files[i].settle_ms > ms) ms = w->files[i].settle_ms;
  return ms;
}

static int look_for_change(Watcher *w, WatchEvent *ev)
{
  int same = -1;
  for (int i = 0; i < w->n; i++) {
    Watched *f = &w->files[i];
    if (!f->active) continue;
    f->active = 0;
    f->under_way = 0;
    uint64_t h = content_hash(f->path);
    if (h == 0) continue;
    if (h == f->loaded) {
      if (same < 0) same = i;
      continue;
    }
    f->loaded = h;
    struct stat st;
    ev->since_mtime = stat(f->path, &st) == 0 ? realtime_seconds() - mtime_seconds(&st) : 0;
    ev->changed = 1;
    ev->index = i;
    for (int j = i + 1; j < w->n; j++) w->files[j].active = 0;
    return i;
  }
  if (same >= 0) {
    ev->changed = 0;
    ev->index = same;
  }
  return same;
}

int watcher_next(Watcher *w, int timeout_ms, WatchEvent *ev)
{
  memset(ev, 0, sizeof *ev);
  ev->index = -1;
  double deadline = timeout_ms < 0 ? 1e300 : monotonic_seconds() + timeout_ms / 1000.0;
  for (int i = 0; i < w->n; i++) {
    w->files[i].active = 0;
    w->files[i].under_way = 0;
  }
  /* A timeout of 0 still looks once: the window asks that way between its
   * frames. */
  for (int first = 1;; first = 0) {
    if (signals_seen && w->catches_signals) {
      ev->interrupted = 1;
      return -1;
    }
    double left = deadline - monotonic_seconds();
    if (left <= 0 && !first) return -1;
    int slice = left <= 0 ? 0 : left > 3600 ? 3600000 : (int)(left * 1000) + 1;
    int polled = any_polled(w);
    if (polled && slice > WATCH_POLL_MS) slice = WATCH_POLL_MS;
    /* Polling, the first look is taken before any sleep: a save made while
     * the caller was busy (rendering the last one) is seen now, not a poll
     * later. */
    if (polled && first) slice = 0;
    int activity = wait_fds(w, slice) && drain_events(w);
    if (polled) activity |= poll_files(w);
    /* Wait out the save: each further event restarts the wait, which is
     * as long as the latest events call for. A wait of 0 still takes the
     * events already queued. */
    while (activity && !signals_seen) {
      int more = wait_fds(w, settle_ms(w)) && drain_events(w);
      if (any_polled(w)) more |= poll_files(w);
      if (!more && !polled_under_way(w)) break;
    }
    if (activity && look_for_change(w, ev) >= 0) return ev->index;
  }
}

int watcher_wait(Watcher *w, int timeout_ms)
{
  double deadline = timeout_ms < 0 ? 1e300 : monotonic_seconds() + timeout_ms / 1000.0;
  WatchEvent ev;
  for (int first = 1;; first = 0) {
    double left = deadline - monotonic_seconds();
    if (timeout_ms >= 0 && left <= 0 && !first) return -1;
    int i = watcher_next(w, timeout_ms < 0 ? -1 : left <= 0 ? 0 : (int)(left * 1000) + 1, &ev);
    if (i < 0 || ev.changed) return i;
  }
}

/* {====== Lua: gs.watch(paths, {polling = bool, signals = bool}) -> watcher
 *   w:wait([timeout_s [, {unchanged = bool}]])
 *     -> path, {changed = bool, since_mtime = s} | nil, "interrupted" | nil
 *   w:set(paths); w:mode() -> "inotify" | "polling" */

#define WATCHER_MT "glsandbox.Watcher"

static Watcher **check_watcher(lua_State *L)
{
  Watcher **w = luaL_checkudata(L, 1, WATCHER_MT);
  if (!*w) luaL_error(L, "watcher is closed");
  return w;
}

static int set_from_table(lua_State *L, Watcher *w, int t)
{
  luaL_checktype(L, t, LUA_TTABLE);
  const char *paths[WATCH_MAX_FILES];
  lua_Integer n = luaL_len(L, t);
  if (n > WATCH_MAX_FILES)
    return luaL_argerror(L, t, lua_pushfstring(L, "at most %d files can be watched", WATCH_MAX_FILES));
  for (int i = 0; i < (int)n; i++) {
    /* Strings only: a number would be converted on the stack, and the
     * converted copy dies with the pop below. */
    if (lua_geti(L, t, i + 1) != LUA_TSTRING) return luaL_argerror(L, t, "paths must be strings");
    size_t len;
    paths[i] = lua_tolstring(L, -1, &len);
    if (len == 0 || len >= sizeof ((Watched *)0)->path) return luaL_argerror(L, t, "a path is empty or too long");
    lua_pop(L, 1);  /* the string stays alive in the table */
  }
  return watcher_set(w, paths, (int)n);
}

static int l_watch(lua_State *L)
{
  int polling = 0, signals = 0;
  if (lua_istable(L, 2)) {
    lua_getfield(L, 2, "polling");
    polling = lua_toboolean(L, -1);
    lua_getfield(L, 2, "signals");
    signals = lua_toboolean(L, -1);
    lua_pop(L, 2);
  }
  Watcher **box = lua_newuserdatauv(L, sizeof *box, 0);
  *box = watcher_new(polling);
  if (!*box) return luaL_error(L, "watch: out of memory");
  luaL_setmetatable(L, WATCHER_MT);
  set_from_table(L, *box, 1);
  if (signals && watcher_catch_signals(*box) != 0)
    return luaL_error(L, "watch: cannot catch SIGINT: %s", strerror(errno));
  return 1;
}

static int l_watcher_set(lua_State *L)
{
  Watcher **w = check_watcher(L);
  set_from_table(L, *w, 2);
  return 0;
}

static int l_watcher_wait(lua_State *L)
{
  Watcher **w = check_watcher(L);
  double t = luaL_optnumber(L, 2, -1);
  luaL_argcheck(L, !isnan(t), 2, "the timeout is a number of seconds");
  int unchanged = 0;
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "unchanged");
    unchanged = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  int ms = t < 0 ? -1 : t > 86400.0 * 24 ? 86400 * 24 * 1000 : (int)(t * 1000);
  WatchEvent ev;
  double deadline = monotonic_seconds() + ms / 1000.0;
  for (;;) {
    int left = ms < 0 ? -1 : (int)((deadline - monotonic_seconds()) * 1000) + 1;
    if (ms >= 0 && left <= 0) return 0;
    int i = watcher_next(*w, ms < 0 ? -1 : left, &ev);
    if (ev.interrupted) {
      lua_pushnil(L);
      lua_pushliteral(L, "interrupted");
      return 2;
    }
    if (i < 0) return 0;
    if (!ev.changed && !unchanged) continue;
    lua_pushstring(L, (*w)->files[i].path);
    lua_createtable(L, 0, 2);
    lua_pushboolean(L, ev.changed);
    lua_setfield(L, -2, "changed");
    lua_pushnumber(L, ev.since_mtime);
    lua_setfield(L, -2, "since_mtime");
    return 2;
  }
}

static int l_watcher_mode(lua_State *L)
{
  lua_pushstring(L, watcher_mode(*check_watcher(L)));
  return 1;
}

static int l_watcher_gc(lua_State *L)
{
  Watcher **w = luaL_checkudata(L, 1, WATCHER_MT);
  watcher_free(*w);
  *w = NULL;
  return 0;
}

void watch_open(lua_State *L)
{
  static const luaL_Reg methods[] = {
    {"set", l_watcher_set}, {"wait", l_watcher_wait}, {"mode", l_watcher_mode}, {NULL, NULL}
  };
  if (luaL_newmetatable(L, WATCHER_MT)) {
    lua_pushcfunction(L, l_watcher_gc);
    lua_setfield(L, -2, "__gc");
    luaL_newlib(L, methods);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
  lua_pushcfunction(L, l_watch);
  lua_setfield(L, -2, "watch");
}

/* }====== */
