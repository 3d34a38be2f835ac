/* The per-vertex calls' argument readers (gl_vertex.c, generated, and
 * glRect in gl_draw.c): the hot path, kept to a type test and a compare.
 *
 * Each reads a Lua number into the C type of the call's suffix, as a C
 * compiler would convert a constant of that type, and refuses what C would
 * not hold: a GLfloat past FLT_MAX, an integer outside its type. GL itself
 * then scales the integer forms (glColor3ub(255, 0, 0) is full red), since
 * the real C call is made with the C type. */
#ifndef GLSANDBOX_VERTEX_ARGS_H
#define GLSANDBOX_VERTEX_ARGS_H

#include "check.h"
#include "list_book.h"

#include <float.h>
#include <math.h>

static inline GLfloat arg_f(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok || !(fabs(v) <= FLT_MAX)) bad_vertex_number(L, arg);
  return (GLfloat)v;
}

static inline GLdouble arg_d(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok || !(fabs(v) <= DBL_MAX)) bad_vertex_number(L, arg);
  return v;
}

static inline GLbyte arg_b(lua_State *L, int arg) { return (GLbyte)check_range(L, arg, INT8_MIN, INT8_MAX); }
static inline GLshort arg_s(lua_State *L, int arg) { return (GLshort)check_range(L, arg, INT16_MIN, INT16_MAX); }
static inline GLint arg_i(lua_State *L, int arg) { return (GLint)check_range(L, arg, INT32_MIN, INT32_MAX); }
static inline GLubyte arg_ub(lua_State *L, int arg) { return (GLubyte)check_range(L, arg, 0, UINT8_MAX); }
static inline GLushort arg_us(lua_State *L, int arg) { return (GLushort)check_range(L, arg, 0, UINT16_MAX); }
static inline GLuint arg_ui(lua_State *L, int arg) { return (GLuint)check_range(L, arg, 0, UINT32_MAX); }

/* The checks every per-vertex call makes before its arguments: a context,
 * the list's charge, and exactly n arguments. */
static inline BindState *vertex_call(lua_State *L, int n, const char *fn)
{
  BindState *B = bind_state(L);
  if (!B->has_context) need_context(L, fn);
  if (B->in_list) list_charge(L, B, 1);
  if (lua_gettop(L) != n) {
    if (lua_gettop(L) > n) check_nargs(L, n, fn);
    luaL_checknumber(L, lua_gettop(L) + 1);  /* "number expected, got no value" */
  }
  return B;
}

/* The "v" forms: C's array is a table of exactly n numbers, each read into
 * out[] as its scalar form reads an argument. The element is pushed at the
 * top so the readers above name it; their message then says which. */
static inline BindState *vector_call(lua_State *L, int n, const char *fn)
{
  BindState *B = bind_state(L);
  if (!B->has_context) need_context(L, fn);
  if (B->in_list) list_charge(L, B, 1);
  check_nargs(L, 1, fn);
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_Integer len = luaL_len(L, 1);
  if (len != n)
    luaL_argerror(L, 1, lua_pushfstring(L, "table of %d number%s expected, got %I", n, n == 1 ? "" : "s", len));
  return B;
}

/* Element i (1-based) of the table at 1, each read at the top and named in
 * an error as the element it is (check.c says how). */
#define VECTOR_READ(T, out, n)                                               \
  for (int i_ = 0; i_ < (n); i_++) {                                         \
    int t_ = lua_geti(L, 1, i_ + 1);                                         \
    if (t_ != LUA_TNUMBER) vector_element_error(L, i_ + 1);                  \
    (out)[i_] = vector_##T(L, i_ + 1);                                       \
    lua_pop(L, 1);                                                           \
  }

/* The element at the top, converted as arg_T would, or an error naming it. */
static inline GLfloat vector_f(lua_State *L, int i) { return (GLfloat)vector_number(L, i, -FLT_MAX, FLT_MAX, 0); }
static inline GLdouble vector_d(lua_State *L, int i) { return vector_number(L, i, -DBL_MAX, DBL_MAX, 0); }
static inline GLbyte vector_b(lua_State *L, int i) { return (GLbyte)vector_number(L, i, INT8_MIN, INT8_MAX, 1); }
static inline GLshort vector_s(lua_State *L, int i) { return (GLshort)vector_number(L, i, INT16_MIN, INT16_MAX, 1); }
static inline GLint vector_i(lua_State *L, int i) { return (GLint)vector_number(L, i, INT32_MIN, INT32_MAX, 1); }
static inline GLubyte vector_ub(lua_State *L, int i) { return (GLubyte)vector_number(L, i, 0, UINT8_MAX, 1); }
static inline GLushort vector_us(lua_State *L, int i) { return (GLushort)vector_number(L, i, 0, UINT16_MAX, 1); }
static inline GLuint vector_ui(lua_State *L, int i) { return (GLuint)vector_number(L, i, 0, UINT32_MAX, 1); }

/* glEdgeFlagv's one element, GL_TRUE/GL_FALSE or 1/0: vector_glbool (check.c). */

#endif
