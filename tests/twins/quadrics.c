/* The four GLU quadrics side by side, lit, as a course's first GLU lab
 * draws them: a sphere, a cylinder, a disk and a partial disk, each with
 * its own draw style and normals. */
#include <GL/glut.h>
#include <GL/glu.h>

static GLUquadric *quadric;

static void init(void)
{
  static const GLfloat light_pos[4] = {2.0f, 3.0f, 4.0f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glEnable(GL_COLOR_MATERIAL);
  quadric = gluNewQuadric();
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gluQuadricDrawStyle(quadric, GLU_FILL);
  gluQuadricNormals(quadric, GLU_SMOOTH);
  glPushMatrix();
  glTranslatef(-1.2f, 1.2f, 0.0f);
  glColor3f(0.9f, 0.3f, 0.2f);
  gluSphere(quadric, 0.8, 24, 16);
  glPopMatrix();

  gluQuadricNormals(quadric, GLU_FLAT);
  glPushMatrix();
  glTranslatef(1.2f, 1.2f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.2f, 0.8f, 0.3f);
  gluCylinder(quadric, 0.6, 0.2, 1.2, 20, 4);
  glPopMatrix();

  gluQuadricDrawStyle(quadric, GLU_LINE);
  gluQuadricOrientation(quadric, GLU_OUTSIDE);
  glPushMatrix();
  glTranslatef(-1.2f, -1.2f, 0.0f);
  glColor3f(0.3f, 0.4f, 0.9f);
  gluDisk(quadric, 0.3, 0.8, 16, 3);
  glPopMatrix();

  gluQuadricDrawStyle(quadric, GLU_FILL);
  gluQuadricOrientation(quadric, GLU_INSIDE);
  gluQuadricNormals(quadric, GLU_SMOOTH);
  glPushMatrix();
  glTranslatef(1.2f, -1.2f, 0.0f);
  glColor3f(0.9f, 0.8f, 0.2f);
  gluPartialDisk(quadric, 0.2, 0.8, 20, 4, 30.0, 250.0);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(160, 160);
  glutCreateWindow("twin quadrics");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
