/* A Lua state for one script: an allow-listed standard library, a memory
 * cap, an instruction budget and a wall-clock budget per callback, and
 * structured errors. Student code is untrusted; `trusted` (an instructor's
 * own script) opens the whole standard library but keeps the budgets. */
#ifndef GLSANDBOX_SANDBOX_H
#define GLSANDBOX_SANDBOX_H

#include <lua.h>
#include <stddef.h>

#define DEFAULT_MAX_MEMORY ((size_t)256 << 20)         /* 256 MiB */
#define DEFAULT_MAX_INSTRUCTIONS 200000000LL           /* per callback */
#define DEFAULT_MAX_SECONDS 10.0                       /* per callback */

typedef struct {
  size_t max_memory, used;
  long long max_instructions, instructions;
  double max_seconds, deadline;
  const char *phase;        /* "display()", for the budget messages */
  int killed;               /* a budget ran out: every later instruction errs */
  char stop_message[320];   /* what ran out, repeated to a script that pcalls on */
  /* Where the hook last saw the script: Lua runs no message handler for a
   * memory error, so this is the best position such an error can have. */
  char last_source[256];
  int last_line;
  lua_State *L;             /* the main thread, to place a refused allocation */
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
/* Resets the per-callback counters before a callback runs. */
void budget_arm(lua_State *L, Budget *b, const char *phase);
double monotonic_seconds(void);
/* Records the caller's line for the watchdog, before a C call that may
 * run long (the hook, which records it otherwise, can't run inside one). */
void sandbox_note_position(lua_State *L);
/* Ends the process when a callback overruns its time budget inside a C
 * function, where the hook can't stop it. For a command that owns its
 * process (render arms it), never for a library caller. */
void sandbox_watchdog(int on);

/* Calls the function under it with nargs arguments and a message handler
 * that records where the error happened. Returns 0, or fills err. */
int sandbox_call(lua_State *L, int nargs, int nresults, ScriptError *err);
/* Loads a text chunk (never bytecode) of at most MAX_SCRIPT_BYTES. */
#define MAX_SCRIPT_BYTES ((size_t)16 << 20)
int sandbox_load_file(lua_State *L, const char *path, ScriptError *err);
int sandbox_load_buffer(lua_State *L, const char *text, size_t len, const char *path, ScriptError *err);
/* Fills err from a plain message with no Lua position. */
void script_error_set(ScriptError *err, const char *kind, const char *source, int line, const char *fmt, ...);

#endif
