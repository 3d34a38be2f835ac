/* Two textures bound at once on two units, the second combined with the
 * first through GL_COMBINE's GL_INTERPOLATE; a sphere-mapped sphere
 * (glTexGen GL_SPHERE_MAP); a cube map of six faces, each given in another
 * pixel type, on a sphere through GL_REFLECTION_MAP; and a slice of a 3D
 * texture. */
#include <GL/glut.h>
#include <GL/glu.h>

static GLuint tex[4];
static GLUquadric *quadric;

static void init(void)
{
  static const GLubyte lum[4][4] = {{255, 0, 255, 0}, {0, 255, 0, 255}, {255, 0, 255, 0}, {0, 255, 0, 255}};
  static const GLfloat warm[2][2][3] = {{{1.0f, 0.5f, 0.0f}, {0.0f, 0.25f, 1.0f}}, {{0.5f, 1.0f, 0.5f}, {1.0f, 0.0f, 0.5f}}};
  static const GLubyte px[3] = {255, 0, 0};
  static const GLushort nx = 0x07E0;                       /* green in 5_6_5 */
  static const GLuint py = 0x0000FFFFu;                    /* blue, alpha in 8_8_8_8 */
  static const GLbyte ny[3] = {127, 127, 0};
  static const GLfloat pz[3] = {0.0f, 1.0f, 1.0f};
  static const GLushort nz[3] = {65535, 0, 65535};
  static const GLubyte vol[2][2][2][3] = {
    {{{255, 0, 0}, {0, 255, 0}}, {{0, 0, 255}, {255, 255, 0}}},
    {{{0, 255, 255}, {255, 0, 255}}, {{255, 255, 255}, {64, 64, 64}}},
  };
  static const GLfloat constant[4] = {0.0f, 0.0f, 0.0f, 0.25f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(4, tex);

  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_FLOAT, warm);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &nx);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &py);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_BYTE, ny);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_FLOAT, pz);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT, nz);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  glBindTexture(GL_TEXTURE_3D, tex[3]);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 2, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, vol);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  glActiveTexture(GL_TEXTURE1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  glActiveTexture(GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  quadric = gluNewQuadric();
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);

  /* Two units at once. */
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f); glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f); glVertex2f(-0.9f, 0.1f);
  glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 0.0f); glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f); glVertex2f(-0.1f, 0.1f);
  glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 1.0f); glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f); glVertex2f(-0.1f, 0.9f);
  glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 1.0f); glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f); glVertex2f(-0.9f, 0.9f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);

  /* Sphere mapping. */
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0.0f);
  gluSphere(quadric, 0.4, 16, 12);
  glPopMatrix();
  glDisable(GL_TEXTURE_2D);

  /* The cube map. */
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glEnable(GL_TEXTURE_GEN_R);
  glPushMatrix();
  glTranslatef(-0.5f, -0.5f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  gluSphere(quadric, 0.4, 16, 12);
  glPopMatrix();
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_TEXTURE_CUBE_MAP);

  /* A slice of the 3D texture. */
  glBindTexture(GL_TEXTURE_3D, tex[3]);
  glEnable(GL_TEXTURE_3D);
  glBegin(GL_QUADS);
  glTexCoord3f(0.0f, 0.0f, 0.75f); glVertex2f(0.1f, -0.9f);
  glTexCoord3f(1.0f, 0.0f, 0.75f); glVertex2f(0.9f, -0.9f);
  glTexCoord3f(1.0f, 1.0f, 0.25f); glVertex2f(0.9f, -0.1f);
  glTexCoord3f(0.0f, 1.0f, 0.25f); glVertex2f(0.1f, -0.1f);
  glEnd();
  glDisable(GL_TEXTURE_3D);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(96, 96);
  glutCreateWindow("twin tex_units");
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
