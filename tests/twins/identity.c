/* Never sets a matrix: GL's identity modelview and projection, so the
 * coordinates are normalised device coordinates. */
#include <GL/glut.h>

static void display(void)
{
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(-0.8f, -0.8f, 0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(0.8f, -0.8f, -0.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.0f, 0.8f, 0.0f);
  glEnd();
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectf(-0.5f, -0.2f, 0.5f, 0.2f);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(96, 96);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("twin identity");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
