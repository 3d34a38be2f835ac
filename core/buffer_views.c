#include "buffer_views.h"

#include "bitmap_font.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The window's text metrics: GLUT_BITMAP_8_BY_13 on 15-pixel lines. */
#define LINE_H 15
#define PAD 6
#define MAX_LEGEND 12
/* The boxes behind text: black at 72 % (GL's 0.72f, 184/255) over the picture. */
#define BOX_ALPHA 184

static const unsigned char WHITE[3] = {255, 255, 255};

/* Distinct colours for the values a lab uses most (1 and 2 above all);
 * none of them is black, which stays for 0, the cleared value. The list
 * is spelled out for students in scripts/glsandbox/run_help.lua. */
static const unsigned char PALETTE[16][3] = {
  {255, 225, 25},   /* 1 yellow */
  {70, 240, 240},   /* 2 cyan */
  {240, 50, 230},   /* 3 magenta */
  {60, 180, 75},    /* 4 green */
  {245, 130, 48},   /* 5 orange */
  {0, 130, 200},    /* 6 blue */
  {210, 245, 60},   /* 7 lime */
  {250, 190, 212},  /* 8 pink */
  {0, 128, 128},    /* 9 teal */
  {220, 190, 255},  /* 10 lavender */
  {170, 110, 40},   /* 11 brown */
  {255, 250, 200},  /* 12 beige */
  {128, 0, 0},      /* 13 maroon */
  {170, 255, 195},  /* 14 mint */
  {128, 128, 0},    /* 15 olive */
  {255, 255, 255},  /* 16 white */
};

void stencil_color(int value, unsigned char rgb[3])
{
  if (value <= 0) {
    rgb[0] = rgb[1] = rgb[2] = 0;
  } else if (value <= 16) {
    memcpy(rgb, PALETTE[value - 1], 3);
  } else {
    /* Past the palette: hues spread by the golden ratio, full brightness. */
    double hue = fmod(value * 0.6180339887, 1.0) * 6.0;
    int sector = (int)hue;
    double f = hue - sector;
    double c[6][3] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
    for (int i = 0; i < 3; i++) rgb[i] = (unsigned char)(55 + 200 * c[sector % 6][i]);
  }
}

void stencil_histogram(const unsigned char *stencil, size_t pixels, long count[256])
{
  memset(count, 0, 256 * sizeof *count);
  for (size_t i = 0; i < pixels; i++) count[stencil[i]]++;
}

DepthRange depth_range(const float *depth, size_t pixels, float clear)
{
  DepthRange r = {clear, 0, 0, 0};
  float lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < pixels; i++) {
    float d = depth[i];
    if (fabsf(d - clear) <= DEPTH_CLEARED_EPS) continue;
    r.drawn = 1;
    if (d < lo) lo = d;
    if (d > hi) hi = d;
  }
  if (r.drawn) {
    r.nearest = lo;
    r.farthest = hi;
  }
  return r;
}

int depth_is_cleared(const DepthRange *r, float d)
{
  return fabsf(d - r->clear) <= DEPTH_CLEARED_EPS;
}

void depth_color(const DepthRange *r, float d, unsigned char rgb[3])
{
  if (depth_is_cleared(r, d)) {
    rgb[0] = rgb[1] = rgb[2] = 0;
    return;
  }
  float range = r->farthest - r->nearest;
  float t = range > 0 ? (d - r->nearest) / range : 0;
  unsigned char g = (unsigned char)lrintf(255.0f - 200.0f * fminf(1.0f, fmaxf(0.0f, t)));
  rgb[0] = rgb[1] = rgb[2] = g;
}

/* {====== drawing into an image, as glRecti and glutBitmapString would */

static unsigned char *pixel(unsigned char *rgba, int width, int x, int y)
{
  return rgba + ((size_t)y * (size_t)width + (size_t)x) * 4;
}

/* Fills [x0, x1) x [y0, y1), clipped; alpha 255 paints, less blends over. */
static void fill_rect(unsigned char *rgba, int width, int height, int x0, int y0, int x1, int y1,
                      const unsigned char rgb[3], int alpha)
{
  if (x0 < 0) x0 = 0;
  if (y0 < 0) y0 = 0;
  if (x1 > width) x1 = width;
  if (y1 > height) y1 = height;
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++) {
      unsigned char *p = pixel(rgba, width, x, y);
      for (int i = 0; i < 3; i++) p[i] = (unsigned char)((rgb[i] * alpha + p[i] * (255 - alpha) + 127) / 255);
      p[3] = 255;
    }
}

static void outline_rect(unsigned char *rgba, int width, int height, int x0, int y0, int x1, int y1,
                         const unsigned char rgb[3])
{
  fill_rect(rgba, width, height, x0, y0, x1, y0 + 1, rgb, 255);
  fill_rect(rgba, width, height, x0, y1 - 1, x1, y1, rgb, 255);
  fill_rect(rgba, width, height, x0, y0, x0 + 1, y1, rgb, 255);
  fill_rect(rgba, width, height, x1 - 1, y0, x1, y1, rgb, 255);
}

static void shade_box(unsigned char *rgba, int width, int height, int x0, int y0, int x1, int y1)
{
  static const unsigned char black[3] = {0, 0, 0};
  fill_rect(rgba, width, height, x0, y0, x1, y1, black, BOX_ALPHA);
}

void paint_text_box(unsigned char *rgba, int width, int height, const char *const *lines, int n, int top)
{
  if (n <= 0) return;
  int longest = 0;
  for (int i = 0; i < n; i++) {
    int len = (int)strlen(lines[i]);
    if (len > longest) longest = len;
  }
  int bw = longest * FONT_CHAR_W + 2 * PAD, bh = n * LINE_H + PAD;
  if (bw > width) bw = width;
  int y0 = top ? height - bh : 0;
  shade_box(rgba, width, height, 0, y0, bw, y0 + bh);
  for (int i = 0; i < n; i++) font_draw_text(rgba, width, height, PAD, y0 + bh - (i + 1) * LINE_H + 2, lines[i], WHITE);
}

/* }====== */

static void paint_stencil_legend(unsigned char *rgba, int width, int height, const long count[256])
{
  int values[MAX_LEGEND], n = 0, more = 0;
  for (int s = 0; s < 256; s++) {
    if (!count[s]) continue;
    if (n < MAX_LEGEND) values[n++] = s;
    else more++;
  }
  int rows = n + 1 + (more > 0);
  int bh = rows * LINE_H + PAD, bw = 26 * FONT_CHAR_W;
  shade_box(rgba, width, height, 0, 0, bw, bh);
  int y = bh - LINE_H + 2;
  font_draw_text(rgba, width, height, PAD, y, "stencil value: pixels", WHITE);
  for (int i = 0; i < n; i++) {
    y -= LINE_H;
    unsigned char rgb[3];
    stencil_color(values[i], rgb);
    fill_rect(rgba, width, height, PAD, y - 1, PAD + 11, y + 10, rgb, 255);
    /* Black on black: outlined. */
    if (values[i] == 0) outline_rect(rgba, width, height, PAD, y - 1, PAD + 11, y + 10, WHITE);
    char text[64];
    snprintf(text, sizeof text, "%3d: %ld", values[i], count[values[i]]);
    font_draw_text(rgba, width, height, PAD + 16, y, text, WHITE);
  }
  if (more) {
    char text[64];
    snprintf(text, sizeof text, "and %d more values", more);
    font_draw_text(rgba, width, height, PAD, y - LINE_H, text, WHITE);
  }
}

void paint_stencil_view(unsigned char *rgba, int width, int height, const unsigned char *stencil,
                        const long count[256])
{
  size_t px = (size_t)width * (size_t)height;
  for (size_t i = 0; i < px; i++) {
    stencil_color(stencil[i], rgba + i * 4);
    rgba[i * 4 + 3] = 255;
  }
  paint_stencil_legend(rgba, width, height, count);
}

void paint_depth_view(unsigned char *rgba, int width, int height, const float *depth, const DepthRange *r)
{
  size_t px = (size_t)width * (size_t)height;
  for (size_t i = 0; i < px; i++) {
    depth_color(r, depth[i], rgba + i * 4);
    rgba[i * 4 + 3] = 255;
  }
  char a[96], b[96];
  const char *lines[3] = {a, b, "cleared (nothing drawn): black"};
  if (r->drawn) {
    snprintf(a, sizeof a, "depth near %.6f: white", r->nearest);
    snprintf(b, sizeof b, "depth far  %.6f: dark grey", r->farthest);
  } else {
    snprintf(a, sizeof a, "depth: nothing drawn");
    snprintf(b, sizeof b, "all cleared to %.6f", r->clear);
  }
  paint_text_box(rgba, width, height, lines, 3, 0);
}
