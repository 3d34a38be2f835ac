/* GLU's NURBS renderer from Mesa's own libGLU: curves, surfaces, trimming
 * curves, properties, the sampling matrices and the callbacks.
 *
 * libGLU's NURBS code is C++, so nothing here ever unwinds through it: the
 * arguments are all checked before GLU sees them, GLU's errors (knots out
 * of order, ...) arrive through the host's error callback and are raised
 * once GLU has returned, and the script's callbacks run under
 * glu_protected. Knots and control points are Lua tables, the control
 * points nested as C's arrays are ([u][v][xyz]) or flat: they are laid out
 * in memory in that order, then read with the script's strides exactly as
 * C reads its array, after a check that the strides stay inside it. GLU
 * copies them, so the copy is a userdata the collector frees. */
#include "check.h"
#include "glu_util.h"
#include "../core/sandbox.h"

#include <GL/glu.h>
#include <math.h>
#include <string.h>

#define NURBS_META "glsandbox.GLUnurbs"
/* GLU's own limit (libnurbs MAXORDER). */
#define NURBS_MAX_ORDER 24
#define NURBS_MAX_KNOTS 4096
#define NURBS_MAX_VALUES (1 << 20)
/* Below these GLU subdivides without end inside one C call. */
#define NURBS_MIN_TOLERANCE 0.5
#define NURBS_MAX_STEP 1024
/* Samples per direction of one curve or surface. GLU samples it inside
 * one C call the budgets can't stop; the step and tolerance caps alone
 * don't bound it (a knot range of 1e6 at GLU_U_STEP 1024 is 1e9 samples).
 * 4096 is a sample a pixel across a 4096-pixel-wide render. */
#define NURBS_MAX_SAMPLES 4096.0
/* ... and of the two directions together: measured on llvmpipe (2 cores),
 * 2048 x 1024 domain-distance samples take 0.8 s, so 2M points stays near
 * a second where 4096 x 4096 would be ~7 s. */
#define NURBS_MAX_SURFACE_SAMPLES (double)(1 << 21)

typedef struct Nurbs {
  GLUnurbs *n;
  lua_State *L;
  int busy, failed;
  GLenum glu_error;
  int in_begin_before;
  struct Nurbs *outer;
  /* The sampling properties as set (GLU's defaults until then), and the
   * widest knot range and control polygon of the curves and surfaces given
   * since gluBegin*: GLU samples them at gluEnd* with the properties of
   * that moment, so both are checked whenever either changes. */
  GLfloat method, u_step, v_step, tolerance;
  double range[2], length[2], pixels[2];
  /* The sampling matrices GLU uses when GLU_AUTO_LOAD_MATRIX is off. */
  int auto_load, loaded;
  double mvp[16];
  GLint view[4];
} Nurbs;

/* The renderer of the GLU call running now (GLU's error callback has no
 * user pointer). */
static Nurbs *running;

/* {====== callbacks */

static const GluName callback_kinds[] = {
  {"GLU_NURBS_ERROR", GLU_NURBS_ERROR}, {"GLU_NURBS_BEGIN", GLU_NURBS_BEGIN}, {"GLU_NURBS_VERTEX", GLU_NURBS_VERTEX},
  {"GLU_NURBS_NORMAL", GLU_NURBS_NORMAL}, {"GLU_NURBS_COLOR", GLU_NURBS_COLOR}, {"GLU_NURBS_END", GLU_NURBS_END},
  {NULL, 0}};

typedef struct {
  Nurbs *n;
  GLenum kind;
  GLenum value;
  const GLfloat *v;
  int count;
} Callback;

static int run_callback(lua_State *L)
{
  Callback *c = lua_touserdata(L, 1);
  lua_rawgetp(L, LUA_REGISTRYINDEX, c->n);
  if (lua_rawgeti(L, -1, c->kind) == LUA_TNIL) return 0;
  int nargs = 0;
  if (c->v) {
    lua_createtable(L, c->count, 0);
    for (int i = 0; i < c->count; i++) {
      lua_pushnumber(L, c->v[i]);
      lua_rawseti(L, -2, i + 1);
    }
    nargs = 1;
  } else if (c->kind == GLU_NURBS_BEGIN || c->kind == GLU_NURBS_ERROR) {
    lua_pushinteger(L, c->value);
    nargs = 1;
  }
  lua_call(L, nargs, 0);
  return 0;
}

static void dispatch(Callback *c)
{
  if (!c->n) return;
  glu_protected(c->n->L, &c->n->failed, run_callback, c);
}

static void GLAPIENTRY on_begin(GLenum type) { Callback c = {running, GLU_NURBS_BEGIN, type, NULL, 0}; dispatch(&c); }
static void GLAPIENTRY on_vertex(GLfloat *v) { Callback c = {running, GLU_NURBS_VERTEX, 0, v, 3}; dispatch(&c); }
static void GLAPIENTRY on_normal(GLfloat *v) { Callback c = {running, GLU_NURBS_NORMAL, 0, v, 3}; dispatch(&c); }
static void GLAPIENTRY on_color(GLfloat *v) { Callback c = {running, GLU_NURBS_COLOR, 0, v, 4}; dispatch(&c); }
static void GLAPIENTRY on_end(void) { Callback c = {running, GLU_NURBS_END, 0, NULL, 0}; dispatch(&c); }

static void GLAPIENTRY on_error(GLenum e)
{
  Nurbs *n = running;
  if (!n) return;
  lua_State *L = n->L;
  int has = 0;
  if (lua_checkstack(L, 2)) {  /* raw reads: nothing here can raise */
    int top = lua_gettop(L);
    lua_rawgetp(L, LUA_REGISTRYINDEX, n);
    has = lua_type(L, -1) == LUA_TTABLE && lua_rawgeti(L, -1, GLU_NURBS_ERROR) != LUA_TNIL;
    lua_settop(L, top);
  }
  if (!has) {
    if (!n->glu_error) n->glu_error = e;
    return;
  }
  Callback c = {n, GLU_NURBS_ERROR, e, NULL, 0};
  dispatch(&c);
}

static _GLUfuncptr host_callback(GLenum kind)
{
  switch (kind) {
  case GLU_NURBS_BEGIN: return (_GLUfuncptr)on_begin;
  case GLU_NURBS_VERTEX: return (_GLUfuncptr)on_vertex;
  case GLU_NURBS_NORMAL: return (_GLUfuncptr)on_normal;
  case GLU_NURBS_COLOR: return (_GLUfuncptr)on_color;
  case GLU_NURBS_END: return (_GLUfuncptr)on_end;
  default: return (_GLUfuncptr)on_error;
  }
}

/* }====== */

static Nurbs *check_nurbs(lua_State *L, const char *fn)
{
  Nurbs *n = luaL_testudata(L, 1, NURBS_META);
  if (!n) luaL_error(L, "%s: argument 1 must be a NURBS renderer from gluNewNurbsRenderer(), got %s", fn,
                     luaL_typename(L, 1));
  if (!n->n)
    luaL_error(L, "%s: this NURBS renderer was deleted with gluDeleteNurbsRenderer; make another with "
               "gluNewNurbsRenderer()", fn);
  if (n->busy)
    luaL_error(L, "%s: the NURBS renderer is running this callback from inside a GLU call; GLU can't be called "
               "again on it until that call returns", fn);
  return n;
}

static void nurbs_enter(lua_State *L, Nurbs *n)
{
  n->L = L;
  n->busy = 1;
  n->failed = 0;
  n->glu_error = 0;
  n->in_begin_before = bind_state(L)->in_begin;
  n->outer = running;
  running = n;
}

static void nurbs_leave(lua_State *L, Nurbs *n, const char *fn)
{
  n->busy = 0;
  running = n->outer;
  if (n->failed) {
    int f = n->failed;
    n->failed = 0;
    glu_close_begin(L, n->in_begin_before);
    glu_raise_failure(L, f, fn);
  }
  if (n->glu_error) {
    GLenum e = n->glu_error;
    n->glu_error = 0;
    const GLubyte *words = gluErrorString(e);
    if (e >= GLU_NURBS_ERROR1 && e <= GLU_NURBS_ERROR37)
      luaL_error(L, "%s: GLU reports %s (GLU_NURBS_ERROR%d)", fn, words ? (const char *)words : "an error",
                 (int)(e - GLU_NURBS_ERROR1 + 1));
    luaL_error(L, "%s: GLU reports %s", fn, words ? (const char *)words : "an unknown error");
  }
  if (bind_state(L)->has_context) gl_check(L, fn);
}

static int l_gluNewNurbsRenderer(lua_State *L)
{
  check_nargs(L, 0, "gluNewNurbsRenderer");
  Nurbs *n = lua_newuserdatauv(L, sizeof *n, 0);
  *n = (Nurbs){0};
  n->method = GLU_PATH_LENGTH;
  n->u_step = n->v_step = 100;
  n->tolerance = 50;
  n->auto_load = 1;
  luaL_setmetatable(L, NURBS_META);
  lua_newtable(L);
  lua_rawsetp(L, LUA_REGISTRYINDEX, n);
  n->n = gluNewNurbsRenderer();
  if (!n->n) return luaL_error(L, "gluNewNurbsRenderer: GLU is out of memory");
  gluNurbsCallback(n->n, GLU_NURBS_ERROR, (_GLUfuncptr)on_error);
  return 1;
}

static void nurbs_free(lua_State *L, Nurbs *n)
{
  if (n->n) gluDeleteNurbsRenderer(n->n);
  n->n = NULL;
  lua_pushnil(L);
  lua_rawsetp(L, LUA_REGISTRYINDEX, n);
}

static int nurbs_gc(lua_State *L)
{
  Nurbs *n = luaL_checkudata(L, 1, NURBS_META);
  if (n->n) nurbs_free(L, n);
  return 0;
}

static int l_gluDeleteNurbsRenderer(lua_State *L)
{
  check_nargs(L, 1, "gluDeleteNurbsRenderer");
  nurbs_free(L, check_nurbs(L, "gluDeleteNurbsRenderer"));
  return 0;
}

static int is_callable(lua_State *L, int arg)
{
  if (lua_isfunction(L, arg)) return 1;
  if (!luaL_getmetafield(L, arg, "__call")) return 0;
  lua_pop(L, 1);
  return 1;
}

static int l_gluNurbsCallback(lua_State *L)
{
  check_nargs(L, 3, "gluNurbsCallback");
  Nurbs *n = check_nurbs(L, "gluNurbsCallback");
  GLenum kind = glu_check_name(L, 2, callback_kinds, "gluNurbsCallback");
  if (!lua_isnil(L, 3) && !is_callable(L, 3))
    luaL_argerror(L, 3, lua_pushfstring(L, "a function (or a GL binding such as glVertex3fv) or nil, got %s",
                                        luaL_typename(L, 3)));
  lua_rawgetp(L, LUA_REGISTRYINDEX, n);
  lua_pushvalue(L, 3);
  lua_rawseti(L, -2, kind);
  if (kind != GLU_NURBS_ERROR) gluNurbsCallback(n->n, kind, lua_isnil(L, 3) ? NULL : host_callback(kind));
  return 0;
}

/* {====== properties */

static const GluName properties[] = {
  {"GLU_SAMPLING_TOLERANCE", GLU_SAMPLING_TOLERANCE}, {"GLU_PARAMETRIC_TOLERANCE", GLU_PARAMETRIC_TOLERANCE},
  {"GLU_SAMPLING_METHOD", GLU_SAMPLING_METHOD}, {"GLU_U_STEP", GLU_U_STEP}, {"GLU_V_STEP", GLU_V_STEP},
  {"GLU_DISPLAY_MODE", GLU_DISPLAY_MODE}, {"GLU_CULLING", GLU_CULLING},
  {"GLU_AUTO_LOAD_MATRIX", GLU_AUTO_LOAD_MATRIX}, {"GLU_NURBS_MODE", GLU_NURBS_MODE}, {NULL, 0}};
static const GluName sampling_methods[] = {
  {"GLU_PATH_LENGTH", GLU_PATH_LENGTH}, {"GLU_PARAMETRIC_ERROR", GLU_PARAMETRIC_ERROR},
  {"GLU_DOMAIN_DISTANCE", GLU_DOMAIN_DISTANCE}, {"GLU_OBJECT_PATH_LENGTH", GLU_OBJECT_PATH_LENGTH},
  {"GLU_OBJECT_PARAMETRIC_ERROR", GLU_OBJECT_PARAMETRIC_ERROR}, {NULL, 0}};
static const GluName display_modes[] = {
  {"GLU_FILL", GLU_FILL}, {"GLU_OUTLINE_POLYGON", GLU_OUTLINE_POLYGON}, {"GLU_OUTLINE_PATCH", GLU_OUTLINE_PATCH},
  {NULL, 0}};
static const GluName nurbs_modes[] = {
  {"GLU_NURBS_RENDERER", GLU_NURBS_RENDERER}, {"GLU_NURBS_TESSELLATOR", GLU_NURBS_TESSELLATOR}, {NULL, 0}};

/* Refuses what would make GLU sample more than NURBS_MAX_SAMPLES points in
 * a direction (or NURBS_MAX_SURFACE_SAMPLES in all): with
 * GLU_DOMAIN_DISTANCE the knot range times the step, with
 * GLU_OBJECT_PATH_LENGTH the control polygon's length (the curve is no
 * longer) over the tolerance, with GLU_PATH_LENGTH the same in pixels. */
static void check_samples(lua_State *L, const Nurbs *n, const char *fn)
{
  static const char *const dir[2] = {"u", "v"};
  for (int d = 0; d < 2; d++) {
    GLfloat step = d ? n->v_step : n->u_step;
    if (n->method == GLU_PATH_LENGTH && n->pixels[d] / n->tolerance > NURBS_MAX_SAMPLES)
      luaL_error(L, "%s: GLU_PATH_LENGTH at GLU_SAMPLING_TOLERANCE %f over a control polygon %f pixels long on "
                 "screen samples up to %f points in %s, more than %d (one GLU call the time budget can't stop); "
                 "raise GLU_SAMPLING_TOLERANCE or draw it smaller", fn, (double)n->tolerance, n->pixels[d],
                 n->pixels[d] / n->tolerance, dir[d], (int)NURBS_MAX_SAMPLES);
    if (n->method == GLU_DOMAIN_DISTANCE && n->range[d] * step > NURBS_MAX_SAMPLES)
      luaL_error(L, "%s: GLU_DOMAIN_DISTANCE at GLU_%s_STEP %f over a knot range of %f samples %f points in %s, more "
                 "than %d (one GLU call the time budget can't stop); lower GLU_%s_STEP or use knots spanning "
                 "a smaller range", fn, d ? "V" : "U", (double)step, n->range[d], n->range[d] * step, dir[d],
                 (int)NURBS_MAX_SAMPLES, d ? "V" : "U");
    if (n->method == GLU_OBJECT_PATH_LENGTH && !(n->length[d] / n->tolerance <= NURBS_MAX_SAMPLES))
      luaL_error(L, "%s: GLU_OBJECT_PATH_LENGTH at GLU_SAMPLING_TOLERANCE %f over a control polygon %f long "
                 "samples up to %f points in %s, more than %d (one GLU call the time budget can't stop); raise "
                 "GLU_SAMPLING_TOLERANCE or make the control points span less", fn, (double)n->tolerance,
                 n->length[d], n->length[d] / n->tolerance, dir[d], (int)NURBS_MAX_SAMPLES);
  }
  if (n->method == GLU_PATH_LENGTH && n->pixels[0] / n->tolerance * (n->pixels[1] / n->tolerance)
                                       > NURBS_MAX_SURFACE_SAMPLES)
    luaL_error(L, "%s: GLU_PATH_LENGTH at GLU_SAMPLING_TOLERANCE %f over a control net %f by %f pixels on screen "
               "samples up to %f points, more than %d (one GLU call the time budget can't stop); raise "
               "GLU_SAMPLING_TOLERANCE or draw it smaller", fn, (double)n->tolerance, n->pixels[0], n->pixels[1],
               n->pixels[0] / n->tolerance * (n->pixels[1] / n->tolerance), (int)NURBS_MAX_SURFACE_SAMPLES);
  if (n->method == GLU_DOMAIN_DISTANCE && n->range[0] * n->u_step * n->range[1] * n->v_step > NURBS_MAX_SURFACE_SAMPLES)
    luaL_error(L, "%s: GLU_DOMAIN_DISTANCE at GLU_U_STEP %f and GLU_V_STEP %f over knot ranges of %f by %f samples "
               "%f points, more than %d (one GLU call the time budget can't stop); lower the steps or use knots "
               "spanning a smaller range", fn, (double)n->u_step, (double)n->v_step, n->range[0], n->range[1],
               n->range[0] * n->u_step * n->range[1] * n->v_step, (int)NURBS_MAX_SURFACE_SAMPLES);
}

static int l_gluNurbsProperty(lua_State *L)
{
  check_nargs(L, 3, "gluNurbsProperty");
  Nurbs *n = check_nurbs(L, "gluNurbsProperty");
  GLenum which = glu_check_name(L, 2, properties, "gluNurbsProperty");
  GLfloat v;
  switch (which) {
  case GLU_SAMPLING_METHOD: v = (GLfloat)glu_check_name(L, 3, sampling_methods, "gluNurbsProperty"); break;
  case GLU_DISPLAY_MODE: v = (GLfloat)glu_check_name(L, 3, display_modes, "gluNurbsProperty"); break;
  case GLU_NURBS_MODE: v = (GLfloat)glu_check_name(L, 3, nurbs_modes, "gluNurbsProperty"); break;
  case GLU_CULLING:
  case GLU_AUTO_LOAD_MATRIX: v = check_glbool(L, 3) ? 1.0f : 0.0f; break;
  case GLU_U_STEP:
  case GLU_V_STEP: {
    lua_Number s = check_finite(L, 3);
    if (s < 1 || s > NURBS_MAX_STEP)
      luaL_argerror(L, 3, lua_pushfstring(L, "a step is 1 to %d samples per unit of the parameter (more would "
                                          "subdivide for minutes inside one GLU call)", NURBS_MAX_STEP));
    v = (GLfloat)s;
    break;
  }
  default: {
    lua_Number t = check_finite(L, 3);
    double min = which == GLU_SAMPLING_TOLERANCE ? NURBS_MIN_TOLERANCE : 1e-3;
    if (t < min || t > 1e6)
      luaL_argerror(L, 3, lua_pushfstring(L, "the tolerance must be %f to 1e6 (smaller would subdivide for "
                                          "minutes inside one GLU call)", min));
    v = (GLfloat)t;
    break;
  }
  }
  Nurbs want = *n;
  if (which == GLU_SAMPLING_METHOD) want.method = v;
  else if (which == GLU_U_STEP) want.u_step = v;
  else if (which == GLU_V_STEP) want.v_step = v;
  else if (which == GLU_SAMPLING_TOLERANCE) want.tolerance = v;
  else if (which == GLU_AUTO_LOAD_MATRIX) want.auto_load = v != 0;
  check_samples(L, &want, "gluNurbsProperty");
  n->method = want.method;
  n->u_step = want.u_step;
  n->v_step = want.v_step;
  n->tolerance = want.tolerance;
  n->auto_load = want.auto_load;
  nurbs_enter(L, n);
  gluNurbsProperty(n->n, which, v);
  nurbs_leave(L, n, "gluNurbsProperty");
  return 0;
}

static int l_gluGetNurbsProperty(lua_State *L)
{
  check_nargs(L, 2, "gluGetNurbsProperty");
  Nurbs *n = check_nurbs(L, "gluGetNurbsProperty");
  GLenum which = glu_check_name(L, 2, properties, "gluGetNurbsProperty");
  GLfloat v = 0;
  nurbs_enter(L, n);
  gluGetNurbsProperty(n->n, which, &v);
  nurbs_leave(L, n, "gluGetNurbsProperty");
  if (which == GLU_CULLING || which == GLU_AUTO_LOAD_MATRIX) lua_pushboolean(L, v != 0);
  else if (v == floorf(v) && fabsf(v) < 1e9f) lua_pushinteger(L, (lua_Integer)v);
  else lua_pushnumber(L, v);
  return 1;
}

static void float_table(lua_State *L, int arg, int count, GLfloat *out)
{
  GLdouble d[16];
  check_number_table(L, arg, count, d);
  for (int i = 0; i < count; i++) out[i] = (GLfloat)d[i];
}

static int l_gluLoadSamplingMatrices(lua_State *L)
{
  check_nargs(L, 4, "gluLoadSamplingMatrices");
  Nurbs *n = check_nurbs(L, "gluLoadSamplingMatrices");
  GLfloat model[16], proj[16];
  GLdouble vd[4];
  float_table(L, 2, 16, model);
  float_table(L, 3, 16, proj);
  check_number_table(L, 4, 4, vd);
  GLint view[4];
  for (int i = 0; i < 4; i++) {
    if (vd[i] != floor(vd[i]) || fabs(vd[i]) > 1e9) luaL_argerror(L, 4, "the viewport is 4 integers");
    view[i] = (GLint)vd[i];
  }
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) {
      double sum = 0;
      for (int k = 0; k < 4; k++) sum += (double)proj[k * 4 + r] * model[c * 4 + k];
      n->mvp[c * 4 + r] = sum;
    }
  memcpy(n->view, view, sizeof view);
  n->loaded = 1;
  nurbs_enter(L, n);
  gluLoadSamplingMatrices(n->n, model, proj, view);
  nurbs_leave(L, n, "gluLoadSamplingMatrices");
  return 0;
}

/* }====== */

/* {====== begin/end: the drawing happens at gluEndCurve and gluEndSurface */

#define NURBS_BRACKET(NAME, DRAWS, NEW_SHAPE) \
  static int l_##NAME(lua_State *L) \
  { \
    check_nargs(L, 1, #NAME); \
    Nurbs *n = check_nurbs(L, #NAME); \
    if (DRAWS) { \
      need_context(L, #NAME); \
      if (bind_state(L)->in_begin) begin_left_open(L, #NAME); \
      sandbox_note_position(L); \
    } \
    if (NEW_SHAPE) n->range[0] = n->range[1] = n->length[0] = n->length[1] = n->pixels[0] = n->pixels[1] = 0; \
    nurbs_enter(L, n); \
    NAME(n->n); \
    nurbs_leave(L, n, #NAME); \
    if (DRAWS) n->range[0] = n->range[1] = n->length[0] = n->length[1] = n->pixels[0] = n->pixels[1] = 0; \
    return 0; \
  }

NURBS_BRACKET(gluBeginSurface, 0, 1)
NURBS_BRACKET(gluEndSurface, 1, 0)
NURBS_BRACKET(gluBeginCurve, 0, 1)
NURBS_BRACKET(gluEndCurve, 1, 0)
NURBS_BRACKET(gluBeginTrim, 0, 0)
NURBS_BRACKET(gluEndTrim, 0, 0)

/* }====== */

/* {====== knots and control points */

/* Lays the numbers of a (nested) table out in C's order, depth first;
 * with out NULL only counts them. */
static void flatten(lua_State *L, int t, int depth, GLfloat *out, lua_Integer *n, lua_Integer cap, int arg)
{
  lua_Integer len = (lua_Integer)lua_rawlen(L, t);
  for (lua_Integer i = 1; i <= len; i++) {
    int type = lua_rawgeti(L, t, i);
    if (type == LUA_TTABLE && depth < 3) {
      flatten(L, lua_gettop(L), depth + 1, out, n, cap, arg);
    } else if (type == LUA_TNUMBER) {
      lua_Number v = lua_tonumber(L, -1);
      if (!isfinite(v) || fabs(v) > 1e30)
        luaL_argerror(L, arg, lua_pushfstring(L, "element %I is %s; pass finite numbers", *n + 1,
                                              isnan(v) ? "NaN" : isinf(v) ? "infinite" : "too large for a GLfloat"));
      if (*n >= cap) luaL_argerror(L, arg, lua_pushfstring(L, "more than %I numbers", cap));
      if (out) out[*n] = (GLfloat)v;
      (*n)++;
    } else {
      luaL_argerror(L, arg, lua_pushfstring(L, "holds a %s where a number or a table of numbers goes",
                                            lua_typename(L, type)));
    }
    lua_pop(L, 1);
  }
}

/* A scratch copy the collector frees (GLU keeps its own). */
static GLfloat *numbers(lua_State *L, int arg, lua_Integer cap, lua_Integer *count)
{
  luaL_checktype(L, arg, LUA_TTABLE);
  *count = 0;
  flatten(L, arg, 0, NULL, count, cap, arg);
  GLfloat *out = lua_newuserdatauv(L, (size_t)(*count > 0 ? *count : 1) * sizeof *out, 0);
  lua_Integer again = 0;
  flatten(L, arg, 0, out, &again, *count, arg);
  return out;
}

static GLint check_count(lua_State *L, int arg, lua_Integer max, const char *what)
{
  lua_Integer v = luaL_checkinteger(L, arg);
  if (v < 1 || v > max) luaL_argerror(L, arg, lua_pushfstring(L, "%s must be 1 to %I, got %I", what, max, v));
  return (GLint)v;
}

static GLfloat *knots(lua_State *L, int count_arg, int arg, GLint *count)
{
  *count = check_count(L, count_arg, NURBS_MAX_KNOTS, "the knot count");
  lua_Integer got;
  GLfloat *k = numbers(L, arg, NURBS_MAX_KNOTS, &got);
  if (got < *count)
    luaL_argerror(L, arg, lua_pushfstring(L, "%d knots were promised but the table holds %I", (int)*count, got));
  return k;
}

static int map_size(GLenum type)
{
  switch (type) {
  case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
  case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: case GLU_MAP1_TRIM_3: return 3;
  case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
  case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
  case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: case GLU_MAP1_TRIM_2: return 2;
  case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
  default: return 0;
  }
}

static const GluName curve_types[] = {
  {"GL_MAP1_VERTEX_3", GL_MAP1_VERTEX_3}, {"GL_MAP1_VERTEX_4", GL_MAP1_VERTEX_4}, {"GL_MAP1_NORMAL", GL_MAP1_NORMAL},
  {"GL_MAP1_COLOR_4", GL_MAP1_COLOR_4}, {"GL_MAP1_INDEX", GL_MAP1_INDEX},
  {"GL_MAP1_TEXTURE_COORD_1", GL_MAP1_TEXTURE_COORD_1}, {"GL_MAP1_TEXTURE_COORD_2", GL_MAP1_TEXTURE_COORD_2},
  {"GL_MAP1_TEXTURE_COORD_3", GL_MAP1_TEXTURE_COORD_3}, {"GL_MAP1_TEXTURE_COORD_4", GL_MAP1_TEXTURE_COORD_4},
  {"GLU_MAP1_TRIM_2", GLU_MAP1_TRIM_2}, {"GLU_MAP1_TRIM_3", GLU_MAP1_TRIM_3}, {NULL, 0}};
static const GluName surface_types[] = {
  {"GL_MAP2_VERTEX_3", GL_MAP2_VERTEX_3}, {"GL_MAP2_VERTEX_4", GL_MAP2_VERTEX_4}, {"GL_MAP2_NORMAL", GL_MAP2_NORMAL},
  {"GL_MAP2_COLOR_4", GL_MAP2_COLOR_4}, {"GL_MAP2_INDEX", GL_MAP2_INDEX},
  {"GL_MAP2_TEXTURE_COORD_1", GL_MAP2_TEXTURE_COORD_1}, {"GL_MAP2_TEXTURE_COORD_2", GL_MAP2_TEXTURE_COORD_2},
  {"GL_MAP2_TEXTURE_COORD_3", GL_MAP2_TEXTURE_COORD_3}, {"GL_MAP2_TEXTURE_COORD_4", GL_MAP2_TEXTURE_COORD_4},
  {NULL, 0}};
static const GluName trim_types[] = {{"GLU_MAP1_TRIM_2", GLU_MAP1_TRIM_2}, {"GLU_MAP1_TRIM_3", GLU_MAP1_TRIM_3}, {NULL, 0}};

static GLint check_order(lua_State *L, int arg, GLint knot_count, const char *which)
{
  GLint order = check_count(L, arg, NURBS_MAX_ORDER, "the order");
  if (knot_count - order < 1)
    luaL_argerror(L, arg, lua_pushfstring(L, "order %d needs more than %d knots%s (control points = knots - order), "
                                          "got %d", (int)order, (int)order, which, (int)knot_count));
  return order;
}

/* The highest value C would read: stride steps over count points, each
 * of size values. */
static void check_reach(lua_State *L, int arg, lua_Integer have, lua_Integer reach, const char *what)
{
  if (reach > have)
    luaL_argerror(L, arg, lua_pushfstring(L, "%s reach value %I but the table holds %I (C would read past its array)",
                                          what, reach, have));
}

static GLint check_stride(lua_State *L, int arg, int size)
{
  lua_Integer s = luaL_checkinteger(L, arg);
  if (s < size || s > NURBS_MAX_VALUES)
    luaL_argerror(L, arg, lua_pushfstring(L, "the stride must be at least the %d values of a point, got %I", size, s));
  return (GLint)s;
}

/* The knot span GLU samples: from knot order-1 to knot count-order. */
static double knot_range(const GLfloat *k, GLint count, GLint order)
{
  return (double)k[count - order] - (double)k[order - 1];
}

/* The length of the control polygon through count points from p, step
 * values apart (a curve is no longer than its control polygon); rational
 * points are divided by w, and a w of 0 makes it infinite. */
static double polygon_length(const GLfloat *p, GLint count, lua_Integer step, int size)
{
  double len = 0, prev[3] = {0, 0, 0};
  for (GLint i = 0; i < count; i++) {
    const GLfloat *q = p + i * step;
    double w = size == 4 ? q[3] : 1, c[3] = {q[0] / w, q[1] / w, q[2] / w};
    if (i > 0) len += sqrt((c[0] - prev[0]) * (c[0] - prev[0]) + (c[1] - prev[1]) * (c[1] - prev[1])
                           + (c[2] - prev[2]) * (c[2] - prev[2]));
    memcpy(prev, c, sizeof prev);
  }
  return isfinite(len) ? len : INFINITY;
}

/* The same polygon's length in window pixels through the sampling
 * matrices, as GLU_PATH_LENGTH measures it; 0 (not bounded here) when a
 * point is at or behind the eye, which GLU does not subdivide by. */
static double screen_length(const GLfloat *p, GLint count, lua_Integer step, int size, const double *m,
                            const GLint *view)
{
  double len = 0, prev[2] = {0, 0};
  for (GLint i = 0; i < count; i++) {
    const GLfloat *q = p + i * step;
    double in[4] = {q[0], q[1], q[2], size == 4 ? q[3] : 1}, out[4];
    for (int r = 0; r < 4; r++) out[r] = m[r] * in[0] + m[4 + r] * in[1] + m[8 + r] * in[2] + m[12 + r] * in[3];
    if (!(out[3] > 0)) return 0;
    double c[2] = {(out[0] / out[3] + 1) * 0.5 * view[2], (out[1] / out[3] + 1) * 0.5 * view[3]};
    if (i > 0) len += hypot(c[0] - prev[0], c[1] - prev[1]);
    memcpy(prev, c, sizeof prev);
  }
  return isfinite(len) ? len : 0;
}

/* GL's matrices (GLU_AUTO_LOAD_MATRIX) or the loaded ones; 0 if neither
 * can be read now. */
static int sampling_matrices(lua_State *L, const Nurbs *n, double *mvp, GLint *view)
{
  if (!n->auto_load) {
    if (!n->loaded) return 0;
    memcpy(mvp, n->mvp, sizeof n->mvp);
    memcpy(view, n->view, sizeof n->view);
    return 1;
  }
  if (!bind_state(L)->has_context || bind_state(L)->in_begin) return 0;
  GLdouble model[16], proj[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  glGetIntegerv(GL_VIEWPORT, view);
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) {
      double sum = 0;
      for (int k = 0; k < 4; k++) sum += proj[k * 4 + r] * model[c * 4 + k];
      mvp[c * 4 + r] = sum;
    }
  return 1;
}

static int is_vertex_map(GLenum type)
{
  return type == GL_MAP1_VERTEX_3 || type == GL_MAP1_VERTEX_4 || type == GL_MAP2_VERTEX_3 || type == GL_MAP2_VERTEX_4;
}

/* Widens the shape's ranges to include this piece's, refused (GLU never
 * sees the piece) if that would sample past NURBS_MAX_SAMPLES. */
static void add_piece(lua_State *L, Nurbs *n, const char *fn, const double range[2], const double length[2],
                      const double pixels[2])
{
  Nurbs want = *n;
  for (int d = 0; d < 2; d++) {
    if (range[d] > want.range[d]) want.range[d] = range[d];
    if (length[d] > want.length[d]) want.length[d] = length[d];
    if (pixels[d] > want.pixels[d]) want.pixels[d] = pixels[d];
  }
  check_samples(L, &want, fn);
  memcpy(n->range, want.range, sizeof n->range);
  memcpy(n->length, want.length, sizeof n->length);
  memcpy(n->pixels, want.pixels, sizeof n->pixels);
}

/* gluNurbsCurve(nobj, knotCount, knots, stride, control, order, type) */
static int l_gluNurbsCurve(lua_State *L)
{
  check_nargs(L, 7, "gluNurbsCurve");
  Nurbs *n = check_nurbs(L, "gluNurbsCurve");
  GLint nk;
  GLfloat *k = knots(L, 2, 3, &nk);
  GLenum type = glu_check_name(L, 7, curve_types, "gluNurbsCurve");
  int size = map_size(type);
  GLint stride = check_stride(L, 4, size);
  GLint order = check_order(L, 6, nk, "");
  lua_Integer have;
  GLfloat *ctl = numbers(L, 5, NURBS_MAX_VALUES, &have);
  check_reach(L, 5, have, (lua_Integer)(nk - order - 1) * stride + size, "the control points");
  /* A trim curve is sampled in the surface's (u, v) domain: either step. */
  int trim = type == GLU_MAP1_TRIM_2 || type == GLU_MAP1_TRIM_3;
  double r = knot_range(k, nk, order);
  double range[2] = {r, trim ? r : 0};
  double length[2] = {is_vertex_map(type) ? polygon_length(ctl, nk - order, stride, size) : 0, 0};
  double pixels[2] = {0, 0}, mvp[16];
  GLint view[4];
  if (is_vertex_map(type) && sampling_matrices(L, n, mvp, view))
    pixels[0] = screen_length(ctl, nk - order, stride, size, mvp, view);
  add_piece(L, n, "gluNurbsCurve", range, length, pixels);
  nurbs_enter(L, n);
  gluNurbsCurve(n->n, nk, k, stride, ctl, order, type);
  nurbs_leave(L, n, "gluNurbsCurve");
  return 0;
}

/* gluNurbsSurface(nobj, sKnotCount, sKnots, tKnotCount, tKnots, sStride,
 * tStride, control, sOrder, tOrder, type) */
static int l_gluNurbsSurface(lua_State *L)
{
  check_nargs(L, 11, "gluNurbsSurface");
  Nurbs *n = check_nurbs(L, "gluNurbsSurface");
  GLint ns, nt;
  GLfloat *sk = knots(L, 2, 3, &ns);
  GLfloat *tk = knots(L, 4, 5, &nt);
  GLenum type = glu_check_name(L, 11, surface_types, "gluNurbsSurface");
  int size = map_size(type);
  GLint ss = check_stride(L, 6, size), ts = check_stride(L, 7, size);
  GLint so = check_order(L, 9, ns, " in s"), to = check_order(L, 10, nt, " in t");
  lua_Integer have;
  GLfloat *ctl = numbers(L, 8, NURBS_MAX_VALUES, &have);
  check_reach(L, 8, have, (lua_Integer)(ns - so - 1) * ss + (lua_Integer)(nt - to - 1) * ts + size,
              "the control points");
  double range[2] = {knot_range(sk, ns, so), knot_range(tk, nt, to)};
  double length[2] = {0, 0}, pixels[2] = {0, 0}, mvp[16];
  GLint view[4];
  if (is_vertex_map(type)) {
    int screen = sampling_matrices(L, n, mvp, view);
    /* The longest row of the control net in each direction. */
    for (GLint j = 0; j < nt - to; j++) {
      length[0] = fmax(length[0], polygon_length(ctl + (lua_Integer)j * ts, ns - so, ss, size));
      if (screen) pixels[0] = fmax(pixels[0], screen_length(ctl + (lua_Integer)j * ts, ns - so, ss, size, mvp, view));
    }
    for (GLint i = 0; i < ns - so; i++) {
      length[1] = fmax(length[1], polygon_length(ctl + (lua_Integer)i * ss, nt - to, ts, size));
      if (screen) pixels[1] = fmax(pixels[1], screen_length(ctl + (lua_Integer)i * ss, nt - to, ts, size, mvp, view));
    }
  }
  add_piece(L, n, "gluNurbsSurface", range, length, pixels);
  nurbs_enter(L, n);
  gluNurbsSurface(n->n, ns, sk, nt, tk, ss, ts, ctl, so, to, type);
  nurbs_leave(L, n, "gluNurbsSurface");
  return 0;
}

/* gluPwlCurve(nobj, count, data, stride, type) */
static int l_gluPwlCurve(lua_State *L)
{
  check_nargs(L, 5, "gluPwlCurve");
  Nurbs *n = check_nurbs(L, "gluPwlCurve");
  GLint count = check_count(L, 2, NURBS_MAX_VALUES / 4, "the point count");
  GLenum type = glu_check_name(L, 5, trim_types, "gluPwlCurve");
  int size = map_size(type);
  GLint stride = check_stride(L, 4, size);
  lua_Integer have;
  GLfloat *data = numbers(L, 3, NURBS_MAX_VALUES, &have);
  check_reach(L, 3, have, (lua_Integer)(count - 1) * stride + size, "the points");
  nurbs_enter(L, n);
  gluPwlCurve(n->n, count, data, stride, type);
  nurbs_leave(L, n, "gluPwlCurve");
  return 0;
}

/* }====== */

static int nurbs_tostring(lua_State *L)
{
  Nurbs *n = luaL_checkudata(L, 1, NURBS_META);
  lua_pushfstring(L, n->n ? "GLUnurbs: %p" : "GLUnurbs (deleted): %p", (void *)n);
  return 1;
}

static const luaL_Reg nurbs_funcs[] = {
  {"gluNewNurbsRenderer", l_gluNewNurbsRenderer}, {"gluDeleteNurbsRenderer", l_gluDeleteNurbsRenderer},
  {"gluNurbsCallback", l_gluNurbsCallback}, {"gluNurbsProperty", l_gluNurbsProperty},
  {"gluGetNurbsProperty", l_gluGetNurbsProperty}, {"gluLoadSamplingMatrices", l_gluLoadSamplingMatrices},
  {"gluBeginSurface", l_gluBeginSurface}, {"gluEndSurface", l_gluEndSurface},
  {"gluBeginCurve", l_gluBeginCurve}, {"gluEndCurve", l_gluEndCurve},
  {"gluBeginTrim", l_gluBeginTrim}, {"gluEndTrim", l_gluEndTrim},
  {"gluNurbsCurve", l_gluNurbsCurve}, {"gluNurbsSurface", l_gluNurbsSurface}, {"gluPwlCurve", l_gluPwlCurve},
  {NULL, NULL}
};

void open_glu_nurbs(lua_State *L)
{
  glu_object_metatable(L, NURBS_META, "GLUnurbs", nurbs_gc, nurbs_tostring);
  bind_register(L, nurbs_funcs);
}
