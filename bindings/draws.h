/* Draws, counted for step mode and the trace (draws.c). */
#ifndef GLSANDBOX_DRAWS_H
#define GLSANDBOX_DRAWS_H

#include "bind_state.h"

/* Before a draw: 0 when step mode skips it. Compiling a list draws nothing. */
int draw_begin(lua_State *L);
/* draw_begin for a draw that runs display lists, which can change any
 * state while they draw. */
int draw_begin_list(lua_State *L);
/* After a draw that draw_begin let through: records it in the trace under
 * the call's name (a glBegin/glEnd is named by its glBegin's line). */
void draw_record(lua_State *L, const char *call, GLenum primitive);
void draw_end(lua_State *L, const char *call);  /* draw_record with no primitive */
/* The grader's forced state (draw_force) around one draw or glClear. */
void force_state(BindState *B);
void unforce_state(BindState *B);
/* A glClear, into the trace when one is recorded. */
void draw_trace_clear(lua_State *L, GLbitfield bits);

#endif
