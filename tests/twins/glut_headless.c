/* GLUT for the lifecycle twins, headless: the calls a twin's main() makes,
 * on an OSMesa context, with glutMainLoop running GLUT's order the way
 * glsandbox documents it (docs/api.md, "The lifecycle"): reshape(w, h),
 * visibility(GLUT_VISIBLE), then each frame at 60 Hz in simulated time the
 * timers due, display(), idle(). Linked instead of freeglut, the same C
 * program renders headless; linked with freeglut, it opens a real window.
 *
 *   TWIN_FRAMES=N TWIN_OUT=out.png ./twin
 *
 * writes the last frame's colour to out.png and, with a stencil buffer, its
 * stencil to out.png.stencil.png; exit status 0, 1 on a GL failure. */
#include <GL/glut.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../core/image.h"
#include "../../core/shapes.h"
#include "../../bindings/alpha_mask.h"

#define MAX_TIMERS 256

static unsigned display_mode;
static int width = 300, height = 300;   /* freeglut's default window size */
static OSMesaContext context;
static unsigned char *pixels;
static double now_ms;
static int redisplay;

static void (*display_cb)(void);
static void (*reshape_cb)(int, int);
static void (*idle_cb)(void);
static void (*visibility_cb)(int);

typedef struct {
  double due;
  long seq;
  void (*fn)(int);
  int value;
} Timer;

static Timer timers[MAX_TIMERS];
static int ntimers;
static long timer_seq;

static void fail(const char *what)
{
  fprintf(stderr, "glut_headless: %s\n", what);
  exit(1);
}

void glutInit(int *argc, char **argv)
{
  (void)argc;
  (void)argv;
}

void glutInitDisplayMode(unsigned int mode) { display_mode = mode; }

void glutInitWindowSize(int w, int h)
{
  width = w;
  height = h;
}

void glutInitWindowPosition(int x, int y)
{
  (void)x;
  (void)y;
}

int glutCreateWindow(const char *title)
{
  (void)title;
  /* As core/backends/backend_osmesa.c makes glsandbox's surface: OSMesa's
   * RGBA buffer, its alpha hidden without GLUT_ALPHA (bindings/alpha_mask.h). */
  int depth = (display_mode & GLUT_DEPTH) ? 24 : 0, stencil = (display_mode & GLUT_STENCIL) ? 8 : 0;
  const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA,
    OSMESA_DEPTH_BITS, depth,
    OSMESA_STENCIL_BITS, stencil,
    OSMESA_ACCUM_BITS, (display_mode & GLUT_ACCUM) ? 16 : 0,
    OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
    0
  };
  context = OSMesaCreateContextAttribs(attribs, NULL);
  pixels = malloc((size_t)width * (size_t)height * 4);
  if (!context || !pixels || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, width, height))
    fail("cannot make the OSMesa context");
  /* glsandbox starts every surface from the default clear values. */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  if (!(display_mode & GLUT_ALPHA)) alpha_hidden_start();
  return 1;
}

/* The shapes as glsandbox draws them, which is as freeglut computes them
 * (core/shapes.h). */
void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks) { shape_solid_sphere(radius, slices, stacks); }
void glutSolidTeapot(GLdouble size) { shape_solid_teapot(size); }
void glutSolidCube(GLdouble size) { shape_solid_cube(size); }
void glutSolidTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings)
{
  shape_solid_torus(inner, outer, sides, rings);
}

void glutDisplayFunc(void (*fn)(void)) { display_cb = fn; }
void glutReshapeFunc(void (*fn)(int, int)) { reshape_cb = fn; }
void glutIdleFunc(void (*fn)(void)) { idle_cb = fn; }
void glutVisibilityFunc(void (*fn)(int)) { visibility_cb = fn; }
/* Headless there is no keyboard, mouse or pointer to report. */
void glutKeyboardFunc(void (*fn)(unsigned char, int, int)) { (void)fn; }
void glutSpecialFunc(void (*fn)(int, int, int)) { (void)fn; }
void glutMouseFunc(void (*fn)(int, int, int, int)) { (void)fn; }
void glutMotionFunc(void (*fn)(int, int)) { (void)fn; }
void glutPassiveMotionFunc(void (*fn)(int, int)) { (void)fn; }
void glutEntryFunc(void (*fn)(int)) { (void)fn; }

static int menus;
int glutCreateMenu(void (*fn)(int))
{
  (void)fn;
  return ++menus;
}
void glutAddMenuEntry(const char *label, int value)
{
  (void)label;
  (void)value;
}
void glutAttachMenu(int button) { (void)button; }

void glutTimerFunc(unsigned int ms, void (*fn)(int), int value)
{
  if (ntimers == MAX_TIMERS) fail("too many timers");
  timers[ntimers++] = (Timer){now_ms + ms, ++timer_seq, fn, value};
}

void glutPostRedisplay(void) { redisplay = 1; }
void glutSwapBuffers(void) {}

int glutGet(GLenum what)
{
  switch (what) {
  case GLUT_ELAPSED_TIME: return (int)now_ms;
  case GLUT_WINDOW_WIDTH: return width;
  case GLUT_WINDOW_HEIGHT: return height;
  default: return 0;
  }
}

/* The earliest timer due by now and set before this round began. */
static void run_timers(void)
{
  long last = timer_seq;
  for (;;) {
    int best = -1;
    for (int i = 0; i < ntimers; i++) {
      if (timers[i].seq > last || timers[i].due > now_ms) continue;
      if (best < 0 || timers[i].due < timers[best].due ||
          (timers[i].due == timers[best].due && timers[i].seq < timers[best].seq)) best = i;
    }
    if (best < 0) return;
    Timer t = timers[best];
    timers[best] = timers[--ntimers];
    t.fn(t.value);
  }
}

static void write_frame(const char *out)
{
  unsigned char *rgba = malloc((size_t)width * (size_t)height * 4);
  if (!rgba) fail("out of memory");
  char err[512] = "glReadPixels failed";
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  /* The C program's own glColorMask turns alpha writes back on, which a
   * window without an alpha buffer ignores: GL reads its alpha as 1. */
  if (!(display_mode & GLUT_ALPHA))
    for (size_t i = 3; i < (size_t)width * (size_t)height * 4; i += 4) rgba[i] = 255;
  if (glGetError() != GL_NO_ERROR || image_write_png(out, width, height, IMAGE_RGBA8, rgba, err, sizeof err)) fail(err);
  if (display_mode & GLUT_STENCIL) {
    char path[4096];
    snprintf(path, sizeof path, "%s.stencil.png", out);
    glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, rgba);
    if (glGetError() != GL_NO_ERROR || image_write_png(path, width, height, IMAGE_GRAY8, rgba, err, sizeof err)) fail(err);
  }
  free(rgba);
}

void glutMainLoop(void)
{
  const char *frames_env = getenv("TWIN_FRAMES");
  const char *out = getenv("TWIN_OUT");
  int frames = frames_env ? atoi(frames_env) : 1;
  if (!context || !display_cb || frames < 1 || !out) fail("needs a window, a display callback, TWIN_FRAMES and TWIN_OUT");
  if (reshape_cb) reshape_cb(width, height);
  else glViewport(0, 0, width, height);
  if (visibility_cb) visibility_cb(GLUT_VISIBLE);
  for (int i = 0; i < frames; i++) {
    now_ms = i * 1000.0 / 60.0;
    run_timers();
    display_cb();
    if (idle_cb && i < frames - 1) idle_cb();
  }
  glFinish();
  GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    fprintf(stderr, "glut_headless: GL error 0x%04x\n", e);
    exit(1);
  }
  write_frame(out);
  exit(0);
}
