/* Feedback tokens printed, as the Red Book's feedback program does: a
 * point, a line and a triangle drawn in GL_FEEDBACK mode with markers from
 * glPassThrough, the buffer walked token by token, then the same scene
 * drawn for real. */
#include <GL/glut.h>
#include <stdio.h>

#define BUFSIZE 256

static void scene(void)
{
  glBegin(GL_POINTS);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(10.0f, 10.0f);
  glEnd();
  glPassThrough(1.0f);
  glBegin(GL_LINES);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(20.0f, 30.0f);
  glVertex2f(70.0f, 40.0f);
  glEnd();
  glPassThrough(2.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(0.2f, 0.4f, 1.0f);
  glVertex2f(30.0f, 50.0f);
  glVertex2f(90.0f, 60.0f);
  glVertex2f(50.0f, 95.0f);
  glEnd();
}

static int print_vertex(const GLfloat *buffer, int i)
{
  printf("  vertex");
  for (int k = 0; k < 7; k++) printf(" %g", buffer[i++]);
  printf("\n");
  return i;
}

static void print_buffer(GLint size, const GLfloat *buffer)
{
  int i = 0;
  while (i < size) {
    GLfloat token = buffer[i++];
    if (token == GL_PASS_THROUGH_TOKEN) {
      printf("GL_PASS_THROUGH_TOKEN %g\n", buffer[i++]);
    } else if (token == GL_POINT_TOKEN) {
      printf("GL_POINT_TOKEN\n");
      i = print_vertex(buffer, i);
    } else if (token == GL_LINE_RESET_TOKEN || token == GL_LINE_TOKEN) {
      printf("%s\n", token == GL_LINE_TOKEN ? "GL_LINE_TOKEN" : "GL_LINE_RESET_TOKEN");
      i = print_vertex(buffer, i);
      i = print_vertex(buffer, i);
    } else if (token == GL_POLYGON_TOKEN) {
      int n = (int)buffer[i++];
      printf("GL_POLYGON_TOKEN %d\n", n);
      for (int k = 0; k < n; k++) i = print_vertex(buffer, i);
    }
  }
}

static void display(void)
{
  GLfloat feed_buffer[BUFSIZE];
  glFeedbackBuffer(BUFSIZE, GL_3D_COLOR, feed_buffer);
  glRenderMode(GL_FEEDBACK);
  scene();
  GLint size = glRenderMode(GL_RENDER);
  printf("values %d\n", size);
  print_buffer(size, feed_buffer);
  glClear(GL_COLOR_BUFFER_BIT);
  scene();
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(100, 100);
  glutCreateWindow("twin feedback");
  glPointSize(3.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
