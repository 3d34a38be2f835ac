/* The reference for tests/fonts_spec.lua: every freeglut font drawn by
 * libglut itself (its glutBitmapString, glutBitmapCharacter,
 * glutStrokeString and glutStrokeCharacter), into an OSMesa context as
 * glsandbox renders, with the spec's scene call for call; and the metrics
 * (glutBitmapLength/Width/Height, glutStrokeLength/Width/Height) printed.
 *
 *   freeglut-fonts-osmesa OUT.png
 *
 * glutInit opens the X display (freeglut's fonts refuse to run before
 * it); libOSMesa is linked ahead of libGL, so libglut's gl* calls draw into
 * the OSMesa context. Exit status 0, 1 on a failure. */
#include "../../core/image.h"

#include <GL/freeglut.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#define SIZE 320

static const char TEXT[] = "AaBbQq 0123 !?{}~\n\xe9\xfc\xdf glsandbox";

int main(int argc, char **argv)
{
  if (argc < 2) {
    fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
    return 1;
  }
  glutInit(&argc, argv);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
  unsigned char *buffer = malloc(SIZE * SIZE * 4);
  if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE)) return 1;

  void *bitmaps[7] = {GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13, GLUT_BITMAP_TIMES_ROMAN_10,
                      GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                      GLUT_BITMAP_HELVETICA_18};
  void *strokes[2] = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN};
  glViewport(0, 0, SIZE, SIZE);
  glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 0.5f);
  for (int i = 0; i < 7; i++) {
    glWindowPos2i(2, 300 - i * 40);
    glutBitmapString(bitmaps[i], (const unsigned char *)TEXT);
    glutBitmapCharacter(bitmaps[i], 'Z');
    glutBitmapCharacter(bitmaps[i], 0xe9);
    printf("%d %d %d %d\n", glutBitmapLength(bitmaps[i], (const unsigned char *)TEXT),
           glutBitmapWidth(bitmaps[i], 'W'), glutBitmapWidth(bitmaps[i], 0xe9), glutBitmapHeight(bitmaps[i]));
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glColor3f(0.5f, 1.0f, 1.0f);
  for (int i = 0; i < 2; i++) {
    glLoadIdentity();
    glTranslatef(170.0f, 60.0f - (float)i * 50.0f, 0.0f);
    glScalef(0.12f, 0.12f, 1.0f);
    glutStrokeString(strokes[i], (const unsigned char *)"Stroke 42\nRoman ~");
    glutStrokeCharacter(strokes[i], 'Q');
    printf("%d %d %.9g %.9g %.9g\n", glutStrokeLength(strokes[i], (const unsigned char *)"Stroke 42\nRoman ~"),
           glutStrokeWidth(strokes[i], 'W'), glutStrokeLengthf(strokes[i], (const unsigned char *)"Stroke"),
           glutStrokeWidthf(strokes[i], 'm'), glutStrokeHeight(strokes[i]));
  }
  glFinish();
  unsigned char *pixels = malloc(SIZE * SIZE * 4);
  char err[256];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (!pixels || image_write_png(argv[1], SIZE, SIZE, IMAGE_RGBA8, pixels, err, sizeof err) != 0) {
    fprintf(stderr, "freeglut-fonts: %s\n", err);
    return 1;
  }
  return 0;
}
