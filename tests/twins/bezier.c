/* A Bezier curve and a Bezier surface from evaluators, as the Red Book's
 * bezcurve and bezmesh programs draw them: the curve point by point with
 * glEvalCoord1f in a line strip, the surface lit with GL_AUTO_NORMAL from
 * glMapGrid2f and glEvalMesh2, and what glGetMap reads back printed. */
#include <GL/glut.h>
#include <stdio.h>

static const GLfloat curve_pts[4][3] = {
  {-4.0f, -4.0f, 0.0f}, {-2.0f, 4.0f, 0.0f}, {2.0f, -4.0f, 0.0f}, {4.0f, 4.0f, 0.0f}};
static GLfloat surface_pts[4][4][3];

static void init(void)
{
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  static const GLfloat position[4] = {0.0f, 0.0f, 2.0f, 1.0f};
  static const GLfloat diffuse[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static const GLfloat specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  for (int u = 0; u < 4; u++)
    for (int v = 0; v < 4; v++) {
      surface_pts[u][v][0] = 1.5f * ((GLfloat)u - 1.5f);
      surface_pts[u][v][1] = 1.5f * ((GLfloat)v - 1.5f);
      surface_pts[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 2.5f : -1.5f;
    }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve_pts[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &surface_pts[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(16, 0.0f, 1.0f, 16, 0.0f, 1.0f);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);

  GLint order[2];
  GLfloat domain[4];
  GLfloat coeff[48];
  glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
  glGetMapfv(GL_MAP2_VERTEX_3, GL_DOMAIN, domain);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
  printf("order %d %d domain %g %g %g %g\n", order[0], order[1], domain[0], domain[1], domain[2], domain[3]);
  printf("curve coeff %g %g %g ... %g\n", coeff[0], coeff[1], coeff[2], coeff[11]);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-4.5f, 0.0f, 0.0f);
  glScalef(0.6f, 0.6f, 0.6f);
  glColor3f(1.0f, 1.0f, 0.2f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 30; i++) glEvalCoord1f((GLfloat)i / 30.0f);
  glEnd();
  glPointSize(4.0f);
  glColor3f(1.0f, 0.3f, 0.3f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 4; i++) glVertex3fv(&curve_pts[i][0]);
  glEnd();
  glPopMatrix();

  glPushMatrix();
  glTranslatef(2.5f, 0.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 1.0f, 1.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEvalMesh2(GL_FILL, 0, 16, 0, 16);
  glDisable(GL_LIGHTING);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-8.0, 8.0, -4.0 * (GLdouble)h / (GLdouble)w * 2.0, 4.0 * (GLdouble)h / (GLdouble)w * 2.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(200, 100);
  glutCreateWindow("twin bezier");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
