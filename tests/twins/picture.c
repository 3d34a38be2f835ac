/* A picture from the program's folder, decoded by libpng to RGBA (top row
 * first, as png_image_finish_read gives it with a positive stride), drawn
 * with glDrawPixels and as a texture. Its Lua twin loads the same file
 * with load_image. The file is argv[1]. */
#include <GL/glut.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>

static GLuint tex;

static void init(const char *file)
{
  png_image image;
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file)) exit(1);
  image.format = PNG_FORMAT_RGBA;
  size_t stride = PNG_IMAGE_ROW_STRIDE(image);
  unsigned char *pixels = malloc(PNG_IMAGE_BUFFER_SIZE(image, stride));
  if (!pixels || !png_image_finish_read(&image, NULL, pixels, (png_int_32)stride, NULL)) exit(1);
  int w = (int)image.width, h = (int)image.height;

  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glNewList(1, GL_COMPILE);
  glWindowPos2i(4, 4);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glEndList();
  free(pixels);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glCallList(1);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 1.0f); glVertex2f(-0.5f, -0.2f);
  glTexCoord2f(1.0f, 1.0f); glVertex2f(0.9f, -0.2f);
  glTexCoord2f(1.0f, 0.0f); glVertex2f(0.9f, 0.9f);
  glTexCoord2f(0.0f, 0.0f); glVertex2f(-0.5f, 0.9f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_BLEND);
  glutSwapBuffers();
}

int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(64, 64);
  glutCreateWindow("twin picture");
  init(argc > 1 ? argv[1] : "picture.png");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
