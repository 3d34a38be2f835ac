#include "bitmap_font.h"

#include "font_8x13.h"

#include <stddef.h>

void font_draw_text(unsigned char *rgba, int width, int height, int x, int y, const char *s,
                    const unsigned char rgb[3])
{
  for (; *s; s++, x += FONT_CHAR_W) {
    const unsigned char *glyph = FONT_8X13[(unsigned char)*s];
    for (int row = 0; row < FONT_8X13_HEIGHT; row++) {
      int py = y - FONT_8X13_DESCENT + row;
      if (py < 0 || py >= height || !glyph[row]) continue;
      for (int col = 0; col < FONT_CHAR_W; col++) {
        int px = x + col;
        if (px < 0 || px >= width || !(glyph[row] & (0x80 >> col))) continue;
        unsigned char *p = rgba + ((size_t)py * (size_t)width + (size_t)px) * 4;
        p[0] = rgb[0];
        p[1] = rgb[1];
        p[2] = rgb[2];
        p[3] = 255;
      }
    }
  }
}
