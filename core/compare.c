/* gs.compare(a, b, opts): the position-deviation compare the GL conformance
 * suites use. A pixel passes when every channel is within `threshold` of
 * the other image's pixel; failing that, when some pixel within `slack`
 * pixels of it in the other image is (so a 1-pixel shift of an edge between
 * two rasterisers is not a failure). Both directions are checked.
 *
 * opts: threshold (3 levels), slack (1 px), allowed (0.001: the fraction of
 * failing pixels that still passes), buffer ("color" | "stencil"),
 * stencil ("exact" | "mask": zero against non-zero, so another reference
 * value still passes), ignore_alpha (true), region {x0, y0, x1, y1},
 * within = FRAME with within_stencil = "nonzero" | "zero": only the pixels
 * where FRAME's stencil is (non-)zero, e.g. on or off a marked floor;
 * diff = "always" (default) | "failed": the diff frame only for a compare
 * that fails. */
#include "compare.h"
#include "frame.h"

#include <lauxlib.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  const Frame *a, *b;
  int threshold, slack, stencil_mask, channels;
  int use_stencil;
} Cmp;

static int pixel_close(const Cmp *c, const Frame *p, size_t i, const Frame *q, size_t j, int *diff)
{
  if (c->use_stencil) {
    int u = p->stencil[i], v = q->stencil[j];
    if (c->stencil_mask) { u = u != 0; v = v != 0; }
    *diff = abs(u - v);
    return u == v;
  }
  int worst = 0;
  for (int ch = 0; ch < c->channels; ch++) {
    int d = abs((int)p->rgba[i * 4 + ch] - (int)q->rgba[j * 4 + ch]);
    if (d > worst) worst = d;
  }
  *diff = worst;
  return worst <= c->threshold;
}

/* 0 = match, 1 = saved by the slack, 2 = fails. */
static int classify(const Cmp *c, const Frame *p, const Frame *q, int x, int y, int *diff)
{
  size_t i = (size_t)y * (size_t)p->width + (size_t)x;
  if (pixel_close(c, p, i, q, i, diff)) return 0;
  int d;
  for (int dy = -c->slack; dy <= c->slack; dy++)
    for (int dx = -c->slack; dx <= c->slack; dx++) {
      int nx = x + dx, ny = y + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= q->width || ny >= q->height) continue;
      if (pixel_close(c, p, i, q, (size_t)ny * (size_t)q->width + (size_t)nx, &d)) return 1;
    }
  return 2;
}

static int rows_equal(const Cmp *c, int y, int x0, int x1)
{
  size_t first = (size_t)y * (size_t)c->a->width + (size_t)x0, n = (size_t)(x1 - x0 + 1);
  if (c->use_stencil) return memcmp(c->a->stencil + first, c->b->stencil + first, n) == 0;
  return memcmp(c->a->rgba + first * 4, c->b->rgba + first * 4, n * 4) == 0;
}

/* A matching pixel in the diff: a faint grey of the first image, for context. */
static void grey_of(const Frame *a, Frame *diff, size_t i)
{
  const unsigned char *s = a->rgba + i * 4;
  unsigned char *p = diff->rgba + i * 4;
  p[0] = p[1] = p[2] = (unsigned char)(200 + ((int)s[0] + s[1] + s[2]) / 3 * 55 / 255);
  p[3] = 255;
}

/* A diff starts white: the pixels outside the region are left out too. */
static Frame *new_diff(int width, int height)
{
  Frame *d = frame_alloc(width, height, 0, 0);
  if (d) memset(d->rgba, 255, (size_t)width * (size_t)height * 4);
  return d;
}

static int left_out(const CompareOptions *o, size_t m)
{
  return o->mask && (o->mask->stencil[m] != 0) != o->mask_nonzero;
}

/* The diff of the pixels before (x, y) in the region, all of them matches
 * or left out: what a diff made only at the first pixel that isn't a
 * match must show for them. */
static void paint_before(const Frame *a, Frame *diff, const CompareOptions *o, int x0, int x1, int y0, int x, int y)
{
  for (int yy = y0; yy <= y; yy++)
    for (int xx = x0; xx <= (yy == y ? x - 1 : x1); xx++) {
      size_t m = (size_t)yy * (size_t)a->width + (size_t)xx;
      if (left_out(o, m)) memset(diff->rgba + m * 4, 255, 4);
      else grey_of(a, diff, m);
    }
}

static int pixels_equal(const Cmp *c, size_t i)
{
  if (c->use_stencil) return c->a->stencil[i] == c->b->stencil[i];
  return memcmp(c->a->rgba + i * 4, c->b->rgba + i * 4, 4) == 0;
}

CompareResult compare_frames(const Frame *a, const Frame *b, const CompareOptions *o, Frame **diff_io, int lazy)
{
  CompareResult r;
  memset(&r, 0, sizeof r);
  Cmp c = {a, b, o->threshold, o->slack, o->stencil_mask, o->ignore_alpha ? 3 : 4, o->use_stencil};
  Frame *diff = diff_io ? *diff_io : NULL;
  r.box[0] = a->width;
  r.box[1] = a->height;
  r.box[2] = r.box[3] = -1;
  int x0 = o->region[0], y0 = o->region[1];
  int x1 = o->region[2] < a->width ? o->region[2] : a->width - 1;
  int y1 = o->region[3] < a->height ? o->region[3] : a->height - 1;
  for (int y = y0; y <= y1; y++) {
    /* A row whose bytes are equal in both frames matches everywhere, within
     * any threshold and slack: most rows of most compares in grading, where
     * a correct submission renders the reference's pixels exactly. Only
     * its count (and the diff's grey) is left to do. */
    if (!o->mask && x0 <= x1 && rows_equal(&c, y, x0, x1)) {
      r.compared += x1 - x0 + 1;
      if (diff)
        for (int x = x0; x <= x1; x++) grey_of(a, diff, (size_t)y * (size_t)a->width + (size_t)x);
      continue;
    }
    for (int x = x0; x <= x1; x++) {
      size_t i = (size_t)y * (size_t)a->width + (size_t)x;
      if (left_out(o, i)) {
        if (diff) memset(diff->rgba + i * 4, 255, 4);  /* left out: white */
        continue;
      }
      r.compared++;
      /* Equal bytes: a match with no difference, whatever the options. */
      if (pixels_equal(&c, i)) {
        if (diff) grey_of(a, diff, i);
        continue;
      }
      int d1 = 0, d2 = 0;
      int k1 = classify(&c, a, b, x, y, &d1);
      /* The direct test is symmetric: only a pixel saved by the slack one way
       * needs the other way checked. */
      int k2 = k1 == 1 ? classify(&c, b, a, x, y, &d2) : k1;
      int k = k1 > k2 ? k1 : k2;
      int d = d1 > d2 ? d1 : d2;
      if (d > r.max_diff) r.max_diff = d;
      if (k == 1) r.slack_saved++;
      if (k == 2) {
        r.mismatched++;
        if (x < r.box[0]) r.box[0] = x;
        if (y < r.box[1]) r.box[1] = y;
        if (x > r.box[2]) r.box[2] = x;
        if (y > r.box[3]) r.box[3] = y;
      }
      /* A lazy diff is made at the first pixel that is not a plain match. */
      if (!diff && lazy && k != 0 && !r.out_of_memory) {
        diff = new_diff(a->width, a->height);
        if (diff) paint_before(a, diff, o, x0, x1, y0, x, y);
        else r.out_of_memory = 1;
      }
      if (diff) {
        unsigned char *p = diff->rgba + i * 4;
        if (k == 2) { p[0] = 255; p[1] = 0; p[2] = 0; }
        else if (k == 1) { p[0] = 255; p[1] = 220; p[2] = 0; }
        else grey_of(a, diff, i);
        p[3] = 255;
      }
    }
  }
  r.fraction = r.compared ? (double)r.mismatched / (double)r.compared : 0;
  r.passed = r.fraction <= o->allowed;
  if (diff_io) *diff_io = diff;
  return r;
}

void compare_options_default(CompareOptions *o)
{
  memset(o, 0, sizeof *o);
  o->threshold = 3;
  o->slack = 1;
  o->allowed = 0.001;
  o->ignore_alpha = 1;
  o->region[2] = o->region[3] = 1 << 30;
}

static int opt_int(lua_State *L, int t, const char *key, int def, int lo, int hi)
{
  int v = def;
  if (lua_getfield(L, t, key) != LUA_TNIL) {
    lua_Integer i = luaL_checkinteger(L, -1);
    if (i < lo || i > hi) luaL_error(L, "compare: %s must be in %d..%d", key, lo, hi);
    v = (int)i;
  }
  lua_pop(L, 1);
  return v;
}

int l_compare(lua_State *L)
{
  const Frame *a = frame_check(L, 1), *b = frame_check(L, 2);
  CompareOptions o;
  compare_options_default(&o);
  int diff_when_failed = 0;
  if (!lua_isnoneornil(L, 3)) {
    luaL_checktype(L, 3, LUA_TTABLE);
    o.threshold = opt_int(L, 3, "threshold", o.threshold, 0, 255);
    o.slack = opt_int(L, 3, "slack", o.slack, 0, 8);
    if (lua_getfield(L, 3, "allowed") != LUA_TNIL) {
      o.allowed = luaL_checknumber(L, -1);
      /* A fraction: below 0 (or NaN) no compare could pass, not even of equal frames. */
      if (!(o.allowed >= 0 && o.allowed <= 1))
        luaL_error(L, "compare: allowed is the fraction of pixels that may differ, in 0..1, got %f", o.allowed);
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "ignore_alpha") != LUA_TNIL) o.ignore_alpha = lua_toboolean(L, -1);
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "buffer") != LUA_TNIL) {
      const char *buf = luaL_checkstring(L, -1);
      if (strcmp(buf, "stencil") == 0) o.use_stencil = 1;
      else if (strcmp(buf, "color") != 0) luaL_error(L, "compare: buffer is 'color' or 'stencil', not '%s'", buf);
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "stencil") != LUA_TNIL) {
      const char *m = luaL_checkstring(L, -1);
      if (strcmp(m, "mask") == 0) o.stencil_mask = 1;
      else if (strcmp(m, "exact") != 0) luaL_error(L, "compare: stencil is 'exact' or 'mask', not '%s'", m);
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "region") == LUA_TTABLE) {
      for (int i = 0; i < 4; i++) {
        lua_geti(L, -1, i + 1);
        lua_Integer c = luaL_checkinteger(L, -1);
        o.region[i] = c < INT_MIN ? INT_MIN : c > INT_MAX ? INT_MAX : (int)c;  /* clamped below, not wrapped */
        lua_pop(L, 1);
      }
      if (o.region[0] < 0) o.region[0] = 0;
      if (o.region[1] < 0) o.region[1] = 0;
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "within") != LUA_TNIL) {
      o.mask = frame_check(L, -1);
      o.mask_nonzero = 1;
      if (!o.mask->stencil)
        luaL_error(L, "compare: within needs a frame with a stencil buffer (GLUT_STENCIL)");
      if (o.mask->width != a->width || o.mask->height != a->height)
        luaL_error(L, "compare: within is %dx%d, the frames %dx%d", o.mask->width, o.mask->height, a->width, a->height);
    }
    lua_pop(L, 1);  /* the frame stays referenced by opts */
    if (lua_getfield(L, 3, "within_stencil") != LUA_TNIL) {
      const char *m = luaL_checkstring(L, -1);
      if (strcmp(m, "zero") == 0) o.mask_nonzero = 0;
      else if (strcmp(m, "nonzero") != 0) luaL_error(L, "compare: within_stencil is 'nonzero' or 'zero', not '%s'", m);
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "diff") != LUA_TNIL) {
      const char *m = luaL_checkstring(L, -1);
      if (strcmp(m, "failed") == 0) diff_when_failed = 1;
      else if (strcmp(m, "always") != 0) luaL_error(L, "compare: diff is 'always' or 'failed', not '%s'", m);
    }
    lua_pop(L, 1);
  }
  if (a->width != b->width || a->height != b->height)
    return luaL_error(L, "compare: the frames differ in size (%dx%d against %dx%d)", a->width, a->height, b->width, b->height);
  if (o.use_stencil && (!a->stencil || !b->stencil))
    return luaL_error(L, "compare: buffer 'stencil' needs both frames to have a stencil buffer (GLUT_STENCIL)");
  /* diff = "failed": a passing compare (most of them, in grading) neither
   * allocates nor paints a diff; a failing one makes it at its first pixel
   * that is not a plain match. */
  Frame *diff = NULL;
  if (!diff_when_failed) {
    diff = new_diff(a->width, a->height);
    if (!diff) return luaL_error(L, "compare: out of memory");
  }
  CompareResult r = compare_frames(a, b, &o, &diff, diff_when_failed);
  if (r.out_of_memory && !r.passed) return luaL_error(L, "compare: out of memory");
  if (diff && diff_when_failed && r.passed) {
    frame_free(diff);
    diff = NULL;
  }
  lua_createtable(L, 0, 8);
  lua_pushboolean(L, r.passed);
  lua_setfield(L, -2, "passed");
  lua_pushinteger(L, r.mismatched);
  lua_setfield(L, -2, "mismatched");
  lua_pushinteger(L, r.slack_saved);
  lua_setfield(L, -2, "slack_saved");
  lua_pushinteger(L, r.compared);
  lua_setfield(L, -2, "compared");
  lua_pushnumber(L, r.fraction);
  lua_setfield(L, -2, "fraction");
  lua_pushinteger(L, r.max_diff);
  lua_setfield(L, -2, "max_diff");
  if (r.mismatched) {
    lua_createtable(L, 4, 0);
    for (int i = 0; i < 4; i++) {
      lua_pushinteger(L, r.box[i]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "box");
  }
  if (diff) {
    frame_push(L, diff);
    lua_setfield(L, -2, "diff");
  }
  return 1;
}

/* gs.triptych(a, b, diff): the three side by side, for feedback. */
int l_triptych(lua_State *L)
{
  const Frame *f[3] = {frame_check(L, 1), frame_check(L, 2), frame_check(L, 3)};
  int w = f[0]->width, h = f[0]->height, gap = 4;
  for (int i = 1; i < 3; i++)
    if (f[i]->width != w || f[i]->height != h) return luaL_error(L, "triptych: the frames differ in size");
  Frame *t = frame_alloc(3 * w + 2 * gap, h, 0, 0);
  if (!t) return luaL_error(L, "triptych: out of memory");
  memset(t->rgba, 255, (size_t)t->width * (size_t)h * 4);
  for (int i = 0; i < 3; i++)
    for (int y = 0; y < h; y++)
      memcpy(t->rgba + ((size_t)y * (size_t)t->width + (size_t)(i * (w + gap))) * 4,
             f[i]->rgba + (size_t)y * (size_t)w * 4, (size_t)w * 4);
  frame_push(L, t);
  return 1;
}
