/*
 * shapes.c - GLUT's solid and wire shapes in OpenGL 1.x immediate mode.
 *
 * The vertex order of every primitive reproduces the triangles freeglut 3.x
 * hands to glDrawElements, down to the last vertex of each triangle, so
 * flat shading (which takes the last vertex's normal) matches too.  Where
 * freeglut pads its triangle strips with zero-area triangles (the caps of
 * the sphere and cone, the cone's apex) we emit the real triangles alone
 * with GL_TRIANGLES: the zero-area ones rasterise nothing anyway.
 *
 * See shapes.h for conventions, minimum counts and the differences from
 * freeglut.
 */
#include "shapes.h"

#include <math.h>

/* M_PI is POSIX, not C11. */
#define SHAPE_PI 3.14159265358979323846

/* Returns the count to use: 0 (draw nothing) below the documented minimum,
 * SHAPE_MAX_DIVISIONS above it, so no argument can make us loop for long
 * or overrun the fixed-size tables below. */
static int clamp_divisions(GLint n, int min)
{
  if (n < min)
    return 0;
  if (n > SHAPE_MAX_DIVISIONS)
    return SHAPE_MAX_DIVISIONS;
  return (int)n;
}

static void emit(double nx, double ny, double nz,
                 double x, double y, double z)
{
  glNormal3d(nx, ny, nz);
  glVertex3d(x, y, z);
}

/* Point i of a regular n-gon on the unit circle.  i == n gives exactly the
 * values of i == 0, so closing vertices land bit for bit on the first ones
 * and strips leave no crack.  sign -1 walks clockwise seen from +z, the
 * direction freeglut uses for slices and tube sides; keeping its direction
 * keeps its triangle order and winding. */
static void circle_point(int i, int n, double sign, double *c, double *s)
{
  double a;

  if (i >= n)
    i -= n;
  a = sign * 2.0 * SHAPE_PI * (double)i / (double)n;
  *c = cos(a);
  *s = sin(a);
}

/* The whole n-gon, entries 0..n, so per-vertex loops avoid trig calls
 * (a 1024 x 1024 sphere emits two million vertices). */
static void circle_table(double *c, double *s, int n, double sign)
{
  int i;

  for (i = 0; i <= n; i++)
    circle_point(i, n, sign, &c[i], &s[i]);
}

/* ---------------------------------------------------------------- cube */

static const double cube_v[8][3] = {
  {  .5,  .5,  .5 }, { -.5,  .5,  .5 }, { -.5, -.5,  .5 }, {  .5, -.5,  .5 },
  {  .5, -.5, -.5 }, {  .5,  .5, -.5 }, { -.5,  .5, -.5 }, { -.5, -.5, -.5 }
};

static const double cube_n[6][3] = {
  {  0,  0,  1 }, {  1,  0,  0 }, {  0,  1,  0 },
  { -1,  0,  0 }, {  0, -1,  0 }, {  0,  0, -1 }
};

/* Corners of each face counter-clockwise seen from outside, in freeglut's
 * order so the wire loops start on the same corner. */
static const unsigned char cube_faces[6][4] = {
  { 0, 1, 2, 3 }, { 0, 3, 4, 5 }, { 0, 5, 6, 1 },
  { 1, 6, 7, 2 }, { 7, 4, 3, 2 }, { 4, 7, 6, 5 }
};

static void cube_corner(int face, int corner, double size)
{
  const double *n = cube_n[face];
  const double *v = cube_v[cube_faces[face][corner]];

  emit(n[0], n[1], n[2], v[0] * size, v[1] * size, v[2] * size);
}

void shape_solid_cube(GLdouble size)
{
  /* freeglut splits each quad along its 0-2 diagonal. */
  static const unsigned char split[6] = { 0, 1, 2, 0, 2, 3 };
  int f, k;

  glBegin(GL_TRIANGLES);
  for (f = 0; f < 6; f++)
    for (k = 0; k < 6; k++)
      cube_corner(f, split[k], size);
  glEnd();
}

void shape_wire_cube(GLdouble size)
{
  int f, k;

  for (f = 0; f < 6; f++) {
    glBegin(GL_LINE_LOOP);
    for (k = 0; k < 4; k++)
      cube_corner(f, k, size);
    glEnd();
  }
}

/* -------------------------------------------------------------- sphere */

/* A point on the unit sphere given the longitude's (c, s) and the
 * latitude ring's radius and height; the unit vector is also the normal. */
static void sphere_vertex(double radius, double c, double s,
                          double ring_r, double ring_z)
{
  double x = c * ring_r, y = s * ring_r;

  emit(x, y, ring_z, x * radius, y * radius, ring_z * radius);
}

void shape_solid_sphere(GLdouble radius, GLint slices, GLint stacks)
{
  int ns = clamp_divisions(slices, SHAPE_MIN_SPHERE_SLICES);
  int nt = clamp_divisions(stacks, SHAPE_MIN_SPHERE_STACKS);
  double c[SHAPE_MAX_DIVISIONS + 1], s[SHAPE_MAX_DIVISIONS + 1];
  double ra, za, rb, zb;
  int i, j;

  if (ns == 0 || nt == 0)
    return;
  circle_table(c, s, ns, -1.0);

  /* Top cap: the real triangles of freeglut's pole strip. */
  ra = sin(SHAPE_PI / nt);
  za = cos(SHAPE_PI / nt);
  glBegin(GL_TRIANGLES);
  for (j = 0; j < ns; j++) {
    sphere_vertex(radius, c[j], s[j], ra, za);
    emit(0.0, 0.0, 1.0, 0.0, 0.0, radius);
    sphere_vertex(radius, c[j + 1], s[j + 1], ra, za);
  }
  glEnd();

  /* One strip per stack between ring i (upper) and ring i + 1. */
  for (i = 1; i < nt - 1; i++) {
    ra = sin(SHAPE_PI * i / nt);
    za = cos(SHAPE_PI * i / nt);
    rb = sin(SHAPE_PI * (i + 1) / nt);
    zb = cos(SHAPE_PI * (i + 1) / nt);
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= ns; j++) {
      sphere_vertex(radius, c[j], s[j], rb, zb);
      sphere_vertex(radius, c[j], s[j], ra, za);
    }
    glEnd();
  }

  /* Bottom cap. */
  rb = sin(SHAPE_PI * (nt - 1) / nt);
  zb = cos(SHAPE_PI * (nt - 1) / nt);
  glBegin(GL_TRIANGLES);
  for (j = 0; j < ns; j++) {
    emit(0.0, 0.0, -1.0, 0.0, 0.0, -radius);
    sphere_vertex(radius, c[j], s[j], rb, zb);
    sphere_vertex(radius, c[j + 1], s[j + 1], rb, zb);
  }
  glEnd();
}

void shape_wire_sphere(GLdouble radius, GLint slices, GLint stacks)
{
  int ns = clamp_divisions(slices, SHAPE_MIN_SPHERE_SLICES);
  int nt = clamp_divisions(stacks, SHAPE_MIN_SPHERE_STACKS);
  double c[SHAPE_MAX_DIVISIONS + 1], s[SHAPE_MAX_DIVISIONS + 1];
  int i, j;

  if (ns == 0 || nt == 0)
    return;
  circle_table(c, s, ns, -1.0);

  /* Meridians pole to pole, then the latitude rings, as freeglut. */
  for (j = 0; j < ns; j++) {
    glBegin(GL_LINE_STRIP);
    emit(0.0, 0.0, 1.0, 0.0, 0.0, radius);
    for (i = 1; i < nt; i++)
      sphere_vertex(radius, c[j], s[j],
                    sin(SHAPE_PI * i / nt), cos(SHAPE_PI * i / nt));
    emit(0.0, 0.0, -1.0, 0.0, 0.0, -radius);
    glEnd();
  }
  for (i = 1; i < nt; i++) {
    double r = sin(SHAPE_PI * i / nt), z = cos(SHAPE_PI * i / nt);

    glBegin(GL_LINE_LOOP);
    for (j = 0; j < ns; j++)
      sphere_vertex(radius, c[j], s[j], r, z);
    glEnd();
  }
}

/* --------------------------------------------------------------- torus */

static void torus_vertex(double inner, double outer,
                         double cring, double sring,
                         double cside, double sside)
{
  double d = outer + cside * inner;

  emit(cring * cside, sring * cside, sside,
       cring * d, sring * d, sside * inner);
}

void shape_solid_torus(GLdouble inner_radius, GLdouble outer_radius,
                       GLint sides, GLint rings)
{
  int nsd = clamp_divisions(sides, SHAPE_MIN_TORUS_SIDES);
  int nr = clamp_divisions(rings, SHAPE_MIN_TORUS_RINGS);
  double c[SHAPE_MAX_DIVISIONS + 1], s[SHAPE_MAX_DIVISIONS + 1];
  int i, j;

  if (nsd == 0 || nr == 0)
    return;
  /* Rings go counter-clockwise around z, sides clockwise, as freeglut. */
  circle_table(c, s, nr, 1.0);

  /* One strip per side, running once around the ring. */
  for (i = 0; i < nsd; i++) {
    double ca, sa, cb, sb;

    circle_point(i, nsd, -1.0, &ca, &sa);
    circle_point(i + 1, nsd, -1.0, &cb, &sb);
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= nr; j++) {
      torus_vertex(inner_radius, outer_radius, c[j], s[j], ca, sa);
      torus_vertex(inner_radius, outer_radius, c[j], s[j], cb, sb);
    }
    glEnd();
  }
}

void shape_wire_torus(GLdouble inner_radius, GLdouble outer_radius,
                      GLint sides, GLint rings)
{
  int nsd = clamp_divisions(sides, SHAPE_MIN_TORUS_SIDES);
  int nr = clamp_divisions(rings, SHAPE_MIN_TORUS_RINGS);
  double c[SHAPE_MAX_DIVISIONS + 1], s[SHAPE_MAX_DIVISIONS + 1];
  int i, j;

  if (nsd == 0 || nr == 0)
    return;
  circle_table(c, s, nsd, -1.0);

  /* Cross-section circles first, then the circles around z, as freeglut. */
  for (j = 0; j < nr; j++) {
    double cr, sr;

    circle_point(j, nr, 1.0, &cr, &sr);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < nsd; i++)
      torus_vertex(inner_radius, outer_radius, cr, sr, c[i], s[i]);
    glEnd();
  }
  for (i = 0; i < nsd; i++) {
    glBegin(GL_LINE_LOOP);
    for (j = 0; j < nr; j++) {
      double cr, sr;

      circle_point(j, nr, 1.0, &cr, &sr);
      torus_vertex(inner_radius, outer_radius, cr, sr, c[i], s[i]);
    }
    glEnd();
  }
}

/* ---------------------------------------------------------------- cone */

/* The side normal's radial and z components: the slope's perpendicular.
 * Dividing by the larger magnitude first keeps hypot finite for any finite
 * input, and a cone with neither base nor height still gets a unit
 * normal instead of 0/0. */
static void cone_slope(double base, double height, double *cosn, double *sinn)
{
  double m = fmax(fabs(base), fabs(height));
  double h, b, len;

  if (!(m > 0.0)) {
    *cosn = 0.0;
    *sinn = 1.0;
    return;
  }
  h = height / m;
  b = base / m;
  len = hypot(h, b);
  *cosn = h / len;
  *sinn = b / len;
}

/* Vertex on side ring i of nt (ring nt is the apex), slice (c, s). */
static void cone_vertex(double base, double height, int i, int nt,
                        double c, double s, double cosn, double sinn)
{
  double r = base * (double)(nt - i) / (double)nt;
  double z = height * (double)i / (double)nt;

  emit(c * cosn, s * cosn, sinn, c * r, s * r, z);
}

void shape_solid_cone(GLdouble base, GLdouble height, GLint slices,
                      GLint stacks)
{
  int ns = clamp_divisions(slices, SHAPE_MIN_CONE_SLICES);
  int nt = clamp_divisions(stacks, SHAPE_MIN_CONE_STACKS);
  double c[SHAPE_MAX_DIVISIONS + 1], s[SHAPE_MAX_DIVISIONS + 1];
  double cosn, sinn;
  int i, j;

  if (ns == 0 || nt == 0)
    return;
  circle_table(c, s, ns, -1.0);
  cone_slope(base, height, &cosn, &sinn);

  /* Base disc, facing -z. */
  glBegin(GL_TRIANGLES);
  for (j = 0; j < ns; j++) {
    emit(0.0, 0.0, -1.0, 0.0, 0.0, 0.0);
    emit(0.0, 0.0, -1.0, c[j] * base, s[j] * base, 0.0);
    emit(0.0, 0.0, -1.0, c[j + 1] * base, s[j + 1] * base, 0.0);
  }
  glEnd();

  /* Side stacks below the top one, one strip each. */
  for (i = 0; i < nt - 1; i++) {
    glBegin(GL_TRIANGLE_STRIP);
    for (j = 0; j <= ns; j++) {
      cone_vertex(base, height, i, nt, c[j], s[j], cosn, sinn);
      cone_vertex(base, height, i + 1, nt, c[j], s[j], cosn, sinn);
    }
    glEnd();
  }

  /* Top stack: its upper ring is the apex, so half of freeglut's strip
   * triangles have zero area; the others keep the per-slice apex normal. */
  glBegin(GL_TRIANGLES);
  for (j = 0; j < ns; j++) {
    cone_vertex(base, height, nt - 1, nt, c[j], s[j], cosn, sinn);
    cone_vertex(base, height, nt, nt, c[j], s[j], cosn, sinn);
    cone_vertex(base, height, nt - 1, nt, c[j + 1], s[j + 1], cosn, sinn);
  }
  glEnd();
}

void shape_wire_cone(GLdouble base, GLdouble height, GLint slices,
                     GLint stacks)
{
  int ns = clamp_divisions(slices, SHAPE_MIN_CONE_SLICES);
  int nt = clamp_divisions(stacks, SHAPE_MIN_CONE_STACKS);
  double c[SHAPE_MAX_DIVISIONS + 1], s[SHAPE_MAX_DIVISIONS + 1];
  double cosn, sinn;
  int i, j;

  if (ns == 0 || nt == 0)
    return;
  circle_table(c, s, ns, -1.0);
  cone_slope(base, height, &cosn, &sinn);

  /* Base-to-apex lines, then one loop per ring from the base up (the apex
   * ring is a point and gets none), as freeglut. */
  glBegin(GL_LINES);
  for (j = 0; j < ns; j++) {
    cone_vertex(base, height, 0, nt, c[j], s[j], cosn, sinn);
    cone_vertex(base, height, nt, nt, c[j], s[j], cosn, sinn);
  }
  glEnd();
  for (i = 0; i < nt; i++) {
    glBegin(GL_LINE_LOOP);
    for (j = 0; j < ns; j++)
      cone_vertex(base, height, i, nt, c[j], s[j], cosn, sinn);
    glEnd();
  }
}

/* -------------------------------------------------------------- teapot */

/*
 * Martin Newell's teapot (public domain) in freeglut 3's compact form
 * (fg_teapot_data.h): 10 bicubic Bezier patches over 129 unique control
 * points, in the original z-up coordinates.  Patches 0-5 (rim, body, lid,
 * bottom) cover one quadrant and are rotated into the other three; patches
 * 6-9 (handle, spout) cover the y <= 0 half and are mirrored.  The bottom
 * (patch 5) is freeglut's addition to Newell's open-bottomed data.
 */
#define TEAPOT_PATCHES 10
#define TEAPOT_ROTATED_PATCHES 6

static const unsigned char teapot_patch[TEAPOT_PATCHES][16] = {
  /* rim */
  { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15 },
  /* body */
  { 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27 },
  { 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39 },
  /* lid */
  { 40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51 },
  { 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63 },
  /* bottom */
  { 64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36 },
  /* handle */
  { 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88 },
  { 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100 },
  /* spout */
  { 101, 102, 103, 104, 105, 106, 107, 108,
    109, 110, 111, 112, 113, 114, 115, 116 },
  { 113, 114, 115, 116, 117, 118, 119, 120,
    121, 122, 123, 124, 125, 126, 127, 128 }
};

static const double teapot_cp[129][3] = {
  {  1.4,      0.0,     2.4     }, {  1.4,     -0.784,   2.4     },
  {  0.784,   -1.4,     2.4     }, {  0.0,     -1.4,     2.4     },
  {  1.3375,   0.0,     2.53125 }, {  1.3375,  -0.749,   2.53125 },
  {  0.749,   -1.3375,  2.53125 }, {  0.0,     -1.3375,  2.53125 },
  {  1.4375,   0.0,     2.53125 }, {  1.4375,  -0.805,   2.53125 },
  {  0.805,   -1.4375,  2.53125 }, {  0.0,     -1.4375,  2.53125 },
  {  1.5,      0.0,     2.4     }, {  1.5,     -0.84,    2.4     },
  {  0.84,    -1.5,     2.4     }, {  0.0,     -1.5,     2.4     },
  {  1.75,     0.0,     1.875   }, {  1.75,    -0.98,    1.875   },
  {  0.98,    -1.75,    1.875   }, {  0.0,     -1.75,    1.875   },
  {  2.0,      0.0,     1.35    }, {  2.0,     -1.12,    1.35    },
  {  1.12,    -2.0,     1.35    }, {  0.0,     -2.0,     1.35    },
  {  2.0,      0.0,     0.9     }, {  2.0,     -1.12,    0.9     },
  {  1.12,    -2.0,     0.9     }, {  0.0,     -2.0,     0.9     },
  {  2.0,      0.0,     0.45    }, {  2.0,     -1.12,    0.45    },
  {  1.12,    -2.0,     0.45    }, {  0.0,     -2.0,     0.45    },
  {  1.5,      0.0,     0.225   }, {  1.5,     -0.84,    0.225   },
  {  0.84,    -1.5,     0.225   }, {  0.0,     -1.5,     0.225   },
  {  1.5,      0.0,     0.15    }, {  1.5,     -0.84,    0.15    },
  {  0.84,    -1.5,     0.15    }, {  0.0,     -1.5,     0.15    },
  {  0.0,      0.0,     3.15    }, {  0.0,     -0.002,   3.15    },
  {  0.002,    0.0,     3.15    }, {  0.8,      0.0,     3.15    },
  {  0.8,     -0.45,    3.15    }, {  0.45,    -0.8,     3.15    },
  {  0.0,     -0.8,     3.15    }, {  0.0,      0.0,     2.85    },
  {  0.2,      0.0,     2.7     }, {  0.2,     -0.112,   2.7     },
  {  0.112,   -0.2,     2.7     }, {  0.0,     -0.2,     2.7     },
  {  0.4,      0.0,     2.55    }, {  0.4,     -0.224,   2.55    },
  {  0.224,   -0.4,     2.55    }, {  0.0,     -0.4,     2.55    },
  {  1.3,      0.0,     2.55    }, {  1.3,     -0.728,   2.55    },
  {  0.728,   -1.3,     2.55    }, {  0.0,     -1.3,     2.55    },
  {  1.3,      0.0,     2.4     }, {  1.3,     -0.728,   2.4     },
  {  0.728,   -1.3,     2.4     }, {  0.0,     -1.3,     2.4     },
  {  0.0,      0.0,     0.0     }, {  0.0,     -1.425,   0.0     },
  {  0.798,   -1.425,   0.0     }, {  1.425,   -0.798,   0.0     },
  {  1.425,    0.0,     0.0     }, {  0.0,     -1.5,     0.075   },
  {  0.84,    -1.5,     0.075   }, {  1.5,     -0.84,    0.075   },
  {  1.5,      0.0,     0.075   }, { -1.6,      0.0,     2.025   },
  { -1.6,     -0.3,     2.025   }, { -1.5,     -0.3,     2.25    },
  { -1.5,      0.0,     2.25    }, { -2.3,      0.0,     2.025   },
  { -2.3,     -0.3,     2.025   }, { -2.5,     -0.3,     2.25    },
  { -2.5,      0.0,     2.25    }, { -2.7,      0.0,     2.025   },
  { -2.7,     -0.3,     2.025   }, { -3.0,     -0.3,     2.25    },
  { -3.0,      0.0,     2.25    }, { -2.7,      0.0,     1.8     },
  { -2.7,     -0.3,     1.8     }, { -3.0,     -0.3,     1.8     },
  { -3.0,      0.0,     1.8     }, { -2.7,      0.0,     1.575   },
  { -2.7,     -0.3,     1.575   }, { -3.0,     -0.3,     1.35    },
  { -3.0,      0.0,     1.35    }, { -2.5,      0.0,     1.125   },
  { -2.5,     -0.3,     1.125   }, { -2.65,    -0.3,     0.9375  },
  { -2.65,     0.0,     0.9375  }, { -2.0,      0.0,     0.9     },
  { -2.0,     -0.3,     0.9     }, { -1.9,     -0.3,     0.6     },
  { -1.9,      0.0,     0.6     }, {  1.7,      0.0,     1.425   },
  {  1.7,     -0.66,    1.425   }, {  1.7,     -0.66,    0.6     },
  {  1.7,      0.0,     0.6     }, {  2.6,      0.0,     1.425   },
  {  2.6,     -0.66,    1.425   }, {  3.1,     -0.66,    0.825   },
  {  3.1,      0.0,     0.825   }, {  2.3,      0.0,     2.1     },
  {  2.3,     -0.25,    2.1     }, {  2.4,     -0.25,    2.025   },
  {  2.4,      0.0,     2.025   }, {  2.7,      0.0,     2.4     },
  {  2.7,     -0.25,    2.4     }, {  3.3,     -0.25,    2.4     },
  {  3.3,      0.0,     2.4     }, {  2.8,      0.0,     2.475   },
  {  2.8,     -0.25,    2.475   }, {  3.525,   -0.25,    2.49375 },
  {  3.525,    0.0,     2.49375 }, {  2.9,      0.0,     2.475   },
  {  2.9,     -0.15,    2.475   }, {  3.45,    -0.15,    2.5125  },
  {  3.45,     0.0,     2.5125  }, {  2.8,      0.0,     2.4     },
  {  2.8,     -0.15,    2.4     }, {  3.2,     -0.15,    2.4     },
  {  3.2,      0.0,     2.4     }
};

/* freeglut 3's samples per patch edge (GLUT_SOLID_N_SUBDIV and
 * GLUT_WIRE_N_SUBDIV). */
#define TEAPOT_SOLID_GRID 8
#define TEAPOT_WIRE_GRID 10
#define TEAPOT_MAX_GRID 10

/* freeglut 3 lowers the teapot by 1.575 (not GLUT's 1.5) so that it is
 * centred vertically on the origin. */
#define TEAPOT_Z_OFFSET 1.575

/* One evaluated patch at unit scale.  Everything is computed at size 1 and
 * scaled on output: the normals then don't depend on size (as in freeglut,
 * where both tangents scale alike) and stay defined for size 0. */
typedef struct {
  double pos[TEAPOT_MAX_GRID][TEAPOT_MAX_GRID][3];
  double nrm[TEAPOT_MAX_GRID][TEAPOT_MAX_GRID][3];
} teapot_grid;

/* Cubic Bernstein basis and its derivative at t. */
static void bernstein3(double t, double b[4], double d[4])
{
  double it = 1.0 - t;

  b[0] = it * it * it;
  b[1] = 3.0 * t * it * it;
  b[2] = 3.0 * t * t * it;
  b[3] = t * t * t;
  d[0] = -3.0 * it * it;
  d[1] = 3.0 * it * it - 6.0 * t * it;
  d[2] = 6.0 * t * it - 3.0 * t * t;
  d[3] = 3.0 * t * t;
}

/* A patch's 4 x 4 control points; a struct so that it can be passed as
 * const without C11's array-qualifier pitfall. */
typedef struct {
  double p[4][4][3];
} teapot_hull;

/* Control points of a patch turned to GL's y-up frame, as freeglut's
 * built-in rotation by 270 degrees about x: (x, y, z) -> (x, z, -y). */
static void teapot_control_points(int patch, teapot_hull *h)
{
  int i, j;

  for (i = 0; i < 4; i++) {
    for (j = 0; j < 4; j++) {
      const double *p = teapot_cp[teapot_patch[patch][i * 4 + j]];

      h->p[i][j][0] = p[0];
      h->p[i][j][1] = p[2] - TEAPOT_Z_OFFSET;
      h->p[i][j][2] = -p[1];
    }
  }
}

/* Surface point and the normal dS/dv x dS/du, which points out of the
 * teapot with u running down the control rows and v along them.  Returns
 * 0 where the tangents are (nearly) parallel or vanish, as at a pole. */
static int patch_eval(const teapot_hull *h, double u, double v,
                      double pos[3], double nrm[3])
{
  double bu[4], du[4], bv[4], dv[4];
  double su[3] = { 0, 0, 0 }, sv[3] = { 0, 0, 0 }, len;
  int i, j, k;

  bernstein3(u, bu, du);
  bernstein3(v, bv, dv);
  for (k = 0; k < 3; k++)
    pos[k] = 0.0;
  for (i = 0; i < 4; i++) {
    for (j = 0; j < 4; j++) {
      for (k = 0; k < 3; k++) {
        pos[k] += bu[i] * bv[j] * h->p[i][j][k];
        su[k] += du[i] * bv[j] * h->p[i][j][k];
        sv[k] += bu[i] * dv[j] * h->p[i][j][k];
      }
    }
  }
  nrm[0] = sv[1] * su[2] - sv[2] * su[1];
  nrm[1] = sv[2] * su[0] - sv[0] * su[2];
  nrm[2] = sv[0] * su[1] - sv[1] * su[0];
  len = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
  if (!(len > 1e-12))
    return 0;
  for (k = 0; k < 3; k++)
    nrm[k] /= len;
  return 1;
}

static void teapot_eval(int patch, int grid, teapot_grid *g)
{
  teapot_hull h;
  int r, c;

  teapot_control_points(patch, &h);
  for (r = 0; r < grid; r++) {
    double u = (double)r / (grid - 1);

    for (c = 0; c < grid; c++) {
      double v = (double)c / (grid - 1);
      double *n = g->nrm[r][c];

      if (!patch_eval(&h, u, v, g->pos[r][c], n)) {
        /* A vanishing tangent: take the normal just inside the patch,
         * which tends to the true one; the up vector is a last resort so
         * that no NaN can ever reach glNormal. */
        double pos[3];
        double du = r < grid / 2 ? 1e-4 : -1e-4;
        double dv = c < grid / 2 ? 1e-4 : -1e-4;

        if (!patch_eval(&h, u + du, v, pos, n) &&
            !patch_eval(&h, u, v + dv, pos, n) &&
            !patch_eval(&h, u + du, v + dv, pos, n)) {
          n[0] = 0.0;
          n[1] = 1.0;
          n[2] = 0.0;
        }
      }
      /* The first rows of the lid and of the bottom are poles of
       * revolution: the axis is the exact normal there, and it is what
       * freeglut forces.  The bottom's row is one point already; the
       * lid's is a loop 0.002 wide in Newell's data that runs the wrong
       * way round, so the slivers touching it would face inwards.
       * Snapping it onto the knob's tip (control point 40, where the loop
       * starts and ends) makes those slivers zero-area, and they are
       * skipped like the bottom's. */
      if (r == 0 && (patch == 3 || patch == 5)) {
        if (patch == 3) {
          g->pos[r][c][0] = h.p[0][0][0];
          g->pos[r][c][1] = h.p[0][0][1];
          g->pos[r][c][2] = h.p[0][0][2];
        }
        n[0] = 0.0;
        n[1] = patch == 3 ? 1.0 : -1.0;
        n[2] = 0.0;
      }
    }
  }
}

static int teapot_copies(int patch)
{
  return patch < TEAPOT_ROTATED_PATCHES ? 4 : 2;
}

/* Sample (r, c) of copy `copy` of an evaluated patch: rotations by 0, 90,
 * 180 and 270 degrees about y for the rotated patches; for the mirrored
 * ones copy 1 negates z and reads the rows in reverse, so that the mirror
 * image keeps the original's winding.  Same transforms as freeglut. */
static void teapot_sample(const teapot_grid *g, int grid, int patch,
                          int copy, int r, int c, double p[3], double n[3])
{
  int mirrored = patch >= TEAPOT_ROTATED_PATCHES;
  int row = mirrored && copy == 1 ? grid - 1 - r : r;
  const double *sp = g->pos[row][c];
  const double *sn = g->nrm[row][c];
  int k;

  if (mirrored) {
    double zs = copy == 1 ? -1.0 : 1.0;

    p[0] = sp[0]; p[1] = sp[1]; p[2] = zs * sp[2];
    n[0] = sn[0]; n[1] = sn[1]; n[2] = zs * sn[2];
    return;
  }
  for (k = 0; k < 2; k++) {
    const double *s = k == 0 ? sp : sn;
    double *d = k == 0 ? p : n;

    switch (copy) {
    case 0: d[0] =  s[0]; d[1] = s[1]; d[2] =  s[2]; break;
    case 1: d[0] =  s[2]; d[1] = s[1]; d[2] = -s[0]; break;
    case 2: d[0] = -s[0]; d[1] = s[1]; d[2] = -s[2]; break;
    default: d[0] = -s[2]; d[1] = s[1]; d[2] =  s[0]; break;
    }
  }
}

/* Emits one triangle of the solid teapot, skipping those collapsed to a
 * line at the lid's and bottom's poles: they rasterise nothing and have no
 * facing. */
static void teapot_triangle(const teapot_grid *g, int grid, int patch,
                            int copy, const int rc[3][2], double scale)
{
  double p[3][3], n[3][3], e1[3], e2[3], x[3];
  int k;

  for (k = 0; k < 3; k++)
    teapot_sample(g, grid, patch, copy, rc[k][0], rc[k][1], p[k], n[k]);
  for (k = 0; k < 3; k++) {
    e1[k] = p[1][k] - p[0][k];
    e2[k] = p[2][k] - p[0][k];
  }
  x[0] = e1[1] * e2[2] - e1[2] * e2[1];
  x[1] = e1[2] * e2[0] - e1[0] * e2[2];
  x[2] = e1[0] * e2[1] - e1[1] * e2[0];
  if (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] < 1e-24)
    return;
  for (k = 0; k < 3; k++) {
    glTexCoord2d((double)rc[k][0] / (grid - 1), (double)rc[k][1] / (grid - 1));
    emit(n[k][0], n[k][1], n[k][2],
         p[k][0] * scale, p[k][1] * scale, p[k][2] * scale);
  }
}

void shape_solid_teapot(GLdouble size)
{
  const int grid = TEAPOT_SOLID_GRID;
  /* The patch data is 2 units across the body; GLUT scales by size / 2. */
  const double scale = 0.5 * size;
  teapot_grid g;
  int patch, copy, r, c;

  glBegin(GL_TRIANGLES);
  for (patch = 0; patch < TEAPOT_PATCHES; patch++) {
    teapot_eval(patch, grid, &g);
    for (copy = 0; copy < teapot_copies(patch); copy++) {
      for (r = 0; r < grid - 1; r++) {
        for (c = 0; c < grid - 1; c++) {
          /* Quad A (r,c), B (r+1,c), C (r+1,c+1), D (r,c+1), drawn as
           * ABC and ACD in freeglut's order: clockwise seen from outside,
           * as GLUT's teapot has always been, so a course program that
           * culls or lights it renders the same pixels here. */
          const int t1[3][2] = { { r, c }, { r + 1, c }, { r + 1, c + 1 } };
          const int t2[3][2] = { { r, c }, { r + 1, c + 1 }, { r, c + 1 } };

          teapot_triangle(&g, grid, patch, copy, t1, scale);
          teapot_triangle(&g, grid, patch, copy, t2, scale);
        }
      }
    }
  }
  glEnd();
}

static void teapot_wire_vertex(const teapot_grid *g, int grid, int patch,
                               int copy, int r, int c, double scale)
{
  double p[3], n[3];

  teapot_sample(g, grid, patch, copy, r, c, p, n);
  emit(n[0], n[1], n[2], p[0] * scale, p[1] * scale, p[2] * scale);
}

void shape_wire_teapot(GLdouble size)
{
  const int grid = TEAPOT_WIRE_GRID;
  const double scale = 0.5 * size;
  teapot_grid g;
  int pass, patch, copy, a, b;

  /* freeglut draws every patch's lines of constant v first, then every
   * patch's lines of constant u; re-evaluating the patches for the second
   * pass is cheaper than keeping 32 grids around. */
  for (pass = 0; pass < 2; pass++) {
    for (patch = 0; patch < TEAPOT_PATCHES; patch++) {
      teapot_eval(patch, grid, &g);
      for (copy = 0; copy < teapot_copies(patch); copy++) {
        for (a = 0; a < grid; a++) {
          glBegin(GL_LINE_STRIP);
          for (b = 0; b < grid; b++) {
            if (pass == 0)
              teapot_wire_vertex(&g, grid, patch, copy, b, a, scale);
            else
              teapot_wire_vertex(&g, grid, patch, copy, a, b, scale);
          }
          glEnd();
        }
      }
    }
  }
}
