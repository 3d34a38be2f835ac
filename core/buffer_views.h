/* The false-colour pictures of the stencil and depth buffers, with their
 * legends, painted into RGBA images: one implementation for the window's
 * views (core/window_views.c) and the headless ones (render/watch
 * --buffer). Images are bottom row first, as glReadPixels gives them. */
#ifndef GLSANDBOX_BUFFER_VIEWS_H
#define GLSANDBOX_BUFFER_VIEWS_H

#include <stddef.h>

/* Depths this close to the clear value count as cleared: a 24-bit buffer
 * resolves 6e-8, and a draw at the far plane still differs by more. */
#define DEPTH_CLEARED_EPS 1e-6f

typedef struct {
  float clear;         /* glClearDepth's value when the frame was read */
  int drawn;           /* some pixel's depth is not the clear value */
  float nearest, farthest;  /* over the drawn pixels; 0 when none is */
} DepthRange;

/* The false colour of a stencil value: 0 is black. */
void stencil_color(int value, unsigned char rgb[3]);
void stencil_histogram(const unsigned char *stencil, size_t pixels, long count[256]);

DepthRange depth_range(const float *depth, size_t pixels, float clear);
int depth_is_cleared(const DepthRange *r, float d);
/* Nearest drawn white, farthest drawn dark grey (55), cleared black. */
void depth_color(const DepthRange *r, float d, unsigned char rgb[3]);

/* Each value in its colour, and the legend of the values present with
 * their pixel counts in the bottom-left corner. */
void paint_stencil_view(unsigned char *rgba, int width, int height, const unsigned char *stencil,
                        const long count[256]);
/* Grey levels over r's range, and the range in the bottom-left corner. */
void paint_depth_view(unsigned char *rgba, int width, int height, const float *depth, const DepthRange *r);

/* Lines of text on a translucent black box across the top (top = 1) or the
 * bottom of the image, as wide as the longest line. */
void paint_text_box(unsigned char *rgba, int width, int height, const char *const *lines, int n, int top);

#endif
