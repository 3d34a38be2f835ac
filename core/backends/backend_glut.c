/* Window backend: every surface is a freeglut subwindow filling the
 * top-level window.
 *
 * A subwindow has its own GLX context and its own visual, so glutInitDisplayMode
 * can ask for other buffers at each reload and get exactly those (the
 * GL_STENCIL_BITS a script reads are the new window's). The top-level window
 * stays put, so the student's window neither moves nor flickers on reload.
 * With SurfaceSpec.allow_reuse, a surface with the same buffers is kept and
 * handed back instead (see `kept`).
 *
 * The window is always double-buffered, whatever the script asked for: the
 * host shows each frame with a swap, so a frame is never seen half-drawn. */
#include "backend_glut.h"

#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

struct Surface {
  int window;
  int width, height;
  unsigned mode;            /* the buffers its visual has */
  int reusable;
};

static int parent_window;

/* One kept surface: a reload whose script asks for the same buffers draws
 * in the same subwindow and context, reset to the defaults by the caller
 * (SurfaceSpec.allow_reuse). That keeps llvmpipe's compiled shaders, which
 * are most of a fresh context's first frame, and the window shows the old
 * frame until the new one is swapped in. */
static Surface *kept;

static void destroy(Surface *s)
{
  /* freeglut destroys the window (and its context) from its main loop. */
  glutDestroyWindow(s->window);
  free(s);
}

void glut_backend_set_parent(int window)
{
  parent_window = window;
}

int glut_surface_window(const Surface *s)
{
  return s ? s->window : 0;
}

void glut_surface_make_current(const Surface *s)
{
  if (s && glutGetWindow() != s->window) glutSetWindow(s->window);
}

void glut_backend_drop_kept(void)
{
  if (kept) destroy(kept);
  kept = NULL;
}

const char *surface_backend_name(void)
{
  return "freeglut";
}

const char *surface_backend_where(void)
{
  return "";
}

int surface_max_size(void)
{
  /* llvmpipe's and most drivers' renderbuffer limit; X itself allows 32767. */
  return 16384;
}

static unsigned display_mode(const SurfaceSpec *spec)
{
  unsigned mode = GLUT_RGBA | GLUT_DOUBLE;
  if (spec->depth_bits) mode |= GLUT_DEPTH;
  if (spec->stencil_bits) mode |= GLUT_STENCIL;
  if (spec->alpha) mode |= GLUT_ALPHA;
  if (spec->accum_bits) mode |= GLUT_ACCUM;
  return mode;
}

Surface *surface_open(const SurfaceSpec *spec, char *err, size_t errlen)
{
  if (!parent_window) {
    snprintf(err, errlen, "there is no window to draw in yet");
    return NULL;
  }
  if (spec->width < 1 || spec->height < 1 || spec->width > surface_max_size() || spec->height > surface_max_size()) {
    snprintf(err, errlen, "size %dx%d is outside 1..%d", spec->width, spec->height, surface_max_size());
    return NULL;
  }
  unsigned mode = display_mode(spec);
  if (spec->allow_reuse && kept && kept->mode == mode) {
    Surface *s = kept;
    kept = NULL;
    s->reusable = 1;
    glut_surface_make_current(s);
    if (s->width != spec->width || s->height != spec->height) surface_resize(s, spec->width, spec->height, err, errlen);
    return s;
  }
  glutInitDisplayMode(mode);
  /* Asked before creating: freeglut ends the process when no visual fits. */
  if (!glutGet(GLUT_DISPLAY_MODE_POSSIBLE)) {
    snprintf(err, errlen, "the display offers no visual with%s%s%s a double-buffered RGBA colour buffer",
             spec->depth_bits ? " a depth buffer," : "", spec->stencil_bits ? " a stencil buffer," : "",
             spec->alpha ? " alpha," : "");
    return NULL;
  }
  Surface *s = calloc(1, sizeof *s);
  if (!s) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  s->window = glutCreateSubWindow(parent_window, 0, 0, spec->width, spec->height);
  if (s->window <= 0) {
    snprintf(err, errlen, "glutCreateSubWindow failed");
    free(s);
    return NULL;
  }
  s->width = spec->width;
  s->height = spec->height;
  s->mode = mode;
  s->reusable = spec->allow_reuse;
  /* The new window's context is current; make sure it answers. */
  if (!glGetString(GL_VERSION)) {
    snprintf(err, errlen, "the new window has no working GL context");
    destroy(s);
    return NULL;
  }
  /* A kept surface with other buffers goes only now, once the new window
   * covers it. */
  if (kept) {
    destroy(kept);
    kept = NULL;
    glutSetWindow(s->window);
  }
  return s;
}

int surface_resize(Surface *s, int width, int height, char *err, size_t errlen)
{
  if (width < 1 || height < 1 || width > surface_max_size() || height > surface_max_size()) {
    snprintf(err, errlen, "size %dx%d is outside 1..%d", width, height, surface_max_size());
    return -1;
  }
  glut_surface_make_current(s);
  glutReshapeWindow(width, height);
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
  glut_surface_make_current(s);
  glutSwapBuffers();
}
