/* Sets its projection and view in reshape, as most C labs do; main()
 * calls init() after glutCreateWindow. */
#include <GL/glut.h>
#include <GL/glu.h>

static const GLfloat faces[6][4][3] = {
  {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
  {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
  {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
  {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
  {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
  {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
};
static const GLfloat colors[6][3] = {
  {0.1f, 0.2f, 1.0f}, {0.05f, 0.1f, 0.55f}, {0.08f, 0.16f, 0.8f},
  {0.06f, 0.13f, 0.65f}, {0.09f, 0.18f, 0.9f}, {0.04f, 0.09f, 0.45f},
};

static void init(void)
{
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
}

static void cube(void)
{
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; f++) {
    glColor3fv(colors[f]);
    for (int k = 0; k < 4; k++) glVertex3f(faces[f][k][0], faces[f][k][1], faces[f][k][2]);
  }
  glEnd();
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
  cube();
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (double)w / h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(3.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(120, 90);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("twin reshape_projection");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
