/* A Lua state for one script: an allow-listed standard library, a memory
 * cap, an instruction budget and a wall-clock budget per callback, and
 * structured errors. Student code is untrusted; `trusted` (an instructor's
 * own script) opens the whole standard library but keeps the budgets. */
#ifndef GLSANDBOX_SANDBOX_H
#define GLSANDBOX_SANDBOX_H

#include <lua.h>
#include <signal.h>
#include <stddef.h>

#define DEFAULT_MAX_MEMORY ((size_t)256 << 20)         /* 256 MiB */
#define DEFAULT_MAX_INSTRUCTIONS 200000000LL           /* per callback */
#define DEFAULT_MAX_SECONDS 10.0                       /* per callback */
/* The GL surface's bytes: 8192x8192 with depth and stencil, at most. */
#define DEFAULT_MAX_SURFACE ((size_t)512 << 20)

/* A spent budget stops every thread of the state at its next instruction,
 * message handlers included: the count hook of each thread raises the same
 * stop again at once, and coroutine.resume/wrap raise it in the resumer.
 * The time budget is a timer (its signal arms the running thread's hook),
 * so it holds in a loop of costly C calls too. */
typedef struct {
  size_t max_memory, used;
  long long max_instructions, instructions;
  double max_seconds, deadline;
  size_t max_surface;       /* bytes of GL surface (colour, depth, stencil) a scene may ask for */
  int uncounted;            /* no count hook: no instruction budget (the time budget holds); for the bench */
  const char *phase;        /* "display()", for the budget messages */
  volatile sig_atomic_t time_up;  /* the timer saw the deadline pass */
  int killed;               /* a budget ran out: every later instruction errs */
  char stop_message[640];   /* "file:line: what ran out", raised again at every later instruction */
  /* Where the script was before a C call that may run long: the watchdog's
   * position, and a memory error's (Lua runs no message handler for one). */
  char last_source[256];
  int last_line;
  lua_State *L;             /* the main thread, to place a refused allocation */
  lua_State *volatile running;  /* the thread running Lua now: the one the timer stops */
  int host_allocs;          /* the host pushes its own small values: let past the cap */
} Budget;

typedef struct {
  char kind[16];            /* "syntax", "runtime", "budget", "file", "gl", "usage" */
  char message[2048];       /* "path:line: what happened", as printed */
  char source[512];
  int line;
  char traceback[4096];
} ScriptError;

lua_State *sandbox_new(Budget *budget, int trusted);
void sandbox_close(lua_State *L);
/* Resets the per-callback counters and starts the clock before a callback
 * runs; sandbox_call stops it. */
void budget_arm(lua_State *L, Budget *b, const char *phase);
/* _G's metatable (the bindings' "did you mean") becomes the host's for
 * good: getmetatable(_G) is false and setmetatable(_G, ...) fails. */
void sandbox_protect_globals(lua_State *L);
/* Pushes the global name, read raw (no metamethod runs), and returns its
 * type. Safe outside any protected call. */
int sandbox_get_global(lua_State *L, const char *name);
/* Between on and off the host's own pushes (a callback's arguments) may
 * allocate past the memory cap, so they can't raise outside a pcall. */
void sandbox_host_allocs(lua_State *L, int on);
double monotonic_seconds(void);
/* Charges bytes the script holds outside Lua (GL's texture memory) to its
 * memory budget, or refunds them with delta < 0. Returns -1 and charges
 * nothing when the budget can't take them; *left (if given) is what it
 * had left before. */
int sandbox_charge(lua_State *L, long long delta, size_t *left);
/* Records the caller's line for the watchdog, before a C call that may
 * run long (the hook, which records it otherwise, can't run inside one). */
void sandbox_note_position(lua_State *L);
/* Ends the process when a callback overruns its time budget by
 * WATCHDOG_GRACE inside one C function, where no hook can stop it. For a
 * command that owns its process (render arms it), never for a library caller. */
#define WATCHDOG_GRACE 2.0
void sandbox_watchdog(int on);

/* Calls the function under it with nargs arguments and a message handler
 * that records where the error happened. Returns 0, or fills err. */
int sandbox_call(lua_State *L, int nargs, int nresults, ScriptError *err);
/* Loads a text chunk (never bytecode) of at most MAX_SCRIPT_BYTES. */
#define MAX_SCRIPT_BYTES ((size_t)16 << 20)
int sandbox_load_file(lua_State *L, const char *path, ScriptError *err);
int sandbox_load_buffer(lua_State *L, const char *text, size_t len, const char *path, ScriptError *err);
/* Warns of the valid Lua in the file loaded from path that a C habit
 * gives another meaning (`i--;`, `glIsEnabled(x) == 1`), once per line. */
void sandbox_lint(lua_State *L, const char *path, void (*warn)(void *ud, const char *source, int line, const char *msg),
                  void *ud);
/* Fills err from a plain message with no Lua position. */
void script_error_set(ScriptError *err, const char *kind, const char *source, int line, const char *fmt, ...);

#endif
