/* An antialiased scene from jittered accumulation, as the Red Book's
 * accpersp does: the scene drawn eight times, each with its projection
 * moved by a fraction of a pixel, averaged in the accumulation buffer. */
#include <GL/glut.h>

static const GLfloat jitter[8][2] = {
  { -0.334818f, 0.435331f }, { 0.286438f, -0.393495f }, { 0.459462f, 0.141540f }, { -0.414498f, -0.192829f },
  { -0.183790f, 0.082102f }, { -0.079263f, -0.317383f }, { 0.102254f, 0.299133f }, { 0.164216f, -0.054399f },
};

static void scene(void)
{
  glColor3f(1.0f, 0.8f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.9f, -0.7f, 0.0f);
  glVertex3f(0.8f, -0.4f, 0.0f);
  glVertex3f(-0.2f, 0.9f, 0.0f);
  glEnd();
  glColor3f(0.2f, 0.6f, 1.0f);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  glVertex2f(-0.9f, 0.6f);
  glVertex2f(0.9f, -0.9f);
  glEnd();
}

static void display(void)
{
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int j = 0; j < 8; j++) {
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(jitter[j][0] * 2.0f / viewport[2], jitter[j][1] * 2.0f / viewport[3], 0.0f);
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    scene();
    glAccum(GL_ACCUM, 1.0f / 8.0f);
  }
  glAccum(GL_RETURN, 1.0f);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_ACCUM);
  glutInitWindowSize(64, 64);
  glutCreateWindow("twin accum aa");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
