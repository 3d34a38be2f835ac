/* Stippled lines and polygons: line patterns with repeat factors, and a
 * polygon mask of 128 bytes, filled as C declares it. */
#include <GL/glut.h>

static GLubyte mask[128];

static void init(void)
{
  for (int i = 0; i < 128; i++) mask[i] = (GLubyte)((i / 4) % 2 == 0 ? 0xF0 : 0x3C);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glShadeModel(GL_FLAT);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 96.0, 0.0, 96.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LINE_STIPPLE);
  glColor3f(1.0f, 1.0f, 0.0f);
  glLineStipple(1, 0x0101);
  glBegin(GL_LINES);
  glVertex2f(4.0f, 90.5f);
  glVertex2f(92.0f, 90.5f);
  glEnd();
  glLineStipple(2, 0x00FF);
  glLineWidth(3.0f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(4.0f, 80.0f);
  glVertex2f(48.0f, 70.0f);
  glVertex2f(92.0f, 80.0f);
  glEnd();
  glLineWidth(1.0f);
  glPushAttrib(GL_LINE_BIT);
  glLineStipple(3, 0x1C47);
  glBegin(GL_LINES);
  glVertex2f(4.0f, 64.5f);
  glVertex2f(92.0f, 64.5f);
  glEnd();
  glPopAttrib();
  glBegin(GL_LINES);
  glVertex2f(4.0f, 60.5f);
  glVertex2f(92.0f, 60.5f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);

  glEnable(GL_POLYGON_STIPPLE);
  glColor3f(0.0f, 1.0f, 1.0f);
  glPolygonStipple(mask);
  glRectf(4.0f, 4.0f, 44.0f, 52.0f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(50.0f, 4.0f);
  glVertex2f(92.0f, 4.0f);
  glVertex2f(70.0f, 52.0f);
  glEnd();
  glDisable(GL_POLYGON_STIPPLE);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(96, 96);
  glutCreateWindow("twin stipple");
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
