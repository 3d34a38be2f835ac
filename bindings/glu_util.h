/* What the GLU bindings share: GLU's enums checked against the few a call
 * takes (GLU's constants are in no gl.xml group), named in the error, and
 * Lua run safely from GLU's callbacks. */
#ifndef GLSANDBOX_GLU_UTIL_H
#define GLSANDBOX_GLU_UTIL_H

#include <GL/gl.h>
#include <lua.h>
#include <lauxlib.h>

typedef struct {
  const char *name;         /* NULL ends a table */
  GLenum value;
} GluName;

/* The argument as one of names' values, or an error listing them. */
GLenum glu_check_name(lua_State *L, int arg, const GluName *names, const char *fn);
/* The first n numbers of a table of at least n (C passes a pointer into a
 * longer array: a vertex's coordinates followed by its colour). */
void glu_check_coords(lua_State *L, int arg, int n, GLdouble *out);
/* The name of value in names, or NULL. */
const char *glu_name_of(const GluName *names, GLenum value);
/* The metatable of a GLU object's userdata (quadric, tessellator, NURBS
 * renderer), registered as meta: gc frees the GLU object, tostring names
 * it, and __metatable hides the table, so a script can't swap __gc and
 * free an object twice. */
void glu_object_metatable(lua_State *L, const char *meta, const char *name, lua_CFunction gc, lua_CFunction tostring);

/* {====== Lua called back from inside libGLU
 * An error must never unwind through GLU's frames (its NURBS code is C++,
 * and neither kind of object would be left consistent): a callback runs
 * fn(L) with arg as its only argument (a light userdata) under lua_pcall,
 * which allocates nothing before it is protected. The first error stays on
 * top of L's stack and sets *failed; the callbacks after it do nothing,
 * and the binding raises it once GLU has returned. The budgets hold inside
 * (the instruction hook and the timer see the callback's Lua). */
enum { GLU_FAILED = 1, GLU_STACK_FULL = 2 };
int glu_protected(lua_State *L, int *failed, lua_CFunction fn, void *arg);
/* Raises the error a callback left on top (failed is GLU_FAILED), adding
 * which GLU call ran it. */
_Noreturn void glu_raise_failure(lua_State *L, int failed, const char *fn);
/* A failed callback skips the ones after it, glEnd among them: a glBegin
 * opened inside the GLU call (in_begin_before was 0) is closed for it, so
 * GL is out of glBegin when the error is raised. */
void glu_close_begin(lua_State *L, int in_begin_before);
/* }====== */

#endif
