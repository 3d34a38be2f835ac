/* Drawing: glBegin/glEnd and glRect (the per-vertex calls are gl_vertex.c,
 * generated; display lists gl_lists.c; how draws are counted, draws.c). */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "trace.h"
#include "vertex_args.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* {====== glBegin / glEnd */

static int l_glBegin(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glBegin");
  check_nargs(L, 1, "glBegin");
  GLenum mode = enum_check(L, 1, K_PRIMITIVE);
  if (B->in_begin) begin_left_open(L, "glBegin");
  B->skipping = !draw_begin(L);
  caller_line(L, &B->begin_pos);
  B->begin_mode = mode;
  if (!B->skipping) {
    gl_check(L, "glBegin");  /* anything pending belongs to earlier calls */
    silent_draw(L, "glBegin", 0);
    glBegin(mode);
  }
  B->in_begin = 1;
  return 0;
}

static int l_glEnd(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glEnd");
  check_nargs(L, 0, "glEnd");
  if (!B->in_begin)
    return luaL_error(L, "glEnd: no glBegin is open; each glEnd closes one glBegin");
  B->in_begin = 0;
  if (B->skipping) {
    B->skipping = 0;
    return 0;
  }
  glEnd();
  gl_check(L, "glEnd");
  draw_record(L, "glBegin", B->begin_mode);
  silent_end(L);
  return 0;
}

/* }====== */

/* {====== glRect */

/* glRect{s,i,f,d}(x1, y1, x2, y2) and glRect{s,i,f,d}v(v1, v2), where
 * C's two-element arrays are tables of two numbers. Each form converts as
 * C does at its own type, and calls its own GL entry point. */
typedef enum { RECT_S, RECT_I, RECT_F, RECT_D } RectType;

static double rect_number(lua_State *L, int arg, RectType type)
{
  switch (type) {
  case RECT_S: return (double)check_range(L, arg, INT16_MIN, INT16_MAX);
  case RECT_I: return (double)arg_i(L, arg);
  case RECT_F: return (double)arg_f(L, arg);
  default: return arg_d(L, arg);
  }
}

/* One corner {x, y} of a "v" form, read into c[0..1]. */
static void rect_corner(lua_State *L, int arg, RectType type, double c[2])
{
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_Integer len = luaL_len(L, arg);
  if (len != 2) luaL_argerror(L, arg, lua_pushfstring(L, "table of 2 numbers {x, y} expected, got %I", len));
  for (int i = 0; i < 2; i++) {
    lua_geti(L, arg, i + 1);
    int top = lua_gettop(L);
    if (lua_type(L, top) != LUA_TNUMBER)
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s, number expected", i + 1, luaL_typename(L, top)));
    lua_Number v = lua_tonumber(L, top);
    lua_Integer n;
    if (!isfinite(v))
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s; pass finite numbers", i + 1,
                                            isnan(v) ? "NaN" : "infinite"));
    if (type == RECT_S || type == RECT_I) {
      lua_Integer lo = type == RECT_S ? INT16_MIN : INT32_MIN, hi = type == RECT_S ? INT16_MAX : INT32_MAX;
      if (!lua_isinteger(L, top) && !(lua_numbertointeger(v, &n) && (lua_Number)n == v))
        luaL_argerror(L, arg, lua_pushfstring(L, "element %d (%f) is not an integer", i + 1, v));
      n = lua_tointeger(L, top);
      if (n < lo || n > hi)
        luaL_argerror(L, arg, lua_pushfstring(L, "element %d (%I) is out of range [%I, %I]", i + 1, n, lo, hi));
      c[i] = (double)n;
    } else {
      if (type == RECT_F && !(fabs(v) <= FLT_MAX))
        luaL_argerror(L, arg, lua_pushfstring(L, "element %d (%f) overflows a GLfloat; use glRectdv", i + 1, v));
      c[i] = v;
    }
    lua_pop(L, 1);
  }
}

static int rect_call(lua_State *L, const char *fn, RectType type, int vector)
{
  BindState *B = bind_state(L);
  double c[4];
  need_context(L, fn);
  check_nargs(L, vector ? 2 : 4, fn);
  if (vector) {
    rect_corner(L, 1, type, c);
    rect_corner(L, 2, type, c + 2);
  } else {
    for (int i = 0; i < 4; i++) c[i] = rect_number(L, i + 1, type);
  }
  if (B->in_begin) begin_left_open(L, fn);
  if (!draw_begin(L)) return 0;
  silent_draw(L, fn, 0);
  if (vector) {
    GLshort s[4];
    GLint i4[4];
    GLfloat f[4];
    for (int k = 0; k < 4; k++) { s[k] = (GLshort)c[k]; i4[k] = (GLint)c[k]; f[k] = (GLfloat)c[k]; }
    switch (type) {
    case RECT_S: glRectsv(s, s + 2); break;
    case RECT_I: glRectiv(i4, i4 + 2); break;
    case RECT_F: glRectfv(f, f + 2); break;
    default: glRectdv(c, c + 2); break;
    }
  } else {
    switch (type) {
    case RECT_S: glRects((GLshort)c[0], (GLshort)c[1], (GLshort)c[2], (GLshort)c[3]); break;
    case RECT_I: glRecti((GLint)c[0], (GLint)c[1], (GLint)c[2], (GLint)c[3]); break;
    case RECT_F: glRectf((GLfloat)c[0], (GLfloat)c[1], (GLfloat)c[2], (GLfloat)c[3]); break;
    default: glRectd(c[0], c[1], c[2], c[3]); break;
    }
  }
  if (B->trace) {
    trace_vertex(B->trace, c[0], c[1], 0, 1);
    trace_vertex(B->trace, c[2], c[3], 0, 1);
  }
  gl_check(L, fn);
  draw_record(L, fn, GL_POLYGON);
  return 0;
}

static int l_glRects(lua_State *L) { return rect_call(L, "glRects", RECT_S, 0); }
static int l_glRecti(lua_State *L) { return rect_call(L, "glRecti", RECT_I, 0); }
static int l_glRectf(lua_State *L) { return rect_call(L, "glRectf", RECT_F, 0); }
static int l_glRectd(lua_State *L) { return rect_call(L, "glRectd", RECT_D, 0); }
static int l_glRectsv(lua_State *L) { return rect_call(L, "glRectsv", RECT_S, 1); }
static int l_glRectiv(lua_State *L) { return rect_call(L, "glRectiv", RECT_I, 1); }
static int l_glRectfv(lua_State *L) { return rect_call(L, "glRectfv", RECT_F, 1); }
static int l_glRectdv(lua_State *L) { return rect_call(L, "glRectdv", RECT_D, 1); }

/* }====== */

static const luaL_Reg draw_funcs[] = {
  {"glBegin", l_glBegin}, {"glEnd", l_glEnd},
  {"glRects", l_glRects}, {"glRecti", l_glRecti}, {"glRectf", l_glRectf}, {"glRectd", l_glRectd},
  {"glRectsv", l_glRectsv}, {"glRectiv", l_glRectiv}, {"glRectfv", l_glRectfv}, {"glRectdv", l_glRectdv},
  {NULL, NULL}
};

void open_gl_draw(lua_State *L)
{
  bind_register(L, draw_funcs);
}
