/* A clip plane cutting a sphere: two planes in eye coordinates, set under
 * a rotation as the textbook does, one reached as GL_CLIP_PLANE0 + 1, and
 * read back with glGetClipPlane. */
#include <GL/glut.h>
#include <stdio.h>

static void display(void)
{
  static const GLdouble cut_y[4] = { 0.0, 1.0, 0.0, 0.0 };
  static const GLdouble cut_x[4] = { 1.0, 0.0, 0.0, 0.2 };
  GLdouble back[4];
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glPushMatrix();
  glClipPlane(GL_CLIP_PLANE0, cut_y);
  glEnable(GL_CLIP_PLANE0);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glClipPlane(GL_CLIP_PLANE0 + 1, cut_x);
  glEnable(GL_CLIP_PLANE1);
  glGetClipPlane(GL_CLIP_PLANE1, back);
  printf("%.6f %.6f %.6f %.6f\n", back[0], back[1], back[2], back[3]);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glutSolidSphere(1.5, 20, 16);
  glPopMatrix();
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE1);
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLdouble)w / h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(96, 96);
  glutCreateWindow("twin clip sphere");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
