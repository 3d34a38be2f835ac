/* Fog over a row of teapots: linear fog in init(), exponential fog set
 * with the integer forms on a second row, as a course shows the modes. */
#include <GL/glut.h>

static void init(void)
{
  static const GLfloat fog_color[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
  static const GLfloat light_pos[4] = { 1.0f, 1.0f, 1.0f, 0.0f };
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_color);
  glHint(GL_FOG_HINT, GL_NICEST);
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (GLdouble)w / h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  gluLookAt(0.0, 1.5, 4.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 14.0f);
  for (int i = 0; i < 5; i++) {
    glPushMatrix();
    glTranslatef(-1.2f, 0.0f, -3.0f * i);
    glutSolidTeapot(0.6);
    glPopMatrix();
  }
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.15f);
  glFrontFace(GL_CW);
  for (int i = 0; i < 5; i++) {
    glPushMatrix();
    glTranslatef(1.2f, 0.0f, -3.0f * i);
    glutSolidTeapot(0.6);
    glPopMatrix();
  }
  glFrontFace(GL_CCW);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(128, 96);
  glutCreateWindow("twin fog teapots");
  init();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
