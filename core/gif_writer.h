/* Animated GIFs through giflib: one frame added at a time, each with its own
 * 256-colour map, looping forever. The file is written as output_file.h
 * describes (atomically, through links, FIFOs written through). */
#ifndef GLSANDBOX_GIF_WRITER_H
#define GLSANDBOX_GIF_WRITER_H

#include <lua.h>
#include <stddef.h>

typedef struct GifWriter GifWriter;

/* delay_cs: each frame's time on screen in hundredths of a second. */
GifWriter *gif_writer_open(const char *path, int width, int height, int delay_cs, char *err, size_t errlen);
/* rgba is width*height*4, bottom row first as glReadPixels gives it. */
int gif_writer_add(GifWriter *g, const unsigned char *rgba, char *err, size_t errlen);
/* Ends the file and puts it in place; frees g either way. */
int gif_writer_close(GifWriter *g, char *err, size_t errlen);
/* Drops a file never closed; frees g. */
void gif_writer_discard(GifWriter *g);

/* gs.gif_writer(path, delay_cs) -> writer with :add(frame) and :close(). */
void gif_writer_lua_open(lua_State *L);

#endif
