/* The reference for tests/shapes_spec.lua: freeglut's own shapes, drawn by
 * libglut itself with the same GL state as the spec's Lua scenes.
 *
 *   freeglut-shapes-glx    --size N --out DIR   (a freeglut window, GLX)
 *   freeglut-shapes-osmesa --size N --out DIR   (OSMesa, as glsandbox renders)
 *
 * Both read cases from standard input, one a line:
 *
 *   NAME LIT call arg... [; call arg...]   e.g.  solid_sphere 1 glutSolidSphere 1.2 24 16
 *
 * and write DIR/NAME.png for each (LIT 1: lit, 0: unlit, flat colour).
 * Both need an X display: freeglut's shapes refuse to run before glutInit,
 * and glutInit opens the display. The OSMesa build links libOSMesa ahead of
 * libGL, so libglut's gl* calls draw into the OSMesa context; it makes no
 * GLX context at all. Exit status 0, 1 on a failure, 2 on bad usage. */
#include "../../core/image.h"

#include <GL/freeglut.h>
#ifdef SHAPES_OSMESA
#include <GL/osmesa.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int size;
static const char *out_dir;

/* The spec's scene, call for call (tests/shapes_spec.lua SCENE). */
static void set_state(int lit)
{
  static const GLfloat light_pos[4] = { 1.0f, 2.0f, 3.0f, 0.0f };
  static const GLfloat diffuse[4] = { 0.75f, 0.5f, 0.25f, 1.0f };
  static const GLfloat specular[4] = { 1.0f, 1.0f, 1.0f, 1.0f };

  glViewport(0, 0, size, size);
  glClearColor(0.125f, 0.125f, 0.125f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 2, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -6);
  glRotatef(30, 1, 0, 0);
  glRotatef(40, 0, 1, 0);
  if (lit) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
  } else {
    glDisable(GL_LIGHTING);
    glColor3f(0.75f, 0.5f, 0.25f);
  }
}

static int draw_call(const char *call, const double *a, int n)
{
#define IS(NAME, NARGS) (strcmp(call, #NAME) == 0 && n == (NARGS))
  if (IS(glutSolidCube, 1)) glutSolidCube(a[0]);
  else if (IS(glutWireCube, 1)) glutWireCube(a[0]);
  else if (IS(glutSolidSphere, 3)) glutSolidSphere(a[0], (GLint)a[1], (GLint)a[2]);
  else if (IS(glutWireSphere, 3)) glutWireSphere(a[0], (GLint)a[1], (GLint)a[2]);
  else if (IS(glutSolidCone, 4)) glutSolidCone(a[0], a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glutWireCone, 4)) glutWireCone(a[0], a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glutSolidCylinder, 4)) glutSolidCylinder(a[0], a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glutWireCylinder, 4)) glutWireCylinder(a[0], a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glutSolidTorus, 4)) glutSolidTorus(a[0], a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glutWireTorus, 4)) glutWireTorus(a[0], a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glutSolidTeapot, 1)) glutSolidTeapot(a[0]);
  else if (IS(glutWireTeapot, 1)) glutWireTeapot(a[0]);
  else if (IS(glutSolidTeacup, 1)) glutSolidTeacup(a[0]);
  else if (IS(glutWireTeacup, 1)) glutWireTeacup(a[0]);
  else if (IS(glutSolidTeaspoon, 1)) glutSolidTeaspoon(a[0]);
  else if (IS(glutWireTeaspoon, 1)) glutWireTeaspoon(a[0]);
  else if (IS(glutSolidTetrahedron, 0)) glutSolidTetrahedron();
  else if (IS(glutWireTetrahedron, 0)) glutWireTetrahedron();
  else if (IS(glutSolidOctahedron, 0)) glutSolidOctahedron();
  else if (IS(glutWireOctahedron, 0)) glutWireOctahedron();
  else if (IS(glutSolidDodecahedron, 0)) glutSolidDodecahedron();
  else if (IS(glutWireDodecahedron, 0)) glutWireDodecahedron();
  else if (IS(glutSolidIcosahedron, 0)) glutSolidIcosahedron();
  else if (IS(glutWireIcosahedron, 0)) glutWireIcosahedron();
  else if (IS(glutSolidRhombicDodecahedron, 0)) glutSolidRhombicDodecahedron();
  else if (IS(glutWireRhombicDodecahedron, 0)) glutWireRhombicDodecahedron();
  else if (IS(glutSolidSierpinskiSponge, 5)) {
    double offset[3] = { a[1], a[2], a[3] };
    glutSolidSierpinskiSponge((int)a[0], offset, a[4]);
  } else if (IS(glutWireSierpinskiSponge, 5)) {
    double offset[3] = { a[1], a[2], a[3] };
    glutWireSierpinskiSponge((int)a[0], offset, a[4]);
  } else if (IS(glRectf, 4)) glRectf((GLfloat)a[0], (GLfloat)a[1], (GLfloat)a[2], (GLfloat)a[3]);
  else if (IS(glRectd, 4)) glRectd(a[0], a[1], a[2], a[3]);
  else if (IS(glRecti, 4)) glRecti((GLint)a[0], (GLint)a[1], (GLint)a[2], (GLint)a[3]);
  else if (IS(glTranslatef, 3)) glTranslatef((GLfloat)a[0], (GLfloat)a[1], (GLfloat)a[2]);
  else if (IS(glRects, 4)) glRects((GLshort)a[0], (GLshort)a[1], (GLshort)a[2], (GLshort)a[3]);
  else return 0;
  return 1;
#undef IS
}

/* Runs every case on standard input; returns the exit status. */
static int run_cases(void)
{
  char line[512];
  unsigned char *pixels = malloc((size_t)size * (size_t)size * 4);

  if (!pixels) return 1;
  while (fgets(line, sizeof line, stdin)) {
    char name[128], err[256], path[1024];
    int lit, used = 0;
    char *p, *next;

    if (sscanf(line, "%127s %d%n", name, &lit, &used) != 2) continue;
    set_state(lit);
    for (p = line + used; p; p = next) {
      char call[128];
      double a[8];
      int n = 0, k;

      next = strchr(p, ';');
      if (next) *next++ = '\0';
      if (sscanf(p, "%127s%n", call, &k) != 1) continue;
      p += k;
      while (n < 8 && sscanf(p, "%lf%n", &a[n], &k) == 1) { p += k; n++; }
      if (!draw_call(call, a, n)) {
        fprintf(stderr, "freeglut-shapes: unknown case '%s' with %d arguments\n", call, n);
        return 2;
      }
    }
    glFinish();
    if (glGetError() != GL_NO_ERROR) {
      fprintf(stderr, "freeglut-shapes: GL error drawing %s\n", name);
      return 1;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    snprintf(path, sizeof path, "%s/%s.png", out_dir, name);
    if (image_write_png(path, size, size, IMAGE_RGBA8, pixels, err, sizeof err) != 0) {
      fprintf(stderr, "freeglut-shapes: %s\n", err);
      return 1;
    }
  }
  free(pixels);
  return 0;
}

#ifndef SHAPES_OSMESA
/* freeglut shows the window, then calls display once; the cases all run
 * there, into the back buffer, read back before any swap. */
static void display(void)
{
  glReadBuffer(GL_BACK);
  exit(run_cases());
}
#endif

int main(int argc, char **argv)
{
  int i;

  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) size = atoi(argv[++i]);
    else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) out_dir = argv[++i];
  }
  if (size < 1 || size > 4096 || !out_dir) {
    fprintf(stderr, "usage: %s --size N --out DIR < cases\n", argv[0]);
    return 2;
  }
  glutInit(&argc, argv);
#ifdef SHAPES_OSMESA
  {
    const int attribs[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
      OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0
    };
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    unsigned char *buffer = malloc((size_t)size * (size_t)size * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, size, size)) {
      fprintf(stderr, "freeglut-shapes: cannot make a %dx%d OSMesa context\n", size, size);
      return 1;
    }
    return run_cases();
  }
#else
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(size, size);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("freeglut shapes");
  glutDisplayFunc(display);
  glutMainLoop();
  return 1;
#endif
}
