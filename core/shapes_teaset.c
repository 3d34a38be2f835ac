/*
 * shapes_teaset.c - GLUT's teapot, teacup and teaspoon, as freeglut 3.x's
 * fg_teapot.c evaluates and draws them.
 *
 * Ported from freeglut's fg_teapot.c, which carries this notice:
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
 * Each piece is a set of bicubic Bezier patches evaluated on a fixed grid
 * (8 x 8 samples solid, 10 x 10 wire) in float, in freeglut's summation
 * order: a lit pixel's colour follows its normal to the last bit, so the
 * order of the float additions below is part of the result (see the note
 * in shapes.c).
 *
 * freeglut caches: the normals of a piece are computed once, at the size of
 * its first call, and only the vertices are recomputed when the size
 * changes.  The normals are normalised, but not to the bit independently of
 * the size, so the cache is kept here too, and forgotten when a scene
 * starts (shape_teaset_forget), as a new C program would start with none.
 */
#include "shapes.h"
#include "shape_emit.h"

#include <math.h>
#include <string.h>

#include "shapes_teaset_data.h"

#define SOLID_N_SUBDIV 8
#define WIRE_N_SUBDIV 10

/* The teapot has the most patches: 6 rotated 4 times and 4 flipped twice. */
#define MAX_PATCHES (6 * 4 + 4 * 2)
#define MAX_VERTS (WIRE_N_SUBDIV * WIRE_N_SUBDIV * MAX_PATCHES)
#define MAX_SOLID_INDICES ((SOLID_N_SUBDIV - 1) * (SOLID_N_SUBDIV - 1) * MAX_PATCHES * 2 * 3)
#define MAX_INDICES (MAX_SOLID_INDICES > MAX_VERTS * 2 ? MAX_SOLID_INDICES : MAX_VERTS * 2)

typedef struct {
  const GLfloat (*cpdata)[3];
  const int (*patchdata)[16];
  int n_input_patches, n_patches;
  int need_normal_fix, rot_flip;
  GLfloat z_offset;
} Piece;

static const Piece teapot = { cpdata_teapot, patchdata_teapot, TEAPOT_N_INPUT_PATCHES,
                              6 * 4 + 4 * 2, 1, 1, 1.575f };
static const Piece teacup = { cpdata_teacup, patchdata_teacup, TEACUP_N_INPUT_PATCHES,
                              6 * 4 + 1 * 2, 0, 1, 1.5121f };
static const Piece teaspoon = { cpdata_teaspoon, patchdata_teaspoon, TEASPOON_N_INPUT_PATCHES,
                                TEASPOON_N_INPUT_PATCHES, 0, 0, -0.0315f };

/* One piece in one mode, as freeglut's static arrays and flags hold it. */
typedef struct {
  GLushort idx[MAX_INDICES];
  GLfloat norms[MAX_VERTS * 3];
  GLfloat verts[MAX_VERTS * 3];
  GLfloat texcs[MAX_VERTS * 2];
  GLfloat last_scale;
  int inited;
} Cache;

static Cache teapot_solid, teapot_wire, teacup_solid, teacup_wire, teaspoon_solid, teaspoon_wire;

static GLfloat bern_wire_0[WIRE_N_SUBDIV][4], bern_wire_1[WIRE_N_SUBDIV][4];
static GLfloat bern_solid_0[SOLID_N_SUBDIV][4], bern_solid_1[SOLID_N_SUBDIV][4];

void shape_teaset_forget(void)
{
  Cache *all[] = { &teapot_solid, &teapot_wire, &teacup_solid, &teacup_wire,
                   &teaspoon_solid, &teaspoon_wire };
  size_t i;

  for (i = 0; i < sizeof all / sizeof all[0]; i++) {
    all[i]->inited = 0;
    all[i]->last_scale = 0.f;
  }
}

/* A cubic Bernstein polynomial and its derivative, with freeglut's
 * integer-times-float factors. */
static void bernstein3(int i, GLfloat x, GLfloat *r0, GLfloat *r1)
{
  float invx = 1.f - x;
  GLfloat temp;

  switch (i) {
  case 0:
    temp = invx * invx;
    *r0 = invx * temp;
    *r1 = -3 * temp;
    break;
  case 1:
    temp = invx * invx;
    *r0 = 3 * x * temp;
    *r1 = 3 * temp - 6 * x * invx;
    break;
  case 2:
    temp = x * x;
    *r0 = 3 * temp * invx;
    *r1 = 6 * x * invx - 3 * temp;
    break;
  case 3:
    temp = x * x;
    *r0 = x * temp;
    *r1 = 3 * temp;
    break;
  default:
    *r0 = *r1 = 0;
  }
}

static void pregen_bernstein(int n_subdivs, GLfloat (*bern_0)[4], GLfloat (*bern_1)[4])
{
  int s, i;

  for (s = 0; s < n_subdivs; s++) {
    GLfloat x = s / (n_subdivs - 1.f);
    for (i = 0; i < 4; i++)
      bernstein3(i, x, bern_0[s] + i, bern_1[s] + i);
  }
}

/* flag 4: copies rotated by 90, 180 and 270 degrees about y; flag 2: one
 * copy mirrored in z with its rows reversed, which keeps the winding. */
static void rot_or_reflect(int flag, int n_vals, int n_subdivs, GLfloat *vals)
{
  int u, i, o;

  if (flag == 4) {
    int i1 = n_vals, i2 = n_vals * 2, i3 = n_vals * 3;
    for (o = 0; o < n_vals; o += 3) {
      vals[i1 + o + 0] = vals[o + 2];
      vals[i1 + o + 1] = vals[o + 1];
      vals[i1 + o + 2] = -vals[o + 0];
      vals[i2 + o + 0] = -vals[o + 0];
      vals[i2 + o + 1] = vals[o + 1];
      vals[i2 + o + 2] = -vals[o + 2];
      vals[i3 + o + 0] = -vals[o + 2];
      vals[i3 + o + 1] = vals[o + 1];
      vals[i3 + o + 2] = vals[o + 0];
    }
  } else if (flag == 2) {
    for (u = 0; u < n_subdivs; u++) {
      int off = (n_subdivs - u - 1) * n_subdivs * 3;
      o = n_vals + u * n_subdivs * 3;
      for (i = 0; i < n_subdivs * 3; i += 3, o += 3) {
        vals[o + 0] = vals[off + i + 0];
        vals[o + 1] = vals[off + i + 1];
        vals[o + 2] = -vals[off + i + 2];
      }
    }
  }
}

/* Vertices (added onto zeroed verts) and, when norms is given, unit
 * normals from the cross product of the two tangents.  normal_fix 1 or 2
 * sets the first row's normals to +y or -y: freeglut's fix for the lid's
 * and the bottom's poles, where the tangents vanish. */
static int eval_bezier(const GLfloat cp[4][4][3], int n_subdivs, GLfloat (*bern_0)[4],
                       GLfloat (*bern_1)[4], int flag, int normal_fix, GLfloat *verts, GLfloat *norms)
{
  int n_vert_vals = n_subdivs * n_subdivs * 3;
  int u, v, i, j, o;

  for (u = 0, o = 0; u < n_subdivs; u++) {
    for (v = 0; v < n_subdivs; v++, o += 3) {
      float tan1[3] = { 0 }, tan2[3] = { 0 }, len;
      for (i = 0; i <= 3; i++) {
        float vert_0[3] = { 0 }, vert_1[3] = { 0 };
        for (j = 0; j <= 3; j++) {
          vert_0[0] += bern_0[v][j] * cp[i][j][0];
          vert_0[1] += bern_0[v][j] * cp[i][j][1];
          vert_0[2] += bern_0[v][j] * cp[i][j][2];
          if (norms) {
            vert_1[0] += bern_1[v][j] * cp[i][j][0];
            vert_1[1] += bern_1[v][j] * cp[i][j][1];
            vert_1[2] += bern_1[v][j] * cp[i][j][2];
          }
        }
        verts[o + 0] += bern_0[u][i] * vert_0[0];
        verts[o + 1] += bern_0[u][i] * vert_0[1];
        verts[o + 2] += bern_0[u][i] * vert_0[2];
        if (norms) {
          tan1[0] += bern_0[u][i] * vert_1[0];
          tan1[1] += bern_0[u][i] * vert_1[1];
          tan1[2] += bern_0[u][i] * vert_1[2];
          tan2[0] += bern_1[u][i] * vert_0[0];
          tan2[1] += bern_1[u][i] * vert_0[1];
          tan2[2] += bern_1[u][i] * vert_0[2];
        }
      }
      if (norms) {
        norms[o + 0] = tan1[1] * tan2[2] - tan1[2] * tan2[1];
        norms[o + 1] = tan1[2] * tan2[0] - tan1[0] * tan2[2];
        norms[o + 2] = tan1[0] * tan2[1] - tan1[1] * tan2[0];
        len = (GLfloat)sqrt(norms[o + 0] * norms[o + 0] + norms[o + 1] * norms[o + 1] +
                            norms[o + 2] * norms[o + 2]);
        norms[o + 0] /= len;
        norms[o + 1] /= len;
        norms[o + 2] /= len;
      }
    }
  }
  if (norms && normal_fix) {
    for (o = 0; o < n_subdivs * 3; o += 3) {
      norms[o + 0] = 0.f;
      norms[o + 1] = normal_fix == 1 ? 1.f : -1.f;
      norms[o + 2] = 0.f;
    }
  }
  rot_or_reflect(flag, n_vert_vals, n_subdivs, verts);
  if (norms)
    rot_or_reflect(flag, n_vert_vals, n_subdivs, norms);
  return n_vert_vals * flag;
}

static void build_indices(Cache *c, int wire, int n_subdivs, int n_patches)
{
  int p, r, col, o;

  if (wire) {
    /* Lines of constant v for every patch, then lines of constant u. */
    for (p = 0, o = 0; p < n_patches; p++) {
      int idx = n_subdivs * n_subdivs * p;
      for (col = 0; col < n_subdivs; col++)
        for (r = 0; r < n_subdivs; r++, o++)
          c->idx[o] = (GLushort)(idx + r * n_subdivs + col);
    }
    for (p = 0; p < n_patches; p++) {
      int idx = n_subdivs * n_subdivs * p;
      for (r = 0; r < n_subdivs; r++) {
        int loc = r * n_subdivs;
        for (col = 0; col < n_subdivs; col++, o++)
          c->idx[o] = (GLushort)(idx + loc + col);
      }
    }
    return;
  }
  /* Two triangles per grid square, ABC and ACD with B and C a row lower. */
  for (p = 0, o = 0; p < n_patches; p++) {
    int idx = n_subdivs * n_subdivs * p;
    for (r = 0; r < n_subdivs - 1; r++) {
      int loc = r * n_subdivs;
      for (col = 0; col < n_subdivs - 1; col++, o += 6) {
        int row1 = idx + loc + col;
        int row2 = row1 + n_subdivs;
        c->idx[o + 0] = (GLushort)(row1 + 0);
        c->idx[o + 1] = (GLushort)(row2 + 0);
        c->idx[o + 2] = (GLushort)(row2 + 1);
        c->idx[o + 3] = (GLushort)(row1 + 0);
        c->idx[o + 4] = (GLushort)(row2 + 1);
        c->idx[o + 5] = (GLushort)(row1 + 1);
      }
    }
  }
}

static void build_texcoords(Cache *c, int n_subdivs, int n_patches)
{
  int r, col, p, o;

  for (r = 0, o = 0; r < n_subdivs; r++) {
    GLfloat u = r / (n_subdivs - 1.f);
    for (col = 0; col < n_subdivs; col++, o += 2) {
      GLfloat v = col / (n_subdivs - 1.f);
      c->texcs[o + 0] = u;
      c->texcs[o + 1] = v;
    }
  }
  for (p = 1; p < n_patches; p++)
    memcpy(c->texcs + p * n_subdivs * n_subdivs * 2, c->texcs,
           (size_t)(n_subdivs * n_subdivs * 2) * sizeof(GLfloat));
}

/* freeglut's fghTeaset. */
static void teaset(const Piece *piece, Cache *c, GLfloat scale, int wire)
{
  GLfloat (*bern_0)[4] = wire ? bern_wire_0 : bern_solid_0;
  GLfloat (*bern_1)[4] = wire ? bern_wire_1 : bern_solid_1;
  int n_subdivs = wire ? WIRE_N_SUBDIV : SOLID_N_SUBDIV;
  int n_verts = n_subdivs * n_subdivs * piece->n_patches;
  int p, o, i;

  if (!c->inited || scale != c->last_scale) {
    GLfloat cp[4][4][3];

    memset(c->verts, 0, (size_t)n_verts * 3 * sizeof(GLfloat));
    if (!c->inited)
      pregen_bernstein(n_subdivs, bern_0, bern_1);
    for (p = 0, o = 0; p < piece->n_input_patches; p++) {
      int flag = piece->rot_flip ? p < 6 ? 4 : 2 : 1;
      int normal_fix = piece->need_normal_fix ? p == 3 ? 1 : p == 5 ? 2 : 0 : 0;

      /* GLUT's original drew the patches rotated 270 degrees about x,
       * scaled by scale / 2 and lowered by zOffset; freeglut folds that
       * into the control points, in this arithmetic. */
      for (i = 0; i < 16; i++) {
        const GLfloat *q = piece->cpdata[piece->patchdata[p][i]];
        cp[i / 4][i % 4][0] = q[0] * scale / 2.f;
        cp[i / 4][i % 4][1] = (q[2] - piece->z_offset) * scale / 2.f;
        cp[i / 4][i % 4][2] = -q[1] * scale / 2.f;
      }
      o += eval_bezier((const GLfloat (*)[4][3])cp, n_subdivs, bern_0, bern_1, flag, normal_fix,
                       c->verts + o, c->inited ? NULL : c->norms + o);
    }
    c->last_scale = scale;
    if (!c->inited) {
      if (!wire)
        build_texcoords(c, n_subdivs, piece->n_patches);
      build_indices(c, wire, n_subdivs, piece->n_patches);
      c->inited = 1;
    }
  }

  if (wire) {
    shape_arrays_begin(c->verts, c->norms, NULL);
    for (p = 0; p < piece->n_patches * n_subdivs * 2; p++)
      glDrawElements(GL_LINE_STRIP, n_subdivs, GL_UNSIGNED_SHORT, c->idx + p * n_subdivs);
    shape_arrays_end(NULL);
  } else {
    int n_triangles = (n_subdivs - 1) * (n_subdivs - 1) * piece->n_patches * 2;
    shape_arrays_begin(c->verts, c->norms, c->texcs);
    glDrawElements(GL_TRIANGLES, n_triangles * 3, GL_UNSIGNED_SHORT, c->idx);
    shape_arrays_end(c->texcs);
  }
}

void shape_solid_teapot(GLdouble size) { teaset(&teapot, &teapot_solid, (GLfloat)size, 0); }
void shape_wire_teapot(GLdouble size) { teaset(&teapot, &teapot_wire, (GLfloat)size, 1); }
void shape_solid_teacup(GLdouble size) { teaset(&teacup, &teacup_solid, (GLfloat)size / 2.5f, 0); }
void shape_wire_teacup(GLdouble size) { teaset(&teacup, &teacup_wire, (GLfloat)size / 2.5f, 1); }
void shape_solid_teaspoon(GLdouble size) { teaset(&teaspoon, &teaspoon_solid, (GLfloat)size / 2.5f, 0); }
void shape_wire_teaspoon(GLdouble size) { teaset(&teaspoon, &teaspoon_wire, (GLfloat)size / 2.5f, 1); }
