/* Every callback registered under a name of its own, a menu on the right
 * button, and a projection in window pixels set in reshape. 'c' cycles the
 * colour; the menu picks one. */
#include <GL/glut.h>
#include <GL/glu.h>

static const GLfloat palette[3][3] = {{0.8f, 0.1f, 0.1f}, {0.1f, 0.7f, 0.2f}, {0.2f, 0.3f, 0.9f}};
static int colour = 0;
static int width = 1, height = 1;

static void drawScene(void)
{
  glClearColor(0.95f, 0.95f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3fv(palette[colour]);
  glRectf(10, 10, width - 10, height / 2);
  glColor3f(0.0f, 0.0f, 0.0f);
  glBegin(GL_LINES);
  glVertex2i(0, height - 5);
  glVertex2i(width, height - 5);
  glEnd();
  glutSwapBuffers();
}

static void resize(int w, int h)
{
  width = w;
  height = h;
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, w, 0.0, h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void keys(unsigned char key, int x, int y)
{
  (void)x;
  (void)y;
  if (key == 'c') colour = (colour + 1) % 3;
  glutPostRedisplay();
}

static void specialKeys(int key, int x, int y)
{
  (void)x;
  (void)y;
  if (key == GLUT_KEY_UP) colour = 2;
  glutPostRedisplay();
}

static void clicks(int button, int state, int x, int y)
{
  (void)button;
  (void)state;
  (void)x;
  (void)y;
}

static void drags(int x, int y)
{
  (void)x;
  (void)y;
}

static void entered(int state) { (void)state; }

static void chosen(int value)
{
  colour = value;
  glutPostRedisplay();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(100, 80);
  glutInitWindowPosition(50, 50);
  glutCreateWindow("twin callbacks");
  glutDisplayFunc(drawScene);
  glutReshapeFunc(resize);
  glutKeyboardFunc(keys);
  glutSpecialFunc(specialKeys);
  glutMouseFunc(clicks);
  glutMotionFunc(drags);
  glutPassiveMotionFunc(drags);
  glutEntryFunc(entered);
  glutCreateMenu(chosen);
  glutAddMenuEntry("red", 0);
  glutAddMenuEntry("green", 1);
  glutAddMenuEntry("blue", 2);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  glutMainLoop();
  return 0;
}
