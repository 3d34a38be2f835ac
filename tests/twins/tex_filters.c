/* A procedural checkerboard texture drawn six times, once with each
 * filter and wrap mode: nearest and linear magnification, repeat, clamp,
 * clamp to edge, mirrored repeat and clamp to a border colour, and
 * mipmaps given level by level on a receding floor, and mipmaps built by
 * gluBuild2DMipmaps. A glTexSubImage2D
 * paints a square into the texture between the first and later draws. */
#include <GL/glut.h>
#include <GL/glu.h>

#define N 8
static GLubyte checker[N][N][4];
static GLuint tex[3];

static void make_checker(void)
{
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      GLubyte c = ((i + j) % 2 == 0) ? 255 : 0;
      checker[i][j][0] = c;
      checker[i][j][1] = (GLubyte)(j * 32);
      checker[i][j][2] = (GLubyte)(255 - c);
      checker[i][j][3] = 255;
    }
}

static void init(void)
{
  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  make_checker();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(3, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);

  /* The mipmapped one: each level a flat colour, halving down to 1x1. */
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  static GLubyte level[16 * 16 * 3];
  int size = 16;
  for (int l = 0; size >= 1; l++, size /= 2) {
    for (int k = 0; k < size * size; k++) {
      level[k * 3 + 0] = (GLubyte)(l * 50);
      level[k * 3 + 1] = (GLubyte)(255 - l * 50);
      level[k * 3 + 2] = (GLubyte)((k % 2) * 200);
    }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  /* The checkerboard again, its mipmaps built by GLU. */
  glBindTexture(GL_TEXTURE_2D, tex[2]);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, N, N, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
}

static void quad(double x, double y, double s0, double s1)
{
  glBegin(GL_QUADS);
  glTexCoord2d(s0, s0); glVertex2d(x, y);
  glTexCoord2d(s1, s0); glVertex2d(x + 0.6, y);
  glTexCoord2d(s1, s1); glVertex2d(x + 0.6, y + 0.6);
  glTexCoord2d(s0, s1); glVertex2d(x, y + 0.6);
  glEnd();
}

static void mode(GLenum filter, GLenum wrap)
{
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

static void display(void)
{
  static const GLfloat border[4] = {1.0f, 1.0f, 0.0f, 1.0f};
  static const GLubyte square[2][2][4] = {{{0, 255, 0, 255}, {0, 255, 0, 255}}, {{0, 255, 0, 255}, {0, 0, 0, 255}}};
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  mode(GL_NEAREST, GL_REPEAT);
  quad(-0.95, 0.3, -0.5, 1.5);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, square);
  mode(GL_LINEAR, GL_CLAMP);
  quad(-0.3, 0.3, -0.5, 1.5);
  mode(GL_LINEAR, GL_CLAMP_TO_EDGE);
  quad(0.35, 0.3, -0.5, 1.5);
  mode(GL_NEAREST, GL_MIRRORED_REPEAT);
  quad(-0.95, -0.4, -1.0, 2.0);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  mode(GL_NEAREST, GL_CLAMP_TO_BORDER);
  quad(-0.3, -0.4, -0.5, 1.5);
  glBindTexture(GL_TEXTURE_2D, tex[2]);
  quad(0.35, -0.4, 0.0, 5.0);

  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glTranslatef(0.4f, -1.0f, -1.5f);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(-0.3f, 0.0f, 0.0f);
  glTexCoord2f(8.0f, 0.0f); glVertex3f(0.3f, 0.0f, 0.0f);
  glTexCoord2f(8.0f, 64.0f); glVertex3f(0.3f, 0.0f, -15.0f);
  glTexCoord2f(0.0f, 64.0f); glVertex3f(-0.3f, 0.0f, -15.0f);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(96, 96);
  glutCreateWindow("twin tex_filters");
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
