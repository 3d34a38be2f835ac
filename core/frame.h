/* A rendered frame as the Lua API sees it: colour, depth and stencil read
 * back from a scene, its trace and its warnings.
 *
 * Coordinates: x = 0 is the left column and y = 0 the BOTTOM row, as in
 * glReadPixels and window coordinates. Depth is window depth in [0, 1]
 * (glDepthRange's default). Saved PNGs are flipped to the usual top-down. */
#ifndef GLSANDBOX_FRAME_H
#define GLSANDBOX_FRAME_H

#include <lua.h>

#include "../bindings/trace.h"

typedef struct Frame {
  int width, height;
  unsigned char *rgba;       /* width*height*4 */
  float *depth;              /* NULL without a depth buffer */
  unsigned char *stencil;    /* NULL without a stencil buffer */
  int depth_bits, stencil_bits;
  float depth_clear;         /* glClearDepth's value when read back (1 unless set) */
  Trace *trace;              /* NULL unless asked for */
} Frame;

#define FRAME_MT "glsandbox.Frame"

Frame *frame_alloc(int width, int height, int with_depth, int with_stencil);
void frame_free(Frame *f);
/* Wraps f in a userdata that owns it (freed by __gc). */
void frame_push(lua_State *L, Frame *f);
Frame *frame_check(lua_State *L, int arg);
/* Box-filters a frame rendered at n x n samples per pixel. */
Frame *frame_downsample(const Frame *f, int n);
void frame_open(lua_State *L);
/* frame:save_view(path, "stencil"|"depth"|"all"), in core/frame_views.c. */
int frame_save_view(lua_State *L);
void trace_push(lua_State *L, const Trace *t);

#endif
