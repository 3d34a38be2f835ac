/* C habits in a Lua script: the C construct behind a Lua error, named with
 * its Lua form ("`!=` is C; Lua writes `~=`"), and the C constructs that
 * are valid Lua with another meaning (`i--;`, `glIsEnabled(x) == 1`).
 *
 * Every sentence starts with the construct in backquotes followed by
 * "` is C", so a test can tell a habit sentence from Lua's own words. The
 * functions read the script's text as Lua's lexer does (strings and
 * comments are not code), and only ever add to Lua's message. */
#ifndef GLSANDBOX_C_HABITS_H
#define GLSANDBOX_C_HABITS_H

#include <stddef.h>

/* The text every habit sentence contains, for tests. */
#define C_HABIT_MARK "` is C"

/* For Lua's syntax error `words` (its message without "path:line: ") at
 * `line` of text: writes the habit sentence into out and returns 1, or
 * returns 0 when no C construct explains the error. When the construct is
 * on another line than Lua's, the sentence names its line. */
int c_habit_syntax(const char *text, size_t len, int line, const char *words, char *out, size_t size);

/* For a run-time error's `words` raised at `line` of text: `printf`,
 * `NULL` (unless the script defines a global NULL), and a C comment
 * after code (`x = 1.5 // cells`: Lua's floor division by a nil global). */
int c_habit_runtime(const char *text, size_t len, int line, const char *words, int null_defined,
                    char *out, size_t size);

/* Valid Lua that a C habit gives another meaning: calls found once per
 * line that has one, with the line and the sentence. */
typedef void (*CHabitFound)(void *ud, int line, const char *msg);
void c_habit_lint(const char *text, size_t len, CHabitFound found, void *ud);

#endif
