/* A native C twin of a glsandbox scene: the same GL calls, through the same
 * OSMesa, with the host's own camera code (core/glu.c, core/camera.c), so
 * its frames can be compared bit for bit with the Lua scene's and its frame
 * time is the floor the Lua host is measured against.
 *
 * Each twin defines one TwinScene; twin.c holds the harness: the context
 * (as core/backends/backend_osmesa.c makes it), the frame loop (as core/render.c runs
 * it with timing on: camera load, display(), glFinish) and the PNG
 * (core/image.c, as frame:save writes it). */
#ifndef GLSANDBOX_BENCH_TWIN_H
#define GLSANDBOX_BENCH_TWIN_H

typedef struct {
  const char *name;
  int depth_bits, stencil_bits;   /* what the Lua scene's glutInitDisplayMode asks for */
  int alpha;                      /* GLUT_ALPHA; without it, no alpha buffer (bindings/alpha_mask.h) */
  int host_camera;                /* the host loads its camera before each display() */
  double eye[3], target[3];       /* the scene's camera{} when host_camera is set */
  void (*init)(int variant);
  void (*display)(void);
  const char *variant_flag;       /* e.g. "--list": selects variant 1, else 0 */
} TwinScene;

extern const TwinScene twin_scene;

#endif
