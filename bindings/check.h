/* Argument and error checks shared by every binding (check.c). Each ends in
 * luaL_argerror or luaL_error, so the message starts with the script's
 * file:line (luaL_where) and names the call. */
#ifndef GLSANDBOX_CHECK_H
#define GLSANDBOX_CHECK_H

#include "bind_state.h"

/* A GL call needs a context: at the script's top level there is none yet. */
void need_context(lua_State *L, const char *fn);
/* luaL_checknumber that also refuses NaN and infinities, naming the argument. */
lua_Number check_finite(lua_State *L, int arg);
lua_Number opt_finite(lua_State *L, int arg, lua_Number def);
/* GLboolean from a Lua boolean or a number (0 is false, as in C). */
GLboolean check_glbool(lua_State *L, int arg);
lua_Integer check_range(lua_State *L, int arg, lua_Integer lo, lua_Integer hi);
/* Exactly n arguments; C's compiler would have said so. */
void check_nargs(lua_State *L, int n, const char *fn);
/* fn is a call GL refuses between glBegin and glEnd, and a glBegin is
 * open: the mistake is the glBegin's (its glEnd is missing, or comes after
 * fn), so the error is placed at the glBegin's line and names fn. */
_Noreturn void begin_left_open(lua_State *L, const char *fn);
/* Raises the pending GL error, if any, as a Lua error naming fn. */
void gl_check(lua_State *L, const char *fn);
const char *gl_error_words(GLenum e);
/* The per-vertex readers' errors (vertex_args.h). */
int bad_vertex_number(lua_State *L, int arg);
void vector_element_error(lua_State *L, int i);
lua_Number vector_number(lua_State *L, int i, lua_Number lo, lua_Number hi, int integer);
GLboolean vector_glbool(lua_State *L);
/* Reads n numbers from a table of n (glLoadMatrixf, glLightfv). */
void check_number_table(lua_State *L, int arg, int n, GLdouble *out);
void check_float_table(lua_State *L, int arg, int min, int max, GLfloat *out, int *count);
/* Element i of the table at arg: a finite number, or with `integer` one in
 * [lo, hi]; the errors name the argument and the element. */
lua_Number table_element(lua_State *L, int arg, lua_Integer i, int integer, lua_Integer lo, lua_Integer hi);
/* Reads t[key] = {x, y, z} into out if present; returns whether it was.
 * Errors name `who` (the call) and the key; `finite` also refuses NaN and
 * infinities here rather than later. */
int opt_vec3_field(lua_State *L, int t, const char *key, double out[3], const char *who, int finite);
/* The caller's script line, for warnings and the trace; with pos, also
 * where, copied. */
int caller_line(lua_State *L, ScriptPos *pos);
/* Appends to the warning in buf " (in drawFloor(), called from line 81)"
 * when the calling line is inside a function the script called, so a line
 * in a helper reached from two places says which one; nothing for a line
 * in display() itself. */
void call_chain_append(lua_State *L, char *buf, size_t size);
void bind_warn(lua_State *L, unsigned once_bit, const char *fmt, ...);
/* A warning placed at a position of its own (where a mask was turned off). */
void bind_warn_at(BindState *B, const char *source, int line, const char *msg);

#endif
