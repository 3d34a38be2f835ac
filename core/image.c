#include "image.h"

#include "output_file.h"

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void png_error_fn(png_structp png, png_const_charp msg)
{
  char *err = png_get_error_ptr(png);
  snprintf(err, 256, "libpng: %s", msg);
  png_longjmp(png, 1);
}

static void png_warning_fn(png_structp png, png_const_charp msg)
{
  (void)png;
  (void)msg;
}

/* libpng's own writer reports a failed fwrite as "Write Error"; this one
 * keeps the system's reason (a full disk, a closed pipe) for the message. */
static void png_write_fn(png_structp png, png_bytep data, size_t len)
{
  OutputFile *out = png_get_io_ptr(png);
  if (output_file_write(out, data, len) != 0) png_error(png, strerror(out->failed_errno));
}

static void png_flush_fn(png_structp png)
{
  (void)png;
}

static int write_stream(OutputFile *out, int width, int height, ImageFormat format, const void *pixels,
                        const char *const *text, int ntext, char *msg)
{
  /* Set up before setjmp: nothing libpng's longjmp could skip back over. */
  png_text chunks[IMAGE_MAX_TEXT];
  const int nchunks = ntext < IMAGE_MAX_TEXT ? ntext : IMAGE_MAX_TEXT;
  for (int i = 0; i < nchunks; i++) {
    memset(&chunks[i], 0, sizeof chunks[i]);
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = (png_charp)text[2 * i];
    chunks[i].text = (png_charp)text[2 * i + 1];
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, msg, png_error_fn, png_warning_fn);
  if (!png) return -1;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return -1;
  }
  png_set_write_fn(png, out, png_write_fn, png_flush_fn);
  /* Speed over size: these images are read once, by a test or a person. */
  png_set_compression_level(png, 1);
  /* No row filters: libpng's adaptive filter choice took 2/3 of a 512x512
   * save (9.2 ms against 2.6 ms) and, on these flat-shaded images, saved
   * only a fifth of the file's size. Hot reload writes a PNG per save. */
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  int type = format == IMAGE_RGBA8 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_GRAY;
  int depth = format == IMAGE_GRAY16 ? 16 : 8;
  size_t bpp = format == IMAGE_RGBA8 ? 4 : format == IMAGE_GRAY16 ? 2 : 1;
  png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, depth, type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (nchunks > 0) png_set_text(png, info, chunks, nchunks);
  png_write_info(png, info);
  if (depth == 16) png_set_swap(png);  /* our samples are host-order uint16 */
  const unsigned char *bytes = pixels;
  size_t stride = (size_t)width * bpp;
  for (int y = height - 1; y >= 0; y--) png_write_row(png, (png_const_bytep)(bytes + (size_t)y * stride));
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  return 0;
}

int image_write_png(const char *path, int width, int height, ImageFormat format,
                    const void *pixels, char *err, size_t errlen)
{
  OutputFile out;
  if (output_file_open(&out, path, err, errlen) != 0) return -1;
  char msg[256] = "";
  if (write_stream(&out, width, height, format, pixels, NULL, 0, msg) != 0) {
    /* A failed write is the commit's to report, with its errno. */
    if (out.failed_errno) return output_file_commit(&out, err, errlen);
    output_file_discard(&out);
    snprintf(err, errlen, "cannot write %s: %s", path, msg[0] ? msg : "libpng failed");
    return -1;
  }
  return output_file_commit(&out, err, errlen);
}

int image_write_png_new(const char *stem, int width, int height, const void *rgba, const char *const *text,
                        int ntext, char *path, size_t pathlen, char *err, size_t errlen)
{
  snprintf(path, pathlen, "%s-001.png", stem);
  OutputFile out;
  if (output_file_open(&out, path, err, errlen) != 0) return -1;
  char msg[256] = "";
  if (write_stream(&out, width, height, IMAGE_RGBA8, rgba, text, ntext, msg) != 0) {
    if (out.failed_errno) return output_file_commit(&out, err, errlen);
    output_file_discard(&out);
    snprintf(err, errlen, "cannot write %s: %s", path, msg[0] ? msg : "libpng failed");
    return -1;
  }
  for (int k = 1; k <= IMAGE_MAX_NUMBERED; k++) {
    if (snprintf(path, pathlen, "%s-%03d.png", stem, k) >= (int)pathlen) break;
    int r = output_file_commit_new(&out, path, err, errlen);
    if (r <= 0) return r;
  }
  output_file_discard(&out);
  snprintf(err, errlen, "cannot write %s-NNN.png: %s-001.png to %s-%03d.png all exist; move some away", stem, stem,
           stem, IMAGE_MAX_NUMBERED);
  return -1;
}

int image_read_png(const char *path, int *width, int *height, unsigned char **pixels,
                   char *err, size_t errlen)
{
  png_image image;
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path)) {
    snprintf(err, errlen, "cannot read %s: %s", path, image.message);
    return -1;
  }
  image.format = PNG_FORMAT_RGBA;
  size_t stride = PNG_IMAGE_ROW_STRIDE(image);
  unsigned char *buf = malloc(PNG_IMAGE_BUFFER_SIZE(image, stride));
  if (!buf) {
    png_image_free(&image);
    snprintf(err, errlen, "out of memory reading %s", path);
    return -1;
  }
  /* A negative stride stores the file's top row last: bottom row first. */
  if (!png_image_finish_read(&image, NULL, buf, -(png_int_32)stride, NULL)) {
    free(buf);
    snprintf(err, errlen, "cannot read %s: %s", path, image.message);
    return -1;
  }
  *width = (int)image.width;
  *height = (int)image.height;
  *pixels = buf;
  return 0;
}
