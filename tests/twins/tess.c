/* A tessellated star with a hole, as the Red Book's tess program builds
 * one: a self-intersecting five-pointed star (the combine callback makes
 * its crossing points, blending the colours of the corners) and a square
 * hole in its top point wound the other way, under GLU_TESS_WINDING_NONZERO
 * (the centre, wound twice, stays filled). glBegin and glEnd are the begin
 * and end callbacks themselves. */
#include <GL/glut.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static GLdouble star[5][6];
static GLdouble hole[4][6] = {
  {-0.06, 0.49, 0.0, 1.0, 1.0, 1.0}, {-0.06, 0.61, 0.0, 1.0, 1.0, 1.0},
  {0.06, 0.61, 0.0, 1.0, 1.0, 1.0}, {0.06, 0.49, 0.0, 1.0, 1.0, 1.0},
};
static GLdouble *made[64];
static int nmade;
static int vertices, combined;

static void GLAPIENTRY vertex_cb(void *data)
{
  const GLdouble *v = data;
  glColor3d(v[3], v[4], v[5]);
  glVertex3d(v[0], v[1], v[2]);
  vertices++;
}

static void GLAPIENTRY combine_cb(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out)
{
  GLdouble *v = malloc(6 * sizeof *v);
  v[0] = coords[0];
  v[1] = coords[1];
  v[2] = coords[2];
  for (int i = 3; i < 6; i++) {
    v[i] = 0.0;
    for (int k = 0; k < 4; k++)
      if (data[k]) v[i] += weight[k] * ((GLdouble *)data[k])[i];
  }
  made[nmade++] = v;
  combined++;
  *out = v;
}

static void init(void)
{
  for (int i = 0; i < 5; i++) {
    double a = 3.14159265358979323846 / 2 + i * 4 * 3.14159265358979323846 / 5;
    star[i][0] = 0.9 * cos(a);
    star[i][1] = 0.9 * sin(a);
    star[i][2] = 0.0;
    star[i][3] = 0.2 + 0.2 * i;
    star[i][4] = 0.9 - 0.15 * i;
    star[i][5] = 0.3;
  }
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glShadeModel(GL_SMOOTH);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  GLUtesselator *tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)vertex_cb);
  gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)glEnd);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)combine_cb);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  for (int i = 0; i < 5; i++) gluTessVertex(tess, star[i], star[i]);
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
  for (int i = 0; i < 4; i++) gluTessVertex(tess, hole[i], hole[i]);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  gluDeleteTess(tess);
  for (int i = 0; i < nmade; i++) free(made[i]);
  nmade = 0;
  printf("vertices %d combined %d\n", vertices, combined);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(120, 120);
  glutCreateWindow("twin tess");
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
