/* The pixel operations: glDrawPixels of one image, zoomed, and of part of
 * it through GL_UNPACK_ROW_LENGTH and the skips, with odd rows padded to
 * GL_UNPACK_ALIGNMENT 2; a glReadPixels read back and drawn again
 * elsewhere; glCopyPixels; a red-scaled glDrawPixels; and the Red Book's
 * image scaled by gluScaleImage; the
 * "F" drawn with glBitmap, which moves the raster position. */
#include <GL/glut.h>
#include <GL/glu.h>

#define W 5
#define H 4
/* Rows of 5 RGB pixels, 15 bytes, padded to 16 for alignment 2. */
static GLubyte image[H][16];
static GLubyte readback[12 * 10 * 4];
static GLubyte scaled[8][9][3];

static const GLubyte letter_f[24] = {
  0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0x00,
  0xff, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0,
};

static void init(void)
{
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      image[y][x * 3 + 0] = (GLubyte)(x * 60);
      image[y][x * 3 + 1] = (GLubyte)(y * 80);
      image[y][x * 3 + 2] = (GLubyte)(255 - x * 40);
    }
  glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glRasterPos2f(-0.9f, -0.9f);
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image);

  glPixelZoom(3.0f, 2.0f);
  glRasterPos2f(-0.9f, -0.6f);
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelZoom(1.0f, 1.0f);

  /* The 3x2 pixels from column 1, row 1 of the same array. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 16 / 3);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glWindowPos2i(60, 10);
  glDrawPixels(3, 2, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

  /* Read back the zoomed image and draw it again above. */
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(5, 14, 12, 10, GL_RGBA, GL_UNSIGNED_BYTE, readback);
  glWindowPos2i(40, 40);
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, readback);

  glWindowPos2i(60, 60);
  glCopyPixels(5, 14, 12, 10, GL_COLOR);

  /* The alignment the array was first drawn with: Mesa 22.3.6 reuses the
   * texture it made of an array drawn before with the same bytes, whatever
   * the alignment says now. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glWindowPos2i(75, 30);
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image);
  glPixelTransferf(GL_RED_SCALE, 1.0f);

  /* GLU scales the image to 9x8, packed with alignment 1. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  gluScaleImage(GL_RGB, W, H, GL_UNSIGNED_BYTE, image, 9, 8, GL_UNSIGNED_BYTE, scaled);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glWindowPos2i(80, 80);
  glDrawPixels(9, 8, GL_RGB, GL_UNSIGNED_BYTE, scaled);

  glColor3f(1.0f, 1.0f, 0.0f);
  glRasterPos2i(-1, 0);
  glBitmap(10, 12, 0.0f, 0.0f, 11.0f, 0.0f, letter_f);
  glBitmap(10, 12, 0.0f, 0.0f, 11.0f, 0.0f, letter_f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glBitmap(10, 12, 0.0f, 0.0f, 11.0f, 0.0f, letter_f);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(96, 96);
  glutCreateWindow("twin pixel_ops");
  init();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
