/* Draws a stencil mask once, in reshape, and reads it in every frame
 * without clearing it: correct GL, and no warning. */
#include <GL/glut.h>
#include <math.h>

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(0.0, 0.0);
  for (int i = 0; i <= 24; i++) {
    double a = 2 * M_PI * i / 24;
    glVertex2d(0.7 * cos(a), 0.7 * sin(a));
  }
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_STENCIL_TEST);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int i = 0; i < 8; i++) {
    glColor3d(i / 7.0, 0.5, 1.0 - i / 7.0);
    glRectf(-1.0 + i * 0.25, -1.0, -1.0 + (i + 1) * 0.25, 1.0);
  }
  glDisable(GL_STENCIL_TEST);
  glFlush();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE | GLUT_STENCIL);
  glutInitWindowSize(80, 80);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("twin stencil_reshape");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
