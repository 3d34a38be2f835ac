/* The GLUT calls a lab uses: display-mode and window-size requests at the
 * top level and glutGet (the shapes are in glut_shapes.c). The window, the main loop and the
 * callbacks belong to the host: a script defines init(), display(),
 * keyboard() ... as globals instead of registering them. */
#include "bindings.h"
#include "../core/sandbox.h"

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
    luaL_error(L, "%s must be called at the top level of the script, before init(): "
               "the buffers are made from it once, when the scene starts", fn);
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

static int l_glutGet(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 1, "glutGet");
  switch (luaL_checkinteger(L, 1)) {
  case 700: lua_pushinteger(L, (lua_Integer)B->time_ms); return 1;
  case 102: lua_pushinteger(L, B->width); return 1;
  case 103: lua_pushinteger(L, B->height); return 1;
  default:
    return luaL_argerror(L, 1, "glsandbox answers GLUT_ELAPSED_TIME, GLUT_WINDOW_WIDTH and GLUT_WINDOW_HEIGHT");
  }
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
  lua_pushglobaltable(L);
  luaL_setfuncs(L, glut_funcs, 0);
#define SET_CONSTANT(name, value) lua_pushinteger(L, value); lua_setfield(L, -2, #name);
  GLUT_CONSTANTS(SET_CONSTANT)
#undef SET_CONSTANT
  lua_pop(L, 1);
}
