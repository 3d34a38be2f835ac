#include "sandbox.h"
#include "../bindings/names.h"
#include "c_habits.h"

#include <ctype.h>
#include <errno.h>
#include <lauxlib.h>
#include <lualib.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <unistd.h>
#include <time.h>

double monotonic_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* {====== memory cap: a lua_Alloc that refuses past the limit */

/* The script's position: the first frame from level up that has a line
 * (C functions have none). Returns the line, or 0 leaving source as it was. */
static int script_position(lua_State *L, int level, char *source, size_t size)
{
  lua_Debug ar;
  for (; lua_getstack(L, level, &ar); level++) {
    if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0) {
      snprintf(source, size, "%s", ar.short_src);
      return ar.currentline;
    }
  }
  return 0;
}

/* A refused allocation ends in a memory error, for which Lua runs no
 * message handler: note the script's line now. Reading the call stack
 * allocates nothing, and Lua saves the position before it allocates. */
static void note_refusal(Budget *b)
{
  int line = b->L ? script_position(b->L, 0, b->last_source, sizeof b->last_source) : 0;
  if (line) b->last_line = line;
}

static void *capped_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
  Budget *b = ud;
  if (ptr == NULL) osize = 0;  /* osize is a type tag when ptr is NULL */
  if (nsize == 0) {
    free(ptr);
    b->used -= osize;
    return NULL;
  }
  if (nsize > osize && b->used + (nsize - osize) > b->max_memory && !b->host_allocs) {
    note_refusal(b);
    return NULL;
  }
  void *p = realloc(ptr, nsize);
  if (p) b->used = b->used - osize + nsize;
  return p;
}

/* }====== */

/* {====== instruction and wall-clock budgets
 *
 * Instructions: a count hook on every thread, each fire adding its count
 * to the one budget. Lua 5.4 keeps a hook and its countdown per thread, so
 * coroutine.create sets the new thread's hook itself and charges it one
 * HOOK_EVERY up front: the countdown a coroutine takes with it when it dies
 * is never more than that, so no work in short-lived coroutines goes
 * uncounted.
 *
 * Time: a POSIX timer on CLOCK_MONOTONIC, aimed at the thread that runs
 * the script, fires at the deadline and every TIMER_REPEAT_NS after. Its
 * handler arms a count-1 hook on the Lua thread running then (lua_sethook
 * may be called from a signal handler, lua.c's SIGINT does the same), so a
 * loop of costly C calls stops after the call in flight, whatever the
 * instruction count. The hook itself never reads the clock.
 *
 * A stop is raised from the hook, where Lua runs no hooks: a message
 * handler (xpcall's) would run unhooked there, so xpcall's handler is
 * skipped once the budget is spent (safe_xpcall), and every thread raises
 * the stop again at each instruction (a count-1 hook) so no pcall can
 * swallow it. coroutine.resume and wrap raise it in the resumer. */

#define HOOK_EVERY 1000
#define TIMER_REPEAT_NS 50000000L  /* 50 ms: the watchdog's tick once the deadline has passed */

static Budget *budget_of(lua_State *L)
{
  void *ud;
  lua_getallocf(L, &ud);
  return ud;
}

static void budget_hook(lua_State *L, lua_Debug *ar);

static void arm_thread(lua_State *L, int every)
{
  lua_sethook(L, budget_hook, LUA_MASKCOUNT, every);
}

/* The stop again, in any thread: its hook fires at every instruction, so a
 * pcall that catches this is stopped at its next one. */
_Noreturn static void raise_stop(lua_State *L, Budget *b)
{
  arm_thread(L, 1);
  b->host_allocs++;
  lua_pushstring(L, b->stop_message);
  b->host_allocs--;
  lua_error(L);
  abort();  /* lua_error does not return */
}

static int watchdog_on_flag(void);
/* Set where no timer could be made: the hook reads the clock instead. */
static int clock_in_hook;

static void budget_hook(lua_State *L, lua_Debug *ar)
{
  Budget *b = budget_of(L);
  if (!b->killed) {
    int every = lua_gethookcount(L);
    b->instructions += every;
    int over_count = !b->uncounted && b->instructions > b->max_instructions;
    if (clock_in_hook && monotonic_seconds() > b->deadline) b->time_up = 1;
    if (!over_count && !b->time_up) {
      /* A count-1 hook left from an earlier stop or a stale timer signal. */
      if (every != HOOK_EVERY) {
        if (b->uncounted) lua_sethook(L, NULL, 0, 0);
        else arm_thread(L, HOOK_EVERY);
      }
      if (watchdog_on_flag() && lua_getinfo(L, "Sl", ar) && ar->currentline > 0) {
        snprintf(b->last_source, sizeof b->last_source, "%s", ar->short_src);
        b->last_line = ar->currentline;
      }
      return;
    }
    char where[300] = "";
    if (lua_getinfo(L, "Sl", ar) && ar->currentline > 0)
      snprintf(where, sizeof where, "%s:%d: ", ar->short_src, ar->currentline);
    if (over_count)
      snprintf(b->stop_message, sizeof b->stop_message,
               "%sinstruction budget exceeded: %s ran more than %lld Lua instructions "
               "(an endless loop?); raise it with --max-instructions", where, b->phase, b->max_instructions);
    else
      snprintf(b->stop_message, sizeof b->stop_message,
               "%stime budget exceeded: %s ran longer than %g s; raise it with --max-seconds",
               where, b->phase, b->max_seconds);
    b->killed = 1;
  }
  raise_stop(L, b);
}

/* {====== the timer, and the watchdog it also runs
 *
 * The hook never runs while a C function does: a backtracking string
 * pattern (string.find(s, ".-.-.-b") on a long s) can run for hours inside
 * one call. Where nothing else would stop it (render, watch and the window
 * turn it on; the grader's workers are killed by their parent instead),
 * the timer ends the process once a callback has overrun its time budget
 * by WATCHDOG_GRACE seconds. Only async-signal-safe calls in the handler. */

static volatile sig_atomic_t watchdog_on;
static Budget *volatile armed;  /* the budget of the callback running, or NULL */
static timer_t budget_timer;
static int timer_ok, timer_running;
/* The timer signals the thread that made it; fork() doesn't copy it. */
static int timer_generation;
static _Thread_local int my_timer_generation;

static int watchdog_on_flag(void)
{
  return watchdog_on;
}

static void write_str(const char *s)
{
  ssize_t r = write(2, s, strlen(s));
  (void)r;
}

static void watchdog_fire(Budget *b)
{
  char line[16];
  int n = b->last_line, i = (int)sizeof line - 1;
  line[i] = '\0';
  do { line[--i] = (char)('0' + n % 10); n /= 10; } while (n > 0 && i > 0);
  if (b->last_line > 0) {
    write_str(b->last_source);
    write_str(":");
    write_str(line + i);
    write_str(": ");
  }
  write_str("time budget exceeded: ");
  write_str(b->phase);
  write_str(" spent its time inside one C call (a glCallList of nested lists, or a string pattern that "
            "backtracks?); glsandbox stopped it. Raise the budget with --max-seconds, or make the call cheaper\n");
  _exit(1);
}

static void budget_alarm(int sig)
{
  (void)sig;
  int saved = errno;
  Budget *b = armed;
  if (b) {
    double now = monotonic_seconds();
    /* A signal from an earlier callback's timer finds a later deadline. */
    if (now >= b->deadline) {
      b->time_up = 1;
      lua_State *running = b->running;
      if (running) arm_thread(running, 1);
      if (watchdog_on && now >= b->deadline + WATCHDOG_GRACE) watchdog_fire(b);
    }
  }
  errno = saved;
}

static void timer_lost_in_fork(void)
{
  timer_ok = timer_running = 0;
  timer_generation++;
}

static int timer_ready(void)
{
  static int atfork_set;
  if (timer_ok && my_timer_generation == timer_generation) return 1;
  if (!atfork_set) atfork_set = pthread_atfork(NULL, NULL, timer_lost_in_fork) == 0;
  if (timer_ok) timer_delete(budget_timer);
  timer_ok = timer_running = 0;
  my_timer_generation = ++timer_generation;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = budget_alarm;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  if (sigaction(SIGALRM, &sa, NULL) != 0) return 0;
  /* To this thread only: llvmpipe's threads must not take the signal. */
  struct sigevent ev;
  memset(&ev, 0, sizeof ev);
  ev.sigev_notify = SIGEV_THREAD_ID;
  ev.sigev_signo = SIGALRM;
  ev._sigev_un._tid = (pid_t)syscall(SYS_gettid);
  timer_ok = timer_create(CLOCK_MONOTONIC, &ev, &budget_timer) == 0;
  return timer_ok;
}

/* Two system calls a callback (about 2 us each on the bench machine): one
 * starts the clock, one stops it. */
static void timer_set(double seconds)
{
  if (!timer_ok || (seconds <= 0 && !timer_running)) return;
  struct itimerspec t;
  memset(&t, 0, sizeof t);
  if (seconds > 0) {
    t.it_value.tv_sec = (time_t)seconds;
    t.it_value.tv_nsec = (long)((seconds - (double)t.it_value.tv_sec) * 1e9);
    if (t.it_value.tv_sec == 0 && t.it_value.tv_nsec == 0) t.it_value.tv_nsec = 1;
    t.it_interval.tv_nsec = TIMER_REPEAT_NS;
  }
  timer_running = timer_settime(budget_timer, 0, &t, NULL) == 0 && seconds > 0;
}

/* Stops the clock of the callback that ran: after this no signal reads b. */
static void budget_disarm(void)
{
  timer_set(0);
  armed = NULL;
}

void sandbox_watchdog(int on)
{
  watchdog_on = on;
}

/* }====== */

void sandbox_note_position(lua_State *L)
{
  Budget *b = budget_of(L);
  int line = script_position(L, 1, b->last_source, sizeof b->last_source);
  if (line) b->last_line = line;
}

int sandbox_charge(lua_State *L, long long delta, size_t *left)
{
  Budget *b = budget_of(L);
  if (left) *left = b->used < b->max_memory ? b->max_memory - b->used : 0;
  if (delta > 0 && b->used + (size_t)delta > b->max_memory) return -1;
  if (delta < 0 && (size_t)-delta > b->used) b->used = 0;
  else b->used = (size_t)((long long)b->used + delta);
  return 0;
}

void budget_arm(lua_State *L, Budget *b, const char *phase)
{
  budget_disarm();
  b->instructions = 0;
  b->killed = 0;
  b->time_up = 0;
  b->phase = phase;
  b->last_line = 0;
  b->running = L;
  if (b->uncounted) lua_sethook(L, NULL, 0, 0);
  else arm_thread(L, HOOK_EVERY);
  b->deadline = monotonic_seconds() + b->max_seconds;
  armed = b;
  clock_in_hook = !timer_ready();
  if (clock_in_hook && b->uncounted) arm_thread(L, HOOK_EVERY);  /* no timer: the count hook is the clock */
  timer_set(b->max_seconds);
}

/* {====== coroutines under the one budget
 *
 * lcorolib.c's create, resume and wrap, with the budget's bookkeeping: the
 * new thread's hook, the running thread for the timer, and a stop raised
 * in the resumer instead of returned as a normal false. */

static lua_State *check_coroutine(lua_State *L)
{
  lua_State *co = lua_tothread(L, 1);
  luaL_argexpected(L, co, 1, "coroutine");
  return co;
}

static int resume_under_budget(lua_State *L, lua_State *co, int narg)
{
  Budget *b = budget_of(L);
  if (b->killed) raise_stop(L, b);
  if (!lua_checkstack(co, narg)) {
    lua_pushliteral(L, "too many arguments to resume");
    return -1;
  }
  lua_xmove(L, co, narg);
  /* The timer arms the thread in b->running: whichever side of this write
   * its signal lands, the thread that runs next is armed. */
  b->running = co;
  if (b->time_up) arm_thread(co, 1);
  int nres;
  int status = lua_resume(co, L, narg, &nres);
  b->running = L;
  if (b->time_up) arm_thread(L, 1);
  if (b->killed) raise_stop(L, b);
  if (status == LUA_OK || status == LUA_YIELD) {
    if (!lua_checkstack(L, nres + 1)) {
      lua_pop(co, nres);
      lua_pushliteral(L, "too many results to resume");
      return -1;
    }
    lua_xmove(co, L, nres);
    return nres;
  }
  lua_xmove(co, L, 1);
  return -1;
}

static int co_create(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TFUNCTION);
  Budget *b = budget_of(L);
  if (b->killed) raise_stop(L, b);
  lua_State *co = lua_newthread(L);
  if (b->uncounted) {
    if (b->time_up) arm_thread(co, 1);
  } else {
    arm_thread(co, b->time_up ? 1 : HOOK_EVERY);
    b->instructions += HOOK_EVERY;  /* the countdown it may take with it, charged now */
  }
  lua_pushvalue(L, 1);
  lua_xmove(L, co, 1);
  return 1;
}

static int co_resume(lua_State *L)
{
  lua_State *co = check_coroutine(L);
  int r = resume_under_budget(L, co, lua_gettop(L) - 1);
  if (r < 0) {
    lua_pushboolean(L, 0);
    lua_insert(L, -2);
    return 2;
  }
  lua_pushboolean(L, 1);
  lua_insert(L, -(r + 1));
  return r + 1;
}

static int co_wrapped(lua_State *L)
{
  lua_State *co = lua_tothread(L, lua_upvalueindex(1));
  int r = resume_under_budget(L, co, lua_gettop(L));
  if (r < 0) {
    int status = lua_status(co);
    if (status != LUA_OK && status != LUA_YIELD) {
      Budget *b = budget_of(L);
      b->running = co;
      status = lua_resetthread(co);  /* close its to-be-closed variables: they run in co */
      b->running = L;
      if (b->time_up) arm_thread(L, 1);
      if (b->killed) raise_stop(L, b);
      lua_xmove(co, L, 1);
    }
    if (status != LUA_ERRMEM && lua_type(L, -1) == LUA_TSTRING) {
      luaL_where(L, 1);
      lua_insert(L, -2);
      lua_concat(L, 2);
    }
    return lua_error(L);
  }
  return r;
}

static int co_wrap(lua_State *L)
{
  co_create(L);
  lua_pushcclosure(L, co_wrapped, 1);
  return 1;
}

/* xpcall whose message handler is skipped once a budget is spent: raised
 * from the hook, the stop would run it with hooks off, where nothing
 * stops it. The handler is a C closure around the script's. */
static int budget_message_handler(lua_State *L)
{
  if (budget_of(L)->killed) return 1;
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

static void open_budgeted_coroutines(lua_State *L)
{
  lua_getglobal(L, LUA_COLIBNAME);
  if (lua_type(L, -1) == LUA_TTABLE) {
    static const luaL_Reg funcs[] = {{"create", co_create}, {"resume", co_resume}, {"wrap", co_wrap}, {NULL, NULL}};
    luaL_setfuncs(L, funcs, 0);
  }
  lua_pop(L, 1);
}

/* }====== */

/* {====== the allow-listed library */

/* A chunk name given to load() is marked as one: "[load "lab.lua"]:1:",
 * so its errors can't pose as the script's "lab.lua:1:". The text itself
 * names a chunk that has no name; Lua shows it as [string "..."] unless it
 * starts with '@' or '=', when it is marked the same way. */
static void push_marked_chunkname(lua_State *L, const char *name)
{
  enum { SHOWN = 40 };
  if (*name == '@' || *name == '=') name++;
  size_t n = strcspn(name, "\r\n");
  char marked[SHOWN + 16];
  snprintf(marked, sizeof marked, "=[load \"%.*s%s\"]", (int)(n > SHOWN ? SHOWN : n), name, n > SHOWN ? "..." : "");
  lua_pushstring(L, marked);
}

/* load() with text chunks only: hand-made bytecode can crash the VM. The
 * arguments are checked here, where an error names the script's line and
 * 'load'; the real load, called from C, would report neither. */
static int safe_load(lua_State *L)
{
  int n = lua_gettop(L);
  if (lua_type(L, 1) != LUA_TFUNCTION && !lua_isstring(L, 1)) luaL_typeerror(L, 1, "string or function");
  const char *name = luaL_optstring(L, 2, NULL);
  luaL_optstring(L, 3, NULL);
  if (n > 4) lua_settop(L, n = 4);
  /* Pad chunkname and mode, but keep env absent if it was: load() treats
   * an absent env (use the globals) differently from a nil one. */
  if (n < 3) lua_settop(L, 3);
  if (!name && lua_type(L, 1) == LUA_TSTRING) {
    const char *text = lua_tostring(L, 1);
    if (*text == '@' || *text == '=') name = text;
  }
  if (name) {
    push_marked_chunkname(L, name);
    lua_replace(L, 2);
  }
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

/* The originals of the calls wrapped below: the same C functions in every
 * state, so one copy each. Each wrapper calls its original directly, on its
 * own stack frame, so the original's argument errors still name it. */
static lua_CFunction lua_xpcall_fn, lua_find_fn, lua_match_fn, lua_gmatch_fn, lua_gsub_fn;

static int safe_xpcall(lua_State *L)
{
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_pushvalue(L, 2);
  lua_pushcclosure(L, budget_message_handler, 1);
  lua_replace(L, 2);
  return lua_xpcall_fn(L);
}

/* A backtracking pattern can run for hours in one call, where the hook
 * can't see: the watchdog's message names the line that made it. */
static void note_for_watchdog(lua_State *L)
{
  if (watchdog_on) sandbox_note_position(L);
}

static int noted_find(lua_State *L) { note_for_watchdog(L); return lua_find_fn(L); }
static int noted_match(lua_State *L) { note_for_watchdog(L); return lua_match_fn(L); }
static int noted_gmatch(lua_State *L) { note_for_watchdog(L); return lua_gmatch_fn(L); }
static int noted_gsub(lua_State *L) { note_for_watchdog(L); return lua_gsub_fn(L); }

static lua_CFunction replace_field(lua_State *L, const char *name, lua_CFunction with)
{
  lua_getfield(L, -1, name);
  lua_CFunction original = lua_tocfunction(L, -1);
  lua_pop(L, 1);
  if (original) {
    lua_pushcfunction(L, with);
    lua_setfield(L, -2, name);
  }
  return original;
}

/* In every state, trusted ones too: the budgets are the same for all. */
static void open_budgeted(lua_State *L)
{
  open_budgeted_coroutines(L);
  lua_pushglobaltable(L);
  lua_xpcall_fn = replace_field(L, "xpcall", safe_xpcall);
  if (lua_getfield(L, -1, LUA_STRLIBNAME) == LUA_TTABLE) {
    lua_find_fn = replace_field(L, "find", noted_find);
    lua_match_fn = replace_field(L, "match", noted_match);
    lua_gmatch_fn = replace_field(L, "gmatch", noted_gmatch);
    lua_gsub_fn = replace_field(L, "gsub", noted_gsub);
  }
  lua_pop(L, 2);
}

/* setmetatable, refusing a __gc field. Lua runs finalizers with hooks off
 * (lgc.c, GCTM), so the budgets can't stop one that loops, and at
 * lua_close, after the last callback, not even the watchdog is armed.
 * Lua marks an object for finalization only if its metatable has __gc
 * when it is set: refusing it here leaves the sandbox with no finalizers
 * (its scripts can make no userdata). The rest is luaB_setmetatable. */
static int safe_setmetatable(lua_State *L)
{
  int t = lua_type(L, 2);
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_argexpected(L, t == LUA_TNIL || t == LUA_TTABLE, 2, "nil or table");
  if (luaL_getmetafield(L, 1, "__metatable") != LUA_TNIL) return luaL_error(L, "cannot change a protected metatable");
  if (t == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    if (lua_rawget(L, 2) != LUA_TNIL)
      return luaL_argerror(L, 2, "a metatable with __gc: finalizers run outside the time and instruction "
                           "budgets, so the sandbox has none");
    lua_pop(L, 1);
  }
  lua_settop(L, 2);
  lua_setmetatable(L, 1);
  return 1;
}

/* {====== table.move, insert, remove and sort, bounded
 *
 * Their loops run in C, where no hook can stop them, over ranges the script
 * gives: table.move(t, 1, 2^40, 2) explicitly, and insert and remove over
 * #t, which for a table with keys 1, 2, 4, 5, 8, 9, 16, 32 ... 2^55 is
 * 2^55. Over sparse ranges they use no memory either, so only the watchdog
 * would stop them, where it is armed. No table within the memory budget
 * holds MAX_SHIFT elements (16 bytes each), so the bound costs nothing
 * real. Otherwise as ltablib.c's tmove, tinsert and tremove. */
#define MAX_SHIFT ((lua_Integer)1 << 24)
#define SHIFT_WORDS "more than 16777216 elements to shift at once (a loop in C that the time budget can't interrupt)"

/* A table, or something with the metamethods the call uses (ltablib's checktab). */
static void check_table_like(lua_State *L, int arg, int writes, int length)
{
  if (lua_type(L, arg) == LUA_TTABLE) return;
  int ok = luaL_getmetafield(L, arg, "__index") != LUA_TNIL;
  if (ok) lua_pop(L, 1);
  if (ok && writes) {
    ok = luaL_getmetafield(L, arg, "__newindex") != LUA_TNIL;
    if (ok) lua_pop(L, 1);
  }
  if (ok && length) {
    ok = luaL_getmetafield(L, arg, "__len") != LUA_TNIL;
    if (ok) lua_pop(L, 1);
  }
  if (!ok) luaL_typeerror(L, arg, "table");
}

static void shift(lua_State *L, int from, int to, lua_Integer src, lua_Integer dst)
{
  lua_geti(L, from, src);
  lua_seti(L, to, dst);
}

static int safe_table_move(lua_State *L)
{
  lua_Integer f = luaL_checkinteger(L, 2);
  lua_Integer e = luaL_checkinteger(L, 3);
  lua_Integer t = luaL_checkinteger(L, 4);
  int tt = !lua_isnoneornil(L, 5) ? 5 : 1;
  check_table_like(L, 1, 0, 0);
  check_table_like(L, tt, 1, 0);
  if (e >= f) {
    luaL_argcheck(L, f > 0 || e < LUA_MAXINTEGER + f, 3, "too many elements to move");
    lua_Integer n = e - f + 1;
    luaL_argcheck(L, n <= MAX_SHIFT, 3, SHIFT_WORDS);
    luaL_argcheck(L, t <= LUA_MAXINTEGER - n + 1, 4, "destination wrap around");
    if (t > e || t <= f || (tt != 1 && !lua_compare(L, 1, tt, LUA_OPEQ))) {
      for (lua_Integer i = 0; i < n; i++) shift(L, 1, tt, f + i, t + i);
    } else {
      for (lua_Integer i = n - 1; i >= 0; i--) shift(L, 1, tt, f + i, t + i);
    }
  }
  lua_pushvalue(L, tt);
  return 1;
}

static int safe_table_insert(lua_State *L)
{
  check_table_like(L, 1, 1, 1);
  lua_Integer e = luaL_intop(+, luaL_len(L, 1), 1);  /* the first empty slot */
  lua_Integer pos = e;
  switch (lua_gettop(L)) {
  case 2:
    break;
  case 3:
    pos = luaL_checkinteger(L, 2);
    luaL_argcheck(L, (lua_Unsigned)pos - 1u < (lua_Unsigned)e, 2, "position out of bounds");
    luaL_argcheck(L, e - pos <= MAX_SHIFT, 2, SHIFT_WORDS);
    for (lua_Integer i = e; i > pos; i--) shift(L, 1, 1, i - 1, i);
    break;
  default:
    return luaL_error(L, "wrong number of arguments to 'insert'");
  }
  lua_seti(L, 1, pos);
  return 0;
}

static int safe_table_remove(lua_State *L)
{
  check_table_like(L, 1, 1, 1);
  lua_Integer size = luaL_len(L, 1);
  lua_Integer pos = luaL_optinteger(L, 2, size);
  if (pos != size) luaL_argcheck(L, (lua_Unsigned)pos - 1u <= (lua_Unsigned)size, 2, "position out of bounds");
  luaL_argcheck(L, size - pos <= MAX_SHIFT, 2, SHIFT_WORDS);
  lua_geti(L, 1, pos);
  for (; pos < size; pos++) shift(L, 1, 1, pos + 1, pos);
  lua_pushnil(L);
  lua_seti(L, 1, pos);
  return 1;
}

/* table.sort, for at most MAX_SHIFT elements: its comparisons run in C
 * (with a C comparator, or __index and __newindex that are C functions,
 * no Lua runs at all), so sort(proxy) with a __len of 2^31 runs for hours.
 * The length is read once, here, and must not come from __len: a __len
 * could answer this check small and the real sort huge. */
static int safe_table_sort(lua_State *L)
{
  check_table_like(L, 1, 1, 0);
  if (luaL_getmetafield(L, 1, "__len") != LUA_TNIL)
    return luaL_argerror(L, 1, "a table with __len: the sandbox sorts tables by their own length");
  luaL_argcheck(L, (lua_Integer)lua_rawlen(L, 1) <= MAX_SHIFT, 1, "more than 16777216 elements to sort at once (a loop in "
                "C that the time budget can't interrupt)");
  if (!lua_isnoneornil(L, 2)) luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_settop(L, 2);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, 2, 0);
  return 0;
}

/* }====== */

static void open_sandboxed(lua_State *L)
{
  static const luaL_Reg libs[] = {
    {LUA_GNAME, luaopen_base}, {LUA_STRLIBNAME, luaopen_string}, {LUA_TABLIBNAME, luaopen_table},
    {LUA_MATHLIBNAME, luaopen_math}, {LUA_UTF8LIBNAME, luaopen_utf8}, {LUA_COLIBNAME, luaopen_coroutine},
    {NULL, NULL}
  };
  for (const luaL_Reg *lib = libs; lib->func; lib++) {
    luaL_requiref(L, lib->name, lib->func, 1);
    lua_pop(L, 1);
  }
  lua_pushglobaltable(L);
  lua_pushnil(L);
  lua_setfield(L, -2, "dofile");
  lua_pushnil(L);
  lua_setfield(L, -2, "loadfile");
  lua_getfield(L, -1, "load");
  lua_pushcclosure(L, safe_load, 1);
  lua_setfield(L, -2, "load");
  lua_pushcfunction(L, safe_setmetatable);
  lua_setfield(L, -2, "setmetatable");
  lua_getfield(L, -1, LUA_TABLIBNAME);
  static const luaL_Reg bounded[] = {
    {"move", safe_table_move}, {"insert", safe_table_insert}, {"remove", safe_table_remove}, {NULL, NULL}
  };
  luaL_setfuncs(L, bounded, 0);
  lua_getfield(L, -1, "sort");
  lua_pushcclosure(L, safe_table_sort, 1);
  lua_setfield(L, -2, "sort");
  lua_pop(L, 1);
  /* os is trimmed to its clocks; os.exit can't end the host. */
  luaL_requiref(L, "os", luaopen_os, 0);
  lua_createtable(L, 0, 2);
  lua_getfield(L, -2, "clock");
  lua_setfield(L, -2, "clock");
  lua_getfield(L, -2, "time");
  lua_setfield(L, -2, "time");
  lua_setfield(L, -3, "os");
  lua_pop(L, 2);
}

/* The last defence: a Lua error outside every protected call is a bug in
 * the host, never the script's doing. Say so, instead of a bare abort. */
static int host_panic(lua_State *L)
{
  const char *msg = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "an error object that is not a string";
  fflush(stdout);
  fprintf(stderr, "glsandbox: internal error: a Lua error escaped the host's protected calls (%s); please "
          "report it with the script that caused it\n", msg);
  _exit(3);
}

lua_State *sandbox_new(Budget *budget, int trusted)
{
  budget->used = 0;
  budget->host_allocs = 0;
  if (budget->max_surface == 0) budget->max_surface = DEFAULT_MAX_SURFACE;
  if (budget->max_memory == 0) budget->max_memory = DEFAULT_MAX_MEMORY;
  if (budget->max_instructions <= 0) budget->max_instructions = DEFAULT_MAX_INSTRUCTIONS;
  if (budget->max_seconds <= 0) budget->max_seconds = DEFAULT_MAX_SECONDS;
  budget->L = NULL;
  lua_State *L = lua_newstate(capped_alloc, budget);
  if (!L) return NULL;
  budget->L = L;
  lua_atpanic(L, host_panic);
  if (trusted) luaL_openlibs(L);
  else open_sandboxed(L);
  open_budgeted(L);
  budget_arm(L, budget, "the script's top level");
  budget_disarm();  /* the clock starts with the first callback, not while the host sets up */
  return L;
}

void sandbox_close(lua_State *L)
{
  if (!L) return;
  /* sandbox_new arms the budget, and a script that fails to load never
   * reaches the sandbox_call that disarms it: the watchdog's next tick
   * must not read the budget once it is freed with its scene. */
  if (armed == budget_of(L)) budget_disarm();
  lua_close(L);
}

void sandbox_protect_globals(lua_State *L)
{
  lua_pushglobaltable(L);
  if (!lua_getmetatable(L, -1)) {
    lua_createtable(L, 0, 1);
    lua_pushvalue(L, -1);
    lua_setmetatable(L, -3);
  }
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 2);
}

void sandbox_host_allocs(lua_State *L, int on)
{
  Budget *b = budget_of(L);
  b->host_allocs += on ? 1 : -1;
}

int sandbox_get_global(lua_State *L, const char *name)
{
  sandbox_host_allocs(L, 1);
  lua_pushglobaltable(L);
  lua_pushstring(L, name);
  int t = lua_rawget(L, -2);
  lua_remove(L, -2);
  sandbox_host_allocs(L, 0);
  return t;
}

/* }====== */

/* {====== errors */

void script_error_set(ScriptError *err, const char *kind, const char *source, int line, const char *fmt, ...)
{
  char what[1536];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  snprintf(err->kind, sizeof err->kind, "%s", kind);
  snprintf(err->source, sizeof err->source, "%s", source ? source : "");
  err->line = line;
  if (source && line > 0) snprintf(err->message, sizeof err->message, "%s:%d: %s", source, line, what);
  else if (source) snprintf(err->message, sizeof err->message, "%s: %s", source, what);
  else snprintf(err->message, sizeof err->message, "%s", what);
  err->traceback[0] = '\0';
}

/* "attempt to call a nil value (global 'drawFlor')" gets a suggestion:
 * the closest global's name, a key of the globals table (so it stays
 * valid while that table holds it), or NULL. */
static const char *suggest_for_nil_global(lua_State *L, const char *msg)
{
  const char *p = strstr(msg, "(global '");
  if (!p) return NULL;
  p += 9;
  const char *q = strchr(p, '\'');
  if (!q || q - p >= 64) return NULL;
  char name[64];
  memcpy(name, p, (size_t)(q - p));
  name[q - p] = '\0';
  lua_pushglobaltable(L);
  const char *hint = names_suggest(L, -1, name);
  lua_pop(L, 1);
  return hint;
}

/* coroutine.wrap adds its position to an error at each level it passes
 * it through: "f.lua:1: f.lua:1: ... C stack overflow". Keep one. */
static const char *skip_repeated_position(const char *msg)
{
  const char *p = strchr(msg, ':');
  if (!p || p[1] < '0' || p[1] > '9') return msg;
  p++;
  while (*p >= '0' && *p <= '9') p++;
  if (p[0] != ':' || p[1] != ' ') return msg;
  size_t n = (size_t)(p + 2 - msg);
  while (strncmp(msg + n, msg, n) == 0) msg += n;
  return msg;
}

/* "name:12: " somewhere in the first line: Lua's mark of a position. */
static int has_position(const char *msg)
{
  for (const char *p = msg; *p && *p != '\n'; p++) {
    if (p == msg || p[0] != ':' || !isdigit((unsigned char)p[1])) continue;
    const char *q = p + 1;
    while (isdigit((unsigned char)*q)) q++;
    if (q[0] == ':' && q[1] == ' ') return 1;
  }
  return 0;
}

static int runtime_habit(lua_State *L, const char *msg, char *out, size_t size);

/* A message that starts with a position of its own in the script's file
 * (an unclosed glBegin, placed at the glBegin) moves the error there, so
 * the line shown is the line the message names. */
static void take_leading_position(lua_State *L, ScriptError *err, const char *msg)
{
  lua_Debug ar;
  const char *full = NULL;
  for (int level = 1; lua_getstack(L, level, &ar); level++) {
    if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0) {
      full = ar.source[0] == '@' || ar.source[0] == '=' ? ar.source + 1 : NULL;
      break;
    }
  }
  const char *names[2] = {err->source, full};
  for (int i = 0; i < 2; i++) {
    size_t n = names[i] ? strlen(names[i]) : 0;
    if (n == 0 || strncmp(msg, names[i], n) != 0 || msg[n] != ':' || !isdigit((unsigned char)msg[n + 1])) continue;
    char *end;
    long line = strtol(msg + n + 1, &end, 10);
    if (end[0] == ':' && end[1] == ' ' && line > 0 && line < 1000000000L) err->line = (int)line;
    return;
  }
}

static int message_handler(lua_State *L)
{
  ScriptError *err = lua_touserdata(L, lua_upvalueindex(1));
  /* Where: the first frame that has a line, which is the script's. Found
   * first, so even an error object whose __tostring fails has a place. */
  err->source[0] = '\0';
  err->line = script_position(L, 1, err->source, sizeof err->source);
  const char *msg = lua_tostring(L, 1);
  if (!msg) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) msg = lua_tostring(L, -1);
    else msg = lua_pushfstring(L, "the error object is a %s value, not a message: give error() a string",
                               luaL_typename(L, 1));
  }
  msg = skip_repeated_position(msg);
  if (err->line > 0) take_leading_position(L, err, msg);
  char habit[512];
  int has_habit = !budget_of(L)->killed && runtime_habit(L, msg, habit, sizeof habit);
  const char *hint = has_habit ? NULL : suggest_for_nil_global(L, msg);
  /* Errors raised inside a C function (math.max, table.concat, a yield
   * across a binding) carry no position: give them the script's. */
  char where[sizeof err->source + 16] = "";
  if (err->line > 0 && !has_position(msg)) snprintf(where, sizeof where, "%s:%d: ", err->source, err->line);
  const char *full = lua_pushfstring(L, "%s%s%s%s%s%s%s", where, msg, hint ? "; did you mean " : "", hint ? hint : "",
                                     hint ? "?" : "", has_habit ? ": " : "", has_habit ? habit : "");
  snprintf(err->message, sizeof err->message, "%s", full);
  snprintf(err->kind, sizeof err->kind, "%s", strstr(full, "budget exceeded") ? "budget" : "runtime");
  if (strstr(full, "not enough memory")) snprintf(err->kind, sizeof err->kind, "budget");
  luaL_traceback(L, L, NULL, 1);
  snprintf(err->traceback, sizeof err->traceback, "%s", lua_tostring(L, -1));
  lua_pop(L, 1);
  return 1;
}

int sandbox_call(lua_State *L, int nargs, int nresults, ScriptError *err)
{
  int base = lua_gettop(L) - nargs;
  Budget *b = budget_of(L);
  b->host_allocs++;
  lua_pushlightuserdata(L, err);
  lua_pushcclosure(L, message_handler, 1);
  b->host_allocs--;
  lua_insert(L, base);
  int status = lua_pcall(L, nargs, nresults, base);
  budget_disarm();
  b->running = L;
  lua_remove(L, base);
  if (status == LUA_OK) return 0;
  if (status == LUA_ERRMEM) {
    snprintf(err->kind, sizeof err->kind, "budget");
    char where[600] = "";
    if (b->last_line > 0) {
      snprintf(where, sizeof where, "%s:%d: ", b->last_source, b->last_line);
      snprintf(err->source, sizeof err->source, "%s", b->last_source);
      err->line = b->last_line;
    }
    err->traceback[0] = '\0';
    snprintf(err->message, sizeof err->message,
             "%smemory budget exceeded: the script asked for more than %zu MiB; raise it with --max-memory",
             where, b->max_memory >> 20);
  } else if (status == LUA_ERRERR) {
    /* Lua's "error in error handling": the stack ran out while the
     * handler ran (an error object whose __tostring fails again and
     * again). The handler finds the place before it calls __tostring. */
    snprintf(err->kind, sizeof err->kind, "budget");
    err->traceback[0] = '\0';
    char where[600] = "";
    if (err->line > 0) snprintf(where, sizeof where, "%s:%d: ", err->source, err->line);
    snprintf(err->message, sizeof err->message, "%sthe error could not be reported: the stack ran out while "
             "describing it (does the error object's __tostring raise errors itself?)", where);
  } else if (strstr(err->message, "stack overflow")) {
    snprintf(err->kind, sizeof err->kind, "budget");
    size_t n = strlen(err->message);
    snprintf(err->message + n, sizeof err->message - n,
             " (the call-depth budget: Lua allows about 200 nested C calls and 1,000,000 stack slots; "
             "is a recursion missing its base case?)");
  }
  lua_pop(L, 1);
  return -1;
}

/* Lua's message, kept whole (students and instructors search its words),
 * and the C habit that explains it, if one does. */
static void parse_syntax_error(ScriptError *err, const char *msg, const char *path, const char *text, size_t len)
{
  snprintf(err->kind, sizeof err->kind, "syntax");
  snprintf(err->message, sizeof err->message, "%s", msg);
  snprintf(err->source, sizeof err->source, "%s", path);
  err->line = 0;
  size_t n = strlen(path);
  if (strncmp(msg, path, n) == 0 && msg[n] == ':') {
    err->line = atoi(msg + n + 1);
    const char *words = strstr(msg + n + 1, ": ");
    char habit[512];
    if (words && c_habit_syntax(text, len, err->line, words + 2, habit, sizeof habit)) {
      size_t used = strlen(err->message);
      snprintf(err->message + used, sizeof err->message - used, ": %s", habit);
    }
  }
  err->traceback[0] = '\0';
}

/* {====== the scripts' text, kept for the messages of run-time errors
 *
 * registry["glsandbox.sources"][path] is the text of each file loaded, as
 * the parser saw it (lines keep their numbers), so a run-time error can be
 * read against its line. */

#define SOURCES_KEY "glsandbox.sources"

static void keep_source(lua_State *L, const char *path, const char *text, size_t len)
{
  sandbox_host_allocs(L, 1);
  if (lua_getfield(L, LUA_REGISTRYINDEX, SOURCES_KEY) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, LUA_REGISTRYINDEX, SOURCES_KEY);
  }
  lua_pushlstring(L, text, len);
  lua_setfield(L, -2, path);
  lua_pop(L, 1);
  sandbox_host_allocs(L, 0);
}

/* The kept text of path, or NULL; the string stays in the registry. */
static const char *kept_source(lua_State *L, const char *path, size_t *len)
{
  const char *text = NULL;
  sandbox_host_allocs(L, 1);
  if (lua_getfield(L, LUA_REGISTRYINDEX, SOURCES_KEY) == LUA_TTABLE) {
    if (lua_getfield(L, -1, path) == LUA_TSTRING) text = lua_tolstring(L, -1, len);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  sandbox_host_allocs(L, 0);
  return text;
}

typedef struct {
  void (*warn)(void *ud, const char *source, int line, const char *msg);
  void *ud;
  const char *path;
} LintSink;

static void lint_found(void *ud, int line, const char *msg)
{
  LintSink *sink = ud;
  sink->warn(sink->ud, sink->path, line, msg);
}

void sandbox_lint(lua_State *L, const char *path, void (*warn)(void *ud, const char *source, int line, const char *msg),
                  void *ud)
{
  size_t len;
  const char *text = warn ? kept_source(L, path, &len) : NULL;
  if (!text) return;
  LintSink sink = {warn, ud, path};
  c_habit_lint(text, len, lint_found, &sink);
}

/* The C habit behind a run-time error, read against the line of the
 * script's first frame up the stack, into out; 0 if none. */
static int runtime_habit(lua_State *L, const char *msg, char *out, size_t size)
{
  lua_Debug ar;
  int level = 1;
  while (lua_getstack(L, level, &ar) && lua_getinfo(L, "Sl", &ar) && ar.currentline <= 0) level++;
  size_t len = 0;
  const char *text = NULL;
  int line = 0;
  if (lua_getstack(L, level, &ar) && lua_getinfo(L, "Sl", &ar) && ar.currentline > 0 && ar.source[0] == '@') {
    text = kept_source(L, ar.source + 1, &len);
    line = ar.currentline;
  }
  int null_defined = sandbox_get_global(L, "NULL") != LUA_TNIL;
  lua_pop(L, 1);
  return c_habit_runtime(text, len, line, msg, null_defined, out, size);
}

/* }====== */

/* Lua's parser raises "C stack overflow" from inside load, where no line
 * is known. The line is the last of the shortest run of whole lines from
 * the top that fails with the same message: the parser reads them all the
 * same way up to there. A binary search, so about 20 parses: only for
 * scripts of at most SEARCHED_SCRIPT_BYTES. Returns 0 if not found. */
#define SEARCHED_SCRIPT_BYTES ((size_t)1 << 20)
static int line_of_parse_error(lua_State *L, const char *text, size_t len, const char *chunkname, const char *msg)
{
  if (len > SEARCHED_SCRIPT_BYTES) return 0;
  size_t lo = 0, hi = len, found = 0;
  int seen = 0;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    const char *nl = memchr(text + mid, '\n', len - mid);
    size_t cut = nl ? (size_t)(nl - text) + 1 : len;
    int same = 0;
    if (luaL_loadbufferx(L, text, cut, chunkname, "t") != LUA_OK)
      same = lua_type(L, -1) == LUA_TSTRING && strcmp(lua_tostring(L, -1), msg) == 0;
    lua_pop(L, 1);
    if (same) {
      found = cut;
      seen = 1;
      hi = mid;
    } else {
      lo = cut;
    }
  }
  if (!seen) return 0;
  int line = 1;
  for (const char *p = text; (p = memchr(p, '\n', (size_t)(text + found - 1 - p))) != NULL; p++) line++;
  return line;
}

int sandbox_load_buffer(lua_State *L, const char *text, size_t len, const char *path, ScriptError *err)
{
  /* As lua5.4 loads a file: past a UTF-8 byte-order mark (Notepad saves
   * one), and with a first line that starts with '#' (#!/usr/bin/env lua)
   * left out, its newline kept so the lines keep their numbers. */
  if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) {
    text += 3;
    len -= 3;
  }
  const char *whole = text;
  size_t whole_len = len;
  if (len > 0 && text[0] == '#') {
    const char *nl = memchr(text, '\n', len);
    size_t skip = nl ? (size_t)(nl - text) : len;
    text += skip;
    len -= skip;
  }
  char chunkname[520];
  snprintf(chunkname, sizeof chunkname, "@%s", path);
  int status = luaL_loadbufferx(L, text, len, chunkname, "t");
  if (status == LUA_OK) {
    keep_source(L, path, whole, whole_len);
    return 0;
  }
  if (status == LUA_ERRMEM) {
    script_error_set(err, "budget", path, 0, "memory budget exceeded while compiling the script");
  } else if (!has_position(lua_tostring(L, -1))) {
    char msg[256];
    snprintf(msg, sizeof msg, "%s", lua_tostring(L, -1));
    int line = line_of_parse_error(L, text, len, chunkname, msg);
    if (strcmp(msg, "C stack overflow") == 0)
      script_error_set(err, "syntax", path, line, "C stack overflow: the code nests more than about 200 levels deep "
                       "(parentheses, tables, calls or blocks); split it into smaller parts");
    else
      script_error_set(err, "syntax", path, line, "%s", msg);
  } else {
    parse_syntax_error(err, lua_tostring(L, -1), path, text, len);
  }
  lua_pop(L, 1);
  return -1;
}

int sandbox_load_file(lua_State *L, const char *path, ScriptError *err)
{
  struct stat st;
  if (stat(path, &st) != 0) {
    script_error_set(err, "file", path, 0, "cannot read the script: %s", strerror(errno));
    return -1;
  }
  if (S_ISDIR(st.st_mode)) {
    script_error_set(err, "file", path, 0, "is a folder; give the path of a .lua script");
    return -1;
  }
  if ((size_t)st.st_size > MAX_SCRIPT_BYTES) {
    script_error_set(err, "file", path, 0, "is %lld bytes; a script may be at most %zu MiB",
                     (long long)st.st_size, MAX_SCRIPT_BYTES >> 20);
    return -1;
  }
  FILE *f = fopen(path, "rb");
  if (!f) {
    script_error_set(err, "file", path, 0, "cannot read the script: %s", strerror(errno));
    return -1;
  }
  /* Read to the end, not to the size stat gave: a pipe (bash's <(...))
   * has size 0, and a file being saved may have grown since. */
  size_t cap = (size_t)st.st_size + 1, len = 0;
  if (cap < 4096) cap = 4096;
  char *buf = malloc(cap);
  int read_error = 0;
  while (buf) {
    len += fread(buf + len, 1, cap - len, f);
    if (len < cap || len > MAX_SCRIPT_BYTES) break;
    char *grown = realloc(buf, cap * 2);
    if (!grown) {
      free(buf);
      buf = NULL;
      break;
    }
    buf = grown;
    cap *= 2;
  }
  read_error = ferror(f);
  fclose(f);
  if (!buf) {
    script_error_set(err, "file", path, 0, "out of memory reading the script");
    return -1;
  }
  if (read_error || len > MAX_SCRIPT_BYTES) {
    free(buf);
    script_error_set(err, "file", path, 0, read_error ? "cannot read the script" : "grew past the size limit while being read");
    return -1;
  }
  if (len == 0) {
    free(buf);
    script_error_set(err, "file", path, 0, "is empty (a save may still be in progress); a scene defines display()");
    return -1;
  }
  int r = sandbox_load_buffer(L, buf, len, path, err);
  free(buf);
  return r;
}

/* }====== */
