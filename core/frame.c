/* The Frame userdata: pixel, stencil and depth probes, region queries,
 * saving and the trace as Lua tables. */
#include "frame.h"
#include "image.h"
#include "../bindings/enums.h"

#include <lauxlib.h>
#include <limits.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

Frame *frame_alloc(int width, int height, int with_depth, int with_stencil)
{
  Frame *f = calloc(1, sizeof *f);
  if (!f) return NULL;
  size_t px = (size_t)width * (size_t)height;
  f->width = width;
  f->height = height;
  f->depth_clear = 1.0f;
  f->rgba = malloc(px * 4);
  if (with_depth) f->depth = malloc(px * sizeof(float));
  if (with_stencil) f->stencil = malloc(px);
  if (!f->rgba || (with_depth && !f->depth) || (with_stencil && !f->stencil)) {
    frame_free(f);
    return NULL;
  }
  return f;
}

void frame_free(Frame *f)
{
  if (!f) return;
  free(f->rgba);
  free(f->depth);
  free(f->stencil);
  trace_free(f->trace);
  free(f);
}

Frame *frame_downsample(const Frame *f, int n)
{
  int w = f->width / n, h = f->height / n;
  Frame *d = frame_alloc(w, h, f->depth != NULL, f->stencil != NULL);
  if (!d) return NULL;
  d->depth_bits = f->depth_bits;
  d->stencil_bits = f->stencil_bits;
  d->depth_clear = f->depth_clear;
  double inv = 1.0 / (n * n);
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      double sum[4] = {0, 0, 0, 0}, dsum = 0;
      for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
          size_t k = (size_t)(y * n + j) * (size_t)f->width + (size_t)(x * n + i);
          for (int c = 0; c < 4; c++) sum[c] += f->rgba[k * 4 + c];
          if (f->depth) dsum += f->depth[k];
        }
      size_t o = (size_t)y * (size_t)w + (size_t)x;
      for (int c = 0; c < 4; c++) d->rgba[o * 4 + c] = (unsigned char)lrint(sum[c] * inv);
      if (f->depth) d->depth[o] = (float)(dsum * inv);
      /* Stencil values are labels, not intensities: keep the centre sample. */
      if (f->stencil) d->stencil[o] = f->stencil[(size_t)(y * n + n / 2) * (size_t)f->width + (size_t)(x * n + n / 2)];
    }
  return d;
}

/* {====== userdata */

typedef struct {
  Frame *f;
} FrameBox;

static size_t frame_bytes(const Frame *f)
{
  size_t px = (size_t)f->width * (size_t)f->height;
  return px * 4 + (f->depth ? px * sizeof(float) : 0) + (f->stencil ? px : 0);
}

void frame_push(lua_State *L, Frame *f)
{
  FrameBox *box = lua_newuserdatauv(L, sizeof *box, 1);
  box->f = f;
  luaL_setmetatable(L, FRAME_MT);
  /* The pixels live in C memory the collector doesn't count, behind a
   * userdata of a few bytes: without this, a loop that renders frame after
   * frame (watch at 2048x2048: 36 MiB each) holds them all until the Lua
   * heap itself grows enough to start a cycle. Charging the collector for
   * them, as if they were Lua allocations, makes it finish its cycle now,
   * so the frames nothing refers to any more are freed as the next comes. */
  size_t kib = frame_bytes(f) >> 10;
  lua_gc(L, LUA_GCSTEP, kib > INT_MAX ? INT_MAX : (int)kib);
}

Frame *frame_check(lua_State *L, int arg)
{
  FrameBox *box = luaL_checkudata(L, arg, FRAME_MT);
  if (!box->f) luaL_error(L, "the frame was freed (frame:free()); render again for a new one");
  return box->f;
}

static int frame_gc(lua_State *L)
{
  FrameBox *box = luaL_checkudata(L, 1, FRAME_MT);
  frame_free(box->f);
  box->f = NULL;
  return 0;
}

/* frame:free(): gives the pixels back now, for a loop that is done with
 * the frame; any later use of it raises "the frame was freed". */
static int frame_free_method(lua_State *L)
{
  FrameBox *box = luaL_checkudata(L, 1, FRAME_MT);
  frame_free(box->f);
  box->f = NULL;
  return 0;
}

static size_t check_xy(lua_State *L, const Frame *f)
{
  lua_Integer x = luaL_checkinteger(L, 2), y = luaL_checkinteger(L, 3);
  if (x < 0 || y < 0 || x >= f->width || y >= f->height)
    luaL_error(L, "pixel (%I, %I) is outside the %dx%d frame (x in 0..%d, y in 0..%d, y = 0 is the bottom row)",
               x, y, f->width, f->height, f->width - 1, f->height - 1);
  return (size_t)y * (size_t)f->width + (size_t)x;
}

static int frame_pixel(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  size_t k = check_xy(L, f) * 4;
  for (int c = 0; c < 4; c++) lua_pushinteger(L, f->rgba[k + c]);
  return 4;
}

static int frame_stencil(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  if (!f->stencil) return luaL_error(L, "this frame has no stencil buffer: the script's glutInitDisplayMode lacks GLUT_STENCIL");
  lua_pushinteger(L, f->stencil[check_xy(L, f)]);
  return 1;
}

static int frame_depth(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  if (!f->depth && f->depth_bits > 0)
    return luaL_error(L, "this frame was read back without its depth buffer: render it with read_depth = true");
  if (!f->depth) return luaL_error(L, "this frame has no depth buffer: the script's glutInitDisplayMode lacks GLUT_DEPTH");
  lua_pushnumber(L, f->depth[check_xy(L, f)]);
  return 1;
}

/* frame:count(query) -> n, {x0, y0, x1, y1} or nil
 * query.color = {r, g, b[, a]} with query.tolerance (default 3) per channel,
 * or query.stencil = v (exact), or query.nonzero_stencil = true, or
 * query.where = function(r, g, b, a, x, y) -> boolean; query.region =
 * {x0, y0, x1, y1} (inclusive) limits the search. */
static int frame_count(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  int x0 = 0, y0 = 0, x1 = f->width - 1, y1 = f->height - 1;
  if (lua_getfield(L, 2, "region") == LUA_TTABLE) {
    int *v[4] = {&x0, &y0, &x1, &y1};
    for (int i = 0; i < 4; i++) {
      lua_geti(L, -1, i + 1);
      lua_Integer c = luaL_checkinteger(L, -1);
      *v[i] = c < INT_MIN ? INT_MIN : c > INT_MAX ? INT_MAX : (int)c;  /* clamped below, not wrapped */
      lua_pop(L, 1);
    }
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 >= f->width) x1 = f->width - 1;
    if (y1 >= f->height) y1 = f->height - 1;
  }
  lua_pop(L, 1);
  int mode = 0, want[4] = {0, 0, 0, -1};
  lua_Integer tol = 3, stencil_value = 0;
  if (lua_getfield(L, 2, "color") == LUA_TTABLE) {
    mode = 1;
    lua_Integer n = luaL_len(L, -1);
    if (n < 3 || n > 4) return luaL_error(L, "count: color is {r, g, b} or {r, g, b, a} in 0..255");
    for (int i = 0; i < n; i++) {
      lua_geti(L, -1, i + 1);
      want[i] = (int)luaL_checkinteger(L, -1);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  if (lua_getfield(L, 2, "tolerance") != LUA_TNIL) tol = luaL_checkinteger(L, -1);
  lua_pop(L, 1);
  if (lua_getfield(L, 2, "stencil") != LUA_TNIL) {
    mode = 2;
    stencil_value = luaL_checkinteger(L, -1);
  }
  lua_pop(L, 1);
  if (lua_getfield(L, 2, "nonzero_stencil") != LUA_TNIL && lua_toboolean(L, -1)) mode = 3;
  lua_pop(L, 1);
  int where = lua_getfield(L, 2, "where") == LUA_TFUNCTION;
  if (where) mode = 4;
  else lua_pop(L, 1);
  if (mode == 0) return luaL_error(L, "count: give color = {r, g, b}, stencil = v, nonzero_stencil = true or where = function");
  if ((mode == 2 || mode == 3) && !f->stencil) return luaL_error(L, "count: this frame has no stencil buffer");
  long n = 0;
  int bx0 = f->width, by0 = f->height, bx1 = -1, by1 = -1;
  for (int y = y0; y <= y1; y++)
    for (int x = x0; x <= x1; x++) {
      size_t k = (size_t)y * (size_t)f->width + (size_t)x;
      const unsigned char *p = f->rgba + k * 4;
      int hit;
      if (mode == 1) {
        hit = 1;
        for (int c = 0; c < 4 && hit; c++)
          if (want[c] >= 0 && labs((long)p[c] - want[c]) > tol) hit = 0;
      } else if (mode == 2) {
        hit = f->stencil[k] == stencil_value;
      } else if (mode == 3) {
        hit = f->stencil[k] != 0;
      } else {
        lua_pushvalue(L, -1);
        for (int c = 0; c < 4; c++) lua_pushinteger(L, p[c]);
        lua_pushinteger(L, x);
        lua_pushinteger(L, y);
        lua_call(L, 6, 1);
        hit = lua_toboolean(L, -1);
        lua_pop(L, 1);
        /* The callback can reach the frame's __gc through getmetatable. */
        f = frame_check(L, 1);
      }
      if (!hit) continue;
      n++;
      if (x < bx0) bx0 = x;
      if (y < by0) by0 = y;
      if (x > bx1) bx1 = x;
      if (y > by1) by1 = y;
    }
  lua_pushinteger(L, n);
  if (n == 0) {
    lua_pushnil(L);
    return 2;
  }
  lua_createtable(L, 4, 0);
  int b[4] = {bx0, by0, bx1, by1};
  for (int i = 0; i < 4; i++) {
    lua_pushinteger(L, b[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 2;
}

static int frame_save(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  const char *path = luaL_checkstring(L, 2);
  static const char *const buffers[] = {"color", "depth", "stencil", NULL};
  int which = luaL_checkoption(L, 3, "color", buffers);
  char err[512];
  int r;
  size_t px = (size_t)f->width * (size_t)f->height;
  if (which == 0) {
    r = image_write_png(path, f->width, f->height, IMAGE_RGBA8, f->rgba, err, sizeof err);
  } else if (which == 2) {
    if (!f->stencil) return luaL_error(L, "save: this frame has no stencil buffer (add GLUT_STENCIL)");
    r = image_write_png(path, f->width, f->height, IMAGE_GRAY8, f->stencil, err, sizeof err);
  } else {
    if (!f->depth && f->depth_bits > 0)
      return luaL_error(L, "save: this frame was read back without its depth buffer (render with read_depth = true)");
    if (!f->depth) return luaL_error(L, "save: this frame has no depth buffer (add GLUT_DEPTH)");
    unsigned short *d = malloc(px * sizeof *d);
    if (!d) return luaL_error(L, "save: out of memory");
    for (size_t i = 0; i < px; i++) d[i] = (unsigned short)lrint(f->depth[i] * 65535.0);
    r = image_write_png(path, f->width, f->height, IMAGE_GRAY16, d, err, sizeof err);
    free(d);
  }
  if (r) return luaL_error(L, "%s", err);
  lua_pushboolean(L, 1);
  return 1;
}

static void set_enum(lua_State *L, const char *key, GLint v)
{
  const char *name = enum_name(v, K_FUNC | K_STENCIL_OP | K_BLEND_FACTOR | K_FACE | K_WINDING | K_MATRIX_MODE);
  if (name) lua_pushstring(L, name);
  else lua_pushinteger(L, v);
  lua_setfield(L, -2, key);
}

static void set_bool(lua_State *L, const char *key, GLboolean v)
{
  lua_pushboolean(L, v);
  lua_setfield(L, -2, key);
}

static void set_floats(lua_State *L, const char *key, const GLfloat *v, int n)
{
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, key);
}

/* A texture filter or wrap mode by its name. */
static void set_texture_enum(lua_State *L, const char *key, GLint v)
{
  static const struct { GLint value; const char *name; } names[] = {
    {GL_NEAREST, "GL_NEAREST"}, {GL_LINEAR, "GL_LINEAR"},
    {GL_NEAREST_MIPMAP_NEAREST, "GL_NEAREST_MIPMAP_NEAREST"}, {GL_LINEAR_MIPMAP_NEAREST, "GL_LINEAR_MIPMAP_NEAREST"},
    {GL_NEAREST_MIPMAP_LINEAR, "GL_NEAREST_MIPMAP_LINEAR"}, {GL_LINEAR_MIPMAP_LINEAR, "GL_LINEAR_MIPMAP_LINEAR"},
    {GL_REPEAT, "GL_REPEAT"}, {GL_CLAMP, "GL_CLAMP"}, {GL_CLAMP_TO_EDGE, "GL_CLAMP_TO_EDGE"},
    {GL_CLAMP_TO_BORDER, "GL_CLAMP_TO_BORDER"}, {GL_MIRRORED_REPEAT, "GL_MIRRORED_REPEAT"},
  };
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    if (names[i].value == v) {
      lua_pushstring(L, names[i].name);
      lua_setfield(L, -2, key);
      return;
    }
  }
  lua_pushinteger(L, v);
  lua_setfield(L, -2, key);
}

/* A fog, render or texture environment mode by its name. */
static void set_named(lua_State *L, const char *key, GLint v)
{
  static const struct { GLint value; const char *name; } names[] = {
    {GL_LINEAR, "GL_LINEAR"}, {GL_EXP, "GL_EXP"}, {GL_EXP2, "GL_EXP2"},
    {GL_RENDER, "GL_RENDER"}, {GL_SELECT, "GL_SELECT"}, {GL_FEEDBACK, "GL_FEEDBACK"},
    {GL_MODULATE, "GL_MODULATE"}, {GL_DECAL, "GL_DECAL"}, {GL_BLEND, "GL_BLEND"},
    {GL_REPLACE, "GL_REPLACE"}, {GL_ADD, "GL_ADD"}, {GL_COMBINE, "GL_COMBINE"},
  };
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    if (names[i].value == v) {
      lua_pushstring(L, names[i].name);
      lua_setfield(L, -2, key);
      return;
    }
  }
  lua_pushinteger(L, v);
  lua_setfield(L, -2, key);
}

/* texture_units.GL_TEXTUREi for each unit with a target enabled: that
 * target (GL_TEXTURE_2D = true ...), its binding by its glGet name, the
 * unit's GL_TEXTURE_ENV_MODE and the texture's filters, wraps and size. */
static void push_texture_units(lua_State *L, const TraceState *s)
{
  static const struct { GLenum target; const char *name, *binding; } targets[] = {
    {GL_TEXTURE_1D, "GL_TEXTURE_1D", "GL_TEXTURE_BINDING_1D"},
    {GL_TEXTURE_2D, "GL_TEXTURE_2D", "GL_TEXTURE_BINDING_2D"},
    {GL_TEXTURE_3D, "GL_TEXTURE_3D", "GL_TEXTURE_BINDING_3D"},
    {GL_TEXTURE_CUBE_MAP, "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_BINDING_CUBE_MAP"},
  };
  lua_createtable(L, 0, 1);
  for (int i = 0; i < s->texture_units; i++) {
    const TraceUnit *u = &s->unit[i];
    for (size_t k = 0; k < sizeof targets / sizeof targets[0]; k++) {
      if (targets[k].target != u->target) continue;
      lua_createtable(L, 0, 10);
      set_bool(L, targets[k].name, GL_TRUE);
      lua_pushinteger(L, u->binding);
      lua_setfield(L, -2, targets[k].binding);
      set_named(L, "GL_TEXTURE_ENV_MODE", u->env_mode);
      set_texture_enum(L, "GL_TEXTURE_MIN_FILTER", u->min_filter);
      set_texture_enum(L, "GL_TEXTURE_MAG_FILTER", u->mag_filter);
      set_texture_enum(L, "GL_TEXTURE_WRAP_S", u->wrap_s);
      set_texture_enum(L, "GL_TEXTURE_WRAP_T", u->wrap_t);
      lua_pushinteger(L, u->width);
      lua_setfield(L, -2, "GL_TEXTURE_WIDTH");
      lua_pushinteger(L, u->height);
      lua_setfield(L, -2, "GL_TEXTURE_HEIGHT");
      set_bool(L, "mipmapped", (GLboolean)u->mipmapped);
      char name[24];
      snprintf(name, sizeof name, "GL_TEXTURE%d", i);
      lua_setfield(L, -2, name);
    }
  }
  lua_setfield(L, -2, "texture_units");
}

/* The state of one draw keyed by glGet names, enums as their names. */
static void push_state(lua_State *L, const TraceState *s)
{
  lua_createtable(L, 0, 80);
  set_bool(L, "GL_STENCIL_TEST", s->stencil_test);
  set_enum(L, "GL_STENCIL_FUNC", s->stencil_func);
  lua_pushinteger(L, s->stencil_ref);
  lua_setfield(L, -2, "GL_STENCIL_REF");
  lua_pushinteger(L, (lua_Integer)(GLuint)s->stencil_value_mask);
  lua_setfield(L, -2, "GL_STENCIL_VALUE_MASK");
  lua_pushinteger(L, (lua_Integer)(GLuint)s->stencil_writemask);
  lua_setfield(L, -2, "GL_STENCIL_WRITEMASK");
  set_enum(L, "GL_STENCIL_FAIL", s->stencil_fail);
  set_enum(L, "GL_STENCIL_PASS_DEPTH_FAIL", s->stencil_pass_depth_fail);
  set_enum(L, "GL_STENCIL_PASS_DEPTH_PASS", s->stencil_pass_depth_pass);
  lua_createtable(L, 4, 0);
  for (int i = 0; i < 4; i++) {
    lua_pushboolean(L, s->color_writemask[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "GL_COLOR_WRITEMASK");
  set_bool(L, "GL_DEPTH_TEST", s->depth_test);
  set_bool(L, "GL_DEPTH_WRITEMASK", s->depth_writemask);
  set_enum(L, "GL_DEPTH_FUNC", s->depth_func);
  set_bool(L, "GL_CULL_FACE", s->cull_face);
  set_enum(L, "GL_CULL_FACE_MODE", s->cull_face_mode);
  set_enum(L, "GL_FRONT_FACE", s->front_face);
  set_bool(L, "GL_BLEND", s->blend);
  set_enum(L, "GL_BLEND_SRC", s->blend_src);
  set_enum(L, "GL_BLEND_DST", s->blend_dst);
  set_enum(L, "GL_MATRIX_MODE", s->matrix_mode);
  set_bool(L, "GL_LIGHTING", s->lighting);
  set_floats(L, "GL_CURRENT_COLOR", s->current_color, 4);
  set_floats(L, "GL_MODELVIEW_MATRIX", s->modelview, 16);
  set_floats(L, "GL_PROJECTION_MATRIX", s->projection, 16);
  set_bool(L, "GL_NORMALIZE", s->normalize);
  set_bool(L, "GL_RESCALE_NORMAL", s->rescale_normal);
  set_bool(L, "GL_COLOR_MATERIAL", s->color_material);
  set_bool(L, "GL_POLYGON_OFFSET_FILL", s->polygon_offset_fill);
  set_bool(L, "GL_TEXTURE_2D", s->texture_2d);
  lua_pushstring(L, s->shade_model == GL_FLAT ? "GL_FLAT" : "GL_SMOOTH");
  lua_setfield(L, -2, "GL_SHADE_MODEL");
  lua_pushnumber(L, s->polygon_offset_factor);
  lua_setfield(L, -2, "GL_POLYGON_OFFSET_FACTOR");
  lua_pushnumber(L, s->polygon_offset_units);
  lua_setfield(L, -2, "GL_POLYGON_OFFSET_UNITS");
  /* GL_LIGHT0..7 as glIsEnabled names them; their positions, which glGet
   * has no name for, as lights[1..8].position (eye coordinates). */
  lua_createtable(L, 8, 0);
  for (int i = 0; i < 8; i++) {
    char name[16];
    snprintf(name, sizeof name, "GL_LIGHT%d", i);
    lua_pushboolean(L, s->light_enabled[i]);
    lua_setfield(L, -3, name);
    lua_createtable(L, 0, 2);
    lua_pushboolean(L, s->light_enabled[i]);
    lua_setfield(L, -2, "enabled");
    set_floats(L, "position", s->light_position[i], 4);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "lights");
  lua_pushinteger(L, s->texture_binding);
  lua_setfield(L, -2, "GL_TEXTURE_BINDING_2D");
  set_texture_enum(L, "GL_TEXTURE_MIN_FILTER", s->min_filter);
  set_texture_enum(L, "GL_TEXTURE_MAG_FILTER", s->mag_filter);
  set_texture_enum(L, "GL_TEXTURE_WRAP_S", s->wrap_s);
  set_texture_enum(L, "GL_TEXTURE_WRAP_T", s->wrap_t);
  lua_pushinteger(L, s->texture_width);
  lua_setfield(L, -2, "GL_TEXTURE_WIDTH");
  lua_pushinteger(L, s->texture_height);
  lua_setfield(L, -2, "GL_TEXTURE_HEIGHT");
  set_bool(L, "mipmapped", (GLboolean)s->mipmapped);
  set_bool(L, "GL_FOG", s->fog);
  set_named(L, "GL_FOG_MODE", s->fog_mode);
  lua_pushnumber(L, s->fog_density);
  lua_setfield(L, -2, "GL_FOG_DENSITY");
  lua_pushnumber(L, s->fog_start);
  lua_setfield(L, -2, "GL_FOG_START");
  lua_pushnumber(L, s->fog_end);
  lua_setfield(L, -2, "GL_FOG_END");
  set_floats(L, "GL_FOG_COLOR", s->fog_color, 4);
  /* GL_CLIP_PLANE0.. as glIsEnabled names them; the enabled ones'
   * equations, which glGet has no name for, as clip_planes[1..]. */
  lua_createtable(L, s->max_clip_planes, 0);
  for (int i = 0; i < s->max_clip_planes; i++) {
    char name[24];
    snprintf(name, sizeof name, "GL_CLIP_PLANE%d", i);
    lua_pushboolean(L, s->clip_plane_enabled[i]);
    lua_setfield(L, -3, name);
    lua_createtable(L, 0, 2);
    lua_pushboolean(L, s->clip_plane_enabled[i]);
    lua_setfield(L, -2, "enabled");
    if (s->clip_plane_enabled[i]) {
      lua_createtable(L, 4, 0);
      for (int j = 0; j < 4; j++) {
        lua_pushnumber(L, s->clip_plane[i][j]);
        lua_rawseti(L, -2, j + 1);
      }
      lua_setfield(L, -2, "equation");
    }
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "clip_planes");
  set_bool(L, "GL_LINE_STIPPLE", s->line_stipple);
  lua_pushinteger(L, s->line_stipple_pattern & 0xFFFF);
  lua_setfield(L, -2, "GL_LINE_STIPPLE_PATTERN");
  lua_pushinteger(L, s->line_stipple_repeat);
  lua_setfield(L, -2, "GL_LINE_STIPPLE_REPEAT");
  set_bool(L, "GL_POLYGON_STIPPLE", s->polygon_stipple);
  set_bool(L, "GL_POINT_SMOOTH", s->point_smooth);
  set_bool(L, "GL_LINE_SMOOTH", s->line_smooth);
  lua_pushnumber(L, s->point_size);
  lua_setfield(L, -2, "GL_POINT_SIZE");
  lua_pushnumber(L, s->line_width);
  lua_setfield(L, -2, "GL_LINE_WIDTH");
  set_named(L, "GL_RENDER_MODE", s->render_mode);
  push_texture_units(L, s);
}

static const struct { GLbitfield bit; const char *name; } CLEAR_BITS[] = {
  {GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"}, {GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"},
  {GL_STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT"}, {GL_ACCUM_BUFFER_BIT, "GL_ACCUM_BUFFER_BIT"},
};

/* trace.clears: each glClear of the frame, {line, lines, source, bits =
 * {GL_..._BUFFER_BIT = true}, draws_before, and the write masks in force}. */
static void push_clears(lua_State *L, const Trace *t)
{
  lua_createtable(L, t->nclears, 0);
  for (int i = 0; i < t->nclears; i++) {
    const TraceClear *c = &t->clears[i];
    lua_createtable(L, 0, 8);
    lua_pushstring(L, t->nsources ? t->sources[c->source] : "?");
    lua_setfield(L, -2, "source");
    lua_pushinteger(L, c->nlines ? c->lines[0] : 0);
    lua_setfield(L, -2, "line");
    lua_createtable(L, c->nlines, 0);
    for (int j = 0; j < c->nlines; j++) {
      lua_pushinteger(L, c->lines[j]);
      lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "lines");
    lua_newtable(L);
    for (size_t k = 0; k < sizeof CLEAR_BITS / sizeof CLEAR_BITS[0]; k++) {
      if (!(c->bits & CLEAR_BITS[k].bit)) continue;
      lua_pushboolean(L, 1);
      lua_setfield(L, -2, CLEAR_BITS[k].name);
    }
    lua_setfield(L, -2, "bits");
    lua_pushinteger(L, (lua_Integer)c->draws_before);
    lua_setfield(L, -2, "draws_before");
    lua_createtable(L, 4, 0);
    for (int j = 0; j < 4; j++) {
      lua_pushboolean(L, c->color_writemask[j]);
      lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "GL_COLOR_WRITEMASK");
    lua_pushboolean(L, c->depth_writemask);
    lua_setfield(L, -2, "GL_DEPTH_WRITEMASK");
    lua_pushinteger(L, (lua_Integer)(GLuint)c->stencil_writemask);
    lua_setfield(L, -2, "GL_STENCIL_WRITEMASK");
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "clears");
  lua_pushboolean(L, t->clears_truncated);
  lua_setfield(L, -2, "clears_truncated");
}

void trace_push(lua_State *L, const Trace *t)
{
  lua_createtable(L, 0, 2);
  lua_createtable(L, (int)t->count, 0);
  for (size_t i = 0; i < t->count; i++) {
    const TraceDraw *d = &t->draws[i];
    lua_createtable(L, 0, 10);
    lua_pushinteger(L, (lua_Integer)i + 1);
    lua_setfield(L, -2, "index");
    lua_pushstring(L, t->nsources ? t->sources[d->source] : "?");
    lua_setfield(L, -2, "source");
    lua_pushinteger(L, d->nlines ? d->lines[0] : 0);
    lua_setfield(L, -2, "line");
    lua_createtable(L, d->nlines, 0);
    for (int j = 0; j < d->nlines; j++) {
      lua_pushinteger(L, d->lines[j]);
      lua_rawseti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "lines");
    lua_pushstring(L, d->call);
    lua_setfield(L, -2, "call");
    if (d->primitive || strcmp(d->call, "glBegin") == 0) {
      const char *p = enum_name(d->primitive, K_PRIMITIVE);
      lua_pushstring(L, p ? p : "?");
      lua_setfield(L, -2, "primitive");
    }
    push_state(L, &d->state);
    lua_setfield(L, -2, "state");
    lua_pushnumber(L, trace_det3(d->state.modelview));
    lua_setfield(L, -2, "modelview_determinant");
    lua_pushinteger(L, d->changed_color);
    lua_setfield(L, -2, "changed_color");
    lua_pushinteger(L, d->changed_stencil);
    lua_setfield(L, -2, "changed_stencil");
    if (d->vertices > 0) set_floats(L, "bounds", d->bounds, 6);  /* object space: min xyz, max xyz */
    lua_pushinteger(L, d->vertices);
    lua_setfield(L, -2, "vertices");
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  lua_setfield(L, -2, "draws");
  lua_pushboolean(L, t->truncated);
  lua_setfield(L, -2, "truncated");
  push_clears(L, t);
}

static int frame_trace(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  if (!f->trace) return luaL_error(L, "trace: render with {trace = true} (or --trace) to record one");
  trace_push(L, f->trace);
  return 1;
}

static int frame_index(lua_State *L)
{
  const char *key = luaL_checkstring(L, 2);
  /* free stays callable on a freed frame: freeing twice is harmless. */
  if (strcmp(key, "free") == 0) {
    luaL_checkudata(L, 1, FRAME_MT);
    lua_pushcfunction(L, frame_free_method);
    return 1;
  }
  Frame *f = frame_check(L, 1);
  if (strcmp(key, "width") == 0) lua_pushinteger(L, f->width);
  else if (strcmp(key, "height") == 0) lua_pushinteger(L, f->height);
  else if (strcmp(key, "stencil_bits") == 0) lua_pushinteger(L, f->stencil_bits);
  else if (strcmp(key, "depth_bits") == 0) lua_pushinteger(L, f->depth_bits);
  else if (strcmp(key, "warnings") == 0 || strcmp(key, "output") == 0 || strcmp(key, "seconds") == 0 ||
           strcmp(key, "files") == 0) {
    if (lua_getiuservalue(L, 1, 1) == LUA_TTABLE) lua_getfield(L, -1, key);
    else lua_pushnil(L);
  } else {
    luaL_getmetafield(L, 1, "methods");
    lua_getfield(L, -1, key);
  }
  return 1;
}

static int frame_tostring(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  lua_pushfstring(L, "frame %dx%d (depth %d bits, stencil %d bits)", f->width, f->height, f->depth_bits, f->stencil_bits);
  return 1;
}

/* }====== */

void frame_open(lua_State *L)
{
  static const luaL_Reg methods[] = {
    {"pixel", frame_pixel}, {"stencil", frame_stencil}, {"depth", frame_depth},
    {"count", frame_count}, {"save", frame_save}, {"trace", frame_trace},
    {"save_view", frame_save_view}, {"free", frame_free_method},
    {NULL, NULL}
  };
  if (luaL_newmetatable(L, FRAME_MT)) {
    lua_pushcfunction(L, frame_gc);
    lua_setfield(L, -2, "__gc");
    lua_pushcfunction(L, frame_index);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, frame_tostring);
    lua_setfield(L, -2, "__tostring");
    luaL_newlib(L, methods);
    lua_setfield(L, -2, "methods");
  }
  lua_pop(L, 1);
}
