/* The live window's check of each save before it loads it.
 *
 * The window's GL context lives in the window process, so a save that
 * crashes Mesa there (a SIGSEGV in glEndList) or sticks in one C call would
 * take the window with it. Before a save is loaded into that context, it is
 * rendered once in `glsandbox check-server` (scripts/glsandbox/
 * check_server.lua), a headless process that renders each request in a
 * renderer process of its own and keeps both across reloads, llvmpipe's
 * compiled shaders with them. Only a save that rendered there, or failed
 * with an ordinary script error, reaches the window's context; a crash
 * shows as an error over the last good frame, and the window waits for the
 * next save.
 *
 * It checks what a render runs: the top level, init, reshape and display,
 * at a reduced size (window_live.c says why). A crash in a later callback
 * (keyboard, idle) still ends the window.
 *
 * The checker is started with posix_spawn, not fork: fork in a process
 * whose llvmpipe threads run can hang (see isolate.h). */
#include "window.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

/* Seconds past the budgets the window waits for an answer. */
#define CHECK_GRACE_SECONDS 10.0
#define CHECK_REPLY_MAX 4096

static pid_t checker_pid;
static int to_checker = -1, from_checker = -1;
static int warned_unchecked;

/* The headless executable: main.c names it when it starts the window;
 * else beside this one (the build tree), else where make install puts it
 * relative to libexec/glsandbox. */
static int find_headless(char *out, size_t n)
{
  const char *env = getenv("GLSANDBOX_HEADLESS");
  if (env && *env && access(env, X_OK) == 0) {
    snprintf(out, n, "%s", env);
    return 0;
  }
  char self[PATH_MAX];
  ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return -1;
  self[len] = '\0';
  char *slash = strrchr(self, '/');
  if (slash) *slash = '\0';
  static const char *const tries[] = {"%s/glsandbox", "%s/../../bin/glsandbox"};
  for (size_t i = 0; i < sizeof tries / sizeof tries[0]; i++) {
    snprintf(out, n, tries[i], self);
    if (access(out, X_OK) == 0) return 0;
  }
  return -1;
}

static void stop_checker(void)
{
  if (to_checker >= 0) close(to_checker);
  if (from_checker >= 0) close(from_checker);
  to_checker = from_checker = -1;
  if (checker_pid > 0) {
    kill(checker_pid, SIGKILL);
    while (waitpid(checker_pid, NULL, 0) < 0 && errno == EINTR) {}
  }
  checker_pid = 0;
}

static int start_checker(char *why, size_t n)
{
  char exe[PATH_MAX + 32];
  if (find_headless(exe, sizeof exe) != 0) {
    snprintf(why, n, "the headless glsandbox executable was not found beside the window's");
    return -1;
  }
  const WindowArgs *a = &live.args;
  char inst[32], mem[32], secs[32], eye[96], target[96];
  char *argv[20];
  int k = 0;
  argv[k++] = exe;
  argv[k++] = "check-server";
  argv[k++] = (char *)a->path;
  if (a->trusted) argv[k++] = "--trusted";
  if (a->budget.max_instructions > 0) {
    snprintf(inst, sizeof inst, "%lld", a->budget.max_instructions);
    argv[k++] = "--max-instructions";
    argv[k++] = inst;
  }
  if (a->budget.max_memory > 0) {
    snprintf(mem, sizeof mem, "%zu", a->budget.max_memory >> 20);
    argv[k++] = "--max-memory";
    argv[k++] = mem;
  }
  if (a->budget.max_seconds > 0) {
    snprintf(secs, sizeof secs, "%.17g", a->budget.max_seconds);
    argv[k++] = "--max-seconds";
    argv[k++] = secs;
  }
  if (a->has_eye) {
    snprintf(eye, sizeof eye, "%.17g,%.17g,%.17g", a->eye[0], a->eye[1], a->eye[2]);
    argv[k++] = "--eye";
    argv[k++] = eye;
  }
  if (a->has_target) {
    snprintf(target, sizeof target, "%.17g,%.17g,%.17g", a->target[0], a->target[1], a->target[2]);
    argv[k++] = "--target";
    argv[k++] = target;
  }
  argv[k] = NULL;
  int down[2], up[2];
  if (pipe(down) != 0) {
    snprintf(why, n, "cannot make a pipe: %s", strerror(errno));
    return -1;
  }
  if (pipe(up) != 0) {
    snprintf(why, n, "cannot make a pipe: %s", strerror(errno));
    close(down[0]);
    close(down[1]);
    return -1;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, down[0], 0);
  posix_spawn_file_actions_adddup2(&fa, up[1], 1);
  posix_spawn_file_actions_addclose(&fa, down[1]);
  posix_spawn_file_actions_addclose(&fa, up[0]);
  pid_t pid;
  /* The checker's stdout is the answer pipe: it echoes neither the
   * script's print() nor its warnings (the window's own load prints them).
   * Its stderr is the window's, for a renderer's last words. */
  int r = posix_spawn(&pid, exe, &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  close(down[0]);
  close(up[1]);
  if (r != 0) {
    snprintf(why, n, "cannot start %s: %s", exe, strerror(r));
    close(down[1]);
    close(up[0]);
    return -1;
  }
  fcntl(down[1], F_SETFD, FD_CLOEXEC);
  fcntl(up[0], F_SETFD, FD_CLOEXEC);
  checker_pid = pid;
  to_checker = down[1];
  from_checker = up[0];
  return 0;
}

/* One line from the checker, with a deadline. Returns its length, or -1. */
static int read_reply(char *buf, size_t n, double deadline)
{
  size_t used = 0;
  for (;;) {
    double left = deadline - monotonic_seconds();
    if (left <= 0) return -1;
    struct pollfd p = {from_checker, POLLIN, 0};
    int r = poll(&p, 1, (int)(left * 1000) + 1);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    ssize_t got = read(from_checker, buf + used, n - 1 - used);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return -1;
    used += (size_t)got;
    char *nl = memchr(buf, '\n', used);
    if (nl) {
      *nl = '\0';
      return (int)(nl - buf);
    }
    if (used >= n - 1) return -1;
  }
}

/* "path:line: message" into e, as a crash. */
static void crash_error(const char *msg, ScriptError *e)
{
  memset(e, 0, sizeof *e);
  snprintf(e->kind, sizeof e->kind, "crash");
  snprintf(e->message, sizeof e->message, "%.2047s", msg);
  snprintf(e->source, sizeof e->source, "%s", live.args.path);
  const char *colon = strstr(msg, ".lua:");
  if (colon) {
    size_t len = (size_t)(colon - msg) + 4;
    if (len < sizeof e->source) {
      memcpy(e->source, msg, len);
      e->source[len] = '\0';
    }
    e->line = atoi(colon + 5);
  }
}

int live_check_save(int width, int height, ScriptError *e)
{
  char why[PATH_MAX + 128] = "";
  if (checker_pid <= 0 && start_checker(why, sizeof why) != 0) goto unchecked;
  char req[64];
  int len = snprintf(req, sizeof req, "%d %d\n", width, height);
  /* A checker that died would raise SIGPIPE here: the window ignores it. */
  signal(SIGPIPE, SIG_IGN);
  if (write(to_checker, req, (size_t)len) != len) {
    snprintf(why, sizeof why, "the check process ended");
    stop_checker();
    goto unchecked;
  }
  double budget = live.args.budget.max_seconds > 0 ? live.args.budget.max_seconds : DEFAULT_MAX_SECONDS;
  char reply[CHECK_REPLY_MAX];
  if (read_reply(reply, sizeof reply, monotonic_seconds() + 4 * budget + CHECK_GRACE_SECONDS) < 0) {
    snprintf(why, sizeof why, "the check process gave no answer");
    stop_checker();
    goto unchecked;
  }
  if (strcmp(reply, "ok") == 0) return 0;
  if (strncmp(reply, "crash ", 6) == 0) {
    crash_error(reply + 6, e);
    return 1;
  }
  snprintf(why, sizeof why, "the check process answered '%.200s'", reply);
  stop_checker();
unchecked:
  if (!warned_unchecked) {
    fprintf(stderr, "glsandbox: saves are loaded unchecked (%s), so a crash inside Mesa would end the window\n", why);
    warned_unchecked = 1;
  }
  return 0;
}

void live_check_stop(void)
{
  stop_checker();
}
