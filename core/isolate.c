/* gs.parallel(n, jobs, fn, {timeout = s, on_done = function(i, result)})
 *
 * Runs fn(i) for i = 1..n, each in its own forked child, at most `jobs` at
 * once. fn returns a string (the child's whole answer, e.g. JSON). Each
 * result is {ok = true, value = string} or {ok = false, reason = "..."} for
 * a child that raised, crashed, was killed at the timeout or exceeded the
 * output cap. The parent never runs task code.
 *
 * gs.parallel_progress(), called in a task, restarts its wall-time budget:
 * a task that works through many items (the grader's batch of submissions)
 * calls it after each, so the timeout bounds one item, not the batch, and a
 * batch can be as long as it likes. Outside a task it does nothing.
 * opts.on_progress(i, beats), if given, is called in the parent as beats
 * arrive (beats: how many task i has sent so far), and for the last ones
 * before on_done, so the parent can take each item's answer while the task
 * goes on with the next. */
#include "isolate.h"
#include "sandbox.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <lauxlib.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct {
  pid_t pid;
  int fd;                 /* read end of the child's pipe */
  int index;
  double deadline, timeout;
  char *buf;
  size_t len, cap;
  int killed_for_time, overflow;
  int answering;          /* the answer's tag came: no more progress bytes */
  long beats, beats_told; /* progress beats received, and handed to on_progress */
} Child;

/* A task's progress beats go up the answer's pipe ahead of the answer: a
 * PROGRESS byte each, which the answer's tag ('V' or 'E') never is. */
#define PROGRESS 'P'
static int progress_fd = -1;

static int l_parallel_progress(lua_State *L)
{
  (void)L;
  if (progress_fd >= 0) {
    char beat = PROGRESS;
    while (write(progress_fd, &beat, 1) < 0 && errno == EINTR) {}
  }
  return 0;
}

static void child_main(lua_State *L, int fn, int index, int fd)
{
  progress_fd = fd;
  /* The child's stdout and stderr stay the parent's: students' prints are
   * captured by the scene, not here. */
  lua_pushvalue(L, fn);
  lua_pushinteger(L, index);
  int status = lua_pcall(L, 1, 1, 0);
  size_t len = 0;
  const char *s = lua_tolstring(L, -1, &len);
  char tag = status == LUA_OK && s ? 'V' : 'E';
  if (!s) {
    s = "the task returned no string";
    len = strlen(s);
  }
  if (write(fd, &tag, 1) != 1) _exit(3);
  while (len > 0) {
    ssize_t n = write(fd, s, len);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);
    s += n;
    len -= (size_t)n;
  }
  _exit(0);
}

static int spawn(lua_State *L, int fn, int index, double timeout, Child *c)
{
  int p[2];
  if (pipe(p) != 0) return -1;
  fflush(stdout);
  fflush(stderr);
  pid_t pid = fork();
  if (pid < 0) {
    close(p[0]);
    close(p[1]);
    return -1;
  }
  if (pid == 0) {
    close(p[0]);
    child_main(L, fn, index, p[1]);
  }
  close(p[1]);
  fcntl(p[0], F_SETFL, O_NONBLOCK);
  memset(c, 0, sizeof *c);
  c->pid = pid;
  c->fd = p[0];
  c->index = index;
  c->timeout = timeout;
  c->deadline = monotonic_seconds() + timeout;
  return 0;
}

/* Progress beats at the front of what the child sent: each restarts its
 * wall-time budget, and is dropped. */
static void take_beats(Child *c)
{
  size_t beats = 0;
  while (!c->answering && beats < c->len) {
    if (c->buf[beats] == PROGRESS) beats++;
    else c->answering = 1;
  }
  if (beats == 0) return;
  memmove(c->buf, c->buf + beats, c->len - beats);
  c->len -= beats;
  c->beats += (long)beats;
  if (!c->killed_for_time) c->deadline = monotonic_seconds() + c->timeout;
}

static void drain(Child *c)
{
  for (;;) {
    if (c->len + 65536 > c->cap) {
      if (c->cap >= ISOLATE_MAX_OUTPUT) {
        c->overflow = 1;
        kill(c->pid, SIGKILL);
        char sink[65536];
        while (read(c->fd, sink, sizeof sink) > 0) {}
        return;
      }
      size_t cap = c->cap ? c->cap * 2 : 65536 * 2;
      char *b = realloc(c->buf, cap);
      if (!b) {
        c->overflow = 1;
        kill(c->pid, SIGKILL);
        return;
      }
      c->buf = b;
      c->cap = cap;
    }
    ssize_t n = read(c->fd, c->buf + c->len, c->cap - c->len);
    if (n > 0) {
      c->len += (size_t)n;
      take_beats(c);
    }
    else if (n < 0 && errno == EINTR) continue;
    else return;  /* EAGAIN or EOF */
  }
}

/* Ends the children still running when the parent stops early (on_done
 * raised): killed and reaped, so none outlives the call as a zombie. */
static void stop_all(Child *kids, int running)
{
  for (int i = 0; i < running; i++) {
    kill(kids[i].pid, SIGKILL);
    while (waitpid(kids[i].pid, NULL, 0) < 0 && errno == EINTR) {}
    close(kids[i].fd);
    free(kids[i].buf);
  }
}

/* Hands on_progress a task's beats not yet told: (task index, beats). */
static int tell_progress(lua_State *L, int on_progress, Child *c)
{
  c->beats_told = c->beats;
  lua_pushvalue(L, on_progress);
  lua_pushinteger(L, c->index);
  lua_pushinteger(L, c->beats);
  return lua_pcall(L, 2, 0, 0);
}

/* Pushes the result table of a finished child. */
static void push_result(lua_State *L, Child *c, int status, double timeout)
{
  lua_createtable(L, 0, 3);
  char reason[256] = "";
  if (c->killed_for_time)
    snprintf(reason, sizeof reason, "killed after the wall-time budget of %g s (a hang, or an endless loop in C)", timeout);
  else if (c->overflow)
    snprintf(reason, sizeof reason, "killed: its answer passed %zu MiB", ISOLATE_MAX_OUTPUT >> 20);
  else if (WIFSIGNALED(status))
    snprintf(reason, sizeof reason, "crashed: %s (signal %d)", strsignal(WTERMSIG(status)), WTERMSIG(status));
  else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    snprintf(reason, sizeof reason, "the worker exited with status %d", WEXITSTATUS(status));
  else if (c->len == 0)
    snprintf(reason, sizeof reason, "the worker ended without an answer");
  if (!reason[0] && c->buf[0] == 'E') {
    lua_pushboolean(L, 0);
    lua_setfield(L, -2, "ok");
    lua_pushlstring(L, c->buf + 1, c->len - 1);
    lua_setfield(L, -2, "reason");
    return;
  }
  lua_pushboolean(L, reason[0] == '\0');
  lua_setfield(L, -2, "ok");
  if (reason[0]) {
    lua_pushstring(L, reason);
    lua_setfield(L, -2, "reason");
  } else {
    lua_pushlstring(L, c->buf + 1, c->len - 1);
    lua_setfield(L, -2, "value");
  }
}

static int l_parallel(lua_State *L)
{
  lua_Integer n = luaL_checkinteger(L, 1);
  lua_Integer jobs = luaL_checkinteger(L, 2);
  luaL_checktype(L, 3, LUA_TFUNCTION);
  luaL_argcheck(L, n >= 0 && n <= INT_MAX, 1, "task count must be in 0..2^31-1");
  luaL_argcheck(L, jobs >= 1 && jobs <= ISOLATE_MAX_JOBS, 2, "jobs must be in 1..64");
  double timeout = 60;
  int on_done = 0, on_progress = 0;
  if (lua_istable(L, 4)) {
    lua_getfield(L, 4, "timeout");
    timeout = luaL_optnumber(L, -1, timeout);
    lua_pop(L, 1);
    if (lua_getfield(L, 4, "on_done") == LUA_TFUNCTION) on_done = lua_gettop(L);
    else lua_pop(L, 1);
    if (lua_getfield(L, 4, "on_progress") == LUA_TFUNCTION) on_progress = lua_gettop(L);
    else lua_pop(L, 1);
  }
  luaL_argcheck(L, timeout > 0, 4, "timeout must be > 0");
  lua_createtable(L, (int)n, 0);
  int results = lua_gettop(L);
  Child kids[ISOLATE_MAX_JOBS];
  int finished[ISOLATE_MAX_JOBS], nfinished = 0;
  int running = 0;
  lua_Integer next = 1, done = 0;
  while (done < n) {
    /* Free slots are filled before on_done runs for the task that freed
     * one: the parent's work on an answer overlaps the next task's. */
    while (running < jobs && next <= n) {
      if (spawn(L, 3, (int)next, timeout, &kids[running]) != 0) {
        lua_createtable(L, 0, 2);
        lua_pushboolean(L, 0);
        lua_setfield(L, -2, "ok");
        lua_pushfstring(L, "could not start a worker: %s", strerror(errno));
        lua_setfield(L, -2, "reason");
        lua_rawseti(L, results, next);
        next++;
        done++;
        continue;
      }
      running++;
      next++;
    }
    if (running <= 0) continue;  /* none to wait for; also tells the compiler poll gets 1..jobs */
    struct pollfd pfd[ISOLATE_MAX_JOBS];
    for (int i = 0; i < running; i++) pfd[i] = (struct pollfd){kids[i].fd, POLLIN, 0};
    poll(pfd, (nfds_t)running, 50);
    double now = monotonic_seconds();
    for (int i = 0; i < running; i++) {
      Child *c = &kids[i];
      if (pfd[i].revents) drain(c);
      if (on_progress && c->beats > c->beats_told && tell_progress(L, on_progress, c) != LUA_OK) {
        stop_all(kids, running);
        return lua_error(L);
      }
      if (now > c->deadline && !c->killed_for_time) {
        c->killed_for_time = 1;
        kill(c->pid, SIGKILL);
      }
      int status;
      pid_t r = waitpid(c->pid, &status, WNOHANG);
      if (r == 0) continue;
      int index = c->index;
      drain(c);
      /* Beats that came with the answer are told before on_done runs. A
       * failure ends the others; this one is reaped, so it is only closed. */
      if (on_progress && c->beats > c->beats_told && tell_progress(L, on_progress, c) != LUA_OK) {
        close(c->fd);
        free(c->buf);
        kids[i] = kids[--running];
        stop_all(kids, running);
        return lua_error(L);
      }
      close(c->fd);
      luaL_checkstack(L, 4, "gs.parallel: too many answers at once");
      push_result(L, c, status, timeout);
      free(c->buf);
      kids[i] = kids[--running];
      pfd[i] = pfd[running];
      i--;
      done++;
      lua_pushvalue(L, -1);
      lua_rawseti(L, results, index);
      finished[nfinished++] = index;  /* its result stays on the stack for on_done */
    }
    /* Refill first (as at the top of the loop), then hand the answers on. */
    while (running < jobs && next <= n && nfinished > 0) {
      if (spawn(L, 3, (int)next, timeout, &kids[running]) != 0) break;  /* the top of the loop reports it */
      running++;
      next++;
    }
    for (int k = 0; k < nfinished; k++) {
      /* The results were pushed in order: the k-th is at -(nfinished - k). */
      int at = lua_gettop(L) - (nfinished - 1 - k);
      if (on_done) {
        lua_pushvalue(L, on_done);
        lua_pushinteger(L, finished[k]);
        lua_pushvalue(L, at);
        if (lua_pcall(L, 2, 0, 0) != LUA_OK) {
          stop_all(kids, running);
          return lua_error(L);
        }
      }
    }
    lua_pop(L, nfinished);
    nfinished = 0;
  }
  lua_pushvalue(L, results);
  return 1;
}

void isolate_open(lua_State *L)
{
  lua_pushcfunction(L, l_parallel);
  lua_setfield(L, -2, "parallel");
  lua_pushcfunction(L, l_parallel_progress);
  lua_setfield(L, -2, "parallel_progress");
}
