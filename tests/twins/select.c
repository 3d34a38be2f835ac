/* A picked square via selection, as a course's picking lab does it: the
 * squares are drawn once with names under gluPickMatrix in GL_SELECT mode
 * around the pixel a click would give, the hit records are printed as read
 * from the buffer, and the square nearest the eye is drawn highlighted. */
#include <GL/glut.h>
#include <GL/glu.h>
#include <stdio.h>

#define BUFSIZE 64

static const GLfloat squares[3][3] = {{1.0f, 1.0f, -0.5f}, {1.6f, 1.4f, -0.2f}, {2.6f, 2.6f, -0.8f}};
static GLuint picked;

static void draw_squares(GLenum mode)
{
  for (int i = 0; i < 3; i++) {
    if (mode == GL_SELECT) glLoadName((GLuint)(i + 1));
    if (mode == GL_SELECT && i == 1) glPushName(7);
    if (picked == (GLuint)(i + 1)) glColor3f(1.0f, 1.0f, 0.2f);
    else glColor3f(0.2f, 0.3f + 0.3f * (float)i, 0.8f);
    glBegin(GL_QUADS);
    glVertex3f(squares[i][0], squares[i][1], squares[i][2]);
    glVertex3f(squares[i][0] + 1.0f, squares[i][1], squares[i][2]);
    glVertex3f(squares[i][0] + 1.0f, squares[i][1] + 1.0f, squares[i][2]);
    glVertex3f(squares[i][0], squares[i][1] + 1.0f, squares[i][2]);
    glEnd();
    if (mode == GL_SELECT && i == 1) glPopName();
  }
}

static void pick(int x, int y)
{
  GLuint select_buf[BUFSIZE];
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(BUFSIZE, select_buf);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  draw_squares(GL_SELECT);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  GLint hits = glRenderMode(GL_RENDER);
  printf("hits %d\n", hits);
  GLuint *ptr = select_buf;
  GLuint nearest = 0xffffffffu;
  for (GLint i = 0; i < hits; i++) {
    GLuint names = *ptr++;
    GLuint z1 = *ptr++;
    GLuint z2 = *ptr++;
    printf("names %u z1 %u z2 %u:", names, z1, z2);
    if (names > 0 && z1 < nearest) {
      nearest = z1;
      picked = *ptr;
    }
    for (GLuint j = 0; j < names; j++) printf(" %u", *ptr++);
    printf("\n");
  }
  printf("picked %u\n", picked);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  pick(45, 55);
  draw_squares(GL_RENDER);
  glutSwapBuffers();
}

static void reshape(int w, int h)
{
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(100, 100);
  glutCreateWindow("twin select");
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
