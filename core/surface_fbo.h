/* The colour, depth and stencil buffers of a headless scene as a
 * framebuffer object, for surfaces the backend's own buffers can't give:
 * a colour buffer without alpha (GL_RGB8) when the scene asked for no
 * GLUT_ALPHA. GL then reports GL_ALPHA_BITS 0 and reads destination alpha
 * as 1, as in a window without an alpha buffer. OSMesa's own RGB format
 * can't stand in: in Mesa 22.3 an OSMESA_RGB surface reads back wrongly. */
#ifndef GLSANDBOX_SURFACE_FBO_H
#define GLSANDBOX_SURFACE_FBO_H

#include <stddef.h>

typedef struct {
  unsigned framebuffer, color, depth_stencil;
  int depth_bits, stencil_bits;
} SurfaceFbo;

/* In the current context: creates the buffers, binds them for drawing and
 * reading, and sets the viewport and scissor box to the whole surface, as
 * a context's first binding to a window does. 0, or -1 with a sentence. */
int surface_fbo_create(SurfaceFbo *f, int width, int height, int depth_bits, int stencil_bits,
                       char *err, size_t errlen);
/* New storage at another size; the contents are undefined, as a resized
 * window's are. */
int surface_fbo_resize(SurfaceFbo *f, int width, int height, char *err, size_t errlen);
void surface_fbo_destroy(SurfaceFbo *f);

#endif
