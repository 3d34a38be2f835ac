/* GLU's polygon tessellator from Mesa's own libGLU: gluNewTess and the
 * gluTess* calls, and the old gluBeginPolygon/gluNextContour/gluEndPolygon.
 *
 * GLU always gets the host's callbacks (the *_DATA kinds, with the
 * tessellator as polygon data); each runs the script's callable for that
 * kind, a Lua function or a binding such as glBegin or glVertex3dv, under
 * glu_protected, so an error inside one never unwinds through GLU: it is
 * raised when the GLU call returns, and the tessellator stays usable. A
 * kind the script did not set is not given to GLU at all: like C, a
 * tessellator without an edge-flag callback emits fans and strips, and one
 * without a combine callback reports GLU_TESS_NEED_COMBINE_CALLBACK.
 *
 * gluTessVertex's data can be any Lua value: GLU gets an index into the
 * polygon's table of them, which also keeps what the combine callback
 * returns alive until gluTessEndPolygon, as C keeps its allocations. That
 * table and the callables live in the registry, keyed by the tessellator.
 * GLU's own memory (about 500 bytes a vertex at its peak, measured) is
 * charged to the memory budget. GLU's sweep runs in one C call the budgets
 * can't interrupt and is quadratic in the worst case (a 30000-point star
 * took 1.7 s, 100000 points 26 s), so a polygon takes at most
 * MAX_TESS_VERTICES. */
#include "check.h"
#include "glu_util.h"
#include "../core/sandbox.h"

#include <GL/glu.h>
#include <stdint.h>

#define TESS_META "glsandbox.GLUtesselator"
#define MAX_TESS_VERTICES 16384
#define TESS_BYTES_PER_VERTEX 512

typedef struct Tess {
  GLUtesselator *t;
  lua_State *L;             /* the thread of the GLU call running now */
  int busy;                 /* inside a GLU call: the callbacks may not call it again */
  int failed;               /* a callback raised: its error is on L's stack */
  GLenum glu_error;         /* GLU reported one and the script has no error callback */
  int in_begin_before;      /* a glBegin was open when the GLU call started */
  long vertices;            /* this polygon's, charged to the budget */
  struct Tess *outer;       /* the tessellator whose callback made this call */
} Tess;

/* The tessellator of the GLU call running now. GLU's polygon data can't
 * say: it is NULL before gluTessBeginPolygon and after GLU's own recovery
 * from a missing one, and GLU calls the error callback then too. */
static Tess *running;

static const GluName callback_kinds[] = {
  {"GLU_TESS_BEGIN", GLU_TESS_BEGIN}, {"GLU_TESS_VERTEX", GLU_TESS_VERTEX}, {"GLU_TESS_END", GLU_TESS_END},
  {"GLU_TESS_ERROR", GLU_TESS_ERROR}, {"GLU_TESS_EDGE_FLAG", GLU_TESS_EDGE_FLAG},
  {"GLU_TESS_COMBINE", GLU_TESS_COMBINE}, {"GLU_TESS_BEGIN_DATA", GLU_TESS_BEGIN_DATA},
  {"GLU_TESS_VERTEX_DATA", GLU_TESS_VERTEX_DATA}, {"GLU_TESS_END_DATA", GLU_TESS_END_DATA},
  {"GLU_TESS_ERROR_DATA", GLU_TESS_ERROR_DATA}, {"GLU_TESS_EDGE_FLAG_DATA", GLU_TESS_EDGE_FLAG_DATA},
  {"GLU_TESS_COMBINE_DATA", GLU_TESS_COMBINE_DATA}, {NULL, 0}};

static const GluName tess_errors[] = {
  {"GLU_TESS_MISSING_BEGIN_POLYGON", GLU_TESS_MISSING_BEGIN_POLYGON},
  {"GLU_TESS_MISSING_BEGIN_CONTOUR", GLU_TESS_MISSING_BEGIN_CONTOUR},
  {"GLU_TESS_MISSING_END_POLYGON", GLU_TESS_MISSING_END_POLYGON},
  {"GLU_TESS_MISSING_END_CONTOUR", GLU_TESS_MISSING_END_CONTOUR},
  {"GLU_TESS_COORD_TOO_LARGE", GLU_TESS_COORD_TOO_LARGE},
  {"GLU_TESS_NEED_COMBINE_CALLBACK", GLU_TESS_NEED_COMBINE_CALLBACK},
  {"GLU_OUT_OF_MEMORY", GLU_OUT_OF_MEMORY}, {"GLU_INVALID_ENUM", GLU_INVALID_ENUM},
  {"GLU_INVALID_VALUE", GLU_INVALID_VALUE}, {NULL, 0}};

/* The plain kind of a *_DATA kind, and back: both share one GLU slot. */
static GLenum plain_kind(GLenum kind) { return kind >= GLU_TESS_BEGIN_DATA ? kind - 6 : kind; }

/* {====== the state table: registry[tess] = {[kind] = callable, data = {...}, n = count, polygon = value} */

static void push_state(lua_State *L, Tess *t)
{
  lua_rawgetp(L, LUA_REGISTRYINDEX, t);
}

static void reset_data(lua_State *L, Tess *t)
{
  push_state(L, t);
  lua_newtable(L);
  lua_setfield(L, -2, "data");
  lua_pushinteger(L, 0);
  lua_setfield(L, -2, "n");
  lua_pop(L, 1);
}

/* }====== */

/* {====== callbacks: GLU -> glu_protected -> run_callback -> the script's callable */

typedef struct {
  Tess *t;
  GLenum kind;              /* the plain kind */
  GLenum value;             /* begin's type, the edge flag, the error */
  void *vertex;             /* the vertex's index */
  GLdouble *coords;         /* combine */
  void **data;
  GLfloat *weight;
  void **out;
} Callback;

static void push_vertex_data(lua_State *L, int state, void *index)
{
  if (!index) {
    lua_pushnil(L);
    return;
  }
  lua_getfield(L, state, "data");
  lua_rawgeti(L, -1, (lua_Integer)(intptr_t)index);
  lua_remove(L, -2);
}

static int run_callback(lua_State *L)
{
  Callback *c = lua_touserdata(L, 1);
  push_state(L, c->t);
  int state = lua_gettop(L);
  /* As GLU does: the *_DATA callable if there is one, else the plain. */
  int with_data = lua_rawgeti(L, state, c->kind + 6) != LUA_TNIL;
  if (!with_data) {
    lua_pop(L, 1);
    if (lua_rawgeti(L, state, c->kind) == LUA_TNIL) return 0;
  }
  int nargs = 0;
  switch (c->kind) {
  case GLU_TESS_BEGIN:
  case GLU_TESS_ERROR:
    lua_pushinteger(L, c->value);
    nargs = 1;
    break;
  case GLU_TESS_EDGE_FLAG:
    lua_pushboolean(L, c->value);
    nargs = 1;
    break;
  case GLU_TESS_VERTEX:
    push_vertex_data(L, state, c->vertex);
    nargs = 1;
    break;
  case GLU_TESS_COMBINE:
    lua_createtable(L, 3, 0);
    for (int i = 0; i < 3; i++) {
      lua_pushnumber(L, c->coords[i]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_createtable(L, 4, 0);
    for (int i = 0; i < 4; i++) {
      push_vertex_data(L, state, c->data[i]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_createtable(L, 4, 0);
    for (int i = 0; i < 4; i++) {
      lua_pushnumber(L, c->weight[i]);
      lua_rawseti(L, -2, i + 1);
    }
    nargs = 3;
    break;
  default:
    break;
  }
  if (with_data) {
    lua_getfield(L, state, "polygon");
    nargs++;
  }
  if (c->kind != GLU_TESS_COMBINE) {
    lua_call(L, nargs, 0);
    return 0;
  }
  lua_call(L, nargs, 1);
  if (lua_isnil(L, -1)) return 0;  /* as a C combine that sets no outData */
  lua_getfield(L, state, "n");
  lua_Integer n = lua_tointeger(L, -1) + 1;
  lua_pop(L, 1);
  lua_getfield(L, state, "data");
  lua_pushvalue(L, -2);
  lua_rawseti(L, -2, n);
  lua_pushinteger(L, n);
  lua_setfield(L, state, "n");
  *c->out = (void *)(intptr_t)n;
  return 0;
}

static void dispatch(Callback *c)
{
  if (!c->t) return;  /* never: every GLU call that calls back sets running */
  glu_protected(c->t->L, &c->t->failed, run_callback, c);
}

static void GLAPIENTRY on_begin(GLenum type, void *t)
{
  (void)t;
  Callback c = {.t = running, .kind = GLU_TESS_BEGIN, .value = type};
  dispatch(&c);
}

static void GLAPIENTRY on_vertex(void *vertex, void *t)
{
  (void)t;
  Callback c = {.t = running, .kind = GLU_TESS_VERTEX, .vertex = vertex};
  dispatch(&c);
}

static void GLAPIENTRY on_end(void *t)
{
  (void)t;
  Callback c = {.t = running, .kind = GLU_TESS_END};
  dispatch(&c);
}

static void GLAPIENTRY on_edge_flag(GLboolean flag, void *t)
{
  (void)t;
  Callback c = {.t = running, .kind = GLU_TESS_EDGE_FLAG, .value = flag};
  dispatch(&c);
}

static void GLAPIENTRY on_combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out, void *t)
{
  (void)t;
  Callback c = {.t = running, .kind = GLU_TESS_COMBINE, .coords = coords, .data = data, .weight = weight, .out = out};
  dispatch(&c);
}

/* Errors are the script's if it asked for them, as in C; otherwise they
 * are raised at the line of the call that caused them. */
static void GLAPIENTRY on_error(GLenum e, void *unused)
{
  (void)unused;
  Tess *t = running;
  if (!t) return;
  lua_State *L = t->L;
  int has = 0;
  if (lua_checkstack(L, 3)) {  /* raw reads: nothing here can raise */
    int top = lua_gettop(L);
    push_state(L, t);
    has = lua_rawgeti(L, top + 1, GLU_TESS_ERROR) != LUA_TNIL || lua_rawgeti(L, top + 1, GLU_TESS_ERROR_DATA) != LUA_TNIL;
    lua_settop(L, top);
  }
  if (!has) {
    if (!t->glu_error) t->glu_error = e;
    return;
  }
  Callback c = {.t = t, .kind = GLU_TESS_ERROR, .value = e};
  dispatch(&c);
}

static _GLUfuncptr host_callback(GLenum plain)
{
  switch (plain) {
  case GLU_TESS_BEGIN: return (_GLUfuncptr)on_begin;
  case GLU_TESS_VERTEX: return (_GLUfuncptr)on_vertex;
  case GLU_TESS_END: return (_GLUfuncptr)on_end;
  case GLU_TESS_EDGE_FLAG: return (_GLUfuncptr)on_edge_flag;
  case GLU_TESS_COMBINE: return (_GLUfuncptr)on_combine;
  default: return (_GLUfuncptr)on_error;
  }
}

/* }====== */

static Tess *check_tess(lua_State *L, const char *fn)
{
  Tess *t = luaL_testudata(L, 1, TESS_META);
  if (!t) luaL_error(L, "%s: argument 1 must be a tessellator from gluNewTess(), got %s", fn, luaL_typename(L, 1));
  if (!t->t) luaL_error(L, "%s: this tessellator was deleted with gluDeleteTess; make another with gluNewTess()", fn);
  if (t->busy)
    luaL_error(L, "%s: the tessellator is running this callback from inside a GLU call; GLU can't be called "
               "again on it until that call returns", fn);
  return t;
}

/* Around every GLU call that may call back. */
static void tess_enter(lua_State *L, Tess *t)
{
  t->L = L;
  t->busy = 1;
  t->failed = 0;
  t->glu_error = 0;
  t->in_begin_before = bind_state(L)->in_begin;
  t->outer = running;
  running = t;
}

static void release_vertices(lua_State *L, Tess *t)
{
  sandbox_charge(L, -(long long)t->vertices * TESS_BYTES_PER_VERTEX, NULL);
  t->vertices = 0;
}

static void tess_leave(lua_State *L, Tess *t, const char *fn)
{
  t->busy = 0;
  running = t->outer;
  if (t->failed) {
    int f = t->failed;
    t->failed = 0;
    glu_close_begin(L, t->in_begin_before);
    glu_raise_failure(L, f, fn);
  }
  if (t->glu_error) {
    GLenum e = t->glu_error;
    t->glu_error = 0;
    const char *name = glu_name_of(tess_errors, e);
    luaL_error(L, "%s: GLU reports %s (%s)", fn, (const char *)gluErrorString(e), name ? name : "an unknown error");
  }
}

static int l_gluNewTess(lua_State *L)
{
  check_nargs(L, 0, "gluNewTess");
  Tess *t = lua_newuserdatauv(L, sizeof *t, 0);
  *t = (Tess){0};
  luaL_setmetatable(L, TESS_META);
  lua_newtable(L);
  lua_rawsetp(L, LUA_REGISTRYINDEX, t);
  reset_data(L, t);
  t->t = gluNewTess();
  if (!t->t) return luaL_error(L, "gluNewTess: GLU is out of memory");
  gluTessCallback(t->t, GLU_TESS_ERROR_DATA, (_GLUfuncptr)on_error);
  return 1;
}

/* Collected (or its state closing): GLU would report a polygon left open
 * to the callbacks, and no script runs from a finaliser. */
static void tess_free(lua_State *L, Tess *t)
{
  if (t->t) {
    for (GLenum kind = GLU_TESS_BEGIN_DATA; kind <= GLU_TESS_COMBINE_DATA; kind++) gluTessCallback(t->t, kind, NULL);
    gluDeleteTess(t->t);
  }
  t->t = NULL;
  release_vertices(L, t);
  lua_pushnil(L);
  lua_rawsetp(L, LUA_REGISTRYINDEX, t);
}

static int tess_gc(lua_State *L)
{
  Tess *t = luaL_checkudata(L, 1, TESS_META);
  if (t->t) tess_free(L, t);
  return 0;
}

static int l_gluDeleteTess(lua_State *L)
{
  check_nargs(L, 1, "gluDeleteTess");
  Tess *t = check_tess(L, "gluDeleteTess");
  /* GLU calls the error callback for a polygon left open. The charge and
   * the state table go before an error GLU reported is raised: the
   * collector's tess_free skips a tessellator already deleted. */
  tess_enter(L, t);
  gluDeleteTess(t->t);
  t->t = NULL;
  tess_free(L, t);
  tess_leave(L, t, "gluDeleteTess");
  return 0;
}

static int is_callable(lua_State *L, int arg)
{
  if (lua_isfunction(L, arg)) return 1;
  if (!luaL_getmetafield(L, arg, "__call")) return 0;
  lua_pop(L, 1);
  return 1;
}

static int l_gluTessCallback(lua_State *L)
{
  check_nargs(L, 3, "gluTessCallback");
  Tess *t = check_tess(L, "gluTessCallback");
  GLenum kind = glu_check_name(L, 2, callback_kinds, "gluTessCallback");
  if (!lua_isnil(L, 3) && !is_callable(L, 3))
    luaL_argerror(L, 3, lua_pushfstring(L, "a function (or a GL binding such as glVertex3dv) or nil, got %s",
                                        luaL_typename(L, 3)));
  push_state(L, t);
  lua_pushvalue(L, 3);
  lua_rawseti(L, -2, kind);
  GLenum plain = plain_kind(kind);
  if (plain == GLU_TESS_ERROR) return 0;  /* the host's is always there */
  int any = lua_rawgeti(L, -1, plain) != LUA_TNIL || lua_rawgeti(L, -2, plain + 6) != LUA_TNIL;
  gluTessCallback(t->t, plain + 6, any ? host_callback(plain) : NULL);
  return 0;
}

static const GluName winding_rules[] = {
  {"GLU_TESS_WINDING_ODD", GLU_TESS_WINDING_ODD}, {"GLU_TESS_WINDING_NONZERO", GLU_TESS_WINDING_NONZERO},
  {"GLU_TESS_WINDING_POSITIVE", GLU_TESS_WINDING_POSITIVE}, {"GLU_TESS_WINDING_NEGATIVE", GLU_TESS_WINDING_NEGATIVE},
  {"GLU_TESS_WINDING_ABS_GEQ_TWO", GLU_TESS_WINDING_ABS_GEQ_TWO}, {NULL, 0}};
static const GluName properties[] = {
  {"GLU_TESS_WINDING_RULE", GLU_TESS_WINDING_RULE}, {"GLU_TESS_BOUNDARY_ONLY", GLU_TESS_BOUNDARY_ONLY},
  {"GLU_TESS_TOLERANCE", GLU_TESS_TOLERANCE}, {NULL, 0}};

static int l_gluTessProperty(lua_State *L)
{
  check_nargs(L, 3, "gluTessProperty");
  Tess *t = check_tess(L, "gluTessProperty");
  GLenum which = glu_check_name(L, 2, properties, "gluTessProperty");
  GLdouble v;
  if (which == GLU_TESS_WINDING_RULE) {
    v = glu_check_name(L, 3, winding_rules, "gluTessProperty");
  } else if (which == GLU_TESS_BOUNDARY_ONLY) {
    v = check_glbool(L, 3);
  } else {
    v = check_finite(L, 3);
    if (v < 0 || v > 1) luaL_argerror(L, 3, "GLU_TESS_TOLERANCE is 0 to 1");
  }
  tess_enter(L, t);
  gluTessProperty(t->t, which, v);
  tess_leave(L, t, "gluTessProperty");
  return 0;
}

static int l_gluGetTessProperty(lua_State *L)
{
  check_nargs(L, 2, "gluGetTessProperty");
  Tess *t = check_tess(L, "gluGetTessProperty");
  GLenum which = glu_check_name(L, 2, properties, "gluGetTessProperty");
  GLdouble v = 0;
  tess_enter(L, t);
  gluGetTessProperty(t->t, which, &v);
  tess_leave(L, t, "gluGetTessProperty");
  if (which == GLU_TESS_BOUNDARY_ONLY) lua_pushboolean(L, v != 0);
  else if (which == GLU_TESS_WINDING_RULE) lua_pushinteger(L, (lua_Integer)v);
  else lua_pushnumber(L, v);
  return 1;
}

static int l_gluTessNormal(lua_State *L)
{
  check_nargs(L, 4, "gluTessNormal");
  Tess *t = check_tess(L, "gluTessNormal");
  GLdouble x = check_finite(L, 2), y = check_finite(L, 3), z = check_finite(L, 4);
  gluTessNormal(t->t, x, y, z);
  return 0;
}

static int l_gluTessBeginPolygon(lua_State *L)
{
  check_nargs(L, 2, "gluTessBeginPolygon");
  Tess *t = check_tess(L, "gluTessBeginPolygon");
  tess_enter(L, t);
  gluTessBeginPolygon(t->t, t);  /* a polygon left open is GLU's error, through the callback */
  tess_leave(L, t, "gluTessBeginPolygon");
  release_vertices(L, t);
  reset_data(L, t);
  push_state(L, t);
  lua_pushvalue(L, 2);
  lua_setfield(L, -2, "polygon");
  return 0;
}

#define CONTOUR_CALL(NAME) \
  static int l_##NAME(lua_State *L) \
  { \
    check_nargs(L, 1, #NAME); \
    Tess *t = check_tess(L, #NAME); \
    tess_enter(L, t); \
    NAME(t->t); \
    tess_leave(L, t, #NAME); \
    return 0; \
  }

CONTOUR_CALL(gluTessBeginContour)
CONTOUR_CALL(gluTessEndContour)

static int l_gluTessVertex(lua_State *L)
{
  check_nargs(L, 3, "gluTessVertex");
  Tess *t = check_tess(L, "gluTessVertex");
  GLdouble coords[3];
  glu_check_coords(L, 2, 3, coords);
  if (t->vertices >= MAX_TESS_VERTICES)
    return luaL_error(L, "gluTessVertex: this polygon already has %d vertices, the most a tessellator takes here "
                      "(GLU's sweep runs in one call the time budget can't stop, and grows with the square of "
                      "the vertices); split the polygon", MAX_TESS_VERTICES);
  if (sandbox_charge(L, TESS_BYTES_PER_VERTEX, NULL) != 0)
    return luaL_error(L, "gluTessVertex: not enough memory in the script's budget for GLU's copy of vertex %d "
                      "(about %d bytes each)", (int)t->vertices + 1, TESS_BYTES_PER_VERTEX);
  t->vertices++;
  push_state(L, t);
  lua_getfield(L, -1, "n");
  lua_Integer n = lua_tointeger(L, -1) + 1;
  lua_pop(L, 1);
  lua_getfield(L, -1, "data");
  lua_pushvalue(L, 3);
  lua_rawseti(L, -2, n);
  lua_pop(L, 1);
  lua_pushinteger(L, n);
  lua_setfield(L, -2, "n");
  lua_pop(L, 1);
  tess_enter(L, t);
  gluTessVertex(t->t, coords, (void *)(intptr_t)n);
  tess_leave(L, t, "gluTessVertex");
  return 0;
}

/* The vertex data, and what combine made, live until the polygon ends. */
static void end_polygon(lua_State *L, Tess *t, const char *fn, void (*end)(GLUtesselator *))
{
  sandbox_note_position(L);  /* the sweep is one C call the budget hook can't see into */
  tess_enter(L, t);
  end(t->t);
  t->busy = 0;
  running = t->outer;
  release_vertices(L, t);
  reset_data(L, t);
  tess_leave(L, t, fn);
}

static int l_gluTessEndPolygon(lua_State *L)
{
  check_nargs(L, 1, "gluTessEndPolygon");
  Tess *t = check_tess(L, "gluTessEndPolygon");
  end_polygon(L, t, "gluTessEndPolygon", gluTessEndPolygon);
  return 0;
}

static int l_gluBeginPolygon(lua_State *L)
{
  check_nargs(L, 1, "gluBeginPolygon");
  Tess *t = check_tess(L, "gluBeginPolygon");
  tess_enter(L, t);
  gluTessBeginPolygon(t->t, t);
  gluTessBeginContour(t->t);
  tess_leave(L, t, "gluBeginPolygon");
  release_vertices(L, t);
  reset_data(L, t);
  push_state(L, t);
  lua_pushnil(L);
  lua_setfield(L, -2, "polygon");
  return 0;
}

static const GluName contour_types[] = {
  {"GLU_CW", GLU_CW}, {"GLU_CCW", GLU_CCW}, {"GLU_INTERIOR", GLU_INTERIOR}, {"GLU_EXTERIOR", GLU_EXTERIOR},
  {"GLU_UNKNOWN", GLU_UNKNOWN}, {NULL, 0}};

static int l_gluNextContour(lua_State *L)
{
  check_nargs(L, 2, "gluNextContour");
  Tess *t = check_tess(L, "gluNextContour");
  GLenum type = glu_check_name(L, 2, contour_types, "gluNextContour");
  tess_enter(L, t);
  gluNextContour(t->t, type);
  tess_leave(L, t, "gluNextContour");
  return 0;
}

static void old_end_polygon(GLUtesselator *t)
{
  gluTessEndContour(t);
  gluTessEndPolygon(t);
}

static int l_gluEndPolygon(lua_State *L)
{
  check_nargs(L, 1, "gluEndPolygon");
  Tess *t = check_tess(L, "gluEndPolygon");
  end_polygon(L, t, "gluEndPolygon", old_end_polygon);
  return 0;
}

static int tess_tostring(lua_State *L)
{
  Tess *t = luaL_checkudata(L, 1, TESS_META);
  lua_pushfstring(L, t->t ? "GLUtesselator: %p" : "GLUtesselator (deleted): %p", (void *)t);
  return 1;
}

static const luaL_Reg tess_funcs[] = {
  {"gluNewTess", l_gluNewTess}, {"gluDeleteTess", l_gluDeleteTess}, {"gluTessCallback", l_gluTessCallback},
  {"gluTessProperty", l_gluTessProperty}, {"gluGetTessProperty", l_gluGetTessProperty},
  {"gluTessNormal", l_gluTessNormal}, {"gluTessBeginPolygon", l_gluTessBeginPolygon},
  {"gluTessBeginContour", l_gluTessBeginContour}, {"gluTessEndContour", l_gluTessEndContour},
  {"gluTessVertex", l_gluTessVertex}, {"gluTessEndPolygon", l_gluTessEndPolygon},
  {"gluBeginPolygon", l_gluBeginPolygon}, {"gluNextContour", l_gluNextContour}, {"gluEndPolygon", l_gluEndPolygon},
  {NULL, NULL}
};

void open_glu_tess(lua_State *L)
{
  glu_object_metatable(L, TESS_META, "GLUtesselator", tess_gc, tess_tostring);
  bind_register(L, tess_funcs);
}
