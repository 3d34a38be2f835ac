/* Pixel data between Lua and GL: what C would hand GL as a pointer, a
 * script hands as a byte string or a table of numbers (flat, or nested as
 * the C array is declared), and what GL writes into C's memory comes back
 * as a byte string.
 *
 * GL reads C's array with the pixel-store state in force (row length,
 * alignment, skips), so the bytes it reads are computed from that state,
 * read back from GL at each call: a script's data must cover them, as C's
 * array must. A table is converted to the C type of the call's type
 * argument element by element, each checked to fit. Every buffer is Lua
 * userdata, so its bytes are charged to the script's memory budget. */
#ifndef GLSANDBOX_PIXEL_DATA_H
#define GLSANDBOX_PIXEL_DATA_H

#include <GL/gl.h>
#include <stddef.h>
#include <lua.h>

/* The most bytes one call may hand GL or take back (the pixels of a
 * 16384x16384 RGBA float image are 4 GiB; the memory budget refuses far
 * less, but the sizes are computed before any is asked for). */
#define PIXEL_MAX_BYTES ((size_t)1 << 31)

typedef struct {
  GLint swap_bytes, lsb_first, row_length, image_height, skip_rows, skip_pixels, skip_images, alignment;
} PixelStore;

/* GL's GL_PACK_* (pack != 0) or GL_UNPACK_* state now. */
void pixel_store_get(int pack, PixelStore *ps);

/* Components one pixel of format has; 0 for a format GL 1.x lacks. */
int pixel_components(GLenum format);
/* Bytes of the C type one element of type is; 0 for a type GL 1.x lacks.
 * *packed: one element holds a whole pixel (GL_UNSIGNED_SHORT_5_6_5). */
int pixel_type_size(GLenum type, int *packed);

/* The bytes GL reads or writes for a w x h x d image of format and type
 * with ps in force (d = 1 and no image skips below 3D: dims < 3). Returns
 * 0 and sets *bytes, or -1 with the reason in why (an unknown format or
 * type, or more than PIXEL_MAX_BYTES). A zero-size image needs none. */
int pixel_extent(GLenum format, GLenum type, long w, long h, long d, int dims, const PixelStore *ps,
                 size_t *bytes, const char **why);

/* The data argument at arg as GL will read it: a pointer to at least
 * `bytes` bytes (a string's own bytes, or a userdata the table was
 * converted into, left on the stack) or an error naming fn, the argument
 * and what is short or does not fit. With bytes == 0 the pointer may be
 * NULL (nil is then allowed, as C's NULL is). `what` describes the image
 * for the messages ("a 64x64 GL_RGB GL_UNSIGNED_BYTE image"). */
const void *pixel_data_arg(lua_State *L, int arg, const char *fn, GLenum type, size_t bytes, const char *what);

/* A zeroed buffer of n bytes (at least 1) as userdata on the stack, for GL
 * to write into. */
void *pixel_out_buffer(lua_State *L, size_t n);

/* The bytes an image call moves: its format and type arguments checked,
 * each refused at its own argument, then the extent with the GL_PACK_*
 * (pack != 0) or GL_UNPACK_* state in force; `what` gets the image's
 * description for pixel_data_arg. */
size_t pixel_bytes_args(lua_State *L, int format_arg, int type_arg, long w, long h, long d, int dims, int pack,
                        char *what, size_t what_size);

/* Raises pixel_extent's refusal (why) for the image described by what,
 * naming the running binding and the GL_PACK_* (pack != 0) or GL_UNPACK_*
 * state that may have made it large. */
_Noreturn void pixel_too_large(lua_State *L, const char *why, const char *what, int pack);

/* "a 64x64 GL_RGB GL_UNSIGNED_BYTE image" into buf. */
const char *pixel_describe(char *buf, size_t size, long w, long h, long d, int dims, GLenum format, GLenum type);

/* glReadPixels for the host (the frame, the trace): tightly packed, no
 * pixel transfer, whatever pack and transfer state the script set, which
 * is put back after. Returns 0, or -1 when GL refused the read. */
int pixel_host_read(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void *out);

#endif
