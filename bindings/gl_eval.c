/* Evaluators: glMap1/glMap2 (f and d), glMapGrid, glEvalCoord, glEvalPoint,
 * glEvalMesh and glGetMap.
 *
 * Control points are Lua tables nested as C's arrays are
 * (points[i][j] = {x, y, z}) or flat: their numbers are laid out in that
 * order and GL reads them with the script's strides, exactly as it reads a
 * C array, after a check that the strides and orders stay inside the table
 * (C would read past its array). GL copies them. The grid and the mesh
 * ranges are bounded: glEvalMesh2 is one C call the budgets can't stop. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "glu_util.h"
#include "../core/sandbox.h"

#include <math.h>

/* Mesa's GL_MAX_EVAL_ORDER is 30; GL guarantees 8. */
#define EVAL_MAX_VALUES (30 * 30 * 4)
#define EVAL_MAX_GRID 1024
#define EVAL_MAX_MESH_POINTS (1L << 22)
/* GL evaluates every enabled map at every mesh point, a cost that grows as
 * uorder * vorder: measured on llvmpipe (2 cores), an order-30x30
 * GL_MAP2_VERTEX_3 costs ~7.6 ns per point per order product (256x256 mesh:
 * 0.45 s), and GL_AUTO_NORMAL's derivatives ~9x that at order 30 (128x128:
 * 1 s) but little at order 4. 2^26 units (~0.5 s plain) keeps the cubic
 * 2048x2048 mesh the point limit already allows. */
#define EVAL_MAX_MESH_WORK (1LL << 26)

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

static const GluName map1_targets[] = {
  {"GL_MAP1_VERTEX_3", GL_MAP1_VERTEX_3}, {"GL_MAP1_VERTEX_4", GL_MAP1_VERTEX_4}, {"GL_MAP1_INDEX", GL_MAP1_INDEX},
  {"GL_MAP1_COLOR_4", GL_MAP1_COLOR_4}, {"GL_MAP1_NORMAL", GL_MAP1_NORMAL},
  {"GL_MAP1_TEXTURE_COORD_1", GL_MAP1_TEXTURE_COORD_1}, {"GL_MAP1_TEXTURE_COORD_2", GL_MAP1_TEXTURE_COORD_2},
  {"GL_MAP1_TEXTURE_COORD_3", GL_MAP1_TEXTURE_COORD_3}, {"GL_MAP1_TEXTURE_COORD_4", GL_MAP1_TEXTURE_COORD_4},
  {NULL, 0}};
static const GluName map2_targets[] = {
  {"GL_MAP2_VERTEX_3", GL_MAP2_VERTEX_3}, {"GL_MAP2_VERTEX_4", GL_MAP2_VERTEX_4}, {"GL_MAP2_INDEX", GL_MAP2_INDEX},
  {"GL_MAP2_COLOR_4", GL_MAP2_COLOR_4}, {"GL_MAP2_NORMAL", GL_MAP2_NORMAL},
  {"GL_MAP2_TEXTURE_COORD_1", GL_MAP2_TEXTURE_COORD_1}, {"GL_MAP2_TEXTURE_COORD_2", GL_MAP2_TEXTURE_COORD_2},
  {"GL_MAP2_TEXTURE_COORD_3", GL_MAP2_TEXTURE_COORD_3}, {"GL_MAP2_TEXTURE_COORD_4", GL_MAP2_TEXTURE_COORD_4},
  {NULL, 0}};

static int target_size(GLenum t)
{
  switch (t) {
  case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
  case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
  case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
  case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
  default: return 4;
  }
}

/* Lays the numbers of a (nested) table out in C's order, depth first;
 * with out NULL only counts them. */
static void flatten(lua_State *L, int t, int depth, GLdouble *out, lua_Integer *n, int arg)
{
  lua_Integer len = (lua_Integer)lua_rawlen(L, t);
  for (lua_Integer i = 1; i <= len; i++) {
    int type = lua_rawgeti(L, t, i);
    if (type == LUA_TTABLE && depth < 3) {
      flatten(L, lua_gettop(L), depth + 1, out, n, arg);
    } else if (type == LUA_TNUMBER) {
      lua_Number v = lua_tonumber(L, -1);
      if (!isfinite(v))
        luaL_argerror(L, arg, lua_pushfstring(L, "element %I is %s; pass finite numbers", *n + 1,
                                              isnan(v) ? "NaN" : "infinite"));
      if (*n >= EVAL_MAX_VALUES)
        luaL_argerror(L, arg, lua_pushfstring(L, "more than %d numbers (order 30 by 30 of 4)", EVAL_MAX_VALUES));
      if (out) out[*n] = v;
      (*n)++;
    } else {
      luaL_argerror(L, arg, lua_pushfstring(L, "holds a %s where a number or a table of numbers goes",
                                            lua_typename(L, type)));
    }
    lua_pop(L, 1);
  }
}

static GLdouble *points(lua_State *L, int arg, lua_Integer *count)
{
  luaL_checktype(L, arg, LUA_TTABLE);
  *count = 0;
  flatten(L, arg, 0, NULL, count, arg);
  GLdouble *out = lua_newuserdatauv(L, (size_t)(*count > 0 ? *count : 1) * sizeof *out, 0);
  lua_Integer again = 0;
  flatten(L, arg, 0, out, &again, arg);
  return out;
}

static GLint max_order(void)
{
  GLint m = 8;
  glGetIntegerv(GL_MAX_EVAL_ORDER, &m);
  return m;
}

static GLint check_order(lua_State *L, int arg)
{
  lua_Integer o = luaL_checkinteger(L, arg);
  GLint max = max_order();
  if (o < 1 || o > max)
    luaL_argerror(L, arg, lua_pushfstring(L, "the order must be 1 to GL_MAX_EVAL_ORDER (%d), got %I", (int)max, o));
  return (GLint)o;
}

static GLint check_stride(lua_State *L, int arg, int size)
{
  lua_Integer s = luaL_checkinteger(L, arg);
  if (s < size || s > EVAL_MAX_VALUES)
    luaL_argerror(L, arg, lua_pushfstring(L, "the stride must be at least the %d values of a point, got %I", size, s));
  return (GLint)s;
}

static void check_domain(lua_State *L, int arg, GLdouble a, GLdouble b)
{
  if (a == b)
    luaL_argerror(L, arg, "the domain is empty: u1 == u2 (GL would raise GL_INVALID_VALUE)");
}

static void check_reach(lua_State *L, int arg, lua_Integer have, lua_Integer reach)
{
  if (reach > have)
    luaL_argerror(L, arg, lua_pushfstring(L, "the orders and strides reach value %I but the table holds %I "
                                          "(C would read past its array)", reach, have));
}

static GLfloat to_float(lua_State *L, int arg, GLdouble v)
{
  if (fabs(v) > 3.4e38) luaL_argerror(L, arg, "a value overflows a GLfloat; use the 'd' form of the call");
  return (GLfloat)v;
}

static int map1(lua_State *L, const char *fn, int is_float)
{
  CALL(fn, 6);
  GLenum target = glu_check_name(L, 1, map1_targets, fn);
  GLdouble u1 = check_finite(L, 2), u2 = check_finite(L, 3);
  check_domain(L, 3, u1, u2);
  int size = target_size(target);
  GLint stride = check_stride(L, 4, size), order = check_order(L, 5);
  lua_Integer n;
  GLdouble *p = points(L, 6, &n);
  check_reach(L, 6, n, (lua_Integer)(order - 1) * stride + size);
  if (is_float) {
    GLfloat *f = lua_newuserdatauv(L, (size_t)n * sizeof *f, 0);
    for (lua_Integer i = 0; i < n; i++) f[i] = to_float(L, 6, p[i]);
    glMap1f(target, (GLfloat)u1, (GLfloat)u2, stride, order, f);
  } else {
    glMap1d(target, u1, u2, stride, order, p);
  }
  gl_check(L, fn);
  return 0;
}

static int map2(lua_State *L, const char *fn, int is_float)
{
  CALL(fn, 10);
  GLenum target = glu_check_name(L, 1, map2_targets, fn);
  GLdouble u1 = check_finite(L, 2), u2 = check_finite(L, 3);
  check_domain(L, 3, u1, u2);
  int size = target_size(target);
  GLint us = check_stride(L, 4, size), uo = check_order(L, 5);
  GLdouble v1 = check_finite(L, 6), v2 = check_finite(L, 7);
  check_domain(L, 7, v1, v2);
  GLint vs = check_stride(L, 8, size), vo = check_order(L, 9);
  lua_Integer n;
  GLdouble *p = points(L, 10, &n);
  check_reach(L, 10, n, (lua_Integer)(uo - 1) * us + (lua_Integer)(vo - 1) * vs + size);
  if (is_float) {
    GLfloat *f = lua_newuserdatauv(L, (size_t)n * sizeof *f, 0);
    for (lua_Integer i = 0; i < n; i++) f[i] = to_float(L, 10, p[i]);
    glMap2f(target, (GLfloat)u1, (GLfloat)u2, us, uo, (GLfloat)v1, (GLfloat)v2, vs, vo, f);
  } else {
    glMap2d(target, u1, u2, us, uo, v1, v2, vs, vo, p);
  }
  gl_check(L, fn);
  return 0;
}

static int l_glMap1f(lua_State *L) { return map1(L, "glMap1f", 1); }
static int l_glMap1d(lua_State *L) { return map1(L, "glMap1d", 0); }
static int l_glMap2f(lua_State *L) { return map2(L, "glMap2f", 1); }
static int l_glMap2d(lua_State *L) { return map2(L, "glMap2d", 0); }

static GLint check_grid(lua_State *L, int arg)
{
  return (GLint)check_range(L, arg, 1, EVAL_MAX_GRID);
}

static int grid1(lua_State *L, const char *fn, int is_float)
{
  CALL(fn, 3);
  GLint un = check_grid(L, 1);
  GLdouble u1 = check_finite(L, 2), u2 = check_finite(L, 3);
  if (is_float) glMapGrid1f(un, to_float(L, 2, u1), to_float(L, 3, u2));
  else glMapGrid1d(un, u1, u2);
  gl_check(L, fn);
  return 0;
}

static int grid2(lua_State *L, const char *fn, int is_float)
{
  CALL(fn, 6);
  GLint un = check_grid(L, 1);
  GLdouble u1 = check_finite(L, 2), u2 = check_finite(L, 3);
  GLint vn = check_grid(L, 4);
  GLdouble v1 = check_finite(L, 5), v2 = check_finite(L, 6);
  if (is_float) glMapGrid2f(un, to_float(L, 2, u1), to_float(L, 3, u2), vn, to_float(L, 5, v1), to_float(L, 6, v2));
  else glMapGrid2d(un, u1, u2, vn, v1, v2);
  gl_check(L, fn);
  return 0;
}

static int l_glMapGrid1f(lua_State *L) { return grid1(L, "glMapGrid1f", 1); }
static int l_glMapGrid1d(lua_State *L) { return grid1(L, "glMapGrid1d", 0); }
static int l_glMapGrid2f(lua_State *L) { return grid2(L, "glMapGrid2f", 1); }
static int l_glMapGrid2d(lua_State *L) { return grid2(L, "glMapGrid2d", 0); }

/* glEvalCoord and glEvalPoint are per-vertex calls: they go between
 * glBegin and glEnd, where GL allows no glGetError (their errors show at
 * glEnd, as for glVertex). */
static void vertex_call(lua_State *L, const char *fn, int n)
{
  BindState *B = bind_state(L);
  if (!B->in_begin) need_context(L, fn);
  else if (B->in_list) list_charge(L, B, 1);
  check_nargs(L, n, fn);
}

static void vertex_done(lua_State *L, const char *fn)
{
  if (!bind_state(L)->in_begin) gl_check(L, fn);
}

static GLdouble vec_element(lua_State *L, int arg, int i)
{
  return table_element(L, arg, i, 0, 0, 0);
}

#define EVAL_COORD(NAME, N, VEC, CALL_F) \
  static int l_##NAME(lua_State *L) \
  { \
    vertex_call(L, #NAME, VEC ? 1 : N); \
    GLdouble c[2] = {0, 0}; \
    if (VEC) { \
      luaL_checktype(L, 1, LUA_TTABLE); \
      for (int i = 0; i < N; i++) c[i] = vec_element(L, 1, i + 1); \
    } else { \
      for (int i = 0; i < N; i++) c[i] = check_finite(L, i + 1); \
    } \
    CALL_F; \
    vertex_done(L, #NAME); \
    return 0; \
  }

EVAL_COORD(glEvalCoord1f, 1, 0, glEvalCoord1f((GLfloat)c[0]))
EVAL_COORD(glEvalCoord1d, 1, 0, glEvalCoord1d(c[0]))
EVAL_COORD(glEvalCoord2f, 2, 0, glEvalCoord2f((GLfloat)c[0], (GLfloat)c[1]))
EVAL_COORD(glEvalCoord2d, 2, 0, glEvalCoord2d(c[0], c[1]))
EVAL_COORD(glEvalCoord1fv, 1, 1, glEvalCoord1f((GLfloat)c[0]))
EVAL_COORD(glEvalCoord1dv, 1, 1, glEvalCoord1d(c[0]))
EVAL_COORD(glEvalCoord2fv, 2, 1, glEvalCoord2f((GLfloat)c[0], (GLfloat)c[1]))
EVAL_COORD(glEvalCoord2dv, 2, 1, glEvalCoord2d(c[0], c[1]))

static GLint check_index(lua_State *L, int arg)
{
  return (GLint)check_range(L, arg, -(1 << 16), 1 << 16);
}

static int l_glEvalPoint1(lua_State *L)
{
  vertex_call(L, "glEvalPoint1", 1);
  glEvalPoint1(check_index(L, 1));
  vertex_done(L, "glEvalPoint1");
  return 0;
}

static int l_glEvalPoint2(lua_State *L)
{
  vertex_call(L, "glEvalPoint2", 2);
  GLint i = check_index(L, 1), j = check_index(L, 2);
  glEvalPoint2(i, j);
  vertex_done(L, "glEvalPoint2");
  return 0;
}

static const GluName mesh1_modes[] = {{"GL_POINT", GL_POINT}, {"GL_LINE", GL_LINE}, {NULL, 0}};
static const GluName mesh2_modes[] = {{"GL_POINT", GL_POINT}, {"GL_LINE", GL_LINE}, {"GL_FILL", GL_FILL}, {NULL, 0}};

/* The work of evaluating every enabled map of the mesh at one point, in
 * order products; the vertex map counts again for GL_AUTO_NORMAL's
 * derivatives, which cost more as the order grows. */
static long long point_work(int two)
{
  const GluName *maps = two ? map2_targets : map1_targets;
  int autonormal = two && glIsEnabled(GL_AUTO_NORMAL);
  long long work = 0;
  for (int i = 0; maps[i].name; i++) {
    if (!glIsEnabled(maps[i].value)) continue;
    GLint order[2] = {1, 1};
    glGetMapiv(maps[i].value, GL_ORDER, order);
    long long w = (long long)order[0] * (two ? order[1] : 1);
    if (autonormal && (maps[i].value == GL_MAP2_VERTEX_3 || maps[i].value == GL_MAP2_VERTEX_4))
      w += w * (order[0] > order[1] ? order[0] : order[1]) / 4;
    work += w;
  }
  return work;
}

/* A mesh is a draw, as a glBegin/glEnd is. */
static void mesh_call(lua_State *L, const char *fn, int n, long points)
{
  CALL(fn, n);
  if (bind_state(L)->in_begin) begin_left_open(L, fn);
  if (points > EVAL_MAX_MESH_POINTS)
    luaL_error(L, "%s: %I grid points in one mesh, more than %I (one C call the time budget can't stop); "
               "draw it in parts or use a coarser glMapGrid", fn, (lua_Integer)points, (lua_Integer)EVAL_MAX_MESH_POINTS);
  long long work = points * point_work(n == 5);
  if (work > EVAL_MAX_MESH_WORK)
    luaL_error(L, "%s: %I grid points times the enabled maps' orders (uorder x vorder summed, more with "
               "GL_AUTO_NORMAL) is %I, more than %I (one C call the time budget can't stop); draw it in parts, "
               "use a coarser glMapGrid or lower the maps' orders", fn, (lua_Integer)points, (lua_Integer)work,
               (lua_Integer)EVAL_MAX_MESH_WORK);
  BindState *B = bind_state(L);
  if (B->in_list) list_charge(L, B, points);
  silent_draw(L, fn, 1);
  sandbox_note_position(L);
}

static long span(GLint a, GLint b) { return b >= a ? (long)b - a + 1 : 0; }

static int l_glEvalMesh1(lua_State *L)
{
  GLenum mode = glu_check_name(L, 1, mesh1_modes, "glEvalMesh1");
  GLint i1 = check_index(L, 2), i2 = check_index(L, 3);
  mesh_call(L, "glEvalMesh1", 3, span(i1, i2));
  if (!draw_begin(L)) return 0;
  glEvalMesh1(mode, i1, i2);
  gl_check(L, "glEvalMesh1");
  draw_end(L, "glEvalMesh1");
  return 0;
}

static int l_glEvalMesh2(lua_State *L)
{
  GLenum mode = glu_check_name(L, 1, mesh2_modes, "glEvalMesh2");
  GLint i1 = check_index(L, 2), i2 = check_index(L, 3), j1 = check_index(L, 4), j2 = check_index(L, 5);
  mesh_call(L, "glEvalMesh2", 5, span(i1, i2) * span(j1, j2));
  if (!draw_begin(L)) return 0;
  glEvalMesh2(mode, i1, i2, j1, j2);
  gl_check(L, "glEvalMesh2");
  draw_end(L, "glEvalMesh2");
  return 0;
}

static const GluName map_queries[] = {{"GL_COEFF", GL_COEFF}, {"GL_ORDER", GL_ORDER}, {"GL_DOMAIN", GL_DOMAIN}, {NULL, 0}};

/* glGetMap returns its values: one as itself, several as a table. */
static int get_map(lua_State *L, const char *fn, int as_int)
{
  CALL(fn, 2);
  lua_Integer t = luaL_checkinteger(L, 1);
  int two = t >= GL_MAP2_COLOR_4 && t <= GL_MAP2_VERTEX_4;
  GLenum target = glu_check_name(L, 1, two ? map2_targets : map1_targets, fn);
  GLenum query = glu_check_name(L, 2, map_queries, fn);
  GLint order[2] = {1, 1};
  glGetMapiv(target, GL_ORDER, order);
  int n = query == GL_ORDER ? (two ? 2 : 1)
        : query == GL_DOMAIN ? (two ? 4 : 2)
        : order[0] * (two ? order[1] : 1) * target_size(target);
  GLdouble *v = lua_newuserdatauv(L, (size_t)n * sizeof *v, 0);
  glGetMapdv(target, query, v);
  gl_check(L, fn);
  if (n == 1) {
    if (as_int || query == GL_ORDER) lua_pushinteger(L, (lua_Integer)v[0]);
    else lua_pushnumber(L, v[0]);
    return 1;
  }
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    /* glGetMapiv rounds as GL does: to the nearest integer. */
    if (as_int || query == GL_ORDER) lua_pushinteger(L, (lua_Integer)lround(v[i]));
    else lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

static int l_glGetMapfv(lua_State *L) { return get_map(L, "glGetMapfv", 0); }
static int l_glGetMapdv(lua_State *L) { return get_map(L, "glGetMapdv", 0); }
static int l_glGetMapiv(lua_State *L) { return get_map(L, "glGetMapiv", 1); }

static const luaL_Reg eval_funcs[] = {
  {"glMap1f", l_glMap1f}, {"glMap1d", l_glMap1d}, {"glMap2f", l_glMap2f}, {"glMap2d", l_glMap2d},
  {"glMapGrid1f", l_glMapGrid1f}, {"glMapGrid1d", l_glMapGrid1d},
  {"glMapGrid2f", l_glMapGrid2f}, {"glMapGrid2d", l_glMapGrid2d},
  {"glEvalCoord1f", l_glEvalCoord1f}, {"glEvalCoord1d", l_glEvalCoord1d},
  {"glEvalCoord2f", l_glEvalCoord2f}, {"glEvalCoord2d", l_glEvalCoord2d},
  {"glEvalCoord1fv", l_glEvalCoord1fv}, {"glEvalCoord1dv", l_glEvalCoord1dv},
  {"glEvalCoord2fv", l_glEvalCoord2fv}, {"glEvalCoord2dv", l_glEvalCoord2dv},
  {"glEvalPoint1", l_glEvalPoint1}, {"glEvalPoint2", l_glEvalPoint2},
  {"glEvalMesh1", l_glEvalMesh1}, {"glEvalMesh2", l_glEvalMesh2},
  {"glGetMapfv", l_glGetMapfv}, {"glGetMapdv", l_glGetMapdv}, {"glGetMapiv", l_glGetMapiv},
  {NULL, NULL}
};

void open_gl_eval(lua_State *L)
{
  bind_register(L, eval_funcs);
}
