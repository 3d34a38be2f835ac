/* PNG in and out through libpng. Buffers are bottom row first, as
 * glReadPixels gives them; the file is top row first, as viewers expect. */
#ifndef GLSANDBOX_IMAGE_H
#define GLSANDBOX_IMAGE_H

#include <stddef.h>

typedef enum { IMAGE_RGBA8, IMAGE_GRAY8, IMAGE_GRAY16 } ImageFormat;

/* Writes path as output_file.h describes (a regular file atomically, a
 * link's target, a FIFO or device written through, "-" standard output).
 * Returns 0, or -1 with a sentence in err. */
int image_write_png(const char *path, int width, int height, ImageFormat format,
                    const void *pixels, char *err, size_t errlen);

#define IMAGE_MAX_TEXT 8          /* text chunks a PNG is written with */
#define IMAGE_MAX_NUMBERED 999

/* A new RGBA PNG at STEM-001.png, or the first of STEM-002.png ..
 * STEM-999.png that doesn't exist: never over another file, and
 * atomically (output_file_commit_new). text holds ntext key, value pairs,
 * written as PNG tEXt chunks (Latin-1, keys of 1 to 79 characters). path
 * gets the name written. Returns 0, or -1 with a sentence in err. */
int image_write_png_new(const char *stem, int width, int height, const void *rgba, const char *const *text,
                        int ntext, char *path, size_t pathlen, char *err, size_t errlen);

/* Reads any PNG as RGBA8, bottom row first; *pixels is malloc'd. */
int image_read_png(const char *path, int *width, int *height, unsigned char **pixels,
                   char *err, size_t errlen);

#endif
