/* Every type of the per-vertex calls: integer colours and normals that GL
 * scales, short and integer vertices, double vectors, texture coordinates
 * and an edge flag, lit so the normals show. */
#include <GL/glut.h>

static void display(void)
{
  static const GLfloat light_pos[4] = { 0.0f, 0.0f, 1.0f, 0.0f };
  static const GLdouble corner[3] = { 4.0, 4.0, 0.0 };
  static const GLshort low[2] = { -4, -4 };
  static const GLbyte normal_b[3] = { 0, 0, 127 };
  static const GLushort grey[4] = { 40000, 40000, 40000, 65535 };
  static const GLint int_corner[2] = { 0, 4 };
  static const GLuint yellow[3] = { 4294967295u, 4294967295u, 0u };
  static const GLboolean edge_off[1] = { GL_FALSE };

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-4, 4, -4, 4, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* Unlit: the colour forms. */
  glBegin(GL_QUADS);
  glColor3ub(255, 0, 0);
  glVertex2sv(low);
  glColor3b(0, 127, 0);
  glVertex2s(0, -4);
  glColor4usv(grey);
  glVertex3i(0, 0, 0);
  glColor3uiv(yellow);
  glVertex2i(-4, 0);
  glEnd();

  glBegin(GL_TRIANGLES);
  glColor3s(16383, 0, 32767);
  glVertex2f(0.5f, -4.0f);
  glColor4i(2147483647, 0, 0, 2147483647);
  glVertex2d(4.0, -4.0);
  glColor3dv((const GLdouble[3]){ 0.25, 0.5, 0.75 });
  glVertex4s(4, 0, 0, 1);
  glEnd();

  /* Lit: the normal forms. */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glBegin(GL_TRIANGLES);
  glNormal3bv(normal_b);
  glVertex2iv(int_corner);
  glNormal3s(0, 16000, 16000);
  glVertex3dv(corner);
  glNormal3i(0, 0, 2147483647);
  glTexCoord2s(1, 1);
  glVertex4i(0, 0, 0, 1);
  glEnd();
  glDisable(GL_LIGHTING);

  /* A wireframe polygon whose first edge is hidden by the edge flag. */
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor4ub(255, 255, 255, 255);
  glBegin(GL_POLYGON);
  glEdgeFlagv(edge_off);
  glTexCoord1i(0);
  glVertex3s(-3, 1, 0);
  glEdgeFlag(GL_TRUE);
  glTexCoord3d(0.5, 0.5, 0.0);
  glVertex3f(-1.0f, 1.0f, 0.0f);
  glTexCoord4f(1.0f, 1.0f, 0.0f, 1.0f);
  glVertex3fv((const GLfloat[3]){ -1.0f, 3.0f, 0.0f });
  glVertex4d(-3.0, 3.0, 0.0, 1.0);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(64, 64);
  glutCreateWindow("twin vertex forms");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
