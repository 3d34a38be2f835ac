/* Text drawn into an RGBA image in freeglut's GLUT_BITMAP_8_BY_13, the font
 * the window writes with, so headless pictures carry the same legends. */
#ifndef GLSANDBOX_BITMAP_FONT_H
#define GLSANDBOX_BITMAP_FONT_H

#define FONT_CHAR_W 8

/* Draws s with its baseline's left end at (x, y), y counted up from the
 * image's bottom row (rgba is bottom row first, as glReadPixels gives it),
 * where glWindowPos2i(x, y) and glutBitmapString would put it. Pixels
 * outside the image are skipped. */
void font_draw_text(unsigned char *rgba, int width, int height, int x, int y, const char *s,
                    const unsigned char rgb[3]);

#endif
