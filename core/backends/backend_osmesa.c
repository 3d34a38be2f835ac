/* Headless backend: Mesa's OSMesa renders into memory we own.
 *
 * This file, and only this one, touches OSMesa. The executable that links it
 * must not link libGL, libGLU, libX11 or freeglut: with -lGL ahead of
 * -lOSMesa, the gl* symbols resolve to libGL and OSMesa renders nothing,
 * silently (glGetString returns NULL and there are 0 stencil bits).
 *
 * Every surface is OSMESA_RGBA, GLUT_ALPHA or not, as a C program's under
 * GLUT is: without GLUT_ALPHA the scene hides the alpha itself
 * (bindings/alpha_mask.h). OSMESA_RGB is no stand-in: its colours round up
 * to 8 levels apart from RGBA's on blended triangles. */
#include "backend.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

struct Surface {
  OSMesaContext ctx;
  unsigned char *pixels;
  int width, height;
  int depth_bits, stencil_bits, alpha, accum_bits, reusable;
};

/* One kept context: the grader renders the views of a submission one after
 * another with the same buffers, and a kept context keeps llvmpipe's
 * compiled shaders. */
static Surface *kept;

static void destroy(Surface *s)
{
  /* Unbind first: Mesa 22 crashes destroying the current context. */
  if (s->ctx) {
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(s->ctx);
  }
  free(s->pixels);
  free(s);
}

const char *surface_backend_name(void)
{
  return "osmesa";
}

const char *surface_backend_where(void)
{
  return "";
}

int surface_max_size(void)
{
  /* OSMesa answers OSMESA_MAX_WIDTH only with a current context; Mesa's
   * limit is its MAX_RENDERBUFFER_SIZE, 16384 in Mesa 22. */
  return 16384;
}

Surface *surface_open(const SurfaceSpec *spec, char *err, size_t errlen)
{
  if (spec->width < 1 || spec->height < 1 || spec->width > surface_max_size() || spec->height > surface_max_size()) {
    snprintf(err, errlen, "size %dx%d is outside 1..%d", spec->width, spec->height, surface_max_size());
    return NULL;
  }
  if (spec->allow_reuse && kept && kept->depth_bits == spec->depth_bits && kept->stencil_bits == spec->stencil_bits &&
      kept->alpha == spec->alpha && kept->accum_bits == spec->accum_bits) {
    Surface *s = kept;
    kept = NULL;
    if (surface_resize(s, spec->width, spec->height, err, errlen) == 0) return s;
    destroy(s);
    return NULL;
  }
  const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA,
    OSMESA_DEPTH_BITS, spec->depth_bits,
    OSMESA_STENCIL_BITS, spec->stencil_bits,
    OSMESA_ACCUM_BITS, spec->accum_bits,
    OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
    0
  };
  Surface *s = calloc(1, sizeof *s);
  if (!s) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  s->ctx = OSMesaCreateContextAttribs(attribs, NULL);
  if (!s->ctx) {
    snprintf(err, errlen, "OSMesaCreateContextAttribs failed (depth %d, stencil %d bits)",
             spec->depth_bits, spec->stencil_bits);
    free(s);
    return NULL;
  }
  s->depth_bits = spec->depth_bits;
  s->stencil_bits = spec->stencil_bits;
  s->alpha = spec->alpha;
  s->accum_bits = spec->accum_bits;
  s->reusable = spec->allow_reuse;
  if (surface_resize(s, spec->width, spec->height, err, errlen) != 0) {
    destroy(s);
    return NULL;
  }
  return s;
}

int surface_resize(Surface *s, int width, int height, char *err, size_t errlen)
{
  if (s->pixels && width == s->width && height == s->height) {
    if (OSMesaMakeCurrent(s->ctx, s->pixels, GL_UNSIGNED_BYTE, width, height)) return 0;
    snprintf(err, errlen, "OSMesaMakeCurrent refused %dx%d", width, height);
    return -1;
  }
  size_t bytes = (size_t)width * (size_t)height * 4;
  unsigned char *pixels = malloc(bytes);
  if (!pixels) {
    snprintf(err, errlen, "out of memory for a %dx%d colour buffer (%zu MiB)", width, height, bytes >> 20);
    return -1;
  }
  if (!OSMesaMakeCurrent(s->ctx, pixels, GL_UNSIGNED_BYTE, width, height)) {
    snprintf(err, errlen, "OSMesaMakeCurrent refused %dx%d", width, height);
    free(pixels);
    return -1;
  }
  free(s->pixels);
  s->pixels = pixels;
  s->width = width;
  s->height = height;
  return 0;
}

void surface_close(Surface *s)
{
  if (!s) return;
  if (s->reusable) {
    if (kept) destroy(kept);
    kept = s;
    return;
  }
  destroy(s);
}

void surface_present(Surface *s)
{
  (void)s;
  glFinish();
}
