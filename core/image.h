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

/* Reads any PNG as RGBA8, bottom row first; *pixels is malloc'd. */
int image_read_png(const char *path, int *width, int *height, unsigned char **pixels,
                   char *err, size_t errlen);

#endif
