/* GLUT's lifecycle as a C main() calls it: glutInit, the window, the
 * callbacks, timers, menus and glutMainLoop, so a C program's main()
 * translates line by line.
 *
 * The host owns the window and the main loop: glutCreateWindow makes the
 * scene's surface (core/scene.c opens it), glutXxxFunc records the function
 * in the registry, and core/scene.c calls them in GLUT's order. glutMainLoop
 * marks the top level as done and returns (in C it never returns, so
 * anything after it is refused rather than run). */
#include "check.h"
#include "glut_callbacks.h"

#include <string.h>

#define GLUT_REGISTRY "glsandbox.glut"
#define MAX_TIMERS 1024
#define MAX_TITLE 256

/* Pushes the registry's GLUT table, field `field` of it (a table). */
static void push_glut_table(lua_State *L, const char *field)
{
  lua_getfield(L, LUA_REGISTRYINDEX, GLUT_REGISTRY);
  lua_getfield(L, -1, field);
  lua_remove(L, -2);
}

/* In C the loop never returns: what follows glutMainLoop() never runs. */
static void not_after_main_loop(lua_State *L, const char *fn)
{
  BindState *B = bind_state(L);
  if (B->main_loop && B->phase == PHASE_LOAD)
    luaL_error(L, "%s after glutMainLoop(): in C glutMainLoop never returns, so nothing after it runs; "
               "move this call above glutMainLoop()", fn);
}

static int l_glutInit(lua_State *L)
{
  /* glutInit(&argc, argv) in C; the arguments, if any, mean nothing here. */
  not_after_main_loop(L, "glutInit");
  return 0;
}

static int l_glutInitWindowPosition(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 2, "glutInitWindowPosition");
  not_after_main_loop(L, "glutInitWindowPosition");
  B->init_x = (int)check_range(L, 1, -16384, 16384);
  B->init_y = (int)check_range(L, 2, -16384, 16384);
  return 0;
}

static int l_glutCreateWindow(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 1, "glutCreateWindow");
  size_t len;
  luaL_checklstring(L, 1, &len);
  if (len > MAX_TITLE) return luaL_argerror(L, 1, "a window title is at most 256 bytes");
  not_after_main_loop(L, "glutCreateWindow");
  if (B->window_made || B->has_context)
    return luaL_error(L, "glutCreateWindow: the scene already has its window; glsandbox shows one window per script");
  if (B->phase != PHASE_LOAD || !B->open_window)
    return luaL_error(L, "glutCreateWindow belongs at the top level of the script, as in C's main()");
  const char *why = B->open_window(B);
  if (why) return luaL_error(L, "glutCreateWindow: %s", why);
  B->window_made = 1;
  caller_line(L, &B->window_pos);
  lua_pushinteger(L, 1);  /* GLUT's first window id */
  return 1;
}

static int l_glutMainLoop(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 0, "glutMainLoop");
  if (B->phase != PHASE_LOAD)
    return luaL_error(L, "glutMainLoop belongs at the end of the script's top level, as in C's main()");
  not_after_main_loop(L, "glutMainLoop");
  B->main_loop = 1;
  return 0;
}

/* {====== callbacks */

static void set_callback(lua_State *L, const char *fn, const char *name, int nil_ok)
{
  check_nargs(L, 1, fn);
  not_after_main_loop(L, fn);
  if (!(lua_isfunction(L, 1) || (nil_ok && lua_isnil(L, 1))))
    luaL_typeerror(L, 1, nil_ok ? "function (or nil to remove it)" : "function");
  push_glut_table(L, "callbacks");
  lua_pushvalue(L, 1);
  lua_setfield(L, -2, name);
  lua_pop(L, 1);
}

#define CALLBACK_SETTER(Fn, name, nil_ok) \
  static int l_##Fn(lua_State *L) { set_callback(L, #Fn, name, nil_ok); return 0; }

/* GLUT refuses a NULL display callback; the others may be removed. */
CALLBACK_SETTER(glutDisplayFunc, "display", 0)
CALLBACK_SETTER(glutReshapeFunc, "reshape", 1)
CALLBACK_SETTER(glutKeyboardFunc, "keyboard", 1)
CALLBACK_SETTER(glutSpecialFunc, "special", 1)
CALLBACK_SETTER(glutMouseFunc, "mouse", 1)
CALLBACK_SETTER(glutMotionFunc, "motion", 1)
CALLBACK_SETTER(glutPassiveMotionFunc, "passivemotion", 1)
CALLBACK_SETTER(glutIdleFunc, "idle", 1)
CALLBACK_SETTER(glutVisibilityFunc, "visibility", 1)
CALLBACK_SETTER(glutEntryFunc, "entry", 1)

int glut_push_registered(lua_State *L, const char *name)
{
  push_glut_table(L, "callbacks");
  int t = lua_getfield(L, -1, name);
  lua_remove(L, -2);
  return t;
}

/* glutTimerFunc(ms, fn, value): fn(value) once, ms after now, in the
 * scene's clock (simulated headless, real in the window). */
static int l_glutTimerFunc(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 3, "glutTimerFunc");
  not_after_main_loop(L, "glutTimerFunc");
  lua_Integer ms = check_range(L, 1, 0, (lua_Integer)1 << 40);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_Integer value = check_range(L, 3, INT32_MIN, INT32_MAX);
  push_glut_table(L, "timers");
  lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
  if (n >= MAX_TIMERS)
    return luaL_error(L, "glutTimerFunc: %d timers are already waiting; a timer that registers "
                      "itself should do so once per call", MAX_TIMERS);
  lua_getfield(L, LUA_REGISTRYINDEX, GLUT_REGISTRY);
  lua_getfield(L, -1, "seq");
  lua_Integer seq = lua_tointeger(L, -1) + 1;
  lua_pop(L, 1);
  lua_pushinteger(L, seq);
  lua_setfield(L, -2, "seq");
  lua_pop(L, 1);
  lua_createtable(L, 4, 0);
  lua_pushnumber(L, B->time_ms + (double)ms);
  lua_rawseti(L, -2, 1);
  lua_pushinteger(L, seq);
  lua_rawseti(L, -2, 2);
  lua_pushvalue(L, 2);
  lua_rawseti(L, -2, 3);
  lua_pushinteger(L, value);
  lua_rawseti(L, -2, 4);
  lua_rawseti(L, -2, n + 1);
  lua_pop(L, 1);
  return 0;
}

/* The queue's index of the earliest timer (by due time, then by order of
 * registration), or 0. The queue is on top of the stack. */
static lua_Integer earliest_timer(lua_State *L, double *due, lua_Integer max_seq)
{
  lua_Integer n = (lua_Integer)lua_rawlen(L, -1), best = 0;
  double best_due = 0;
  lua_Integer best_seq = 0;
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, -1, i);
    lua_rawgeti(L, -1, 1);
    lua_rawgeti(L, -2, 2);
    double d = lua_tonumber(L, -2);
    lua_Integer seq = lua_tointeger(L, -1);
    lua_pop(L, 3);
    if (seq > max_seq) continue;
    if (!best || d < best_due || (d == best_due && seq < best_seq)) {
      best = i;
      best_due = d;
      best_seq = seq;
    }
  }
  *due = best_due;
  return best;
}

double glut_next_timer_due(lua_State *L)
{
  push_glut_table(L, "timers");
  double due;
  lua_Integer i = earliest_timer(L, &due, LUA_MAXINTEGER);
  lua_pop(L, 1);
  return i ? due : -1;
}

lua_Integer glut_timer_seq(lua_State *L)
{
  lua_getfield(L, LUA_REGISTRYINDEX, GLUT_REGISTRY);
  lua_getfield(L, -1, "seq");
  lua_Integer seq = lua_tointeger(L, -1);
  lua_pop(L, 2);
  return seq;
}

int glut_pop_due_timer(lua_State *L, double now_ms, lua_Integer max_seq)
{
  push_glut_table(L, "timers");
  double due;
  lua_Integer i = earliest_timer(L, &due, max_seq);
  if (!i || due > now_ms) {
    lua_pop(L, 1);
    return 0;
  }
  lua_rawgeti(L, -1, i);
  lua_Integer n = (lua_Integer)lua_rawlen(L, -2);
  for (lua_Integer k = i; k < n; k++) {
    lua_rawgeti(L, -2, k + 1);
    lua_rawseti(L, -3, k);
  }
  lua_pushnil(L);
  lua_rawseti(L, -3, n);
  lua_rawgeti(L, -1, 3);
  lua_rawgeti(L, -2, 4);
  lua_remove(L, -3);  /* the timer's table */
  lua_remove(L, -3);  /* the queue */
  return 1;
}

/* }====== */

/* {====== glutGetModifiers */

static int l_glutGetModifiers(lua_State *L)
{
  BindState *B = bind_state(L);
  check_nargs(L, 0, "glutGetModifiers");
  if (!B->in_input) {
    /* freeglut warns and answers 0 outside an input callback. */
    bind_warn(L, WARN_MODIFIERS_OUTSIDE_INPUT, "glutGetModifiers called outside keyboard, special or mouse: GLUT answers 0 there");
    lua_pushinteger(L, 0);
    return 1;
  }
  lua_pushinteger(L, B->modifiers);
  return 1;
}

/* }====== */

/* {====== menus */

static GlutMenu *current_menu(lua_State *L, const char *fn)
{
  GlutMenus *m = &bind_state(L)->menus;
  if (m->current < 1 || m->current > m->count)
    luaL_error(L, "%s: there is no current menu; call glutCreateMenu(fn) first", fn);
  return &m->menu[m->current - 1];
}

static int l_glutCreateMenu(lua_State *L)
{
  GlutMenus *m = &bind_state(L)->menus;
  check_nargs(L, 1, "glutCreateMenu");
  not_after_main_loop(L, "glutCreateMenu");
  luaL_checktype(L, 1, LUA_TFUNCTION);
  if (m->count >= MAX_MENUS) return luaL_error(L, "glutCreateMenu: a scene has at most %d menus", MAX_MENUS);
  int id = ++m->count;
  memset(&m->menu[id - 1], 0, sizeof m->menu[id - 1]);
  push_glut_table(L, "menus");
  lua_pushvalue(L, 1);
  lua_rawseti(L, -2, id);
  lua_pop(L, 1);
  m->current = id;
  m->changed = 1;
  lua_pushinteger(L, id);
  return 1;
}

static int l_glutSetMenu(lua_State *L)
{
  GlutMenus *m = &bind_state(L)->menus;
  check_nargs(L, 1, "glutSetMenu");
  m->current = (int)check_range(L, 1, 1, m->count > 0 ? m->count : 1);
  if (m->current > m->count) return luaL_argerror(L, 1, "no menu has this id; glutCreateMenu returns the ids");
  return 0;
}

static int l_glutGetMenu(lua_State *L)
{
  check_nargs(L, 0, "glutGetMenu");
  lua_pushinteger(L, bind_state(L)->menus.current);
  return 1;
}

static int l_glutAddMenuEntry(lua_State *L)
{
  check_nargs(L, 2, "glutAddMenuEntry");
  not_after_main_loop(L, "glutAddMenuEntry");
  size_t len;
  const char *label = luaL_checklstring(L, 1, &len);
  int value = (int)check_range(L, 2, INT32_MIN, INT32_MAX);
  GlutMenu *menu = current_menu(L, "glutAddMenuEntry");
  if (len >= sizeof menu->label[0]) return luaL_argerror(L, 1, "a menu entry's label is at most 63 bytes");
  if (menu->nentries >= MAX_MENU_ENTRIES)
    return luaL_error(L, "glutAddMenuEntry: a menu has at most %d entries", MAX_MENU_ENTRIES);
  memcpy(menu->label[menu->nentries], label, len + 1);
  menu->value[menu->nentries++] = value;
  bind_state(L)->menus.changed = 1;
  return 0;
}

static int check_button(lua_State *L, int arg)
{
  return (int)check_range(L, arg, 0, 2);  /* GLUT_LEFT_BUTTON .. GLUT_RIGHT_BUTTON */
}

static int l_glutAttachMenu(lua_State *L)
{
  check_nargs(L, 1, "glutAttachMenu");
  not_after_main_loop(L, "glutAttachMenu");
  int button = check_button(L, 1);
  current_menu(L, "glutAttachMenu");
  GlutMenus *m = &bind_state(L)->menus;
  m->attached[button] = m->current;
  m->changed = 1;
  return 0;
}

static int l_glutDetachMenu(lua_State *L)
{
  check_nargs(L, 1, "glutDetachMenu");
  GlutMenus *m = &bind_state(L)->menus;
  m->attached[check_button(L, 1)] = 0;
  m->changed = 1;
  return 0;
}

int glut_push_menu_function(lua_State *L, int id)
{
  push_glut_table(L, "menus");
  int t = lua_rawgeti(L, -1, id);
  lua_remove(L, -2);
  return t;
}

/* }====== */

static const luaL_Reg lifecycle_funcs[] = {
  {"glutInit", l_glutInit}, {"glutInitWindowPosition", l_glutInitWindowPosition},
  {"glutCreateWindow", l_glutCreateWindow}, {"glutMainLoop", l_glutMainLoop},
  {"glutDisplayFunc", l_glutDisplayFunc}, {"glutReshapeFunc", l_glutReshapeFunc},
  {"glutKeyboardFunc", l_glutKeyboardFunc}, {"glutSpecialFunc", l_glutSpecialFunc},
  {"glutMouseFunc", l_glutMouseFunc}, {"glutMotionFunc", l_glutMotionFunc},
  {"glutPassiveMotionFunc", l_glutPassiveMotionFunc}, {"glutIdleFunc", l_glutIdleFunc},
  {"glutVisibilityFunc", l_glutVisibilityFunc}, {"glutEntryFunc", l_glutEntryFunc},
  {"glutTimerFunc", l_glutTimerFunc}, {"glutGetModifiers", l_glutGetModifiers},
  {"glutCreateMenu", l_glutCreateMenu}, {"glutSetMenu", l_glutSetMenu}, {"glutGetMenu", l_glutGetMenu},
  {"glutAddMenuEntry", l_glutAddMenuEntry}, {"glutAttachMenu", l_glutAttachMenu},
  {"glutDetachMenu", l_glutDetachMenu},
  {NULL, NULL}
};

void open_glut_callbacks(lua_State *L)
{
  lua_createtable(L, 0, 4);
  lua_newtable(L);
  lua_setfield(L, -2, "callbacks");
  lua_newtable(L);
  lua_setfield(L, -2, "timers");
  lua_newtable(L);
  lua_setfield(L, -2, "menus");
  lua_setfield(L, LUA_REGISTRYINDEX, GLUT_REGISTRY);
  bind_register(L, lifecycle_funcs);  /* the GLUT_* constants are the generated table's */
}
