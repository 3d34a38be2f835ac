/* The GLUT calls a lab uses: display-mode and window-size requests at the
 * top level and glutGet (the shapes are in glut_shapes.c). The window, the
 * callbacks and the main loop are glut_callbacks.c's. */
#include "check.h"
#include "../core/sandbox.h"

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
  caller_line(L, &B->window_size_pos);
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


static const luaL_Reg glut_funcs[] = {
  {"glutInitDisplayMode", l_glutInitDisplayMode}, {"glutInitWindowSize", l_glutInitWindowSize},
  {"glutGet", l_glutGet}, {"glutPostRedisplay", l_glutPostRedisplay},
  {"glutSwapBuffers", l_glutSwapBuffers},
  {NULL, NULL}
};

void open_glut(lua_State *L)
{
  bind_register(L, glut_funcs);
}
