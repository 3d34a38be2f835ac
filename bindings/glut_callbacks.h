/* What the host (core/scene.c, the window) asks of GLUT's callbacks as the
 * script registered them (glut_callbacks.c). */
#ifndef GLSANDBOX_GLUT_CALLBACKS_H
#define GLSANDBOX_GLUT_CALLBACKS_H

#include <lua.h>

/* Pushes the function registered for a GLUT callback ("display",
 * "reshape", "keyboard", "special", "mouse", "motion", "passivemotion",
 * "idle", "visibility", "entry") or nil; returns its Lua type. */
int glut_push_registered(lua_State *L, const char *name);
/* The earliest timer due at or before now_ms and set no later than
 * registration number max_seq: pushes its function and value, drops it
 * from the queue and returns 1; 0 when none is due. */
int glut_pop_due_timer(lua_State *L, double now_ms, lua_Integer max_seq);
/* The registration number of the last timer set. */
lua_Integer glut_timer_seq(lua_State *L);
/* When the next timer is due, or -1 with none waiting. */
double glut_next_timer_due(lua_State *L);
/* Pushes the function of menu id (1-based) or nil. */
int glut_push_menu_function(lua_State *L, int id);

#endif
