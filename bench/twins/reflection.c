/* Twin of examples/reflection/solution.lua: the same calls in the same
 * order with the same values. Lua numbers are doubles, so every value is
 * computed in double exactly as the script computes it, then converted
 * where the binding converts it (to GLfloat for the 'f' calls). */
#include "twin.h"

#include <GL/gl.h>

static void draw_floor(void)
{
  int n = 8;
  double half = 1.5;
  double step = 2 * half / n;
  glColor4f(1.0, 0.0, 0.0, 0.6);
  glNormal3f(0, 1, 0);
  glBegin(GL_QUADS);
  for (int i = 0; i <= n - 1; i++) {
    for (int j = 0; j <= n - 1; j++) {
      double x0 = -half + i * step, z0 = -half + j * step;
      double x1 = x0 + step, z1 = z0 + step;
      glVertex3f((GLfloat)x0, 0, (GLfloat)z0);
      glVertex3f((GLfloat)x0, 0, (GLfloat)z1);
      glVertex3f((GLfloat)x1, 0, (GLfloat)z1);
      glVertex3f((GLfloat)x1, 0, (GLfloat)z0);
    }
  }
  glEnd();
}

/* shade, normal, four corners wound counter-clockwise seen from outside */
static const double faces[6][1 + 3 + 12] = {
  {1.00,  0, 0, 1,  -1,-1, 1,   1,-1, 1,   1, 1, 1,  -1, 1, 1},
  {0.55,  0, 0,-1,   1,-1,-1,  -1,-1,-1,  -1, 1,-1,   1, 1,-1},
  {0.80,  1, 0, 0,   1,-1, 1,   1,-1,-1,   1, 1,-1,   1, 1, 1},
  {0.65, -1, 0, 0,  -1,-1,-1,  -1,-1, 1,  -1, 1, 1,  -1, 1,-1},
  {0.90,  0, 1, 0,  -1, 1, 1,   1, 1, 1,   1, 1,-1,  -1, 1,-1},
  {0.45,  0,-1, 0,  -1,-1,-1,   1,-1,-1,   1,-1, 1,  -1,-1, 1},
};

static void draw_cube(void)
{
  glPushMatrix();
  glTranslatef(0, 1, 0);
  glScalef(0.5, 0.5, 0.5);
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; f++) {
    const double *face = faces[f];
    double shade = face[0];
    glColor3f((GLfloat)(0.1 * shade), (GLfloat)(0.2 * shade), (GLfloat)shade);
    glNormal3f((GLfloat)face[1], (GLfloat)face[2], (GLfloat)face[3]);
    for (int k = 0; k < 4; k++) {
      const double *v = face + 4 + 3 * k;
      glVertex3f((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2]);
    }
  }
  glEnd();
  glPopMatrix();
}

static void init(int variant)
{
  (void)variant;
  glClearColor(1.0, 1.0, 1.0, 1.0);
  glEnable(GL_DEPTH_TEST);
  glClearStencil(0);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  glDisable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_GREATER, 1, 3);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  draw_floor();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);

  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 3);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glPushMatrix();
  glScalef(1, -1, 1);
  draw_cube();
  glPopMatrix();
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  draw_floor();
  glDisable(GL_BLEND);
  draw_cube();
}

const TwinScene twin_scene = {
  .name = "reflection",
  .depth_bits = 24,
  .stencil_bits = 8,
  .host_camera = 1,
  .eye = {0, 2.5, 5},
  .target = {0, 0, 0},
  .init = init,
  .display = display,
};
