/* Drawing: glBegin/glEnd with the per-vertex calls, and glRect (display
 * lists are gl_lists.c; how draws are counted, draws.c). */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "trace.h"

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

/* {====== per-vertex calls: the hot path, kept to a type test and a compare
 * (and, only while a trace is recorded, the draw's box for the grader) */

static int bad_number(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok) return (int)luaL_checknumber(L, arg);  /* Lua's own wording */
  if (isnan(v)) return luaL_argerror(L, arg, "number is NaN; pass a finite number");
  if (isinf(v)) return luaL_argerror(L, arg, "number is infinite; pass a finite number");
  return luaL_argerror(L, arg, lua_pushfstring(L, "%f overflows a GLfloat; use the 'd' form of the call", v));
}

static inline GLfloat arg_f(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok || !(fabs(v) <= FLT_MAX)) bad_number(L, arg);
  return (GLfloat)v;
}

static inline GLdouble arg_d(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok || !(fabs(v) <= DBL_MAX)) bad_number(L, arg);
  return v;
}

static inline GLint arg_i(lua_State *L, int arg)
{
  return (GLint)check_range(L, arg, INT32_MIN, INT32_MAX);
}

static inline GLubyte arg_ub(lua_State *L, int arg)
{
  return (GLubyte)check_range(L, arg, 0, 255);
}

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

/* Arguments are read left to right so the first bad one is the one named. */
#define A(T, i) arg_##T(L, i)

static int l_glVertex2f(lua_State *L) { BindState *B = vertex_call(L, 2, "glVertex2f"); GLfloat x = A(f, 1), y = A(f, 2); if (!B->skipping) { glVertex2f(x, y); if (B->trace) trace_vertex(B->trace, x, y, 0, 1); } return 0; }
static int l_glVertex3f(lua_State *L) { BindState *B = vertex_call(L, 3, "glVertex3f"); GLfloat x = A(f, 1), y = A(f, 2), z = A(f, 3); if (!B->skipping) { glVertex3f(x, y, z); if (B->trace) trace_vertex(B->trace, x, y, z, 1); } return 0; }
static int l_glVertex4f(lua_State *L) { BindState *B = vertex_call(L, 4, "glVertex4f"); GLfloat x = A(f, 1), y = A(f, 2), z = A(f, 3), w = A(f, 4); if (!B->skipping) { glVertex4f(x, y, z, w); if (B->trace) trace_vertex(B->trace, x, y, z, w); } return 0; }
static int l_glVertex2d(lua_State *L) { BindState *B = vertex_call(L, 2, "glVertex2d"); GLdouble x = A(d, 1), y = A(d, 2); if (!B->skipping) { glVertex2d(x, y); if (B->trace) trace_vertex(B->trace, x, y, 0, 1); } return 0; }
static int l_glVertex3d(lua_State *L) { BindState *B = vertex_call(L, 3, "glVertex3d"); GLdouble x = A(d, 1), y = A(d, 2), z = A(d, 3); if (!B->skipping) { glVertex3d(x, y, z); if (B->trace) trace_vertex(B->trace, x, y, z, 1); } return 0; }
static int l_glVertex4d(lua_State *L) { BindState *B = vertex_call(L, 4, "glVertex4d"); GLdouble x = A(d, 1), y = A(d, 2), z = A(d, 3), w = A(d, 4); if (!B->skipping) { glVertex4d(x, y, z, w); if (B->trace) trace_vertex(B->trace, x, y, z, w); } return 0; }
static int l_glVertex2i(lua_State *L) { BindState *B = vertex_call(L, 2, "glVertex2i"); GLint x = A(i, 1), y = A(i, 2); if (!B->skipping) { glVertex2i(x, y); if (B->trace) trace_vertex(B->trace, x, y, 0, 1); } return 0; }
static int l_glVertex3i(lua_State *L) { BindState *B = vertex_call(L, 3, "glVertex3i"); GLint x = A(i, 1), y = A(i, 2), z = A(i, 3); if (!B->skipping) { glVertex3i(x, y, z); if (B->trace) trace_vertex(B->trace, x, y, z, 1); } return 0; }

/* Current colour, normal and texture coordinate are state that outlives the
 * draw, so they are set even inside a skipped draw. */
static int l_glColor3f(lua_State *L) { vertex_call(L, 3, "glColor3f"); GLfloat r = A(f, 1), g = A(f, 2), b = A(f, 3); silent_color(L, "glColor3f", 3, r, g, b, 1); glColor3f(r, g, b); return 0; }
static int l_glColor4f(lua_State *L) { vertex_call(L, 4, "glColor4f"); GLfloat r = A(f, 1), g = A(f, 2), b = A(f, 3), a = A(f, 4); silent_color(L, "glColor4f", 4, r, g, b, a); glColor4f(r, g, b, a); return 0; }
static int l_glColor3d(lua_State *L) { vertex_call(L, 3, "glColor3d"); GLdouble r = A(d, 1), g = A(d, 2), b = A(d, 3); silent_color(L, "glColor3d", 3, r, g, b, 1); glColor3d(r, g, b); return 0; }
static int l_glColor4d(lua_State *L) { vertex_call(L, 4, "glColor4d"); GLdouble r = A(d, 1), g = A(d, 2), b = A(d, 3), a = A(d, 4); silent_color(L, "glColor4d", 4, r, g, b, a); glColor4d(r, g, b, a); return 0; }
static int l_glColor3ub(lua_State *L) { vertex_call(L, 3, "glColor3ub"); GLubyte r = A(ub, 1), g = A(ub, 2), b = A(ub, 3); glColor3ub(r, g, b); return 0; }
static int l_glColor4ub(lua_State *L) { vertex_call(L, 4, "glColor4ub"); GLubyte r = A(ub, 1), g = A(ub, 2), b = A(ub, 3), a = A(ub, 4); glColor4ub(r, g, b, a); return 0; }
static int l_glNormal3f(lua_State *L) { vertex_call(L, 3, "glNormal3f")->silent.normals_given = 1; GLfloat x = A(f, 1), y = A(f, 2), z = A(f, 3); glNormal3f(x, y, z); return 0; }
static int l_glNormal3d(lua_State *L) { vertex_call(L, 3, "glNormal3d")->silent.normals_given = 1; GLdouble x = A(d, 1), y = A(d, 2), z = A(d, 3); glNormal3d(x, y, z); return 0; }
static int l_glTexCoord1f(lua_State *L) { vertex_call(L, 1, "glTexCoord1f")->silent.texcoords_given = 1; GLfloat s = A(f, 1); glTexCoord1f(s); return 0; }
static int l_glTexCoord2f(lua_State *L) { vertex_call(L, 2, "glTexCoord2f")->silent.texcoords_given = 1; GLfloat s = A(f, 1), t = A(f, 2); glTexCoord2f(s, t); return 0; }
static int l_glTexCoord3f(lua_State *L) { vertex_call(L, 3, "glTexCoord3f")->silent.texcoords_given = 1; GLfloat s = A(f, 1), t = A(f, 2), r = A(f, 3); glTexCoord3f(s, t, r); return 0; }
static int l_glTexCoord4f(lua_State *L) { vertex_call(L, 4, "glTexCoord4f")->silent.texcoords_given = 1; GLfloat s = A(f, 1), t = A(f, 2), r = A(f, 3), q = A(f, 4); glTexCoord4f(s, t, r, q); return 0; }
static int l_glTexCoord2d(lua_State *L) { vertex_call(L, 2, "glTexCoord2d")->silent.texcoords_given = 1; GLdouble s = A(d, 1), t = A(d, 2); glTexCoord2d(s, t); return 0; }

/* The "v" forms take a table, as C takes an array. */
static void vector_arg(lua_State *L, int n, const char *fn, GLfloat *out)
{
  int count;
  BindState *B = bind_state(L);
  if (!B->has_context) need_context(L, fn);
  if (B->in_list) list_charge(L, B, 1);
  check_nargs(L, 1, fn);
  check_float_table(L, 1, n, n, out, &count);
}

static int l_glVertex2fv(lua_State *L) { GLfloat v[2]; vector_arg(L, 2, "glVertex2fv", v); BindState *B = bind_state(L); if (!B->skipping) { glVertex2fv(v); if (B->trace) trace_vertex(B->trace, v[0], v[1], 0, 1); } return 0; }
static int l_glVertex3fv(lua_State *L) { GLfloat v[3]; vector_arg(L, 3, "glVertex3fv", v); BindState *B = bind_state(L); if (!B->skipping) { glVertex3fv(v); if (B->trace) trace_vertex(B->trace, v[0], v[1], v[2], 1); } return 0; }
static int l_glColor3fv(lua_State *L) { GLfloat v[3]; vector_arg(L, 3, "glColor3fv", v); silent_color(L, "glColor3fv", 3, v[0], v[1], v[2], 1); glColor3fv(v); return 0; }
static int l_glColor4fv(lua_State *L) { GLfloat v[4]; vector_arg(L, 4, "glColor4fv", v); silent_color(L, "glColor4fv", 4, v[0], v[1], v[2], v[3]); glColor4fv(v); return 0; }
static int l_glNormal3fv(lua_State *L) { GLfloat v[3]; vector_arg(L, 3, "glNormal3fv", v); bind_state(L)->silent.normals_given = 1; glNormal3fv(v); return 0; }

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
  {"glVertex2f", l_glVertex2f}, {"glVertex3f", l_glVertex3f}, {"glVertex4f", l_glVertex4f},
  {"glVertex2d", l_glVertex2d}, {"glVertex3d", l_glVertex3d}, {"glVertex4d", l_glVertex4d},
  {"glVertex2i", l_glVertex2i}, {"glVertex3i", l_glVertex3i},
  {"glVertex2fv", l_glVertex2fv}, {"glVertex3fv", l_glVertex3fv},
  {"glColor3f", l_glColor3f}, {"glColor4f", l_glColor4f}, {"glColor3d", l_glColor3d},
  {"glColor4d", l_glColor4d}, {"glColor3ub", l_glColor3ub}, {"glColor4ub", l_glColor4ub},
  {"glColor3fv", l_glColor3fv}, {"glColor4fv", l_glColor4fv},
  {"glNormal3f", l_glNormal3f}, {"glNormal3d", l_glNormal3d}, {"glNormal3fv", l_glNormal3fv},
  {"glTexCoord1f", l_glTexCoord1f}, {"glTexCoord2f", l_glTexCoord2f},
  {"glTexCoord3f", l_glTexCoord3f}, {"glTexCoord4f", l_glTexCoord4f}, {"glTexCoord2d", l_glTexCoord2d},
  {"glRects", l_glRects}, {"glRecti", l_glRecti}, {"glRectf", l_glRectf}, {"glRectd", l_glRectd},
  {"glRectsv", l_glRectsv}, {"glRectiv", l_glRectiv}, {"glRectfv", l_glRectfv}, {"glRectdv", l_glRectdv},
  {NULL, NULL}
};

void open_gl_draw(lua_State *L)
{
  bind_register(L, draw_funcs);
}
