/* The GLUT calls a lab uses: display-mode and window-size requests at the
 * top level and glutGet (the shapes are in glut_shapes.c). The window, the main loop and the
 * callbacks belong to the host: a script defines init(), display(),
 * keyboard() ... as globals instead of registering them. */
#include "bindings.h"
#include "../core/sandbox.h"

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
  lua_pop(L, 1);
}
