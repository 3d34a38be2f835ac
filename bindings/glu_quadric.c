/* GLU's quadrics from Mesa's own libGLU, and gluErrorString/gluGetString.
 *
 * A quadric is a Lua userdata holding GLU's object: the collector deletes
 * what a script forgets, and gluDeleteQuadric leaves an empty box that
 * every later use refuses by name. GLU reports its errors through a
 * callback with no user pointer; the host's records the error, and it is
 * raised at the script's line once GLU has returned (never from inside
 * GLU). Each shape is one draw for step mode and the trace. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "glu_util.h"
#include "../core/sandbox.h"

#include <GL/glu.h>

#define QUADRIC_META "glsandbox.GLUquadric"
/* GLU caches at most 240 slices of a sphere; more only cost the checks. */
#define QUADRIC_MAX_DIVISIONS 1024

typedef struct {
  GLUquadric *q;
} Quadric;

static GLenum quadric_error;  /* set by GLU's error callback during one call */

static void GLAPIENTRY on_quadric_error(GLenum e)
{
  if (!quadric_error) quadric_error = e;
}

static Quadric *check_quadric(lua_State *L, int arg, const char *fn)
{
  Quadric *q = luaL_testudata(L, arg, QUADRIC_META);
  if (!q) luaL_error(L, "%s: argument %d must be a quadric from gluNewQuadric(), got %s", fn, arg, luaL_typename(L, arg));
  if (!q->q)
    luaL_error(L, "%s: this quadric was deleted with gluDeleteQuadric; make another with gluNewQuadric()", fn);
  return q;
}

static void quadric_done(lua_State *L, const char *fn)
{
  GLenum e = quadric_error;
  quadric_error = 0;
  if (e) luaL_error(L, "%s: GLU reports %s", fn, (const char *)gluErrorString(e));
  gl_check(L, fn);
}

static int l_gluNewQuadric(lua_State *L)
{
  check_nargs(L, 0, "gluNewQuadric");
  Quadric *q = lua_newuserdatauv(L, sizeof *q, 0);
  q->q = NULL;
  luaL_setmetatable(L, QUADRIC_META);
  q->q = gluNewQuadric();
  if (!q->q) return luaL_error(L, "gluNewQuadric: GLU is out of memory");
  gluQuadricCallback(q->q, GLU_ERROR, (_GLUfuncptr)on_quadric_error);
  return 1;
}

static int quadric_gc(lua_State *L)
{
  Quadric *q = luaL_checkudata(L, 1, QUADRIC_META);
  if (q->q) gluDeleteQuadric(q->q);
  q->q = NULL;
  return 0;
}

static int l_gluDeleteQuadric(lua_State *L)
{
  check_nargs(L, 1, "gluDeleteQuadric");
  check_quadric(L, 1, "gluDeleteQuadric");
  return quadric_gc(L);
}

static int quadric_tostring(lua_State *L)
{
  Quadric *q = luaL_checkudata(L, 1, QUADRIC_META);
  lua_pushfstring(L, q->q ? "GLUquadric: %p" : "GLUquadric (deleted): %p", (void *)q);
  return 1;
}

static const GluName draw_styles[] = {
  {"GLU_FILL", GLU_FILL}, {"GLU_LINE", GLU_LINE}, {"GLU_SILHOUETTE", GLU_SILHOUETTE}, {"GLU_POINT", GLU_POINT}, {NULL, 0}};
static const GluName normal_modes[] = {
  {"GLU_NONE", GLU_NONE}, {"GLU_FLAT", GLU_FLAT}, {"GLU_SMOOTH", GLU_SMOOTH}, {NULL, 0}};
static const GluName orientations[] = {{"GLU_OUTSIDE", GLU_OUTSIDE}, {"GLU_INSIDE", GLU_INSIDE}, {NULL, 0}};

/* The settings only change the quadric, never GL: no context needed. */
#define QUADRIC_SETTING(NAME, TABLE) \
  static int l_##NAME(lua_State *L) \
  { \
    check_nargs(L, 2, #NAME); \
    Quadric *q = check_quadric(L, 1, #NAME); \
    GLenum v = glu_check_name(L, 2, TABLE, #NAME); \
    NAME(q->q, v); \
    quadric_done(L, #NAME); \
    return 0; \
  }

QUADRIC_SETTING(gluQuadricDrawStyle, draw_styles)
QUADRIC_SETTING(gluQuadricNormals, normal_modes)
QUADRIC_SETTING(gluQuadricOrientation, orientations)

static int l_gluQuadricTexture(lua_State *L)
{
  check_nargs(L, 2, "gluQuadricTexture");
  Quadric *q = check_quadric(L, 1, "gluQuadricTexture");
  gluQuadricTexture(q->q, check_glbool(L, 2));
  quadric_done(L, "gluQuadricTexture");
  return 0;
}

static GLdouble check_size(lua_State *L, int arg, const char *what)
{
  lua_Number v = check_finite(L, arg);
  if (v < 0) luaL_argerror(L, arg, lua_pushfstring(L, "the %s is negative (GLU would draw nothing)", what));
  return v;
}

static GLint check_divisions(lua_State *L, int arg, int min, const char *what)
{
  lua_Integer v = luaL_checkinteger(L, arg);
  if (v < min || v > QUADRIC_MAX_DIVISIONS)
    luaL_argerror(L, arg, lua_pushfstring(L, "%s must be %d to %d, got %I (GLU draws nothing below %d)", what, min,
                                          QUADRIC_MAX_DIVISIONS, v, min));
  return (GLint)v;
}

/* Before a shape: the checks every draw call has, then the list charge
 * for the vertices GLU will emit (about two per grid point). */
static int shape_start(lua_State *L, const char *fn, int nargs, long a, long b)
{
  need_context(L, fn);
  check_nargs(L, nargs, fn);
  if (bind_state(L)->in_begin) begin_left_open(L, fn);
  silent_draw(L, fn, 1);
  BindState *B = bind_state(L);
  if (B->in_list) list_charge(L, B, 2 * (a + 1) * (b + 1));
  sandbox_note_position(L);  /* one C call the budget hook can't see into */
  return draw_begin(L);
}

static void shape_end(lua_State *L, const char *fn)
{
  quadric_done(L, fn);
  draw_end(L, fn);
}

static int l_gluSphere(lua_State *L)
{
  Quadric *q = check_quadric(L, 1, "gluSphere");
  GLdouble r = check_size(L, 2, "radius");
  GLint sl = check_divisions(L, 3, 2, "slices"), st = check_divisions(L, 4, 1, "stacks");
  if (!shape_start(L, "gluSphere", 4, sl, st)) return 0;
  gluSphere(q->q, r, sl, st);
  shape_end(L, "gluSphere");
  return 0;
}

static int l_gluCylinder(lua_State *L)
{
  Quadric *q = check_quadric(L, 1, "gluCylinder");
  GLdouble base = check_size(L, 2, "base radius"), top = check_size(L, 3, "top radius");
  GLdouble h = check_size(L, 4, "height");
  GLint sl = check_divisions(L, 5, 2, "slices"), st = check_divisions(L, 6, 1, "stacks");
  if (!shape_start(L, "gluCylinder", 6, sl, st)) return 0;
  gluCylinder(q->q, base, top, h, sl, st);
  shape_end(L, "gluCylinder");
  return 0;
}

static void check_radii(lua_State *L, GLdouble inner, GLdouble outer)
{
  if (outer < inner)
    luaL_argerror(L, 3, lua_pushfstring(L, "the outer radius %f is less than the inner %f (GLU draws nothing)",
                                        outer, inner));
}

static int l_gluDisk(lua_State *L)
{
  Quadric *q = check_quadric(L, 1, "gluDisk");
  GLdouble in = check_size(L, 2, "inner radius"), out = check_size(L, 3, "outer radius");
  check_radii(L, in, out);
  GLint sl = check_divisions(L, 4, 3, "slices"), loops = check_divisions(L, 5, 1, "loops");
  if (!shape_start(L, "gluDisk", 5, sl, loops)) return 0;
  gluDisk(q->q, in, out, sl, loops);
  shape_end(L, "gluDisk");
  return 0;
}

static int l_gluPartialDisk(lua_State *L)
{
  Quadric *q = check_quadric(L, 1, "gluPartialDisk");
  GLdouble in = check_size(L, 2, "inner radius"), out = check_size(L, 3, "outer radius");
  check_radii(L, in, out);
  GLint sl = check_divisions(L, 4, 2, "slices"), loops = check_divisions(L, 5, 1, "loops");
  GLdouble start = check_finite(L, 6), sweep = check_finite(L, 7);
  if (!shape_start(L, "gluPartialDisk", 7, sl, loops)) return 0;
  gluPartialDisk(q->q, in, out, sl, loops, start, sweep);
  shape_end(L, "gluPartialDisk");
  return 0;
}

static int l_gluErrorString(lua_State *L)
{
  check_nargs(L, 1, "gluErrorString");
  lua_Integer e = luaL_checkinteger(L, 1);
  const GLubyte *s = e >= 0 && e <= 0xFFFFFFFF ? gluErrorString((GLenum)e) : NULL;
  if (s) lua_pushstring(L, (const char *)s);
  else lua_pushnil(L);
  return 1;
}

static const GluName string_names[] = {{"GLU_VERSION", GLU_VERSION}, {"GLU_EXTENSIONS", GLU_EXTENSIONS}, {NULL, 0}};

static int l_gluGetString(lua_State *L)
{
  check_nargs(L, 1, "gluGetString");
  GLenum name = glu_check_name(L, 1, string_names, "gluGetString");
  const GLubyte *s = gluGetString(name);
  if (s) lua_pushstring(L, (const char *)s);
  else lua_pushnil(L);
  return 1;
}

static const luaL_Reg quadric_funcs[] = {
  {"gluNewQuadric", l_gluNewQuadric}, {"gluDeleteQuadric", l_gluDeleteQuadric},
  {"gluQuadricDrawStyle", l_gluQuadricDrawStyle}, {"gluQuadricNormals", l_gluQuadricNormals},
  {"gluQuadricOrientation", l_gluQuadricOrientation}, {"gluQuadricTexture", l_gluQuadricTexture},
  {"gluSphere", l_gluSphere}, {"gluCylinder", l_gluCylinder}, {"gluDisk", l_gluDisk},
  {"gluPartialDisk", l_gluPartialDisk}, {"gluErrorString", l_gluErrorString}, {"gluGetString", l_gluGetString},
  {NULL, NULL}
};

void open_glu_quadric(lua_State *L)
{
  glu_object_metatable(L, QUADRIC_META, "GLUquadric", quadric_gc, quadric_tostring);
  bind_register(L, quadric_funcs);
}
