/* Vertex arrays: a coloured grid drawn with glDrawElements from an index
 * array, and a lit cube drawn with glDrawArrays from double positions and
 * float normals, the grid's colours changed between its two draws. */
#include <GL/glut.h>

#define N 6   /* grid cells per side */

static GLfloat grid[(N + 1) * (N + 1) * 2];
static GLubyte colors[(N + 1) * (N + 1) * 3];
static GLushort indices[N * N * 6];

static const GLdouble cube[] = {
  -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1,      -1, -1, -1, -1, 1, -1, 1, 1, -1, 1, -1, -1,
  -1, 1, -1, -1, 1, 1, 1, 1, 1, 1, 1, -1,      -1, -1, -1, 1, -1, -1, 1, -1, 1, -1, -1, 1,
  1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1,      -1, -1, -1, -1, -1, 1, -1, 1, 1, -1, 1, -1,
};
static const GLfloat normals[] = {
  0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1,          0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1,
  0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0,          0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1, 0,
  1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0,          -1, 0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0,
};

static void init(void)
{
  int k = 0;
  for (int j = 0; j <= N; j++)
    for (int i = 0; i <= N; i++) {
      int v = j * (N + 1) + i;
      grid[2 * v] = (GLfloat)(i * 0.3 - 0.9);
      grid[2 * v + 1] = (GLfloat)(j * 0.3 - 0.9);
      colors[3 * v] = (GLubyte)(i * 255 / N);
      colors[3 * v + 1] = (GLubyte)(j * 255 / N);
      colors[3 * v + 2] = 128;
    }
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) {
      GLushort a = (GLushort)(j * (N + 1) + i), b = (GLushort)(a + 1), c = (GLushort)(a + N + 1), d = (GLushort)(c + 1);
      indices[k++] = a; indices[k++] = b; indices[k++] = d;
      indices[k++] = a; indices[k++] = d; indices[k++] = c;
    }
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, grid);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
  glPushMatrix();
  glTranslatef(-0.5f, 0.5f, -5.0f);
  glScalef(0.45f, 0.45f, 1.0f);
  glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_SHORT, indices);
  glPopMatrix();
  for (int v = 0; v < (N + 1) * (N + 1); v++) colors[3 * v + 2] = 255;
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, -5.0f);
  glScalef(0.45f, 0.45f, 1.0f);
  glDrawElements(GL_LINES, N * 6, GL_UNSIGNED_SHORT, indices);
  glPopMatrix();
  glDisableClientState(GL_COLOR_ARRAY);

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_DOUBLE, 0, cube);
  glNormalPointer(GL_FLOAT, 0, normals);
  glPushMatrix();
  glTranslatef(0.0f, -0.5f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
  glScalef(0.3f, 0.3f, 0.3f);
  glDrawArrays(GL_QUADS, 0, 24);
  glPopMatrix();
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(96, 96);
  glutCreateWindow("twin arrays_mesh");
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
