/* Animates with a timer that re-arms itself five times and an idle
 * function that stops itself after 40 calls: the last frame is the same
 * whatever the clock, headless or in a window. */
#include <GL/glut.h>

static int ticks = 0;
static int spins = 0;

static void tick(int value)
{
  ticks += value;
  if (ticks < 5) glutTimerFunc(100, tick, 1);
  glutPostRedisplay();
}

static void idle(void)
{
  spins++;
  if (spins >= 40) glutIdleFunc(NULL);
  glutPostRedisplay();
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.2f, 0.8f, 0.2f);
  for (int i = 0; i < ticks; i++) glRectf(-0.9 + i * 0.35, -0.9, -0.65 + i * 0.35, -0.5);
  glPushMatrix();
  glRotated(spins * 2.0, 0.0, 0.0, 1.0);
  glColor3f(0.9f, 0.3f, 0.1f);
  glRectf(-0.3, -0.1, 0.3, 0.5);
  glPopMatrix();
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(96, 96);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("twin timers_idle");
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutTimerFunc(100, tick, 1);
  glutMainLoop();
  return 0;
}
