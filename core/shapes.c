/*
 * shapes.c - GLUT's polyhedra and round shapes, as freeglut 3.x's
 * fg_geometry.c computes and draws them.
 *
 * The data tables and the arithmetic below are ported from freeglut's
 * fg_geometry.c, which carries this notice:
 *
 *   Copyright (c) 1999-2000 Pawel W. Olszta. All Rights Reserved.
 *   Written by Pawel W. Olszta, <olszta@sourceforge.net>
 *
 *   Permission is hereby granted, free of charge, to any person obtaining a
 *   copy of this software and associated documentation files (the "Software"),
 *   to deal in the Software without restriction, including without limitation
 *   the rights to use, copy, modify, merge, publish, distribute, sublicense,
 *   and/or sell copies of the Software, and to permit persons to whom the
 *   Software is furnished to do so, subject to the following conditions:
 *
 *   The above copyright notice and this permission notice shall be included
 *   in all copies or substantial portions of the Software.
 *
 *   THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS
 *   OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
 *   FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT.  IN NO EVENT SHALL
 *   PAWEL W. OLSZTA BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER
 *   IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
 *   CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
 *
 * Why every GLfloat and every cast matters: a lit pixel's colour is a
 * function of the vertex and normal values, and one float rounding step
 * (float * float, or a sin taken in double and then rounded to float)
 * moves some pixels by one colour level.  So each expression keeps
 * freeglut's types and evaluation order: float operands stay float (C11
 * with SSE evaluates float arithmetic in float, FLT_EVAL_METHOD 0), sin,
 * cos and sqrt are the double functions freeglut calls, and the result is
 * rounded to float where freeglut rounds it.  The index arrays, the draw
 * calls and their primitives are freeglut's too (see shape_emit.h).
 */
#include "shapes.h"
#include "shape_emit.h"

#include <math.h>
#include <stdlib.h>

/* M_PI is POSIX, not C11; freeglut rounds it to float before use. */
#define SHAPE_PI 3.14159265358979323846

/* ------------------------------------------------ polyhedra: the data */

#define CUBE_NUM_VERT 8
#define CUBE_NUM_FACES 6
#define CUBE_NUM_EDGE_PER_FACE 4
static const GLfloat cube_v[CUBE_NUM_VERT * 3] = {
   .5f, .5f, .5f,   -.5f, .5f, .5f,   -.5f,-.5f, .5f,    .5f,-.5f, .5f,
   .5f,-.5f,-.5f,    .5f, .5f,-.5f,   -.5f, .5f,-.5f,   -.5f,-.5f,-.5f
};
static const GLfloat cube_n[CUBE_NUM_FACES * 3] = {
   0.0f, 0.0f, 1.0f,   1.0f, 0.0f, 0.0f,   0.0f, 1.0f, 0.0f,
  -1.0f, 0.0f, 0.0f,   0.0f,-1.0f, 0.0f,   0.0f, 0.0f,-1.0f
};
static const GLubyte cube_vi[CUBE_NUM_FACES * CUBE_NUM_EDGE_PER_FACE] = {
  0,1,2,3,  0,3,4,5,  0,5,6,1,  1,6,7,2,  7,4,3,2,  4,7,6,5
};

/* Two pentagons on each face of a cube: (+-x, 0, z), (+-1, 1, 1), (0, z, x)
 * with x = (-1 + sqrt(5))/2 and z = (1 + sqrt(5))/2. */
#define DODECAHEDRON_NUM_VERT 20
#define DODECAHEDRON_NUM_FACES 12
#define DODECAHEDRON_NUM_EDGE_PER_FACE 5
static const GLfloat dodecahedron_v[DODECAHEDRON_NUM_VERT * 3] = {
             0.0f,  1.61803398875f,  0.61803398875f,
  -          1.0f,            1.0f,            1.0f,
  -0.61803398875f,            0.0f,  1.61803398875f,
   0.61803398875f,            0.0f,  1.61803398875f,
             1.0f,            1.0f,            1.0f,
             0.0f,  1.61803398875f, -0.61803398875f,
             1.0f,            1.0f, -          1.0f,
   0.61803398875f,            0.0f, -1.61803398875f,
  -0.61803398875f,            0.0f, -1.61803398875f,
  -          1.0f,            1.0f, -          1.0f,
             0.0f, -1.61803398875f,  0.61803398875f,
             1.0f, -          1.0f,            1.0f,
  -          1.0f, -          1.0f,            1.0f,
             0.0f, -1.61803398875f, -0.61803398875f,
  -          1.0f, -          1.0f, -          1.0f,
             1.0f, -          1.0f, -          1.0f,
   1.61803398875f, -0.61803398875f,            0.0f,
   1.61803398875f,  0.61803398875f,            0.0f,
  -1.61803398875f,  0.61803398875f,            0.0f,
  -1.61803398875f, -0.61803398875f,            0.0f
};
static const GLfloat dodecahedron_n[DODECAHEDRON_NUM_FACES * 3] = {
              0.0f,  0.525731112119f,  0.850650808354f,
              0.0f,  0.525731112119f, -0.850650808354f,
              0.0f, -0.525731112119f,  0.850650808354f,
              0.0f, -0.525731112119f, -0.850650808354f,
   0.850650808354f,             0.0f,  0.525731112119f,
  -0.850650808354f,             0.0f,  0.525731112119f,
   0.850650808354f,             0.0f, -0.525731112119f,
  -0.850650808354f,             0.0f, -0.525731112119f,
   0.525731112119f,  0.850650808354f,             0.0f,
   0.525731112119f, -0.850650808354f,             0.0f,
  -0.525731112119f,  0.850650808354f,             0.0f,
  -0.525731112119f, -0.850650808354f,             0.0f
};
static const GLubyte dodecahedron_vi[DODECAHEDRON_NUM_FACES * DODECAHEDRON_NUM_EDGE_PER_FACE] = {
   0,  1,  2,  3,  4,     5,  6,  7,  8,  9,    10, 11,  3,  2, 12,    13, 14,  8,  7, 15,
   3, 11, 16, 17,  4,     2,  1, 18, 19, 12,     7,  6, 17, 16, 15,     8, 14, 19, 18,  9,
  17,  6,  5,  0,  4,    16, 11, 10, 13, 15,    18,  1,  0,  5,  9,    19, 14, 13, 10, 12
};

#define ICOSAHEDRON_NUM_VERT 12
#define ICOSAHEDRON_NUM_FACES 20
#define ICOSAHEDRON_NUM_EDGE_PER_FACE 3
static const GLfloat icosahedron_v[ICOSAHEDRON_NUM_VERT * 3] = {
              1.0f,             0.0f,             0.0f,
   0.447213595500f,  0.894427191000f,             0.0f,
   0.447213595500f,  0.276393202252f,  0.850650808354f,
   0.447213595500f, -0.723606797748f,  0.525731112119f,
   0.447213595500f, -0.723606797748f, -0.525731112119f,
   0.447213595500f,  0.276393202252f, -0.850650808354f,
  -0.447213595500f, -0.894427191000f,             0.0f,
  -0.447213595500f, -0.276393202252f,  0.850650808354f,
  -0.447213595500f,  0.723606797748f,  0.525731112119f,
  -0.447213595500f,  0.723606797748f, -0.525731112119f,
  -0.447213595500f, -0.276393202252f, -0.850650808354f,
  -           1.0f,             0.0f,             0.0f
};
static const GLfloat icosahedron_n[ICOSAHEDRON_NUM_FACES * 3] = {
   0.760845213037948f,  0.470228201835026f,  0.341640786498800f,
   0.760845213036861f, -0.179611190632978f,  0.552786404500000f,
   0.760845213033849f, -0.581234022404097f,                0.0f,
   0.760845213036861f, -0.179611190632978f, -0.552786404500000f,
   0.760845213037948f,  0.470228201835026f, -0.341640786498800f,
   0.179611190628666f,  0.760845213037948f,  0.552786404498399f,
   0.179611190634277f, -0.290617011204044f,  0.894427191000000f,
   0.179611190633958f, -0.940456403667806f,                0.0f,
   0.179611190634278f, -0.290617011204044f, -0.894427191000000f,
   0.179611190628666f,  0.760845213037948f, -0.552786404498399f,
  -0.179611190633958f,  0.940456403667806f,                0.0f,
  -0.179611190634277f,  0.290617011204044f,  0.894427191000000f,
  -0.179611190628666f, -0.760845213037948f,  0.552786404498399f,
  -0.179611190628666f, -0.760845213037948f, -0.552786404498399f,
  -0.179611190634277f,  0.290617011204044f, -0.894427191000000f,
  -0.760845213036861f,  0.179611190632978f, -0.552786404500000f,
  -0.760845213033849f,  0.581234022404097f,                0.0f,
  -0.760845213036861f,  0.179611190632978f,  0.552786404500000f,
  -0.760845213037948f, -0.470228201835026f,  0.341640786498800f,
  -0.760845213037948f, -0.470228201835026f, -0.341640786498800f
};
static const GLubyte icosahedron_vi[ICOSAHEDRON_NUM_FACES * ICOSAHEDRON_NUM_EDGE_PER_FACE] = {
   0,  1,  2,    0,  2,  3,    0,  3,  4,    0,  4,  5,    0,  5,  1,
   1,  8,  2,    2,  7,  3,    3,  6,  4,    4, 10,  5,    5,  9,  1,
   1,  9,  8,    2,  8,  7,    3,  7,  6,    4,  6, 10,    5, 10,  9,
  11,  9, 10,   11,  8,  9,   11,  7,  8,   11,  6,  7,   11, 10,  6
};

#define OCTAHEDRON_NUM_VERT 6
#define OCTAHEDRON_NUM_FACES 8
#define OCTAHEDRON_NUM_EDGE_PER_FACE 3
static const GLfloat octahedron_v[OCTAHEDRON_NUM_VERT * 3] = {
   1.f,  0.f,  0.f,    0.f,  1.f,  0.f,    0.f,  0.f,  1.f,
  -1.f,  0.f,  0.f,    0.f, -1.f,  0.f,    0.f,  0.f, -1.f
};
static const GLfloat octahedron_n[OCTAHEDRON_NUM_FACES * 3] = {
   0.577350269189f, 0.577350269189f, 0.577350269189f,    /* sqrt(1/3) */
   0.577350269189f, 0.577350269189f,-0.577350269189f,
   0.577350269189f,-0.577350269189f, 0.577350269189f,
   0.577350269189f,-0.577350269189f,-0.577350269189f,
  -0.577350269189f, 0.577350269189f, 0.577350269189f,
  -0.577350269189f, 0.577350269189f,-0.577350269189f,
  -0.577350269189f,-0.577350269189f, 0.577350269189f,
  -0.577350269189f,-0.577350269189f,-0.577350269189f
};
static const GLubyte octahedron_vi[OCTAHEDRON_NUM_FACES * OCTAHEDRON_NUM_EDGE_PER_FACE] = {
  0, 1, 2,   0, 5, 1,   0, 2, 4,   0, 4, 5,   3, 2, 1,   3, 1, 5,   3, 4, 2,   3, 5, 4
};

#define RHOMBICDODECAHEDRON_NUM_VERT 14
#define RHOMBICDODECAHEDRON_NUM_FACES 12
#define RHOMBICDODECAHEDRON_NUM_EDGE_PER_FACE 4
static const GLfloat rhombicdodecahedron_v[RHOMBICDODECAHEDRON_NUM_VERT * 3] = {
              0.0f,             0.0f,  1.0f,
   0.707106781187f,             0.0f,  0.5f,
              0.0f,  0.707106781187f,  0.5f,
  -0.707106781187f,             0.0f,  0.5f,
              0.0f, -0.707106781187f,  0.5f,
   0.707106781187f,  0.707106781187f,  0.0f,
  -0.707106781187f,  0.707106781187f,  0.0f,
  -0.707106781187f, -0.707106781187f,  0.0f,
   0.707106781187f, -0.707106781187f,  0.0f,
   0.707106781187f,             0.0f, -0.5f,
              0.0f,  0.707106781187f, -0.5f,
  -0.707106781187f,             0.0f, -0.5f,
              0.0f, -0.707106781187f, -0.5f,
              0.0f,             0.0f, -1.0f
};
static const GLfloat rhombicdodecahedron_n[RHOMBICDODECAHEDRON_NUM_FACES * 3] = {
   0.353553390594f,  0.353553390594f,  0.5f,
  -0.353553390594f,  0.353553390594f,  0.5f,
  -0.353553390594f, -0.353553390594f,  0.5f,
   0.353553390594f, -0.353553390594f,  0.5f,
              0.0f,             1.0f,  0.0f,
  -           1.0f,             0.0f,  0.0f,
              0.0f, -           1.0f,  0.0f,
              1.0f,             0.0f,  0.0f,
   0.353553390594f,  0.353553390594f, -0.5f,
  -0.353553390594f,  0.353553390594f, -0.5f,
  -0.353553390594f, -0.353553390594f, -0.5f,
   0.353553390594f, -0.353553390594f, -0.5f
};
static const GLubyte rhombicdodecahedron_vi[RHOMBICDODECAHEDRON_NUM_FACES * RHOMBICDODECAHEDRON_NUM_EDGE_PER_FACE] = {
  0,  1,  5,  2,    0,  2,  6,  3,    0,  3,  7,  4,    0,  4,  8,  1,
  5, 10,  6,  2,    6, 11,  7,  3,    7, 12,  8,  4,    8,  9,  5,  1,
  5,  9, 13, 10,    6, 10, 13, 11,    7, 11, 13, 12,    8, 12, 13,  9
};

/* r0 = (1, 0, 0), r1 = (-1/3, 2 sqrt(2)/3, 0), r2 = (-1/3, -sqrt(2)/3, sqrt(6)/3),
 * r3 = (-1/3, -sqrt(2)/3, -sqrt(6)/3); each face's normal is minus the
 * vertex not on it. */
#define TETRAHEDRON_NUM_VERT 4
#define TETRAHEDRON_NUM_FACES 4
#define TETRAHEDRON_NUM_EDGE_PER_FACE 3
#define TETRAHEDRON_VERT_PER_OBJ (TETRAHEDRON_NUM_FACES * TETRAHEDRON_NUM_EDGE_PER_FACE)
#define TETRAHEDRON_VERT_ELEM_PER_OBJ (TETRAHEDRON_VERT_PER_OBJ * 3)
static const GLfloat tetrahedron_v[TETRAHEDRON_NUM_VERT * 3] = {
              1.0f,             0.0f,             0.0f,
  -0.333333333333f,  0.942809041582f,             0.0f,
  -0.333333333333f, -0.471404520791f,  0.816496580928f,
  -0.333333333333f, -0.471404520791f, -0.816496580928f
};
static const GLfloat tetrahedron_n[TETRAHEDRON_NUM_FACES * 3] = {
  -           1.0f,             0.0f,             0.0f,
   0.333333333333f, -0.942809041582f,             0.0f,
   0.333333333333f,  0.471404520791f, -0.816496580928f,
   0.333333333333f,  0.471404520791f,  0.816496580928f
};
static const GLubyte tetrahedron_vi[TETRAHEDRON_VERT_PER_OBJ] = {
  1, 3, 2,   0, 2, 3,   0, 3, 1,   0, 1, 2
};

/* ------------------------------------------- polyhedra: the geometry */

/* The largest polyhedron: the dodecahedron's 12 pentagons, 9 indices each
 * once split into triangles. */
#define POLY_MAX_VERTS (DODECAHEDRON_NUM_FACES * DODECAHEDRON_NUM_EDGE_PER_FACE)
#define POLY_MAX_INDICES (DODECAHEDRON_NUM_FACES * 9)

typedef struct {
  GLfloat verts[POLY_MAX_VERTS * 3];
  GLfloat norms[POLY_MAX_VERTS * 3];
  GLushort idx[POLY_MAX_INDICES];
  int faces, edges, nvert, nidx;
} Polyhedron;

typedef struct {
  int faces, edges;
  const GLfloat *v, *n;
  const GLubyte *vi;
} PolyData;

/* freeglut's fghGenerateGeometryWithIndexArray: one vertex per face corner,
 * with the face's normal, and quads and pentagons split into triangles in
 * its order, which keeps each face's winding. */
static void poly_build(const PolyData *d, Polyhedron *p)
{
  static const GLubyte quad[6] = { 0,1,2, 0,2,3 };
  static const GLubyte pentagon[9] = { 0,1,2, 0,2,4, 4,2,3 };
  const GLubyte *split = d->edges == 4 ? quad : d->edges == 5 ? pentagon : NULL;
  int per_face = d->edges == 4 ? 6 : 9;
  int i, j;

  p->faces = d->faces;
  p->edges = d->edges;
  p->nvert = d->faces * d->edges;
  p->nidx = split ? d->faces * per_face : 0;
  for (i = 0; i < d->faces; i++) {
    int first = i * d->edges;

    for (j = 0; j < d->edges; j++) {
      int out = (first + j) * 3, in = d->vi[first + j] * 3;

      p->verts[out] = d->v[in];
      p->verts[out + 1] = d->v[in + 1];
      p->verts[out + 2] = d->v[in + 2];
      p->norms[out] = d->n[i * 3];
      p->norms[out + 1] = d->n[i * 3 + 1];
      p->norms[out + 2] = d->n[i * 3 + 2];
    }
    if (split)
      for (j = 0; j < per_face; j++)
        p->idx[i * per_face + j] = (GLushort)(first + split[j]);
  }
}

/* Wire: a line loop per face.  Solid: triangular faces as they are, the
 * others through the index array of their split. */
static void poly_draw(const Polyhedron *p, int wire)
{
  int i;

  shape_arrays_begin(p->verts, p->norms, NULL);
  if (wire) {
    for (i = 0; i < p->faces; i++)
      glDrawArrays(GL_LINE_LOOP, i * p->edges, p->edges);
  } else if (p->nidx == 0) {
    glDrawArrays(GL_TRIANGLES, 0, p->nvert);
  } else {
    glDrawElements(GL_TRIANGLES, p->nidx, GL_UNSIGNED_SHORT, p->idx);
  }
  shape_arrays_end(NULL);
}

static void poly_shape(int faces, int edges, const GLfloat *v, const GLfloat *n,
                       const GLubyte *vi, int wire)
{
  PolyData d = { faces, edges, v, n, vi };
  Polyhedron p;

  poly_build(&d, &p);
  poly_draw(&p, wire);
}

/* freeglut builds the unit cube and, for any other size, multiplies each
 * coordinate by the size in float. */
static int cube(GLfloat size, int wire)
{
  PolyData d = { CUBE_NUM_FACES, CUBE_NUM_EDGE_PER_FACE, cube_v, cube_n, cube_vi };
  Polyhedron p;
  int i;

  poly_build(&d, &p);
  if (size != 1.f)
    for (i = 0; i < p.nvert * 3; i++)
      p.verts[i] = size * p.verts[i];
  poly_draw(&p, wire);
  return 1;
}

int shape_solid_cube(GLdouble size) { return cube((GLfloat)size, 0); }
int shape_wire_cube(GLdouble size) { return cube((GLfloat)size, 1); }

#define POLY_ARGS(NAME, CAPS) CAPS##_NUM_FACES, CAPS##_NUM_EDGE_PER_FACE, NAME##_v, NAME##_n, NAME##_vi
void shape_solid_tetrahedron(void) { poly_shape(POLY_ARGS(tetrahedron, TETRAHEDRON), 0); }
void shape_wire_tetrahedron(void) { poly_shape(POLY_ARGS(tetrahedron, TETRAHEDRON), 1); }
void shape_solid_octahedron(void) { poly_shape(POLY_ARGS(octahedron, OCTAHEDRON), 0); }
void shape_wire_octahedron(void) { poly_shape(POLY_ARGS(octahedron, OCTAHEDRON), 1); }
void shape_solid_dodecahedron(void) { poly_shape(POLY_ARGS(dodecahedron, DODECAHEDRON), 0); }
void shape_wire_dodecahedron(void) { poly_shape(POLY_ARGS(dodecahedron, DODECAHEDRON), 1); }
void shape_solid_icosahedron(void) { poly_shape(POLY_ARGS(icosahedron, ICOSAHEDRON), 0); }
void shape_wire_icosahedron(void) { poly_shape(POLY_ARGS(icosahedron, ICOSAHEDRON), 1); }
void shape_solid_rhombic_dodecahedron(void) { poly_shape(POLY_ARGS(rhombicdodecahedron, RHOMBICDODECAHEDRON), 0); }
void shape_wire_rhombic_dodecahedron(void) { poly_shape(POLY_ARGS(rhombicdodecahedron, RHOMBICDODECAHEDRON), 1); }

/* ---------------------------------------------------- Sierpinski sponge */

static unsigned int ipow4(int y)
{
  unsigned int r = 1;

  while (y-- > 0)
    r *= 4;
  return r;
}

/* freeglut's fghSierpinskiSpongeGenerate: the offsets recurse in double,
 * "to avoid buildup of roundoff errors", the scale in float. */
static void sponge_generate(int levels, const double offset[3], GLfloat scale,
                            GLfloat *vertices, GLfloat *normals)
{
  int i, j;

  if (levels == 0) {
    for (i = 0; i < TETRAHEDRON_NUM_FACES; i++) {
      for (j = 0; j < TETRAHEDRON_NUM_EDGE_PER_FACE; j++) {
        int out = i * TETRAHEDRON_NUM_EDGE_PER_FACE * 3 + j * 3;
        int in = tetrahedron_vi[i * TETRAHEDRON_NUM_EDGE_PER_FACE + j] * 3;

        vertices[out] = (GLfloat)offset[0] + scale * tetrahedron_v[in];
        vertices[out + 1] = (GLfloat)offset[1] + scale * tetrahedron_v[in + 1];
        vertices[out + 2] = (GLfloat)offset[2] + scale * tetrahedron_v[in + 2];
        normals[out] = tetrahedron_n[i * 3];
        normals[out + 1] = tetrahedron_n[i * 3 + 1];
        normals[out + 2] = tetrahedron_n[i * 3 + 2];
      }
    }
  } else if (levels > 0) {
    double local[3];
    unsigned int stride = ipow4(--levels) * TETRAHEDRON_VERT_ELEM_PER_OBJ;

    scale /= 2.0;
    for (i = 0; i < TETRAHEDRON_NUM_FACES; i++) {
      local[0] = offset[0] + scale * tetrahedron_v[i * 3];
      local[1] = offset[1] + scale * tetrahedron_v[i * 3 + 1];
      local[2] = offset[2] + scale * tetrahedron_v[i * 3 + 2];
      sponge_generate(levels, local, scale, vertices + i * stride, normals + i * stride);
    }
  }
}

static int sponge(int levels, const GLdouble offset[3], GLfloat scale, int wire)
{
  int tetrahedra, nvert, i;
  GLfloat *vertices, *normals;

  if (levels < 0)
    return 1;
  if (levels > SHAPE_MAX_SPONGE_LEVELS)
    levels = SHAPE_MAX_SPONGE_LEVELS;
  tetrahedra = (int)ipow4(levels);
  nvert = tetrahedra * TETRAHEDRON_VERT_PER_OBJ;
  vertices = malloc((size_t)nvert * 3 * sizeof(GLfloat));
  normals = malloc((size_t)nvert * 3 * sizeof(GLfloat));
  if (!vertices || !normals) {
    free(vertices);
    free(normals);
    return 0;
  }
  sponge_generate(levels, offset, scale, vertices, normals);
  shape_arrays_begin(vertices, normals, NULL);
  if (wire)
    for (i = 0; i < tetrahedra * TETRAHEDRON_NUM_FACES; i++)
      glDrawArrays(GL_LINE_LOOP, i * TETRAHEDRON_NUM_EDGE_PER_FACE, TETRAHEDRON_NUM_EDGE_PER_FACE);
  else
    glDrawArrays(GL_TRIANGLES, 0, nvert);
  shape_arrays_end(NULL);
  free(vertices);
  free(normals);
  return 1;
}

int shape_solid_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale)
{
  return sponge(levels, offset, (GLfloat)scale, 0);
}

int shape_wire_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale)
{
  return sponge(levels, offset, (GLfloat)scale, 1);
}

/* ------------------------------------------------- round shapes: data */

/* The vertices, normals and index runs of one round shape, as freeglut's
 * fgh* functions hand them to fghDrawGeometrySolid/Wire. */
typedef struct {
  GLfloat *v, *n;
  int nvert;
  GLushort *idx, *idx2;
  GLfloat *sint, *cost, *sint2, *cost2;
} Mesh;

static void mesh_free(Mesh *m)
{
  free(m->v);
  free(m->n);
  free(m->idx);
  free(m->idx2);
  free(m->sint);
  free(m->cost);
  free(m->sint2);
  free(m->cost2);
}

/* freeglut's fghCircleTable: n + 1 samples of a circle (or half circle),
 * the last equal to the first; a negative n walks it backwards.  The angle
 * is a float; each sample is sin/cos in double of angle * i in float,
 * rounded to float. */
static int circle_table(GLfloat **sint, GLfloat **cost, const int n, const int half)
{
  const int size = abs(n);
  const GLfloat angle = (half ? 1 : 2) * (GLfloat)SHAPE_PI / (GLfloat)((n == 0) ? 1 : n);
  int i;

  *sint = malloc(sizeof(GLfloat) * (size_t)(size + 1));
  *cost = malloc(sizeof(GLfloat) * (size_t)(size + 1));
  if (!*sint || !*cost)
    return 0;
  (*sint)[0] = 0.0;
  (*cost)[0] = 1.0;
  for (i = 1; i < size; i++) {
    (*sint)[i] = (GLfloat)sin(angle * i);
    (*cost)[i] = (GLfloat)cos(angle * i);
  }
  if (half) {
    (*sint)[size] = 0.0f;
    (*cost)[size] = -1.0f;
  } else {
    (*sint)[size] = (*sint)[0];
    (*cost)[size] = (*cost)[0];
  }
  return 1;
}

static int mesh_alloc(Mesh *m, int nvert, long nidx, long nidx2)
{
  m->nvert = nvert;
  m->v = malloc((size_t)nvert * 3 * sizeof(GLfloat));
  m->n = malloc((size_t)nvert * 3 * sizeof(GLfloat));
  m->idx = malloc((size_t)(nidx > 0 ? nidx : 1) * sizeof(GLushort));
  m->idx2 = malloc((size_t)(nidx2 > 0 ? nidx2 : 1) * sizeof(GLushort));
  return m->v && m->n && m->idx && m->idx2;
}

static void put3(GLfloat *a, int idx, GLfloat x, GLfloat y, GLfloat z)
{
  a[idx] = x;
  a[idx + 1] = y;
  a[idx + 2] = z;
}

/* Solid: numParts strips of per_part indices (freeglut draws a single part
 * as GL_TRIANGLES, which none of these shapes has).  Wire: parts of mode,
 * then parts2 line loops. */
static void mesh_draw_solid(const Mesh *m, int parts, int per_part)
{
  int i;

  shape_arrays_begin(m->v, m->n, NULL);
  for (i = 0; i < parts; i++)
    glDrawElements(GL_TRIANGLE_STRIP, per_part, GL_UNSIGNED_SHORT, m->idx + i * per_part);
  shape_arrays_end(NULL);
}

static void mesh_draw_wire(const Mesh *m, GLenum mode, int parts, int per_part,
                           int parts2, int per_part2)
{
  int i;

  shape_arrays_begin(m->v, m->n, NULL);
  for (i = 0; i < parts; i++)
    glDrawElements(mode, per_part, GL_UNSIGNED_SHORT, m->idx + i * per_part);
  for (i = 0; i < parts2; i++)
    glDrawElements(GL_LINE_LOOP, per_part2, GL_UNSIGNED_SHORT, m->idx2 + i * per_part2);
  shape_arrays_end(NULL);
}

/* ---------------------------------------------------------------- sphere */

static int sphere(GLfloat radius, GLint slices, GLint stacks, int wire)
{
  Mesh m = { 0 };
  GLfloat x, y, z;
  int i, j, idx, nvert, ok = 0;

  if (slices == 0 || stacks < 2)
    return 1;
  nvert = slices * (stacks - 1) + 2;
  if (!circle_table(&m.sint, &m.cost, -slices, 0) ||
      !circle_table(&m.sint2, &m.cost2, stacks, 1) ||
      !mesh_alloc(&m, nvert, wire ? (long)slices * (stacks + 1) : (long)(slices + 1) * 2 * stacks,
                  wire ? (long)slices * (stacks - 1) : 0))
    goto done;

  put3(m.v, 0, 0.f, 0.f, radius);
  put3(m.n, 0, 0.f, 0.f, 1.f);
  idx = 3;
  for (i = 1; i < stacks; i++) {
    for (j = 0; j < slices; j++, idx += 3) {
      x = m.cost[j] * m.sint2[i];
      y = m.sint[j] * m.sint2[i];
      z = m.cost2[i];
      put3(m.v, idx, x * radius, y * radius, z * radius);
      put3(m.n, idx, x, y, z);
    }
  }
  put3(m.v, idx, 0.f, 0.f, -radius);
  put3(m.n, idx, 0.f, 0.f, -1.f);

  if (wire) {
    GLushort *slice_idx = m.idx, *stack_idx = m.idx2;

    for (i = 0, idx = 0; i < stacks - 1; i++) {
      GLushort offset = (GLushort)(1 + i * slices);
      for (j = 0; j < slices; j++, idx++)
        stack_idx[idx] = (GLushort)(offset + j);
    }
    for (i = 0, idx = 0; i < slices; i++) {
      GLushort offset = (GLushort)(1 + i);
      slice_idx[idx++] = 0;
      for (j = 0; j < stacks - 1; j++, idx++)
        slice_idx[idx] = (GLushort)(offset + j * slices);
      slice_idx[idx++] = (GLushort)(nvert - 1);
    }
    mesh_draw_wire(&m, GL_LINE_STRIP, slices, stacks + 1, stacks - 1, slices);
  } else {
    GLushort *strip = m.idx, offset;

    for (j = 0, idx = 0; j < slices; j++, idx += 2) {
      strip[idx] = (GLushort)(j + 1);
      strip[idx + 1] = 0;
    }
    strip[idx] = 1;
    strip[idx + 1] = 0;
    idx += 2;
    for (i = 0; i < stacks - 2; i++, idx += 2) {
      offset = (GLushort)(1 + i * slices);
      for (j = 0; j < slices; j++, idx += 2) {
        strip[idx] = (GLushort)(offset + j + slices);
        strip[idx + 1] = (GLushort)(offset + j);
      }
      strip[idx] = (GLushort)(offset + slices);
      strip[idx + 1] = offset;
    }
    offset = (GLushort)(1 + (stacks - 2) * slices);
    for (j = 0; j < slices; j++, idx += 2) {
      strip[idx] = (GLushort)(nvert - 1);
      strip[idx + 1] = (GLushort)(offset + j);
    }
    strip[idx] = (GLushort)(nvert - 1);
    strip[idx + 1] = offset;
    mesh_draw_solid(&m, stacks, (slices + 1) * 2);
  }
  ok = 1;
done:
  mesh_free(&m);
  return ok;
}

int shape_solid_sphere(GLdouble radius, GLint slices, GLint stacks)
{
  return sphere((GLfloat)radius, slices, stacks, 0);
}

int shape_wire_sphere(GLdouble radius, GLint slices, GLint stacks)
{
  return sphere((GLfloat)radius, slices, stacks, 1);
}

/* ------------------------------------------------------------------ cone */

/* freeglut's fghGenerateCone: z and r step in float; the normal's slope is
 * computed with float squares under a double sqrt. */
static void cone_vertices(Mesh *m, GLfloat base, GLfloat height, GLint slices, GLint stacks)
{
  GLfloat z = 0;
  GLfloat r = (GLfloat)base;
  const GLfloat zStep = (GLfloat)height / ((stacks > 0) ? stacks : 1);
  const GLfloat rStep = (GLfloat)base / ((stacks > 0) ? stacks : 1);
  const GLfloat cosn = (GLfloat)(height / sqrt(height * height + base * base));
  const GLfloat sinn = (GLfloat)(base / sqrt(height * height + base * base));
  int i, j, idx;

  put3(m->v, 0, 0.f, 0.f, z);
  put3(m->n, 0, 0.f, 0.f, -1.f);
  idx = 3;
  for (j = 0; j < slices; j++, idx += 3) {
    put3(m->v, idx, m->cost[j] * r, m->sint[j] * r, z);
    put3(m->n, idx, 0.f, 0.f, -1.f);
  }
  for (i = 0; i < stacks + 1; i++) {
    for (j = 0; j < slices; j++, idx += 3) {
      put3(m->v, idx, m->cost[j] * r, m->sint[j] * r, z);
      put3(m->n, idx, m->cost[j] * cosn, m->sint[j] * cosn, sinn);
    }
    z += zStep;
    r -= rStep;
  }
}

static int cone(GLfloat base, GLfloat height, GLint slices, GLint stacks, int wire)
{
  Mesh m = { 0 };
  int i, j, idx, ok = 0;

  if (slices == 0 || stacks < 1)
    return 1;
  if (!circle_table(&m.sint, &m.cost, -slices, 0) ||
      !mesh_alloc(&m, slices * (stacks + 2) + 1,
                  wire ? (long)slices * 2 : (long)(slices + 1) * 2 * (stacks + 1),
                  wire ? (long)slices * stacks : 0))
    goto done;
  cone_vertices(&m, base, height, slices, stacks);

  if (wire) {
    GLushort *slice_idx = m.idx, *stack_idx = m.idx2;

    for (i = 0, idx = 0; i < stacks; i++) {
      GLushort offset = (GLushort)(1 + (i + 1) * slices);
      for (j = 0; j < slices; j++, idx++)
        stack_idx[idx] = (GLushort)(offset + j);
    }
    for (i = 0, idx = 0; i < slices; i++) {
      GLushort offset = (GLushort)(1 + i);
      slice_idx[idx++] = (GLushort)(offset + slices);
      slice_idx[idx++] = (GLushort)(offset + (stacks + 1) * slices);
    }
    mesh_draw_wire(&m, GL_LINES, 1, slices * 2, stacks, slices);
  } else {
    GLushort *strip = m.idx, offset;

    for (j = 0, idx = 0; j < slices; j++, idx += 2) {
      strip[idx] = 0;
      strip[idx + 1] = (GLushort)(j + 1);
    }
    strip[idx] = 0;
    strip[idx + 1] = 1;
    idx += 2;
    for (i = 0; i < stacks; i++, idx += 2) {
      offset = (GLushort)(1 + (i + 1) * slices);
      for (j = 0; j < slices; j++, idx += 2) {
        strip[idx] = (GLushort)(offset + j);
        strip[idx + 1] = (GLushort)(offset + j + slices);
      }
      strip[idx] = offset;
      strip[idx + 1] = (GLushort)(offset + slices);
    }
    mesh_draw_solid(&m, stacks + 1, (slices + 1) * 2);
  }
  ok = 1;
done:
  mesh_free(&m);
  return ok;
}

int shape_solid_cone(GLdouble base, GLdouble height, GLint slices, GLint stacks)
{
  return cone((GLfloat)base, (GLfloat)height, slices, stacks, 0);
}

int shape_wire_cone(GLdouble base, GLdouble height, GLint slices, GLint stacks)
{
  return cone((GLfloat)base, (GLfloat)height, slices, stacks, 1);
}

/* -------------------------------------------------------------- cylinder */

static void cylinder_vertices(Mesh *m, GLfloat radius, GLfloat height, GLint slices, GLint stacks)
{
  GLfloat radf = (GLfloat)radius;
  GLfloat z;
  const GLfloat zStep = (GLfloat)height / ((stacks > 0) ? stacks : 1);
  int i, j, idx;

  z = 0;
  put3(m->v, 0, 0.f, 0.f, 0.f);
  put3(m->n, 0, 0.f, 0.f, -1.f);
  idx = 3;
  for (j = 0; j < slices; j++, idx += 3) {
    put3(m->v, idx, m->cost[j] * radf, m->sint[j] * radf, z);
    put3(m->n, idx, 0.f, 0.f, -1.f);
  }
  for (i = 0; i < stacks + 1; i++) {
    for (j = 0; j < slices; j++, idx += 3) {
      put3(m->v, idx, m->cost[j] * radf, m->sint[j] * radf, z);
      put3(m->n, idx, m->cost[j], m->sint[j], 0.f);
    }
    z += zStep;
  }
  z -= zStep;
  for (j = 0; j < slices; j++, idx += 3) {
    put3(m->v, idx, m->cost[j] * radf, m->sint[j] * radf, z);
    put3(m->n, idx, 0.f, 0.f, 1.f);
  }
  put3(m->v, idx, 0.f, 0.f, height);
  put3(m->n, idx, 0.f, 0.f, 1.f);
}

static int cylinder(GLfloat radius, GLfloat height, GLint slices, GLint stacks, int wire)
{
  Mesh m = { 0 };
  int i, j, idx, nvert, ok = 0;

  if (slices == 0 || stacks < 1)
    return 1;
  nvert = slices * (stacks + 3) + 2;
  if (!circle_table(&m.sint, &m.cost, -slices, 0) ||
      !mesh_alloc(&m, nvert, wire ? (long)slices * 2 : (long)(slices + 1) * 2 * (stacks + 2),
                  wire ? (long)slices * (stacks + 1) : 0))
    goto done;
  cylinder_vertices(&m, radius, height, slices, stacks);

  if (wire) {
    GLushort *slice_idx = m.idx, *stack_idx = m.idx2;

    for (i = 0, idx = 0; i < stacks + 1; i++) {
      GLushort offset = (GLushort)(1 + (i + 1) * slices);
      for (j = 0; j < slices; j++, idx++)
        stack_idx[idx] = (GLushort)(offset + j);
    }
    for (i = 0, idx = 0; i < slices; i++) {
      GLushort offset = (GLushort)(1 + i);
      slice_idx[idx++] = (GLushort)(offset + slices);
      slice_idx[idx++] = (GLushort)(offset + (stacks + 1) * slices);
    }
    mesh_draw_wire(&m, GL_LINES, 1, slices * 2, stacks + 1, slices);
  } else {
    GLushort *strip = m.idx, offset;

    for (j = 0, idx = 0; j < slices; j++, idx += 2) {
      strip[idx] = 0;
      strip[idx + 1] = (GLushort)(j + 1);
    }
    strip[idx] = 0;
    strip[idx + 1] = 1;
    idx += 2;
    for (i = 0; i < stacks; i++, idx += 2) {
      offset = (GLushort)(1 + (i + 1) * slices);
      for (j = 0; j < slices; j++, idx += 2) {
        strip[idx] = (GLushort)(offset + j);
        strip[idx + 1] = (GLushort)(offset + j + slices);
      }
      strip[idx] = offset;
      strip[idx + 1] = (GLushort)(offset + slices);
    }
    offset = (GLushort)(1 + (stacks + 2) * slices);
    for (j = 0; j < slices; j++, idx += 2) {
      strip[idx] = (GLushort)(offset + j);
      strip[idx + 1] = (GLushort)(nvert - 1);
    }
    strip[idx] = offset;
    strip[idx + 1] = (GLushort)(nvert - 1);
    mesh_draw_solid(&m, stacks + 2, (slices + 1) * 2);
  }
  ok = 1;
done:
  mesh_free(&m);
  return ok;
}

int shape_solid_cylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks)
{
  return cylinder((GLfloat)radius, (GLfloat)height, slices, stacks, 0);
}

int shape_wire_cylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks)
{
  return cylinder((GLfloat)radius, (GLfloat)height, slices, stacks, 1);
}

/* ----------------------------------------------------------------- torus */

/* freeglut's fghGenerateTorus: rings run counter-clockwise around z, the
 * tube's sides clockwise. */
static int torus(GLfloat iradius, GLfloat oradius, GLint sides, GLint rings, int wire)
{
  Mesh m = { 0 };
  GLfloat *spsi, *cpsi, *sphi, *cphi;
  int i, j, idx, ok = 0;

  if (sides < 2 || rings < 2)
    return 1;
  if (!circle_table(&m.sint, &m.cost, rings, 0) ||
      !circle_table(&m.sint2, &m.cost2, -sides, 0) ||
      !mesh_alloc(&m, sides * rings, wire ? (long)rings * sides : (long)(rings + 1) * 2 * sides,
                  wire ? (long)sides * rings : 0))
    goto done;
  spsi = m.sint;
  cpsi = m.cost;
  sphi = m.sint2;
  cphi = m.cost2;
  for (j = 0; j < rings; j++) {
    for (i = 0; i < sides; i++) {
      int offset = 3 * (j * sides + i);

      put3(m.v, offset, cpsi[j] * (oradius + cphi[i] * iradius),
           spsi[j] * (oradius + cphi[i] * iradius), sphi[i] * iradius);
      put3(m.n, offset, cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]);
    }
  }

  if (wire) {
    GLushort *ring_idx = m.idx, *side_idx = m.idx2;

    for (j = 0, idx = 0; j < rings; j++)
      for (i = 0; i < sides; i++, idx++)
        ring_idx[idx] = (GLushort)(j * sides + i);
    for (i = 0, idx = 0; i < sides; i++)
      for (j = 0; j < rings; j++, idx++)
        side_idx[idx] = (GLushort)(j * sides + i);
    mesh_draw_wire(&m, GL_LINE_LOOP, rings, sides, sides, rings);
  } else {
    GLushort *strip = m.idx;

    for (i = 0, idx = 0; i < sides; i++) {
      int ioff = 1;
      if (i == sides - 1)
        ioff = -i;
      for (j = 0; j < rings; j++, idx += 2) {
        int offset = j * sides + i;
        strip[idx] = (GLushort)offset;
        strip[idx + 1] = (GLushort)(offset + ioff);
      }
      strip[idx] = (GLushort)i;
      strip[idx + 1] = (GLushort)(i + ioff);
      idx += 2;
    }
    mesh_draw_solid(&m, sides, (rings + 1) * 2);
  }
  ok = 1;
done:
  mesh_free(&m);
  return ok;
}

int shape_solid_torus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings)
{
  return torus((GLfloat)inner_radius, (GLfloat)outer_radius, sides, rings, 0);
}

int shape_wire_torus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings)
{
  return torus((GLfloat)inner_radius, (GLfloat)outer_radius, sides, rings, 1);
}
