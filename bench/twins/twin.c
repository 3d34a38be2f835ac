/* The harness every twin shares.
 *
 *   twin --size N [--frames F] [--out OUT.png] [--default-malloc] [--grading] [VARIANT_FLAG]
 *
 * prints "frame_ms t1 t2 ... tF" (each frame from the camera load to
 * glFinish, as gs.render's timing=true measures it) and writes the last
 * frame to OUT.png. With --grading each frame is what grading one view
 * costs at the least: the camera moves round grade's four default views
 * (above, below, grazing, above), and the frame's colour, depth and stencil
 * are read back after it, inside its time; the sum of the times is the
 * floor the bench sets grading against. Exit status 0, 1 on a GL failure,
 * 2 on bad usage. */
#include "twin.h"
#include "../../core/camera.h"
#include "../../core/glu.h"
#include "../../core/image.h"
#include "../../bindings/alpha_mask.h"

#include <GL/osmesa.h>
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static int usage(const char *prog)
{
  fprintf(stderr, "usage: %s --size N [--frames F] [--out OUT.png] [--default-malloc] [--grading]%s%s\n", prog,
          twin_scene.variant_flag ? " " : "", twin_scene.variant_flag ? twin_scene.variant_flag : "");
  return 2;
}

/* core/scene.c load_camera, for a script that owns neither stack. */
static void load_camera(const Camera *c, int width, int height)
{
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glu_perspective(c->fovy, (double)width / height, c->znear, c->zfar);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glu_look_at(c->eye, c->target, c->up);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
  int size = 0, frames = 1, variant = 0, default_malloc = 0, grading = 0;
  const char *out = NULL;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) size = atoi(argv[++i]);
    else if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) frames = atoi(argv[++i]);
    else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) out = argv[++i];
    else if (strcmp(argv[i], "--default-malloc") == 0) default_malloc = 1;
    else if (strcmp(argv[i], "--grading") == 0) grading = 1;
    else if (twin_scene.variant_flag && strcmp(argv[i], twin_scene.variant_flag) == 0) variant = 1;
    else return usage(argv[0]);
  }
  if (size < 1 || size > 16384 || frames < 1) return usage(argv[0]);
  /* As core/main.c does, so both sides run under the same allocator policy;
   * --default-malloc shows what glibc's default costs. */
  if (!default_malloc) mallopt(M_TRIM_THRESHOLD, 256 << 20);

  const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA,
    OSMESA_DEPTH_BITS, twin_scene.depth_bits,
    OSMESA_STENCIL_BITS, twin_scene.stencil_bits,
    OSMESA_ACCUM_BITS, 0,
    OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
    0
  };
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
  unsigned char *buffer = malloc((size_t)size * (size_t)size * 4);
  if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, size, size)) {
    fprintf(stderr, "%s: cannot make a %dx%d OSMesa context\n", twin_scene.name, size, size);
    return 1;
  }
  /* As core/scene.c does once the surface exists. */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  if (!twin_scene.alpha) alpha_hidden_start();

  Camera camera;
  camera_default(&camera);
  memcpy(camera.eye, twin_scene.eye, sizeof camera.eye);
  memcpy(camera.target, twin_scene.target, sizeof camera.target);

  twin_scene.init(variant);
  double *ms = malloc((size_t)frames * sizeof *ms);
  size_t px = (size_t)size * (size_t)size;
  unsigned char *read_rgba = grading ? malloc(px * 4) : NULL, *read_stencil = grading ? malloc(px) : NULL;
  float *read_depth = grading ? malloc(px * sizeof *read_depth) : NULL;
  if (!ms || (grading && (!read_rgba || !read_stencil || !read_depth))) return 1;
  /* grade's default views (scripts/glsandbox/grade_views.lua), elevation
   * and azimuth in degrees, at the lab camera's distance from its target. */
  static const double views[4][2] = {{35, 30}, {-35, 90}, {4, 270}, {55, 150}};
  double dx = camera.eye[0] - camera.target[0], dy = camera.eye[1] - camera.target[1];
  double dz = camera.eye[2] - camera.target[2];
  double distance = sqrt(dx * dx + dy * dy + dz * dz);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int f = 0; f < frames; f++) {
    double t0 = now_ms();
    if (grading) {
      double el = views[f % 4][0] * M_PI / 180, az = views[f % 4][1] * M_PI / 180;
      camera.eye[0] = camera.target[0] + distance * cos(el) * sin(az);
      camera.eye[1] = camera.target[1] + distance * sin(el);
      camera.eye[2] = camera.target[2] + distance * cos(el) * cos(az);
    }
    if (twin_scene.host_camera) load_camera(&camera, size, size);
    twin_scene.display();
    if (grading) {
      glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, read_rgba);
      glReadPixels(0, 0, size, size, GL_DEPTH_COMPONENT, GL_FLOAT, read_depth);
      glReadPixels(0, 0, size, size, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, read_stencil);
    }
    glFinish();
    ms[f] = now_ms() - t0;
  }
  free(read_rgba);
  free(read_stencil);
  free(read_depth);
  GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    fprintf(stderr, "%s: GL error 0x%04x\n", twin_scene.name, e);
    return 1;
  }
  printf("frame_ms");
  for (int f = 0; f < frames; f++) printf(" %.4f", ms[f]);
  printf("\n");

  if (out) {
    unsigned char *rgba = malloc((size_t)size * (size_t)size * 4);
    if (!rgba) return 1;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    /* The C program's own glColorMask turns alpha writes back on, which a
     * window without an alpha buffer ignores: GL reads its alpha as 1. */
    if (!twin_scene.alpha)
      for (size_t i = 3; i < (size_t)size * (size_t)size * 4; i += 4) rgba[i] = 255;
    char err[512] = "glReadPixels failed";
    if (glGetError() != GL_NO_ERROR || image_write_png(out, size, size, IMAGE_RGBA8, rgba, err, sizeof err)) {
      fprintf(stderr, "%s: cannot write %s: %s\n", twin_scene.name, out, err);
      return 1;
    }
    free(rgba);
  }
  free(ms);
  OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(ctx);
  free(buffer);
  return 0;
}
