#include "scene.h"
#include "gl_defaults.h"
#include "glu.h"
#include "picture_load.h"
#include "../bindings/alpha_mask.h"
#include "../bindings/pixel_data.h"

#include <ctype.h>
#include <lauxlib.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define GLUT_DEPTH_BIT 16u
#define GLUT_STENCIL_BIT 32u
#define GLUT_DOUBLE_BIT 2u
#define GLUT_ALPHA_BIT 8u
#define GLUT_MULTISAMPLE_BIT 128u
#define GLUT_ACCUM_BIT 4u

static Scene *scene_of(lua_State *L)
{
  return (Scene *)bind_state(L);  /* BindState is Scene's first member */
}

/* {====== host globals a scene sees besides GL: camera, print, require */

static void read_num(lua_State *L, int t, const char *key, double *out)
{
  if (lua_getfield(L, t, key) != LUA_TNIL) {
    int ok;
    *out = lua_tonumberx(L, -1, &ok);
    if (!ok) luaL_error(L, "camera: %s must be a number", key);
  }
  lua_pop(L, 1);
}

/* camera{eye=, target=, up=, fovy=, near=, far=} turns the host's orbit
 * camera on: at the top level it sets the scene's default camera; in a
 * callback it moves the camera. With no argument it returns the camera (in
 * force or not) as such a table. */
static int l_camera(lua_State *L)
{
  Scene *s = scene_of(L);
  if (lua_isnoneornil(L, 1)) {
    lua_createtable(L, 0, 6);
    const double *v[3] = {s->camera.eye, s->camera.target, s->camera.up};
    const char *k[3] = {"eye", "target", "up"};
    for (int j = 0; j < 3; j++) {
      lua_createtable(L, 3, 0);
      for (int i = 0; i < 3; i++) {
        lua_pushnumber(L, v[j][i]);
        lua_rawseti(L, -2, i + 1);
      }
      lua_setfield(L, -2, k[j]);
    }
    lua_pushnumber(L, s->camera.fovy);
    lua_setfield(L, -2, "fovy");
    lua_pushnumber(L, s->camera.znear);
    lua_setfield(L, -2, "near");
    lua_pushnumber(L, s->camera.zfar);
    lua_setfield(L, -2, "far");
    return 1;
  }
  luaL_checktype(L, 1, LUA_TTABLE);
  Camera c = s->camera;
  opt_vec3_field(L, 1, "eye", c.eye, "camera", 0);
  opt_vec3_field(L, 1, "target", c.target, "camera", 0);
  opt_vec3_field(L, 1, "up", c.up, "camera", 0);
  read_num(L, 1, "fovy", &c.fovy);
  read_num(L, 1, "near", &c.znear);
  read_num(L, 1, "far", &c.zfar);
  const char *err = camera_check(&c);
  if (err) return luaL_error(L, "camera: %s", err);
  s->camera = c;
  s->camera_on = 1;
  if (s->bind.phase == PHASE_LOAD) {
    s->script_camera = c;
    s->script_asked_camera = 1;
  }
  return 0;
}

static int l_print(lua_State *L)
{
  Scene *s = scene_of(L);
  int n = lua_gettop(L);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (int i = 1; i <= n; i++) {
    /* The separator first: a luaL_Buffer may only grow while it is on
     * top of the stack, and luaL_tolstring pushes above it. */
    if (i > 1) luaL_addchar(&b, '\t');
    luaL_tolstring(L, i, NULL);
    luaL_addvalue(&b);
  }
  luaL_addchar(&b, '\n');
  luaL_pushresult(&b);
  size_t len;
  const char *text = lua_tolstring(L, -1, &len);
  if (s->opt.print) s->opt.print(s->opt.print_ud, text, len);
  return 0;
}

static int valid_module_name(const char *name, size_t len)
{
  if (len == 0 || strlen(name) != len || name[0] == '.' || name[len - 1] == '.') return 0;
  for (const char *p = name; *p; p++) {
    if (!(isalnum((unsigned char)*p) || *p == '_' || *p == '.')) return 0;
    if (p[0] == '.' && p[1] == '.') return 0;
  }
  return 1;
}

/* The module's file must be a regular file inside the script's folder once
 * links are followed: a link in a submission must not reach another
 * student's work or the reference solution, and a FIFO would block. */
static const char *module_outside(const char *dir, const char *path)
{
  char real_dir[PATH_MAX], real_path[PATH_MAX];
  struct stat st;
  if (stat(path, &st) != 0) return NULL;  /* missing: sandbox_load_file says so */
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  if (!realpath(dir, real_dir) || !realpath(path, real_path)) return "cannot be resolved";
  size_t n = strlen(real_dir);
  if (n == 1) n = 0;  /* the folder is / */
  if (strncmp(real_path, real_dir, n) != 0 || real_path[n] != '/') return "is a link to a file outside the script's folder";
  return NULL;
}

/* require "name" loads name.lua from the script's own folder (dots become
 * folders), text only, into the same sandbox, and the file joins the ones a
 * hot reload watches. Nothing outside the folder can be named. */
static int l_require(lua_State *L)
{
  Scene *s = scene_of(L);
  size_t name_len;
  const char *name = luaL_checklstring(L, 1, &name_len);
  if (!valid_module_name(name, name_len))
    return luaL_argerror(L, 1, "a module name is letters, digits, '_' and '.', naming a .lua file beside the script");
  lua_getfield(L, LUA_REGISTRYINDEX, "glsandbox.modules");
  if (lua_getfield(L, -1, name) != LUA_TNIL) return 1;
  lua_pop(L, 1);
  char path[sizeof s->files[0]];
  size_t n = (size_t)snprintf(path, sizeof path, "%s/", s->dir);
  if (n + strlen(name) + 5 > sizeof path) return luaL_argerror(L, 1, "the module's path is too long");
  for (const char *p = name; *p; p++) path[n++] = *p == '.' ? '/' : *p;
  memcpy(path + n, ".lua", 5);
  const char *outside = module_outside(s->dir, path);
  if (outside) return luaL_error(L, "require '%s': %s %s; modules are .lua files in the script's folder", name, path, outside);
  ScriptError err;
  if (sandbox_load_file(L, path, &err) != 0) {
    if (strcmp(err.kind, "file") == 0)
      return luaL_error(L, "require '%s': %s (modules are .lua files beside the script)", name, err.message);
    lua_pushstring(L, err.message);
    return lua_error(L);
  }
  if (s->nfiles < MAX_SCENE_FILES) snprintf(s->files[s->nfiles++], sizeof s->files[0], "%s", path);
  lua_pushstring(L, name);
  lua_call(L, 1, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, -3, name);
  return 1;
}

static void open_host_globals(lua_State *L)
{
  lua_register(L, "camera", l_camera);
  lua_register(L, "print", l_print);
  lua_register(L, "require", l_require);
  picture_open(L);
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, "glsandbox.modules");
  lua_newtable(L);
  lua_setglobal(L, "keep");
}

/* }====== */

static int open_surface(Scene *s);
static int close_open_draw(Scene *s);
static int check_balanced(Scene *s, const char *callback);
static int push_callback(Scene *s, const char *name);

/* glutCreateWindow at the top level. */
static const char *open_window_for_script(BindState *B)
{
  Scene *s = (Scene *)B;  /* BindState is Scene's first member */
  return open_surface(s) ? s->err.message : NULL;
}

static void default_print(void *ud, const char *text, size_t len)
{
  (void)ud;
  fwrite(text, 1, len, stdout);
}

void scene_options_default(SceneOptions *o)
{
  memset(o, 0, sizeof *o);
  o->supersample = 1;
  o->draw_limit = -1;
  o->print = default_print;
}

Scene *scene_new(const SceneOptions *o)
{
  Scene *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->opt = *o;
  if (s->opt.supersample < 1) s->opt.supersample = 1;
  bind_state_init(&s->bind);
  s->bind.warn = o->warn;
  s->bind.warn_ud = o->warn_ud;
  s->bind.draw_limit = o->draw_limit;
  s->bind.draw_only = o->draw_only;
  s->bind.ndraw_only = o->ndraw_only;
  memcpy(s->bind.draw_force, o->draw_force, sizeof s->bind.draw_force);
  camera_default(&s->camera);
  s->script_camera = s->camera;
  s->L = sandbox_new(&s->opt.budget, o->trusted);
  if (!s->L) {
    free(s);
    return NULL;
  }
  *(BindState **)lua_getextraspace(s->L) = &s->bind;
  s->bind.open_window = open_window_for_script;
  bindings_open(s->L);
  open_host_globals(s->L);
  sandbox_protect_globals(s->L);
  return s;
}

void scene_free(Scene *s)
{
  if (!s) return;
  sandbox_close(s->L);
  bind_state_free(&s->bind);
  trace_free(s->trace);
  if (s->surface) surface_close(s->surface);
  free(s);
}

static void set_paths(Scene *s, const char *path)
{
  snprintf(s->path, sizeof s->path, "%s", path);
  snprintf(s->dir, sizeof s->dir, "%s", path);
  char *slash = strrchr(s->dir, '/');
  if (slash) *slash = '\0';
  else snprintf(s->dir, sizeof s->dir, ".");
  snprintf(s->files[0], sizeof s->files[0], "%s", path);
  s->nfiles = 1;
}

/* A callback, read raw: the host never runs a script's metamethod outside
 * a protected call. Pushes it and returns its type. */
static int get_callback(Scene *s, const char *name)
{
  return sandbox_get_global(s->L, name);
}

int scene_load(Scene *s, const char *path, const char *text, size_t len)
{
  set_paths(s, path);
  lua_State *L = s->L;
  int r = text ? sandbox_load_buffer(L, text, len, path, &s->err) : sandbox_load_file(L, path, &s->err);
  if (r) return -1;
  sandbox_lint(L, path, s->bind.warn, s->bind.warn_ud);
  s->bind.phase = PHASE_LOAD;
  budget_arm(L, &s->opt.budget, "the script's top level");
  if (sandbox_call(L, 0, 0, &s->err)) {
    close_open_draw(s);
    return -1;
  }
  if (s->bind.window_made && check_balanced(s, "the top level")) return -1;
  int t = push_callback(s, "display");
  lua_pop(L, 1);
  if (t != LUA_TFUNCTION) {
    script_error_set(&s->err, "runtime", path, 0,
                     t == LUA_TNIL ? "the script defines no display() function: a scene draws its frame in "
                                     "function display() ... end, or in the function it registers with glutDisplayFunc"
                                   : "display is a %s, not a function", lua_typename(L, t));
    return -1;
  }
  t = get_callback(s, "init");
  lua_pop(L, 1);
  if (t != LUA_TNIL && t != LUA_TFUNCTION) {
    script_error_set(&s->err, "runtime", path, 0, "init is a %s, not a function", lua_typename(L, t));
    return -1;
  }
  if (s->opt.has_eye) memcpy(s->camera.eye, s->opt.eye, sizeof s->camera.eye);
  if (s->opt.has_target) memcpy(s->camera.target, s->opt.target, sizeof s->camera.target);
  if (s->opt.has_eye || s->opt.has_target) s->camera_on = 1;
  const char *cerr = camera_check(&s->camera);
  if (cerr && (s->opt.has_eye || s->opt.has_target)) {
    /* The command line can't set up: say what to move instead. */
    const Camera *c = &s->camera;
    script_error_set(&s->err, "usage", path, 0,
                     "the camera is degenerate: %s (eye %g,%g,%g and target %g,%g,%g from the command line, "
                     "the script's up %g,%g,%g: move --eye a little sideways)",
                     cerr, c->eye[0], c->eye[1], c->eye[2], c->target[0], c->target[1], c->target[2],
                     c->up[0], c->up[1], c->up[2]);
    return -1;
  }
  if (cerr) {
    script_error_set(&s->err, "usage", path, 0, "the camera is degenerate: %s", cerr);
    return -1;
  }
  return 0;
}

/* Ends a glBegin and a display list left open, so GL accepts the next call
 * (and a context kept for the next scene isn't left compiling a list).
 * Returns which were open: 1 glBegin, 2 a list. */
static int close_open_draw(Scene *s)
{
  BindState *B = &s->bind;
  int open = 0;
  if (B->in_begin) {
    if (!B->skipping) glEnd();
    B->in_begin = B->skipping = 0;
    open |= 1;
  }
  if (B->in_list) {
    list_close(B);
    open |= 2;
  }
  while (glGetError() != GL_NO_ERROR) {}
  return open;
}

/* The state after init() or display(): what must be closed by then. */
static int check_balanced(Scene *s, const char *callback)
{
  BindState *B = &s->bind;
  static const char *const names[3] = {"GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"};
  ScriptPos begin = B->begin_pos, list = B->list_pos;
  int open = close_open_draw(s);
  if (open & 1) {
    script_error_set(&s->err, "runtime", begin.line ? begin.source : s->path, begin.line,
                     "glBegin without glEnd: %s returned with this glBegin still open; add glEnd() after its last vertex",
                     callback);
    return -1;
  }
  if (open & 2) {
    script_error_set(&s->err, "runtime", list.line ? list.source : s->path, list.line,
                     "glNewList without glEndList: %s returned with this display list still open; "
                     "add glEndList() after its last call", callback);
    return -1;
  }
  for (int st = 0; st < 3; st++) {
    PushStack *p = &B->stacks[st];
    if (p->depth <= 1) continue;
    ScriptPos push = {"", 0};
    if (p->depth - 1 < MAX_TRACKED_PUSHES) push = p->pos[p->depth - 1];
    int depth = p->depth;
    GLint mode;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glMatrixMode(st == 0 ? GL_MODELVIEW : st == 1 ? GL_PROJECTION : GL_TEXTURE);
    while (p->depth > 1) {
      glPopMatrix();
      p->depth--;
    }
    glMatrixMode((GLenum)mode);
    script_error_set(&s->err, "runtime", push.line ? push.source : s->path, push.line,
                     "glPushMatrix without glPopMatrix: the %s stack is %d deep when %s returns; "
                     "add glPopMatrix() after the draws this push was for",
                     names[st], depth, callback);
    return -1;
  }
  return 0;
}

/* Asked of GL, not of the last glColorMask call: a glPopAttrib may have
 * turned the mask back on. */
static void frame_end_warnings(Scene *s)
{
  BindState *B = &s->bind;
  if (!B->warn) return;
  GLboolean color[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE}, depth = GL_TRUE;
  alpha_color_writemask(B->alpha_bits, color);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth);
  if (B->color_mask_off.line && !(color[0] && color[1] && color[2]) && !(B->warned & WARN_COLOR_MASK_OFF)) {
    B->warned |= WARN_COLOR_MASK_OFF;
    bind_warn_at(B, B->color_mask_off.source, B->color_mask_off.line,
                 "the colour mask set off here is still off when display() returns, so later frames draw no colour; "
                 "restore it with glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)");
  }
  if (B->depth_mask_off.line && !depth && !(B->warned & WARN_DEPTH_MASK_OFF)) {
    B->warned |= WARN_DEPTH_MASK_OFF;
    bind_warn_at(B, B->depth_mask_off.source, B->depth_mask_off.line,
                 "the depth mask set off here is still off when display() returns, so glClear can't clear depth next frame; "
                 "restore it with glDepthMask(GL_TRUE)");
  }
}

/* init() is the host's convention alone: GLUT has no glutInitFunc. */
/* Calls the value just pushed above nargs arguments, of Lua type `type`
 * (get_callback's or push_callback's answer): nothing when it is not a
 * function, as GLUT calls nothing that was not registered. */
static int call_pushed(Scene *s, int type, Phase phase, const char *label, int nargs)
{
  lua_State *L = s->L;
  if (type != LUA_TFUNCTION) {
    lua_pop(L, 1 + nargs);
    return 0;
  }
  if (nargs) lua_insert(L, -1 - nargs);
  s->bind.phase = phase;
  budget_arm(L, &s->opt.budget, label);
  if (sandbox_call(L, nargs, 0, &s->err)) {
    close_open_draw(s);
    return -1;
  }
  return 0;
}

/* The older convention's callbacks: globals of these names. */
static int has_global_convention(const char *name)
{
  static const char *const names[] = {"display", "reshape", "keyboard", "special", "mouse", "motion", "idle", NULL};
  for (int i = 0; names[i]; i++)
    if (strcmp(name, names[i]) == 0) return 1;
  return 0;
}

static const char *registrar_of(const char *name)
{
  static const char *const pairs[][2] = {
    {"display", "glutDisplayFunc"}, {"reshape", "glutReshapeFunc"}, {"keyboard", "glutKeyboardFunc"},
    {"special", "glutSpecialFunc"}, {"mouse", "glutMouseFunc"}, {"motion", "glutMotionFunc"},
    {"idle", "glutIdleFunc"}, {NULL, NULL}};
  for (int i = 0; pairs[i][0]; i++)
    if (strcmp(name, pairs[i][0]) == 0) return pairs[i][1];
  return "glutXxxFunc";
}

/* Tells once per callback that a script using both conventions runs the
 * registered function. */
static void warn_both_conventions(Scene *s, const char *name)
{
  char key[24];
  snprintf(key, sizeof key, ";%s;", name);
  if (strstr(s->warned_both, key) || !s->bind.warn) return;
  size_t used = strlen(s->warned_both);
  if (used + strlen(key) < sizeof s->warned_both) snprintf(s->warned_both + used, sizeof s->warned_both - used, "%s", key);
  char msg[400];
  snprintf(msg, sizeof msg, "%s() is a global function and %s registered another one: the registered function "
           "runs, as GLUT calls only what was registered; remove one of them", name, registrar_of(name));
  bind_warn_at(&s->bind, s->path, 0, msg);
}

/* The one place a callback is looked up: the function registered with
 * glutXxxFunc first (GLUT's rule), else the global of the same name (the
 * older convention) for the callbacks that have one. Pushes the function
 * or nil and returns its Lua type. */
static int push_callback(Scene *s, const char *name)
{
  lua_State *L = s->L;
  int t = glut_push_registered(L, name);
  if (!has_global_convention(name)) return t;
  if (t == LUA_TFUNCTION) {
    if (get_callback(s, name) == LUA_TFUNCTION && !lua_rawequal(L, -1, -2)) warn_both_conventions(s, name);
    lua_pop(L, 1);
    return t;
  }
  lua_pop(L, 1);
  return get_callback(s, name);
}

/* Calls callback `name` with the nargs values on top of the stack, if the
 * script has it. */
static int call_callback(Scene *s, const char *name, Phase phase, const char *label, int nargs)
{
  return call_pushed(s, push_callback(s, name), phase, label, nargs);
}

/* The surface, with the display mode asked for so far: at glutCreateWindow,
 * or when the top level ends. */
static int open_surface(Scene *s)
{
  BindState *B = &s->bind;
  if (s->opt.prepare_surface) s->opt.prepare_surface(s, s->opt.prepare_ud);
  unsigned mode = B->mode_set ? B->display_mode : 0;  /* GLUT's default: RGBA, single, no depth */
  int w = s->opt.width ? s->opt.width : B->req_width ? B->req_width : DEFAULT_SIZE;
  int h = s->opt.height ? s->opt.height : B->req_height ? B->req_height : DEFAULT_SIZE;
  long long ss = s->opt.supersample;
  int max = surface_max_size();
  if ((long long)w * ss > max || (long long)h * ss > max) {
    script_error_set(&s->err, "usage", s->path, 0, "%dx%d%s is larger than the %s backend's limit of %d",
                     w, h, ss > 1 ? " supersampled" : "", surface_backend_name(), max);
    return -1;
  }
  /* GL keeps the surface outside the memory budget: charge it to its own
   * before GL allocates it. */
  unsigned long long pixel_bytes = 4 + ((mode & (GLUT_DEPTH_BIT | GLUT_STENCIL_BIT)) ? 4 : 0) +
                                   ((mode & GLUT_ACCUM_BIT) ? 8 : 0);  /* 16 bits a channel */
  unsigned long long surface_bytes = (unsigned long long)(w * ss) * (unsigned long long)(h * ss) * pixel_bytes;
  if (surface_bytes > s->opt.budget.max_surface) {
    const ScriptPos *at = &B->window_size_pos;
    int from_script = !s->opt.width && at->line > 0;
    char sampled[64] = "";
    if (ss > 1) snprintf(sampled, sizeof sampled, " (%dx%d supersampled %lld times)", w, h, ss);
    script_error_set(&s->err, "budget", from_script ? at->source : s->path, from_script ? at->line : 0,
                     "surface budget exceeded: a %lldx%lld GL surface%s with %s takes %llu MiB, more than the %zu MiB "
                     "allowed; ask for a smaller window, or raise the budget with --max-surface",
                     w * ss, h * ss, sampled, pixel_bytes > 8 ? "colour, accumulation and more (up to 16 bytes a pixel)"
                     : pixel_bytes > 4 ? "colour and depth/stencil (8 bytes a pixel)"
                     : "colour only (4 bytes a pixel)", surface_bytes >> 20, s->opt.budget.max_surface >> 20);
    return -1;
  }
  s->spec.width = (int)(w * ss);
  s->spec.height = (int)(h * ss);
  s->spec.depth_bits = (mode & GLUT_DEPTH_BIT) ? 24 : 0;
  s->spec.stencil_bits = (mode & GLUT_STENCIL_BIT) ? 8 : 0;
  s->spec.double_buffer = (mode & GLUT_DOUBLE_BIT) != 0;
  s->spec.alpha = (mode & GLUT_ALPHA_BIT) != 0;
  s->spec.accum_bits = (mode & GLUT_ACCUM_BIT) ? 16 : 0;
  s->spec.allow_reuse = s->opt.reuse_context;
  char why[256];
  s->surface = surface_open(&s->spec, why, sizeof why);
  if (!s->surface) {
    script_error_set(&s->err, "gl", s->path, 0, "cannot create the GL surface: %s", why);
    return -1;
  }
  if (s->opt.reuse_context) gl_defaults_reset(s->spec.width, s->spec.height);
  /* A new buffer's content is undefined; start every scene from the
   * default clear values (black, depth 1, stencil 0), so a script that
   * forgets glClear still renders the same everywhere. */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  GLint bits = 0;
  glGetIntegerv(GL_ALPHA_BITS, &bits);
  B->alpha_bits = s->spec.alpha ? bits : 0;
  if (!s->spec.alpha) alpha_hidden_start();
  B->has_context = 1;
  B->width = s->spec.width;
  B->height = s->spec.height;
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  B->depth_bits = bits;
  glGetIntegerv(GL_STENCIL_BITS, &bits);
  B->stencil_bits = bits;
  /* Sample buffers exist only when asked for, and only where the backend
   * can make them: say so where it can't, rather than draw aliased edges
   * the script believes smoothed. */
  bits = 0;
  if (mode & GLUT_MULTISAMPLE_BIT) glGetIntegerv(GL_SAMPLE_BUFFERS, &bits);
  GLint accum = 0;
  if (mode & GLUT_ACCUM_BIT) glGetIntegerv(GL_ACCUM_RED_BITS, &accum);
  if ((mode & GLUT_ACCUM_BIT) && accum == 0) {
    char msg[300];
    snprintf(msg, sizeof msg, "GLUT_ACCUM: the %s backend gives no accumulation buffer (GL_ACCUM_RED_BITS is 0), so "
             "glAccum fails with GL_INVALID_OPERATION; render with the osmesa backend (--backend osmesa) for one",
             surface_backend_name());
    bind_warn_at(B, B->window_pos.line > 0 ? B->window_pos.source : s->path, B->window_pos.line, msg);
  }
  if ((mode & GLUT_MULTISAMPLE_BIT) && bits == 0) {
    char msg[400];
    snprintf(msg, sizeof msg, "GLUT_MULTISAMPLE: the %s backend gives no multisample buffers (GL_SAMPLE_BUFFERS is 0), "
             "so GL_MULTISAMPLE and glSampleCoverage change nothing; for smooth edges use the accumulation buffer "
             "(GLUT_ACCUM, jittered glAccum) or GL_LINE_SMOOTH/GL_POLYGON_SMOOTH with blending", surface_backend_name());
    bind_warn_at(B, B->window_pos.line > 0 ? B->window_pos.source : s->path, B->window_pos.line, msg);
  }
  /* The stacks' limits are the context's: read them once, not per push. */
  static const GLenum limits[3] = {GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                                   GL_MAX_TEXTURE_STACK_DEPTH};
  for (int i = 0; i < 3; i++) {
    GLint limit = 1;
    glGetIntegerv(limits[i], &limit);
    B->stacks[i].max = limit;
  }
  while (glGetError() != GL_NO_ERROR) {}
  if (s->opt.trace) {
    s->trace = trace_new(s->spec.width, s->spec.height, B->stencil_bits > 0);
    if (!s->trace) {
      script_error_set(&s->err, "gl", s->path, 0, "out of memory for the trace at %dx%d", s->spec.width, s->spec.height);
      return -1;
    }
    B->trace = s->trace;
  }
  return 0;
}

/* A C main() that makes its window calls its own init(): the host calls
 * none then, and says so when the top level made no GL call after
 * glutCreateWindow although an init() is there. */
static void warn_init_not_called(Scene *s)
{
  BindState *B = &s->bind;
  int t = get_callback(s, "init");
  lua_pop(s->L, 1);
  if (t != LUA_TFUNCTION || B->top_level_gl > 0 || !B->warn || (B->warned & WARN_INIT_NOT_CALLED)) return;
  B->warned |= WARN_INIT_NOT_CALLED;
  bind_warn_at(B, B->window_pos.source, B->window_pos.line,
               "the top level calls glutCreateWindow, so it is C's main() and the host calls no init(); "
               "init() is defined but never called: call init() after glutCreateWindow, as main() does in C");
}

int scene_start(Scene *s)
{
  BindState *B = &s->bind;
  if (!s->surface && open_surface(s)) return -1;
  if (B->window_made) {
    warn_init_not_called(s);
  } else {
    if (call_pushed(s, get_callback(s, "init"), PHASE_INIT, "init()", 0)) return -1;
    if (check_balanced(s, "init()")) return -1;
  }
  /* GLUT's first reshape comes before the first display, then the window
   * shows. */
  if (scene_reshape(s, B->width, B->height, 1)) return -1;
  lua_Integer visible = 1;  /* GLUT_VISIBLE */
  return scene_callback(s, "visibility", 1, &visible);
}

/* Before each display(), when the camera is on: it goes into the
 * projection unless the script set its own, and into the modelview unless
 * display() loads its own there. */
static void load_camera(Scene *s)
{
  BindState *B = &s->bind;
  s->host_loaded = 0;
  if (!s->camera_on) return;
  int take_proj = !(B->owned_stacks & (1u << STACK_PROJECTION));
  int take_view = !(B->display_owned & (1u << STACK_MODELVIEW));
  if (!take_proj && !take_view) return;
  if (take_proj) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glu_perspective(s->camera.fovy, (double)B->width / B->height, s->camera.znear, s->camera.zfar);
    s->host_loaded |= 1u << STACK_PROJECTION;
  }
  if (take_view) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glu_look_at(s->camera.eye, s->camera.target, s->camera.up);
    s->host_loaded |= 1u << STACK_MODELVIEW;
  }
  glMatrixMode(B->matrix_mode);
}

const ScriptPos *scene_own_view(const Scene *s)
{
  return (s->bind.display_owned & (1u << STACK_MODELVIEW)) ? &s->bind.display_view_pos : NULL;
}

/* --eye/--target on a script whose display() replaces the modelview
 * would silently do nothing: refused, with why. */
static int refuse_eye(Scene *s)
{
  const ScriptPos *own = scene_own_view(s);
  if (!own || !(s->opt.has_eye || s->opt.has_target)) return 0;
  script_error_set(&s->err, "usage", own->line ? own->source : s->path, own->line,
                   "--eye and --target move the host's camera, but display() loads its own modelview here, "
                   "which replaces the camera every frame: render without --eye/--target to see the script's "
                   "own view, or leave the view to camera{...}");
  return -1;
}

int scene_frame(Scene *s, double time_ms)
{
  BindState *B = &s->bind;
  B->time_ms = time_ms;
  B->draw_count = 0;
  B->cleared_bits = 0;
  B->clear_pos.line = 0;
  if (B->trace) trace_reset(B->trace);  /* a frame not traced keeps the one that was */
  load_camera(s);
  s->frame_index++;
  if (call_callback(s, "display", PHASE_DISPLAY, "display()", 0)) return -1;
  if (check_balanced(s, "display()")) return -1;
  if (refuse_eye(s)) return -1;
  frame_end_warnings(s);
  B->phase = PHASE_CALLBACK;
  return 0;
}

int scene_has_callback(Scene *s, const char *name)
{
  int t = push_callback(s, name);
  lua_pop(s->L, 1);
  return t == LUA_TFUNCTION;
}

int scene_callback(Scene *s, const char *name, int nargs, const lua_Integer *args)
{
  static char label[64];  /* the budget keeps a pointer to it for its messages */
  snprintf(label, sizeof label, "%s()", name);
  sandbox_host_allocs(s->L, 1);
  for (int i = 0; i < nargs; i++) {
    if (i == 0 && strcmp(name, "keyboard") == 0) {
      char ch = (char)args[0];
      lua_pushlstring(s->L, &ch, 1);  /* GLUT passes the key as a char */
    } else {
      lua_pushinteger(s->L, args[i]);
    }
  }
  sandbox_host_allocs(s->L, 0);
  if (call_callback(s, name, PHASE_CALLBACK, label, nargs)) return -1;
  return check_balanced(s, label);
}

int scene_reshape(Scene *s, int w, int h, int force)
{
  if (!force && w == s->reshape_w && h == s->reshape_h) return 0;
  s->reshape_w = w;
  s->reshape_h = h;
  if (!scene_has_callback(s, "reshape")) {
    glViewport(0, 0, w, h);  /* what GLUT does for a program without reshape */
    return 0;
  }
  lua_Integer a[2] = {w, h};
  return scene_callback(s, "reshape", 2, a);
}

int scene_run_timers(Scene *s, double now_ms)
{
  lua_State *L = s->L;
  s->bind.time_ms = now_ms;
  /* A timer set from a timer waits for the next round, even at 0 ms, so a
   * timer that re-arms itself can't hold the loop. */
  lua_Integer last_seq = glut_timer_seq(L);
  while (glut_pop_due_timer(L, now_ms, last_seq)) {
    s->bind.phase = PHASE_CALLBACK;
    budget_arm(L, &s->opt.budget, "the timer function");
    if (sandbox_call(L, 1, 0, &s->err)) {
      close_open_draw(s);
      return -1;
    }
    if (check_balanced(s, "the timer function")) return -1;
  }
  return 0;
}

int scene_menu_choice(Scene *s, int menu, int value)
{
  lua_State *L = s->L;
  if (glut_push_menu_function(L, menu) != LUA_TFUNCTION) {
    lua_pop(L, 1);
    return 0;
  }
  lua_pushinteger(L, value);
  s->bind.phase = PHASE_CALLBACK;
  budget_arm(L, &s->opt.budget, "the menu function");
  if (sandbox_call(L, 1, 0, &s->err)) {
    close_open_draw(s);
    return -1;
  }
  return check_balanced(s, "the menu function");
}

int scene_idle(Scene *s, double now_ms)
{
  s->bind.time_ms = now_ms;
  return scene_callback(s, "idle", 0, NULL);
}

const char *scene_use_camera(Scene *s, int on)
{
  if (on) {
    if (scene_own_view(s))
      return "display() loads its own modelview, which replaces the camera every frame";
    s->camera_on = 1;
    return NULL;
  }
  s->camera = s->script_camera;
  if (s->script_asked_camera || s->opt.has_eye || s->opt.has_target) return NULL;
  s->camera_on = 0;
  /* The script's own view: GL's identity where the camera was, then the
   * script's reshape, as after a resize. */
  BindState *B = &s->bind;
  if (s->host_loaded & (1u << STACK_PROJECTION)) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
  }
  if (s->host_loaded & (1u << STACK_MODELVIEW)) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  glMatrixMode(B->matrix_mode);
  s->host_loaded = 0;
  if (scene_reshape(s, B->width, B->height, 1)) return s->err.message;
  return NULL;
}

static int read_pixels(Scene *s, GLenum format, GLenum type, void *out)
{
  return pixel_host_read(0, 0, s->spec.width, s->spec.height, format, type, out);
}

int scene_read_rgba(Scene *s, unsigned char *out)
{
  return read_pixels(s, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

int scene_read_depth(Scene *s, float *out)
{
  if (s->bind.depth_bits == 0) return -1;
  return read_pixels(s, GL_DEPTH_COMPONENT, GL_FLOAT, out);
}

int scene_read_stencil(Scene *s, unsigned char *out)
{
  if (s->bind.stencil_bits == 0) return -1;
  return read_pixels(s, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
}
