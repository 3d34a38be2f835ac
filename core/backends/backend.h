/* The context backend: where a scene's pixels live. Each backend is one file
 * implementing these functions (raylib's platform split), chosen at link
 * time: backend_osmesa.c or backend_egl.c for a headless executable (one
 * executable per backend, see the Makefile), backend_glut.c for the window.
 * The bindings never see which one is in use. */
#ifndef GLSANDBOX_BACKEND_H
#define GLSANDBOX_BACKEND_H

#include <stddef.h>

typedef struct {
  int width, height;
  int depth_bits;    /* 0 unless the script asked for GLUT_DEPTH */
  int stencil_bits;  /* 0 unless the script asked for GLUT_STENCIL */
  int double_buffer; /* GLUT_DOUBLE; headless backends render to one buffer */
  int alpha;         /* GLUT_ALPHA */
  int accum_bits;    /* per channel, 0 unless the script asked for GLUT_ACCUM; a backend without
                      * accumulation buffers gives none (GL_ACCUM_RED_BITS then says 0) */
  /* The caller resets GL state itself (core/gl_defaults.c), so a backend
   * may hand back a context kept from an earlier surface with the same
   * buffers, and keep this one when it is closed. Backends may ignore it. */
  int allow_reuse;
} SurfaceSpec;

typedef struct Surface Surface;

/* Creates a context with exactly the buffers in spec and makes it current.
 * On failure returns NULL and writes a sentence into err. */
Surface *surface_open(const SurfaceSpec *spec, char *err, size_t errlen);
/* Resizes in place where the backend can; returns 0 on success. */
int surface_resize(Surface *s, int width, int height, char *err, size_t errlen);
void surface_close(Surface *s);
/* Shows the frame: a buffer swap in a window, nothing headless. */
void surface_present(Surface *s);
const char *surface_backend_name(void);
/* Where it renders, once a surface was opened ("surfaceless platform,
 * software"), or "" where there is only one place. */
const char *surface_backend_where(void);
/* Largest width and height the backend accepts (OSMESA_MAX_WIDTH). */
int surface_max_size(void);

#endif
