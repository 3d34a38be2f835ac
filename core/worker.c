/* gs.worker(fn): a forked child that answers requests with fn(request),
 * one at a time, until its parent closes it or it dies. See worker.h.
 *
 * Wire, both ways: a one-byte tag, a 4-byte length, the bytes. Requests are
 * tagged 'Q'; replies 'V' (fn returned a string) or 'E' (fn raised). A child
 * dying of a signal first writes a 'P' record: the script position it was
 * at, the best place the parent can name for a crash inside Mesa. */
#include "worker.h"
#include "render.h"
#include "sandbox.h"

#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct {
  pid_t pid;              /* 0 once reaped */
  int to_child, from_child;
  int status;             /* wait status, once reaped */
} Worker;

/* {====== the child */

static int reply_fd = -1;

static int write_all(int fd, const void *p, size_t len)
{
  const char *s = p;
  while (len > 0) {
    ssize_t n = write(fd, s, len);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return -1;
    s += n;
    len -= (size_t)n;
  }
  return 0;
}

static int read_all(int fd, void *p, size_t len)
{
  char *s = p;
  while (len > 0) {
    ssize_t n = read(fd, s, len);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return -1;
    s += n;
    len -= (size_t)n;
  }
  return 0;
}

static int write_record(int fd, char tag, const char *s, size_t len)
{
  uint32_t n = (uint32_t)len;
  if (write_all(fd, &tag, 1) || write_all(fd, &n, sizeof n)) return -1;
  return write_all(fd, s, len);
}

/* Runs on SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT in the child. The
 * Lua state is consistent at that moment (the crash is inside a C function
 * the script called, so Lua is between instructions); reading its call
 * stack allocates nothing. The process is lost either way: if reading it
 * faults again, SA_RESETHAND has restored the default action and the parent
 * sees the signal without a position. */
static void on_fatal_signal(int sig)
{
  lua_State *L = render_active_script();
  if (L && reply_fd >= 0) {
    lua_Debug ar;
    for (int level = 0; level < 64 && lua_getstack(L, level, &ar); level++) {
      if (!lua_getinfo(L, "Sl", &ar) || ar.currentline <= 0) continue;
      char where[600];
      const char *src = ar.source && (ar.source[0] == '@' || ar.source[0] == '=') ? ar.source + 1 : ar.short_src;
      int n = snprintf(where, sizeof where, "%s:%d", src, ar.currentline);
      if (n > 0) write_record(reply_fd, 'P', where, (size_t)n < sizeof where ? (size_t)n : sizeof where - 1);
      break;
    }
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

static void child_main(lua_State *L, int fn, int from_parent, int to_parent)
{
  /* A parent killed outright takes its renderer with it. */
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() == 1) _exit(0);
  reply_fd = to_parent;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_fatal_signal;
  sa.sa_flags = (int)SA_RESETHAND;
  static const int fatal[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
  for (size_t i = 0; i < sizeof fatal / sizeof fatal[0]; i++) sigaction(fatal[i], &sa, NULL);
  /* Ctrl-C reaches the whole process group: the parent decides, and the
   * child ends when the parent closes it. */
  signal(SIGINT, SIG_IGN);
  signal(SIGTERM, SIG_DFL);
  for (;;) {
    char tag;
    uint32_t len;
    if (read_all(from_parent, &tag, 1) || tag != 'Q' || read_all(from_parent, &len, sizeof len)) _exit(0);
    luaL_Buffer b;
    lua_pushvalue(L, fn);
    char *req = luaL_buffinitsize(L, &b, len);
    if (read_all(from_parent, req, len)) _exit(0);
    luaL_pushresultsize(&b, len);
    int status = lua_pcall(L, 1, 1, 0);
    size_t n = 0;
    const char *s = lua_tolstring(L, -1, &n);
    char rtag = status == LUA_OK && s ? 'V' : 'E';
    if (!s) {
      s = "the worker's function returned no string";
      n = strlen(s);
    }
    if (n > WORKER_MAX_MESSAGE) {
      s = "the worker's reply is larger than its 16 MiB cap";
      n = strlen(s);
      rtag = 'E';
    }
    if (write_record(to_parent, rtag, s, n)) _exit(3);
    lua_pop(L, 1);
    /* The request and reply strings of this round are garbage now. */
    lua_gc(L, LUA_GCCOLLECT);
  }
}

/* }====== */

/* {====== the parent */

static Worker *check_worker(lua_State *L)
{
  return luaL_checkudata(L, 1, WORKER_MT);
}

static void reap(Worker *w, int block)
{
  if (w->pid <= 0) return;
  int status;
  pid_t r;
  while ((r = waitpid(w->pid, &status, block ? 0 : WNOHANG)) < 0 && errno == EINTR) {}
  if (r == w->pid || r < 0) {
    w->status = r == w->pid ? status : 0;
    w->pid = 0;
  }
}

static void close_fds(Worker *w)
{
  if (w->to_child >= 0) close(w->to_child);
  if (w->from_child >= 0) close(w->from_child);
  w->to_child = w->from_child = -1;
}

/* Ends the child (its request pipe closed first, so an idle child leaves
 * by itself) and reaps it. */
static void stop(Worker *w, int kill_it)
{
  if (w->to_child >= 0) {
    close(w->to_child);
    w->to_child = -1;
  }
  if (w->pid > 0 && kill_it) kill(w->pid, SIGKILL);
  reap(w, 1);
  close_fds(w);
}

static int l_worker(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TFUNCTION);
  Worker *w = lua_newuserdatauv(L, sizeof *w, 0);
  w->pid = 0;
  w->to_child = w->from_child = -1;
  w->status = 0;
  luaL_setmetatable(L, WORKER_MT);
  int down[2], up[2];
  if (pipe(down) != 0) return luaL_error(L, "worker: cannot make a pipe: %s", strerror(errno));
  if (pipe(up) != 0) {
    close(down[0]);
    close(down[1]);
    return luaL_error(L, "worker: cannot make a pipe: %s", strerror(errno));
  }
  fflush(stdout);
  fflush(stderr);
  pid_t pid = fork();
  if (pid < 0) {
    int e = errno;
    close(down[0]);
    close(down[1]);
    close(up[0]);
    close(up[1]);
    return luaL_error(L, "worker: cannot fork: %s", strerror(e));
  }
  if (pid == 0) {
    close(down[1]);
    close(up[0]);
    child_main(L, 1, down[0], up[1]);
  }
  close(down[0]);
  close(up[1]);
  fcntl(down[1], F_SETFD, FD_CLOEXEC);
  fcntl(up[0], F_SETFD, FD_CLOEXEC);
  w->pid = pid;
  w->to_child = down[1];
  w->from_child = up[0];
  return 1;
}

/* Reads one record with a deadline (< 0: none). Returns the tag, 0 on EOF
 * or a broken record, or 'T' when the deadline passed. */
static char read_record(lua_State *L, Worker *w, double deadline, luaL_Buffer *b, size_t *len)
{
  unsigned char head[5];
  size_t got = 0, want = sizeof head;
  size_t body = 0;
  int in_body = 0;
  char tag = 0;
  char *dst = NULL;
  for (;;) {
    int timeout_ms = -1;
    if (deadline >= 0) {
      double left = deadline - monotonic_seconds();
      if (left <= 0) return 'T';
      timeout_ms = (int)(left * 1000) + 1;
    }
    struct pollfd p = {w->from_child, POLLIN, 0};
    int r = poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) continue;
    ssize_t n = read(w->from_child, in_body ? (void *)(dst + got) : (void *)(head + got), want - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return 0;
    got += (size_t)n;
    if (got < want) continue;
    if (!in_body) {
      tag = (char)head[0];
      uint32_t l32;
      memcpy(&l32, head + 1, sizeof l32);
      body = l32;
      if (body > WORKER_MAX_MESSAGE) return 0;
      dst = luaL_buffinitsize(L, b, body);
      in_body = 1;
      got = 0;
      want = body;
      if (body > 0) continue;
    }
    *len = body;
    return tag;
  }
}

static const char *signal_name(int sig)
{
  switch (sig) {
  case SIGSEGV: return "SIGSEGV";
  case SIGBUS: return "SIGBUS";
  case SIGFPE: return "SIGFPE";
  case SIGILL: return "SIGILL";
  case SIGABRT: return "SIGABRT";
  case SIGKILL: return "SIGKILL";
  case SIGTERM: return "SIGTERM";
  default: return "a signal";
  }
}

/* The reason a child ended without an answer. */
static void push_reason(lua_State *L, const Worker *w, int timed_out, double timeout)
{
  int st = w->status;
  if (timed_out)
    lua_pushfstring(L, "killed after %f s without an answer (a C call that never returned)", timeout);
  else if (WIFSIGNALED(st))
    lua_pushfstring(L, "crashed (%s, signal %d)", signal_name(WTERMSIG(st)), WTERMSIG(st));
  else if (WIFEXITED(st))
    lua_pushfstring(L, "exited with status %d before answering", WEXITSTATUS(st));
  else
    lua_pushstring(L, "ended before answering");
}

/* w:call(request [, timeout]) -> true, reply | false, reason, position|nil
 * A child that raised answers false, its error. A child that died answers
 * false, why (crashed (SEGV, signal 11), exited ..., killed after ...), and
 * where the script was; it is reaped, and the worker is dead from then on. */
static int l_call(lua_State *L)
{
  Worker *w = check_worker(L);
  size_t len;
  const char *req = luaL_checklstring(L, 2, &len);
  double timeout = luaL_optnumber(L, 3, -1);
  if (len > WORKER_MAX_MESSAGE) return luaL_error(L, "worker: the request is larger than its 16 MiB cap");
  if (w->pid <= 0) return luaL_error(L, "worker: the worker has ended; start a new one");
  double deadline = timeout > 0 ? monotonic_seconds() + timeout : -1;
  /* A child that died writes nothing more: a write to its pipe would
   * raise SIGPIPE in the caller, so that signal is ignored around it. */
  struct sigaction ign, old;
  memset(&ign, 0, sizeof ign);
  ign.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ign, &old);
  int sent = write_record(w->to_child, 'Q', req, len) == 0;
  sigaction(SIGPIPE, &old, NULL);
  lua_settop(L, 3);
  char tag = 0;
  int have_position = 0;
  luaL_Buffer b;
  size_t n = 0;
  if (sent) {
    for (;;) {
      tag = read_record(L, w, deadline, &b, &n);
      if (tag != 'P') break;
      luaL_pushresultsize(&b, n);  /* the position, at index 4 */
      have_position = 1;
    }
  }
  if (tag == 'V' || tag == 'E') {
    luaL_pushresultsize(&b, n);
    lua_pushboolean(L, tag == 'V');
    lua_insert(L, -2);
    return 2;
  }
  if (tag != 0 && tag != 'T') luaL_pushresultsize(&b, n);  /* an unknown record: dropped below */
  int timed_out = tag == 'T';
  stop(w, 1);
  lua_pushboolean(L, 0);
  push_reason(L, w, timed_out, timeout);
  if (have_position) lua_pushvalue(L, 4);
  else lua_pushnil(L);
  return 3;
}

static int l_pid(lua_State *L)
{
  Worker *w = check_worker(L);
  if (w->pid <= 0) return 0;
  lua_pushinteger(L, w->pid);
  return 1;
}

/* w:alive() -> whether the child still runs (reaps it if it ended). */
static int l_alive(lua_State *L)
{
  Worker *w = check_worker(L);
  reap(w, 0);
  lua_pushboolean(L, w->pid > 0);
  return 1;
}

static int l_close(lua_State *L)
{
  Worker *w = check_worker(L);
  stop(w, 0);
  return 0;
}

static int l_gc(lua_State *L)
{
  Worker *w = check_worker(L);
  stop(w, 1);
  return 0;
}

/* }====== */

void worker_open(lua_State *L)
{
  static const luaL_Reg methods[] = {
    {"call", l_call}, {"pid", l_pid}, {"alive", l_alive}, {"close", l_close}, {NULL, NULL}
  };
  if (luaL_newmetatable(L, WORKER_MT)) {
    lua_pushcfunction(L, l_gc);
    lua_setfield(L, -2, "__gc");
    luaL_newlib(L, methods);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
  lua_pushcfunction(L, l_worker);
  lua_setfield(L, -2, "worker");
}
