#include "watch.h"
#include "sandbox.h"

#include <errno.h>
#include <lauxlib.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

typedef struct {
  char path[512];
  char dir[512];
  const char *base;
  int wd;
  uint64_t loaded;       /* hash of the content last loaded; 0 = missing */
  struct stat st;        /* for the polling fallback */
} Watched;

struct Watcher {
  int fd;                /* inotify, or -1 when polling */
  Watched files[WATCH_MAX_FILES];
  int n;
};

/* FNV-1a over the file's bytes: 0 stands for "missing or unreadable". */
static uint64_t content_hash(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return 0;
  uint64_t h = 1469598103934665603ULL;
  unsigned char buf[65536];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0)
    for (size_t i = 0; i < n; i++) h = (h ^ buf[i]) * 1099511628211ULL;
  fclose(f);
  return h ? h : 1;
}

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
  if (w->fd >= 0) close(w->fd);
  free(w);
}

const char *watcher_mode(const Watcher *w)
{
  return w->fd >= 0 ? "inotify" : "polling";
}

int watcher_set(Watcher *w, const char *const *paths, int n)
{
  if (w->fd >= 0)
    for (int i = 0; i < w->n; i++)
      if (w->files[i].wd >= 0) inotify_rm_watch(w->fd, w->files[i].wd);
  if (n > WATCH_MAX_FILES) n = WATCH_MAX_FILES;
  w->n = n;
  for (int i = 0; i < n; i++) {
    Watched *f = &w->files[i];
    snprintf(f->path, sizeof f->path, "%s", paths[i]);
    snprintf(f->dir, sizeof f->dir, "%s", paths[i]);
    char *slash = strrchr(f->dir, '/');
    if (slash) {
      *slash = '\0';
      if (!f->dir[0]) snprintf(f->dir, sizeof f->dir, "/");
      f->base = f->path + (slash - f->dir) + 1;
    } else {
      snprintf(f->dir, sizeof f->dir, ".");
      f->base = f->path;
    }
    f->wd = -1;
    if (w->fd >= 0)
      f->wd = inotify_add_watch(w->fd, f->dir, IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM);
    f->loaded = content_hash(f->path);
    if (stat(f->path, &f->st) != 0) memset(&f->st, 0, sizeof f->st);
  }
  return 0;
}

/* A changed file: one present whose content differs from what was loaded.
 * A missing file is not a change: an editor's save may be mid-rename, or
 * the student deleted it and will save it again. */
static int changed_file(Watcher *w)
{
  for (int i = 0; i < w->n; i++) {
    uint64_t h = content_hash(w->files[i].path);
    if (h != 0 && h != w->files[i].loaded) {
      w->files[i].loaded = h;
      return i;
    }
  }
  return -1;
}

static int drain_events(Watcher *w)
{
  char buf[8192] __attribute__((aligned(__alignof__(struct inotify_event))));
  int relevant = 0;
  for (;;) {
    ssize_t len = read(w->fd, buf, sizeof buf);
    if (len <= 0) break;
    for (char *p = buf; p < buf + len;) {
      struct inotify_event *ev = (struct inotify_event *)p;
      for (int i = 0; i < w->n; i++)
        if (ev->wd == w->files[i].wd && ev->len && strcmp(ev->name, w->files[i].base) == 0) relevant = 1;
      p += sizeof *ev + ev->len;
    }
  }
  return relevant;
}

static int stat_changed(Watcher *w)
{
  int any = 0;
  for (int i = 0; i < w->n; i++) {
    struct stat st;
    if (stat(w->files[i].path, &st) != 0) memset(&st, 0, sizeof st);
    if (st.st_mtim.tv_sec != w->files[i].st.st_mtim.tv_sec || st.st_mtim.tv_nsec != w->files[i].st.st_mtim.tv_nsec ||
        st.st_size != w->files[i].st.st_size || st.st_ino != w->files[i].st.st_ino) {
      w->files[i].st = st;
      any = 1;
    }
  }
  return any;
}

int watcher_wait(Watcher *w, int timeout_ms)
{
  double deadline = timeout_ms < 0 ? 1e300 : monotonic_seconds() + timeout_ms / 1000.0;
  for (;;) {
    double left = deadline - monotonic_seconds();
    if (left <= 0) return -1;
    int slice = left > 3600 ? 3600000 : (int)(left * 1000) + 1;
    int activity;
    if (w->fd >= 0) {
      struct pollfd pfd = {w->fd, POLLIN, 0};
      int r = poll(&pfd, 1, slice);
      if (r < 0 && errno != EINTR) return -1;
      activity = r > 0 && drain_events(w);
      /* Wait out the burst: each further event restarts the quiet time. */
      while (activity) {
        r = poll(&pfd, 1, WATCH_QUIET_MS);
        if (r <= 0) break;
        drain_events(w);
      }
    } else {
      usleep((useconds_t)(slice < WATCH_POLL_MS ? slice : WATCH_POLL_MS) * 1000);
      activity = stat_changed(w);
      while (activity) {
        usleep(WATCH_QUIET_MS * 1000);
        if (!stat_changed(w)) break;
      }
    }
    if (activity) {
      int i = changed_file(w);
      if (i >= 0) return i;
    }
  }
}

/* {====== Lua: gs.watch(paths, {polling = bool}) -> watcher */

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
  int n = (int)luaL_len(L, t);
  if (n > WATCH_MAX_FILES) n = WATCH_MAX_FILES;
  for (int i = 0; i < n; i++) {
    lua_geti(L, t, i + 1);
    paths[i] = luaL_checkstring(L, -1);
    lua_pop(L, 1);  /* the string stays alive in the table */
  }
  return watcher_set(w, paths, n);
}

static int l_watch(lua_State *L)
{
  int polling = 0;
  if (lua_istable(L, 2)) {
    lua_getfield(L, 2, "polling");
    polling = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  Watcher **box = lua_newuserdatauv(L, sizeof *box, 0);
  *box = watcher_new(polling);
  if (!*box) return luaL_error(L, "watch: out of memory");
  luaL_setmetatable(L, WATCHER_MT);
  set_from_table(L, *box, 1);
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
  int i = watcher_wait(*w, t < 0 ? -1 : (int)(t * 1000));
  if (i < 0) return 0;
  lua_pushstring(L, (*w)->files[i].path);
  return 1;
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
