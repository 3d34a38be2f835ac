/* The `keep` table across a hot reload: each reload runs the script in a
 * fresh Lua state, and keep is the one thing the script itself carries over
 * (a counter, a chosen mode, a tuned constant).
 *
 * Only plain data crosses: numbers, strings, booleans and tables of them,
 * copied value by value. Functions, coroutines and userdata belong to the
 * old state and are left behind with a note, as are tables nested deeper
 * than KEEP_MAX_DEPTH (which is also where a cycle is cut). */
#ifndef GLSANDBOX_KEEP_H
#define GLSANDBOX_KEEP_H

#include <lua.h>
#include <stddef.h>

#define KEEP_MAX_DEPTH 16
#define KEEP_MAX_VALUES 100000

/* Copies the global `keep` of from into the global `keep` of to, replacing
 * it. Raw access only: no metamethod of the old state runs. Returns the
 * number of values left behind (0: everything was kept); note then says
 * which and why, as "keep.a.b is a function: ...". A copy that fails in to
 * (its memory budget) leaves to's keep empty and says so in note. */
int keep_copy(lua_State *from, lua_State *to, char *note, size_t notelen);

#endif
