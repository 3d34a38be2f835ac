/* frame:save_view: a frame's stencil or depth buffer as the window shows it
 * (false colour and legend), or the three buffers side by side, labelled. */
#include "frame.h"

#include "buffer_views.h"
#include "image.h"

#include <lauxlib.h>
#include <stdlib.h>
#include <string.h>

#define STRIP_GAP 4

static void paint_missing(unsigned char *rgba, int w, int h, const char *what, const char *flag)
{
  memset(rgba, 0, (size_t)w * (size_t)h * 4);
  for (size_t i = 0; i < (size_t)w * (size_t)h; i++) rgba[i * 4 + 3] = 255;
  char a[64], b[96];
  snprintf(a, sizeof a, "no %s buffer", what);
  snprintf(b, sizeof b, "add %s to glutInitDisplayMode", flag);
  const char *lines[2] = {a, b};
  paint_text_box(rgba, w, h, lines, 2, 0);
}

static void paint_stencil(const Frame *f, unsigned char *rgba)
{
  long count[256];
  stencil_histogram(f->stencil, (size_t)f->width * (size_t)f->height, count);
  paint_stencil_view(rgba, f->width, f->height, f->stencil, count);
}

static void paint_depth(const Frame *f, unsigned char *rgba)
{
  DepthRange r = depth_range(f->depth, (size_t)f->width * (size_t)f->height, f->depth_clear);
  paint_depth_view(rgba, f->width, f->height, f->depth, &r);
}

static void paint_panel(const Frame *f, int which, unsigned char *rgba)
{
  size_t px = (size_t)f->width * (size_t)f->height;
  if (which == 0) {
    memcpy(rgba, f->rgba, px * 4);
    /* A picture for people: what the scene's alpha holds is not shown. */
    for (size_t i = 0; i < px; i++) rgba[i * 4 + 3] = 255;
  } else if (which == 1) {
    if (f->stencil) paint_stencil(f, rgba);
    else paint_missing(rgba, f->width, f->height, "stencil", "GLUT_STENCIL");
  } else {
    if (f->depth) paint_depth(f, rgba);
    else paint_missing(rgba, f->width, f->height, "depth", "GLUT_DEPTH");
  }
}

/* Colour, stencil and depth left to right, each labelled at its top. */
static unsigned char *paint_strip(const Frame *f, int *out_w)
{
  static const char *const labels[3] = {"colour", "stencil", "depth"};
  int w = f->width, h = f->height, sw = 3 * w + 2 * STRIP_GAP;
  size_t px = (size_t)w * (size_t)h;
  unsigned char *strip = malloc((size_t)sw * (size_t)h * 4);
  unsigned char *panel = malloc(px * 4);
  if (!strip || !panel) {
    free(strip);
    free(panel);
    return NULL;
  }
  memset(strip, 128, (size_t)sw * (size_t)h * 4);
  for (int k = 0; k < 3; k++) {
    paint_panel(f, k, panel);
    const char *label = labels[k];
    paint_text_box(panel, w, h, &label, 1, 1);
    for (int y = 0; y < h; y++)
      memcpy(strip + ((size_t)y * (size_t)sw + (size_t)k * (size_t)(w + STRIP_GAP)) * 4,
             panel + (size_t)y * (size_t)w * 4, (size_t)w * 4);
  }
  for (size_t i = 0; i < (size_t)sw * (size_t)h; i++) strip[i * 4 + 3] = 255;
  free(panel);
  *out_w = sw;
  return strip;
}

int frame_save_view(lua_State *L)
{
  Frame *f = frame_check(L, 1);
  const char *path = luaL_checkstring(L, 2);
  static const char *const views[] = {"stencil", "depth", "all", NULL};
  int which = luaL_checkoption(L, 3, NULL, views);
  if (which == 0 && !f->stencil) return luaL_error(L, "save_view: this frame has no stencil buffer (add GLUT_STENCIL)");
  if (which == 1 && !f->depth) return luaL_error(L, "save_view: this frame has no depth buffer (add GLUT_DEPTH)");
  int w = f->width;
  unsigned char *rgba;
  if (which == 2) {
    rgba = paint_strip(f, &w);
  } else {
    rgba = malloc((size_t)f->width * (size_t)f->height * 4);
    if (rgba && which == 0) paint_stencil(f, rgba);
    else if (rgba) paint_depth(f, rgba);
  }
  if (!rgba) return luaL_error(L, "save_view: out of memory for a %dx%d picture", w, f->height);
  char err[512];
  int r = image_write_png(path, w, f->height, IMAGE_RGBA8, rgba, err, sizeof err);
  free(rgba);
  if (r) return luaL_error(L, "%s", err);
  lua_pushboolean(L, 1);
  return 1;
}
