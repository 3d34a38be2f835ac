/* The `glsandbox` Lua module: what tests, the grader and the command line
 * are written with.
 *
 *   local gs = require "glsandbox"
 *   local frame, err = gs.render("lab.lua", {size = {256, 256}, eye = {0, 3, 5}})
 *   frame:pixel(x, y), frame:stencil(x, y), frame:depth(x, y), frame:count{...}
 *   gs.compare(a, b, opts), gs.triptych(a, b, diff)
 *   gs.render(path, {frames = 20, timing = true}) also gives extras.frame_ms:
 *   each frame's ms from the camera load to glFinish, for the benchmark
 *
 * A script that fails does not raise: gs.render returns nil and a table
 * {message, source, line, traceback, kind}, so one broken script can't stop
 * a test run or a grading batch. */
#include "module.h"
#include "compare.h"
#include "frame.h"
#include "image.h"
#include "render.h"
#include "watch.h"
#include "isolate.h"
#include "worker.h"
#include "output_file.h"
#include "backend_choice.h"
#include "gif_writer.h"

#include <lauxlib.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static lua_Integer get_int(lua_State *L, int t, const char *key, lua_Integer def, lua_Integer lo, lua_Integer hi)
{
  lua_Integer v = def;
  if (lua_getfield(L, t, key) != LUA_TNIL) {
    int ok;
    v = lua_tointegerx(L, -1, &ok);
    if (!ok || v < lo || v > hi) luaL_error(L, "render: %s must be an integer in %I..%I", key, lo, hi);
  }
  lua_pop(L, 1);
  return v;
}

static double get_num(lua_State *L, int t, const char *key, double def)
{
  double v = def;
  if (lua_getfield(L, t, key) != LUA_TNIL) {
    int ok;
    v = lua_tonumberx(L, -1, &ok);
    if (!ok || !isfinite(v)) luaL_error(L, "render: %s must be a finite number", key);
  }
  lua_pop(L, 1);
  return v;
}

static int get_bool(lua_State *L, int t, const char *key)
{
  lua_getfield(L, t, key);
  int v = lua_toboolean(L, -1);
  lua_pop(L, 1);
  return v;
}

/* size = N or {width, height}, each a whole number in 1..16384; checked
 * as Lua integers before any cast, so 2^32 + 16 can't wrap to 16. */
static void get_size(lua_State *L, int t, SceneOptions *o)
{
  int type = lua_getfield(L, t, "size");
  lua_Integer w = 0, h = 0;
  if (type == LUA_TNUMBER) {
    w = h = luaL_checkinteger(L, -1);
  } else if (type == LUA_TTABLE) {
    lua_geti(L, -1, 1);
    lua_geti(L, -2, 2);
    if (!lua_isinteger(L, -2) || !lua_isinteger(L, -1))
      luaL_error(L, "render: size is a number or {width, height} of whole numbers");
    w = lua_tointeger(L, -2);
    h = lua_tointeger(L, -1);
    lua_pop(L, 2);
  } else if (type != LUA_TNIL) {
    luaL_error(L, "render: size is a number or {width, height}");
  }
  lua_pop(L, 1);
  if (type == LUA_TNIL) return;
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    luaL_error(L, "render: size %Ix%I is outside 1x1..16384x16384", w, h);
  o->width = (int)w;
  o->height = (int)h;
}

void push_script_error(lua_State *L, const ScriptError *e)
{
  lua_createtable(L, 0, 5);
  lua_pushstring(L, e->message);
  lua_setfield(L, -2, "message");
  lua_pushstring(L, e->source);
  lua_setfield(L, -2, "source");
  lua_pushinteger(L, e->line);
  lua_setfield(L, -2, "line");
  lua_pushstring(L, e->traceback);
  lua_setfield(L, -2, "traceback");
  lua_pushstring(L, e->kind);
  lua_setfield(L, -2, "kind");
  luaL_getmetatable(L, "glsandbox.Error");
  lua_setmetatable(L, -2);
}

static int error_tostring(lua_State *L)
{
  lua_getfield(L, 1, "message");
  return 1;
}

/* extras.selections: each time the script left GL_SELECT, {hits = n,
 * records = {{names = {...}, zmin = z, zmax = z}, ...}, source =, line =},
 * the records read from the words as a C program walks its buffer;
 * projection and viewport: those of the first draw in GL_SELECT; cut =
 * true when the words kept ran out before the hits; extras.selections_dropped
 * counts the selections past the ones kept. */
static void push_selections(lua_State *L, const SelectionLog *log)
{
  lua_createtable(L, log->count, 0);
  for (int i = 0; i < log->count; i++) {
    const Selection *sel = &log->item[i];
    lua_createtable(L, 0, 5);
    lua_pushinteger(L, sel->hits);
    lua_setfield(L, -2, "hits");
    lua_newtable(L);
    int at = 0, cut = sel->cut;
    for (int h = 0; h < sel->hits; h++) {
      if (at + 3 > sel->nwords || at + 3 + (long long)sel->words[at] > sel->nwords) {
        cut = 1;
        break;
      }
      int names = (int)sel->words[at];
      lua_createtable(L, 0, 3);
      lua_pushinteger(L, sel->words[at + 1]);
      lua_setfield(L, -2, "zmin");
      lua_pushinteger(L, sel->words[at + 2]);
      lua_setfield(L, -2, "zmax");
      lua_createtable(L, names, 0);
      for (int k = 0; k < names; k++) {
        lua_pushinteger(L, sel->words[at + 3 + k]);
        lua_rawseti(L, -2, k + 1);
      }
      lua_setfield(L, -2, "names");
      lua_rawseti(L, -2, h + 1);
      at += 3 + names;
    }
    lua_setfield(L, -2, "records");
    lua_pushboolean(L, cut);
    lua_setfield(L, -2, "cut");
    if (sel->drew) {
      lua_createtable(L, 16, 0);
      for (int k = 0; k < 16; k++) {
        lua_pushnumber(L, sel->projection[k]);
        lua_rawseti(L, -2, k + 1);
      }
      lua_setfield(L, -2, "projection");
      lua_createtable(L, 4, 0);
      for (int k = 0; k < 4; k++) {
        lua_pushinteger(L, sel->viewport[k]);
        lua_rawseti(L, -2, k + 1);
      }
      lua_setfield(L, -2, "viewport");
    }
    lua_pushstring(L, sel->source);
    lua_setfield(L, -2, "source");
    lua_pushinteger(L, sel->line);
    lua_setfield(L, -2, "line");
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "selections");
  lua_pushinteger(L, log->dropped);
  lua_setfield(L, -2, "selections_dropped");
}

static void push_result_extras(lua_State *L, const RenderResult *r)
{
  lua_createtable(L, 0, 4);
  lua_createtable(L, r->warnings.count, 0);
  for (int i = 0; i < r->warnings.count; i++) {
    lua_pushstring(L, r->warnings.items[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "warnings");
  lua_pushlstring(L, r->output ? r->output : "", r->output_len);
  lua_setfield(L, -2, "output");
  lua_pushnumber(L, r->seconds);
  lua_setfield(L, -2, "seconds");
  lua_createtable(L, r->nfiles, 0);
  for (int i = 0; i < r->nfiles; i++) {
    lua_pushstring(L, r->files[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "files");
  /* "script": camera{...} at its top level; "options": only eye/target
   * asked for it; "none": GL's own matrices. */
  static const char *const cameras[] = {"none", "script", "options"};
  lua_pushstring(L, cameras[r->camera]);
  lua_setfield(L, -2, "camera");
  if (r->selections) push_selections(L, r->selections);
  lua_pushboolean(L, r->mouse_callback);
  lua_setfield(L, -2, "mouse_callback");
  if (r->frame_ms) {
    lua_createtable(L, r->nframe_ms, 0);
    for (int i = 0; i < r->nframe_ms; i++) {
      lua_pushnumber(L, r->frame_ms[i]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "frame_ms");
  }
}

/* gs.render(path, opts) -> frame | nil, error, extras */
/* {====== sequences: opts.on_frame(frame, index) for every opts.every-th frame */

typedef struct {
  lua_State *L;
  int opts;  /* the stack index of gs.render's options */
} FrameSink;

static int push_and_call(lua_State *L)
{
  Frame *f = lua_touserdata(L, 1);
  lua_Integer index = lua_tointeger(L, 2);
  lua_settop(L, 3);
  frame_push(L, f);
  lua_pushinteger(L, index);
  lua_call(L, 2, 0);
  return 0;
}

static int call_on_frame(void *ud, int index, Frame *f, char *err, size_t errlen)
{
  FrameSink *sink = ud;
  lua_State *L = sink->L;
  lua_pushcfunction(L, push_and_call);
  lua_pushlightuserdata(L, f);
  lua_pushinteger(L, index);
  lua_getfield(L, sink->opts, "on_frame");
  if (lua_pcall(L, 3, 0, 0) == LUA_OK) return 0;
  const char *msg = lua_tostring(L, -1);
  snprintf(err, errlen, "%s", msg ? msg : "on_frame raised a non-string error");
  lua_pop(L, 1);
  return -1;
}

/* }====== */

/* path = {{eye = {x, y, z}, target = {x, y, z}}, ...}: the host camera
 * of the frames before the last (see RenderRequest.path). */
static void get_path(lua_State *L, int t, RenderRequest *req)
{
  int type = lua_getfield(L, t, "path");
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return;
  }
  if (type != LUA_TTABLE) luaL_error(L, "render: path must be a list of {eye = {x, y, z}, target = {x, y, z}}");
  lua_Integer n = luaL_len(L, -1);
  if (n > RENDER_MAX_PATH) luaL_error(L, "render: path has %I cameras, at most %d", n, RENDER_MAX_PATH);
  for (lua_Integer i = 1; i <= n; i++) {
    if (lua_geti(L, -1, i) != LUA_TTABLE) luaL_error(L, "render: path[%I] must be {eye = {x, y, z}, target = {x, y, z}}", i);
    int at = lua_gettop(L);
    if (!opt_vec3_field(L, at, "eye", req->camera_path[i - 1][0], "render: path", 1) ||
        !opt_vec3_field(L, at, "target", req->camera_path[i - 1][1], "render: path", 1))
      luaL_error(L, "render: path[%I] needs both eye and target", i);
    lua_pop(L, 1);
  }
  req->npath = (int)n;
  if (req->frames < req->npath + 1) req->frames = req->npath + 1;
  lua_pop(L, 1);
}

/* clicks = {{x = X, y = Y, button = "left"}, ...}: mouse clicks before
 * the last frame, at window coordinates (y = 0 the top row, as GLUT gives
 * them); see RenderRequest.clicks. */
static void get_clicks(lua_State *L, int t, RenderRequest *req)
{
  static const char *const buttons[] = {"left", "middle", "right", NULL};
  int type = lua_getfield(L, t, "clicks");
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return;
  }
  if (type != LUA_TTABLE) luaL_error(L, "render: clicks must be a list of {x = X, y = Y, button = \"left\"}");
  lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
  if (n > RENDER_MAX_CLICKS) luaL_error(L, "render: clicks has %I clicks, at most %d", n, RENDER_MAX_CLICKS);
  for (lua_Integer i = 1; i <= n; i++) {
    if (lua_rawgeti(L, -1, i) != LUA_TTABLE) luaL_error(L, "render: clicks[%I] must be {x = X, y = Y, button = \"left\"}", i);
    RenderClick *c = &req->clicks[i - 1];
    int *xy[2] = {&c->x, &c->y};
    for (int k = 0; k < 2; k++) {
      lua_getfield(L, -1, k ? "y" : "x");
      int ok;
      lua_Integer v = lua_tointegerx(L, -1, &ok);
      if (!ok || v < 0 || v > 1 << 16)
        luaL_error(L, "render: clicks[%I].%s must be a whole number of pixels >= 0 (window coordinates, y from "
                   "the top)", i, k ? "y" : "x");
      *xy[k] = (int)v;
      lua_pop(L, 1);
    }
    c->button = 0;
    if (lua_getfield(L, -1, "button") != LUA_TNIL) {
      const char *b = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
      int found = -1;
      for (int k = 0; b && buttons[k]; k++)
        if (strcmp(b, buttons[k]) == 0) found = k;
      if (found < 0) luaL_error(L, "render: clicks[%I].button must be \"left\", \"middle\" or \"right\"", i);
      c->button = found;  /* GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON, GLUT_RIGHT_BUTTON */
    }
    lua_pop(L, 2);
  }
  req->nclicks = (int)n;
  lua_pop(L, 1);
}

/* only = {i, ...}: draw only these draws of each frame (1-based, as the
 * trace numbers them); force = {GL_STENCIL_TEST = false, ...}: the state
 * each of them is drawn with. For the grader's per-step renders. */
static const char *const FORCE_NAMES[DRAW_FORCE_N] = {
  "GL_STENCIL_TEST", "GL_DEPTH_TEST", "GL_BLEND", "GL_CULL_FACE", "GL_COLOR_WRITEMASK", "GL_DEPTH_WRITEMASK",
};

static unsigned char *get_only(lua_State *L, int t, RenderRequest *req)
{
  int type = lua_getfield(L, t, "only");
  unsigned char *only = NULL;
  if (type != LUA_TNIL) {
    if (type != LUA_TTABLE) luaL_error(L, "render: only must be a list of draw numbers");
    /* Raw reads: a __len or __index could answer differently on the
     * second pass and write past the buffer sized by the first. */
    lua_Integer n = (lua_Integer)lua_rawlen(L, -1), top = 0;
    for (lua_Integer i = 1; i <= n; i++) {
      lua_rawgeti(L, -1, i);
      int ok;
      lua_Integer k = lua_tointegerx(L, -1, &ok);
      if (!ok || k < 1 || k > (1 << 24)) luaL_error(L, "render: only[%I] must be a draw number in 1..%d", i, 1 << 24);
      if (k > top) top = k;
      lua_pop(L, 1);
    }
    /* A userdata left on l_render's stack: the GC frees it, even when a
     * later option raises, and not before render_run is done with it. */
    only = lua_newuserdatauv(L, (size_t)top + 1, 0);
    memset(only, 0, (size_t)top + 1);
    for (lua_Integer i = 1; i <= n; i++) {
      lua_rawgeti(L, -2, i);
      only[lua_tointeger(L, -1) - 1] = 1;
      lua_pop(L, 1);
    }
    lua_remove(L, -2);
    req->scene.draw_only = only;
    req->scene.ndraw_only = (int)top;
  } else {
    lua_pop(L, 1);
  }
  if (lua_getfield(L, t, "force") != LUA_TNIL) {
    if (!lua_istable(L, -1)) luaL_error(L, "render: force must be a table {GL_STENCIL_TEST = false, ...}");
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
      int found = -1;
      for (int i = 0; k && i < DRAW_FORCE_N; i++)
        if (strcmp(k, FORCE_NAMES[i]) == 0) found = i;
      if (found < 0 || !lua_isboolean(L, -1))
        luaL_error(L, "render: force takes GL_STENCIL_TEST, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, "
                   "GL_COLOR_WRITEMASK or GL_DEPTH_WRITEMASK = true or false");
      req->scene.draw_force[found] = lua_toboolean(L, -1) ? DRAW_FORCE_ON : DRAW_FORCE_OFF;
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  return only;
}

static int l_render(lua_State *L)
{
  FrameSink sink = {L, 2};
  const char *path = luaL_checkstring(L, 1);
  RenderRequest req;
  render_request_default(&req);
  req.path = path;
  if (!lua_isnoneornil(L, 2)) {
    luaL_checktype(L, 2, LUA_TTABLE);
    get_size(L, 2, &req.scene);
    req.scene.has_eye = opt_vec3_field(L, 2, "eye", req.scene.eye, "render", 1);
    req.scene.has_target = opt_vec3_field(L, 2, "target", req.scene.target, "render", 1);
    req.frames = (int)get_int(L, 2, "frames", 1, 1, MAX_FRAMES);
    get_path(L, 2, &req);
    get_clicks(L, 2, &req);
    get_only(L, 2, &req);
    req.time = get_num(L, 2, "time", 0);
    req.scene.trace = get_bool(L, 2, "trace");
    req.scene.draw_limit = (int)get_int(L, 2, "draws", -1, -1, 1 << 30);
    req.scene.supersample = (int)get_int(L, 2, "supersample", 1, 1, 16);
    req.scene.trusted = get_bool(L, 2, "trusted");
    req.scene.reuse_context = get_bool(L, 2, "reuse_context");
    req.scene.budget.max_instructions = get_int(L, 2, "max_instructions", 0, 0, (lua_Integer)1 << 50);
    req.scene.budget.max_memory = (size_t)get_int(L, 2, "max_memory", 0, 0, 1 << 16) << 20;
    req.scene.budget.max_seconds = get_num(L, 2, "max_seconds", 0);
    req.scene.budget.max_surface = (size_t)get_int(L, 2, "max_surface", 0, 0, 1 << 16) << 20;
    /* count_instructions = false: no count hook, so no instruction budget;
     * the time budget still holds. The bench measures the hook with it. */
    lua_getfield(L, 2, "count_instructions");
    req.scene.budget.uncounted = lua_type(L, -1) == LUA_TBOOLEAN && !lua_toboolean(L, -1);
    lua_pop(L, 1);
    req.echo = get_bool(L, 2, "echo");
    req.echo_to_stderr = get_bool(L, 2, "echo_to_stderr");
    req.timing = get_bool(L, 2, "timing");
    req.every = (int)get_int(L, 2, "every", 1, 1, MAX_FRAMES);
    /* handed = {first, last}: only frames first..last (0-based, as on_frame
     * numbers them) go to on_frame. */
    if (lua_getfield(L, 2, "handed") != LUA_TNIL) {
      luaL_checktype(L, -1, LUA_TTABLE);
      lua_Integer v[2];
      for (int k = 0; k < 2; k++) {
        lua_geti(L, -1, k + 1);
        int isnum;
        v[k] = lua_tointegerx(L, -1, &isnum);
        if (!isnum || v[k] < 0 || v[k] > MAX_FRAMES) luaL_error(L, "render: handed must be {first, last}, 0..%d", MAX_FRAMES);
        lua_pop(L, 1);
      }
      req.hand_first = (int)v[0];
      req.hand_last = (int)v[1];
    }
    lua_pop(L, 1);
    /* traced = k: with trace = true, the frame on_frame gets as index k is
     * the one traced, and carries frame:trace(), instead of the last. */
    if (lua_getfield(L, 2, "traced") != LUA_TNIL) {
      int isnum;
      lua_Integer k = lua_tointegerx(L, -1, &isnum);
      /* frames and every are read above (at least 1; frames grown to the path). */
      int hand_last = req.hand_last < 0 ? (req.frames - 1) / req.every : req.hand_last;
      if (!isnum || k < req.hand_first || k > hand_last || k * req.every >= req.frames)
        luaL_error(L, "render: traced must be the number of a frame handed to on_frame (%d..%d here)", req.hand_first,
                   hand_last);
      req.trace_handed = (int)k;
    }
    lua_pop(L, 1);
    req.scene.skip_depth = lua_getfield(L, 2, "read_depth") == LUA_TBOOLEAN && !lua_toboolean(L, -1);
    lua_pop(L, 1);
    int on_frame = lua_getfield(L, 2, "on_frame");
    lua_pop(L, 1);
    if (on_frame == LUA_TFUNCTION) {
      req.on_frame = call_on_frame;
      req.on_frame_ud = &sink;
    } else if (on_frame != LUA_TNIL) {
      return luaL_error(L, "render: on_frame must be a function(frame, index)");
    }
    if (req.trace_handed >= 0 && !req.on_frame) return luaL_error(L, "render: traced needs an on_frame to hand the frame to");
    if (lua_getfield(L, 2, "source") == LUA_TSTRING) req.text = lua_tolstring(L, -1, &req.text_len);
    lua_pop(L, 1);
  }
  /* Keep the inline source alive: opts is still on the stack. */
  RenderResult res;
  int r = render_run(&req, &res);
  if (r != 0) {
    lua_pushnil(L);
    push_script_error(L, &res.err);
    push_result_extras(L, &res);
    render_result_free(&res);
    return 3;
  }
  Frame *f = res.frame;
  res.frame = NULL;
  frame_push(L, f);
  push_result_extras(L, &res);
  lua_pushvalue(L, -1);
  lua_setiuservalue(L, -3, 1);  /* frame.warnings, frame.output ... */
  render_result_free(&res);
  lua_pushnil(L);
  lua_insert(L, -2);
  return 3;  /* frame, nil, extras */
}

static int l_load_png(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  int w, h;
  unsigned char *px;
  char err[512];
  if (image_read_png(path, &w, &h, &px, err, sizeof err)) {
    lua_pushnil(L);
    lua_pushstring(L, err);
    return 2;
  }
  Frame *f = calloc(1, sizeof *f);
  if (!f) {
    free(px);
    return luaL_error(L, "load_png: out of memory");
  }
  f->width = w;
  f->height = h;
  f->rgba = px;
  frame_push(L, f);
  return 1;
}

static int l_clock(lua_State *L)
{
  lua_pushnumber(L, monotonic_seconds());
  return 1;
}

static int l_watchdog(lua_State *L)
{
  sandbox_watchdog(lua_toboolean(L, 1));
  return 0;
}

static int l_backend(lua_State *L)
{
  lua_pushstring(L, surface_backend_name());
  return 1;
}

int luaopen_glsandbox(lua_State *L)
{
  static const luaL_Reg funcs[] = {
    {"render", l_render}, {"compare", l_compare}, {"triptych", l_triptych},
    {"load_png", l_load_png}, {"clock", l_clock}, {"backend", l_backend},
    {"watchdog", l_watchdog},
    {NULL, NULL}
  };
  frame_open(L);
  if (luaL_newmetatable(L, "glsandbox.Error")) {
    lua_pushcfunction(L, error_tostring);
    lua_setfield(L, -2, "__tostring");
  }
  lua_pop(L, 1);
  luaL_newlib(L, funcs);
  watch_open(L);
  isolate_open(L);
  backend_choice_open(L);
  worker_open(L);
  output_file_lua_open(L);
  gif_writer_lua_open(L);
  lua_pushinteger(L, DEFAULT_SIZE);
  lua_setfield(L, -2, "DEFAULT_SIZE");
  lua_pushinteger(L, RENDER_MAX_PATH);
  lua_setfield(L, -2, "RENDER_MAX_PATH");
  return 1;
}
