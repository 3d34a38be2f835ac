/* The GLUT calls a lab uses: display-mode and window-size requests at the
 * top level, glutGet, and the solid and wire shapes (drawn by core/shapes.c,
 * so they need no window system). The window, the callbacks and the main
 * loop are glut_callbacks.c's. */
#include "bindings.h"
#include "../core/sandbox.h"
#include "../core/shapes.h"

/* freeglut's values, so code written against <GL/glut.h> means the same. */
#define GLUT_CONSTANTS(X) \
  X(GLUT_RGB, 0) X(GLUT_RGBA, 0) X(GLUT_INDEX, 1) X(GLUT_SINGLE, 0) X(GLUT_DOUBLE, 2) \
  X(GLUT_ACCUM, 4) X(GLUT_ALPHA, 8) X(GLUT_DEPTH, 16) X(GLUT_STENCIL, 32) \
  X(GLUT_MULTISAMPLE, 128) \
  X(GLUT_WINDOW_WIDTH, 102) X(GLUT_WINDOW_HEIGHT, 103) X(GLUT_ELAPSED_TIME, 700) \
  X(GLUT_LEFT_BUTTON, 0) X(GLUT_MIDDLE_BUTTON, 1) X(GLUT_RIGHT_BUTTON, 2) \
  X(GLUT_DOWN, 0) X(GLUT_UP, 1) \
  X(GLUT_KEY_F1, 1) X(GLUT_KEY_F2, 2) X(GLUT_KEY_F3, 3) X(GLUT_KEY_F4, 4) X(GLUT_KEY_F5, 5) \
  X(GLUT_KEY_F6, 6) X(GLUT_KEY_F7, 7) X(GLUT_KEY_F8, 8) X(GLUT_KEY_F9, 9) X(GLUT_KEY_F10, 10) \
  X(GLUT_KEY_F11, 11) X(GLUT_KEY_F12, 12) X(GLUT_KEY_LEFT, 100) X(GLUT_KEY_UP, 101) \
  X(GLUT_KEY_RIGHT, 102) X(GLUT_KEY_DOWN, 103) X(GLUT_KEY_PAGE_UP, 104) \
  X(GLUT_KEY_PAGE_DOWN, 105) X(GLUT_KEY_HOME, 106) X(GLUT_KEY_END, 107) X(GLUT_KEY_INSERT, 108)

#define KNOWN_MODE_BITS (2u | 4u | 8u | 16u | 32u | 128u)
#define MAX_WINDOW_SIZE 16384

static void top_level_only(lua_State *L, const char *fn)
{
  if (bind_state(L)->has_context)
    luaL_error(L, "%s must be called at the top level of the script, before glutCreateWindow and init(): "
               "the buffers are made from it once, when the window is", fn);
}

static int l_glutInitDisplayMode(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 1, "glutInitDisplayMode");
  top_level_only(L, "glutInitDisplayMode");
  lua_Integer mode = luaL_checkinteger(L, 1);
  if (mode < 0 || ((unsigned long long)mode & ~(unsigned long long)KNOWN_MODE_BITS))
    return luaL_argerror(L, 1, "unknown bits: combine GLUT_RGBA, GLUT_DOUBLE, GLUT_DEPTH, "
                         "GLUT_STENCIL, GLUT_ALPHA, GLUT_ACCUM with |");
  B->display_mode = (unsigned)mode;
  B->mode_set = 1;
  return 0;
}

static int l_glutInitWindowSize(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 2, "glutInitWindowSize");
  top_level_only(L, "glutInitWindowSize");
  B->req_width = (int)check_range(L, 1, 1, MAX_WINDOW_SIZE);
  B->req_height = (int)check_range(L, 2, 1, MAX_WINDOW_SIZE);
  return 0;
}

/* glutGet as freeglut answers it; before the window exists the window's
 * own queries answer 0, as freeglut's do without a current window. */
static int l_glutGet(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 1, "glutGet");
  unsigned mode = B->mode_set ? B->display_mode : 0;
  int win = B->has_context;
  lua_Integer v;
  switch (luaL_checkinteger(L, 1)) {
  case 700: v = (lua_Integer)B->time_ms; break;                 /* GLUT_ELAPSED_TIME */
  case 100: case 101: v = 0; break;                             /* GLUT_WINDOW_X, _Y */
  case 102: v = win ? B->width : 0; break;                      /* GLUT_WINDOW_WIDTH */
  case 103: v = win ? B->height : 0; break;                     /* GLUT_WINDOW_HEIGHT */
  case 105: v = win ? B->stencil_bits : 0; break;               /* GLUT_WINDOW_STENCIL_SIZE */
  case 106: v = win ? B->depth_bits : 0; break;                 /* GLUT_WINDOW_DEPTH_SIZE */
  case 107: case 108: case 109: v = win ? 8 : 0; break;         /* GLUT_WINDOW_RED/GREEN/BLUE_SIZE */
  case 110: v = win && (mode & 8u) ? 8 : 0; break;              /* GLUT_WINDOW_ALPHA_SIZE */
  case 104: v = win ? ((mode & 8u) ? 32 : 24) : 0; break;       /* GLUT_WINDOW_BUFFER_SIZE */
  case 115: v = win && (mode & 2u) ? 1 : 0; break;              /* GLUT_WINDOW_DOUBLEBUFFER */
  case 116: v = win ? 1 : 0; break;                             /* GLUT_WINDOW_RGBA */
  case 500: v = B->init_x; break;                               /* GLUT_INIT_WINDOW_X */
  case 501: v = B->init_y; break;                               /* GLUT_INIT_WINDOW_Y */
  case 502: v = B->req_width ? B->req_width : 300; break;       /* GLUT_INIT_WINDOW_WIDTH: freeglut's default */
  case 503: v = B->req_height ? B->req_height : 300; break;     /* GLUT_INIT_WINDOW_HEIGHT */
  case 504: v = mode; break;                                    /* GLUT_INIT_DISPLAY_MODE */
  default:
    return luaL_argerror(L, 1, "glsandbox answers GLUT_ELAPSED_TIME, GLUT_WINDOW_X/Y/WIDTH/HEIGHT, "
                         "GLUT_WINDOW_*_SIZE, GLUT_WINDOW_DOUBLEBUFFER, GLUT_WINDOW_RGBA and GLUT_INIT_*");
  }
  lua_pushinteger(L, v);
  return 1;
}

static int l_glutPostRedisplay(lua_State *L)
{
  bind_state(L)->redisplay = 1;
  return 0;
}

/* The host swaps after display(); a C habit costs nothing here. */
static int l_glutSwapBuffers(lua_State *L)
{
  (void)L;
  return 0;
}

/* {====== shapes: each one draw */

static GLdouble size_arg(lua_State *L, int arg)
{
  return check_finite(L, arg);
}

static GLint div_arg(lua_State *L, int arg, int min)
{
  return (GLint)check_range(L, arg, min, SHAPE_MAX_DIVISIONS);
}

static int shape_call(lua_State *L, const char *fn, int nargs)
{
  need_context(L, fn);
  check_nargs(L, nargs, fn);
  if (bind_state(L)->in_begin) return luaL_error(L, "%s: not allowed between glBegin and glEnd", fn);
  return 1;
}

#define SHAPE_DONE(fn) gl_check(L, fn); draw_end(L, fn); return 0

/* Compiled into a display list a shape is all its vertices: a 1024 x 1024
 * sphere is two million of them, from one call. */
#define TEAPOT_VERTICES 20000
static void charge_vertices(lua_State *L, long vertices)
{
  BindState *B = bind_state(L);
  if (B->in_list) list_charge(L, B, vertices);
  sandbox_note_position(L);  /* a shape is one C call the budget hook can't see into */
}

static int l_glutSolidCube(lua_State *L)
{
  shape_call(L, "glutSolidCube", 1);
  GLdouble s = size_arg(L, 1);
  charge_vertices(L, 36);
  if (!draw_begin(L)) return 0;
  shape_solid_cube(s);
  SHAPE_DONE("glutSolidCube");
}

static int l_glutWireCube(lua_State *L)
{
  shape_call(L, "glutWireCube", 1);
  GLdouble s = size_arg(L, 1);
  charge_vertices(L, 24);
  if (!draw_begin(L)) return 0;
  shape_wire_cube(s);
  SHAPE_DONE("glutWireCube");
}

static int l_glutSolidSphere(lua_State *L)
{
  shape_call(L, "glutSolidSphere", 3);
  GLdouble r = size_arg(L, 1);
  GLint sl = div_arg(L, 2, SHAPE_MIN_SPHERE_SLICES), st = div_arg(L, 3, SHAPE_MIN_SPHERE_STACKS);
  charge_vertices(L, 2L * sl * (st + 1));
  if (!draw_begin(L)) return 0;
  shape_solid_sphere(r, sl, st);
  SHAPE_DONE("glutSolidSphere");
}

static int l_glutWireSphere(lua_State *L)
{
  shape_call(L, "glutWireSphere", 3);
  GLdouble r = size_arg(L, 1);
  GLint sl = div_arg(L, 2, SHAPE_MIN_SPHERE_SLICES), st = div_arg(L, 3, SHAPE_MIN_SPHERE_STACKS);
  charge_vertices(L, 2L * sl * (st + 1));
  if (!draw_begin(L)) return 0;
  shape_wire_sphere(r, sl, st);
  SHAPE_DONE("glutWireSphere");
}

static int l_glutSolidCone(lua_State *L)
{
  shape_call(L, "glutSolidCone", 4);
  GLdouble b = size_arg(L, 1), h = size_arg(L, 2);
  GLint sl = div_arg(L, 3, SHAPE_MIN_CONE_SLICES), st = div_arg(L, 4, SHAPE_MIN_CONE_STACKS);
  charge_vertices(L, 2L * sl * (st + 2));
  if (!draw_begin(L)) return 0;
  shape_solid_cone(b, h, sl, st);
  SHAPE_DONE("glutSolidCone");
}

static int l_glutWireCone(lua_State *L)
{
  shape_call(L, "glutWireCone", 4);
  GLdouble b = size_arg(L, 1), h = size_arg(L, 2);
  GLint sl = div_arg(L, 3, SHAPE_MIN_CONE_SLICES), st = div_arg(L, 4, SHAPE_MIN_CONE_STACKS);
  charge_vertices(L, 2L * sl * (st + 2));
  if (!draw_begin(L)) return 0;
  shape_wire_cone(b, h, sl, st);
  SHAPE_DONE("glutWireCone");
}

static int l_glutSolidTorus(lua_State *L)
{
  shape_call(L, "glutSolidTorus", 4);
  GLdouble in = size_arg(L, 1), out = size_arg(L, 2);
  GLint sides = div_arg(L, 3, SHAPE_MIN_TORUS_SIDES), rings = div_arg(L, 4, SHAPE_MIN_TORUS_RINGS);
  charge_vertices(L, 2L * sides * (rings + 1));
  if (!draw_begin(L)) return 0;
  shape_solid_torus(in, out, sides, rings);
  SHAPE_DONE("glutSolidTorus");
}

static int l_glutWireTorus(lua_State *L)
{
  shape_call(L, "glutWireTorus", 4);
  GLdouble in = size_arg(L, 1), out = size_arg(L, 2);
  GLint sides = div_arg(L, 3, SHAPE_MIN_TORUS_SIDES), rings = div_arg(L, 4, SHAPE_MIN_TORUS_RINGS);
  charge_vertices(L, 2L * sides * (rings + 1));
  if (!draw_begin(L)) return 0;
  shape_wire_torus(in, out, sides, rings);
  SHAPE_DONE("glutWireTorus");
}

static int l_glutSolidTeapot(lua_State *L)
{
  shape_call(L, "glutSolidTeapot", 1);
  GLdouble s = size_arg(L, 1);
  charge_vertices(L, TEAPOT_VERTICES);
  if (!draw_begin(L)) return 0;
  shape_solid_teapot(s);
  SHAPE_DONE("glutSolidTeapot");
}

static int l_glutWireTeapot(lua_State *L)
{
  shape_call(L, "glutWireTeapot", 1);
  GLdouble s = size_arg(L, 1);
  charge_vertices(L, TEAPOT_VERTICES);
  if (!draw_begin(L)) return 0;
  shape_wire_teapot(s);
  SHAPE_DONE("glutWireTeapot");
}

/* }====== */

static const luaL_Reg glut_funcs[] = {
  {"glutInitDisplayMode", l_glutInitDisplayMode}, {"glutInitWindowSize", l_glutInitWindowSize},
  {"glutGet", l_glutGet}, {"glutPostRedisplay", l_glutPostRedisplay},
  {"glutSwapBuffers", l_glutSwapBuffers},
  {"glutSolidCube", l_glutSolidCube}, {"glutWireCube", l_glutWireCube},
  {"glutSolidSphere", l_glutSolidSphere}, {"glutWireSphere", l_glutWireSphere},
  {"glutSolidCone", l_glutSolidCone}, {"glutWireCone", l_glutWireCone},
  {"glutSolidTorus", l_glutSolidTorus}, {"glutWireTorus", l_glutWireTorus},
  {"glutSolidTeapot", l_glutSolidTeapot}, {"glutWireTeapot", l_glutWireTeapot},
  {NULL, NULL}
};

void open_glut(lua_State *L)
{
  lua_pushglobaltable(L);
  luaL_setfuncs(L, glut_funcs, 0);
#define SET_CONSTANT(name, value) lua_pushinteger(L, value); lua_setfield(L, -2, #name);
  GLUT_CONSTANTS(SET_CONSTANT)
#undef SET_CONSTANT
  lua_pop(L, 1);
}
