/* Twin of bench/scenes/teximage_table.lua and, with --picture, of
 * bench/picture/teximage_picture.lua: every frame uploads a 512x512 RGBA
 * image with glTexImage2D and draws it on a quad filling the frame. The
 * image is made in code, or with --picture decoded by libpng from the PNG
 * named by TEXIMAGE_PNG (the file the picture scene loads). */
#include "twin.h"

#include <GL/gl.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>

enum { N = 512 };

static GLubyte *image;
static GLuint tex;

static void init(int variant)
{
  image = malloc(N * N * 4);
  if (!image) exit(1);
  if (variant) {
    const char *file = getenv("TEXIMAGE_PNG");
    png_image png;
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!file || !png_image_begin_read_from_file(&png, file)) exit(1);
    png.format = PNG_FORMAT_RGBA;
    if (png.width != N || png.height != N || !png_image_finish_read(&png, NULL, image, N * 4, NULL)) exit(1);
  } else {
    for (int y = 0; y < N; y++)
      for (int x = 0; x < N; x++) {
        GLubyte *p = image + (y * N + x) * 4;
        p[0] = (GLubyte)(x / 2);
        p[1] = (GLubyte)(y / 2);
        p[2] = (GLubyte)(((x / 32 + y / 32) % 2) * 255);
        p[3] = 255;
      }
  }
  glClearColor(0, 0, 0, 1);
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex2f(-1, -1);
  glTexCoord2f(1, 0); glVertex2f(1, -1);
  glTexCoord2f(1, 1); glVertex2f(1, 1);
  glTexCoord2f(0, 1); glVertex2f(-1, 1);
  glEnd();
}

const TwinScene twin_scene = {
  .name = "teximage",
  .depth_bits = 0,
  .stencil_bits = 0,
  .host_camera = 0,
  .init = init,
  .display = display,
  .variant_flag = "--picture",
};
