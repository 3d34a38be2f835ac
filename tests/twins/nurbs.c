/* A trimmed NURBS surface, as the Red Book's trim program draws it: a
 * bicubic hill of 4 x 4 control points, lit, with a hole cut by a trimming
 * loop made of a piecewise-linear curve and a NURBS curve, inside the
 * outer trim that bounds the whole domain. */
#include <GL/glut.h>
#include <GL/glu.h>
#include <stdio.h>

static GLfloat ctlpoints[4][4][3];
static GLUnurbs *nurb;
static int errors;

static void GLAPIENTRY nurbs_error(GLenum code)
{
  errors++;
  printf("nurbs error %s\n", (const char *)gluErrorString(code));
}

static void init_surface(void)
{
  for (int u = 0; u < 4; u++) {
    for (int v = 0; v < 4; v++) {
      ctlpoints[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      ctlpoints[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      if ((u == 1 || u == 2) && (v == 1 || v == 2)) ctlpoints[u][v][2] = 3.0f;
      else ctlpoints[u][v][2] = -3.0f;
    }
  }
}

static void init(void)
{
  static const GLfloat diffuse[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  static const GLfloat specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  init_surface();
  nurb = gluNewNurbsRenderer();
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, (GLfloat)GLU_FILL);
  gluNurbsCallback(nurb, GLU_ERROR, (_GLUfuncptr)nurbs_error);
}

static void display(void)
{
  static GLfloat knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  static GLfloat edge_pt[5][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}, {0.0f, 0.0f}};
  static GLfloat curve_pt[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
  static GLfloat curve_knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};
  static GLfloat pwl_pt[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.5f, 0.5f, 0.5f);

  gluBeginSurface(nurb);
  gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &ctlpoints[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, 5, &edge_pt[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
  gluBeginTrim(nurb);
  gluNurbsCurve(nurb, 8, curve_knots, 2, &curve_pt[0][0], 4, GLU_MAP1_TRIM_2);
  gluPwlCurve(nurb, 3, &pwl_pt[0][0], 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
  gluEndSurface(nurb);

  glPopMatrix();
  printf("errors %d\n", errors);
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 3.0, 8.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(160, 160);
  glutCreateWindow("twin nurbs");
  init();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
