/* Pixel data between Lua and GL (pixel_data.h). The byte counts follow the
 * GL 1.5 specification, section 3.6.4 ("Unpacking"): a row is the row
 * length's pixels (the width when it is 0), padded to the alignment when
 * an element is smaller than it; a 3D image is the image height's rows;
 * the skips move the first pixel. GL reads up to the last pixel of the
 * last row, not the padding after it, and so do these counts. */
#include "pixel_data.h"
#include "check.h"
#include "draws.h"
#include "list_book.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void pixel_store_get(int pack, PixelStore *ps)
{
  static const GLenum packs[8] = {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_IMAGE_HEIGHT,
                                  GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_IMAGES, GL_PACK_ALIGNMENT};
  static const GLenum unpacks[8] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
                                    GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                                    GL_UNPACK_SKIP_IMAGES, GL_UNPACK_ALIGNMENT};
  const GLenum *names = pack ? packs : unpacks;
  GLint v[8] = {0, 0, 0, 0, 0, 0, 0, 4};
  for (int i = 0; i < 8; i++) glGetIntegerv(names[i], &v[i]);
  ps->swap_bytes = v[0];
  ps->lsb_first = v[1];
  ps->row_length = v[2];
  ps->image_height = v[3];
  ps->skip_rows = v[4];
  ps->skip_pixels = v[5];
  ps->skip_images = v[6];
  ps->alignment = v[7] > 0 ? v[7] : 4;
}

int pixel_components(GLenum format)
{
  switch (format) {
  case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT:
  case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    return 1;
  case GL_LUMINANCE_ALPHA: return 2;
  case GL_RGB: case GL_BGR: return 3;
  case GL_RGBA: case GL_BGRA: return 4;
  default: return 0;
  }
}

int pixel_type_size(GLenum type, int *packed)
{
  *packed = 0;
  switch (type) {
  case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_BITMAP: return 1;
  case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
  case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
  case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
    *packed = 1;
    return 1;
  case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
  case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    *packed = 1;
    return 2;
  case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
  case GL_UNSIGNED_INT_2_10_10_10_REV:
    *packed = 1;
    return 4;
  default: return 0;
  }
}

int pixel_extent(GLenum format, GLenum type, long w, long h, long d, int dims, const PixelStore *ps,
                 size_t *bytes, const char **why)
{
  int packed, size = pixel_type_size(type, &packed), n = pixel_components(format);
  if (size == 0) {
    *why = "the type is not a pixel type of GL 1.x (GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5, ...)";
    return -1;
  }
  if (n == 0) {
    *why = "the format is not a pixel format of GL 1.x (GL_RGB, GL_RGBA, GL_LUMINANCE, ...)";
    return -1;
  }
  *bytes = 0;
  if (w <= 0 || h <= 0 || d <= 0) return 0;
  if (dims < 3) d = 1;
  double a = ps->alignment;
  double len = ps->row_length > 0 ? ps->row_length : w;
  double skip_images = dims == 3 ? ps->skip_images : 0;
  double rows = dims == 3 && ps->image_height > 0 ? ps->image_height : h;
  double total;
  if (type == GL_BITMAP) {
    /* Bits, eight to a byte; rows padded to the alignment in bytes. */
    double row = a * ceil(len / (8 * a));
    total = (ps->skip_rows + h - 1) * row + ceil((ps->skip_pixels + (double)w) / 8);
  } else {
    double pixel = packed ? size : (double)size * n;
    double row = size >= a ? pixel * len : a * ceil(pixel * len / a);
    total = (skip_images + d - 1) * row * rows + (ps->skip_rows + h - 1) * row + (ps->skip_pixels + w) * pixel;
  }
  if (total > (double)PIXEL_MAX_BYTES) {
    *why = "it takes more bytes than glsandbox hands GL in one call (2 GiB)";
    return -1;
  }
  *bytes = (size_t)total;
  return 0;
}

void pixel_too_large(lua_State *L, const char *why, const char *what, int pack)
{
  /* The running binding's name, as luaL_argerror finds it. */
  lua_Debug ar;
  const char *fn = lua_getstack(L, 0, &ar) && lua_getinfo(L, "n", &ar) && ar.name ? ar.name : "?";
  luaL_error(L, "%s: %s: %s with the pixel-store state in force; check the sizes, and the %s row length, image "
             "height and skips set with glPixelStorei", fn, what, why, pack ? "GL_PACK_*" : "GL_UNPACK_*");
  abort();  /* luaL_error does not return */
}

size_t pixel_bytes_args(lua_State *L, int format_arg, int type_arg, long w, long h, long d, int dims, int pack,
                        char *what, size_t what_size)
{
  GLenum format = (GLenum)luaL_checkinteger(L, format_arg);
  GLenum type = (GLenum)luaL_checkinteger(L, type_arg);
  int packed;
  if (pixel_components(format) == 0)
    luaL_argerror(L, format_arg, "not a pixel format of GL 1.x (GL_RGB, GL_RGBA, GL_LUMINANCE, GL_DEPTH_COMPONENT, ...)");
  if (pixel_type_size(type, &packed) == 0)
    luaL_argerror(L, type_arg, "not a pixel type of GL 1.x (GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5, ...)");
  PixelStore ps;
  pixel_store_get(pack, &ps);
  size_t bytes;
  const char *why;
  pixel_describe(what, what_size, w, h, d, dims, format, type);
  if (pixel_extent(format, type, w, h, d, dims, &ps, &bytes, &why) != 0) pixel_too_large(L, why, what, pack);
  return bytes;
}

const char *pixel_describe(char *buf, size_t size, long w, long h, long d, int dims, GLenum format, GLenum type)
{
  const char *f = enum_name(format, K_PIXEL), *t = enum_name(type, K_PIXEL);
  char fb[16], tb[16];
  if (!f) snprintf(fb, sizeof fb, "0x%X", (unsigned)format), f = fb;
  if (!t) snprintf(tb, sizeof tb, "0x%X", (unsigned)type), t = tb;
  if (dims == 3) snprintf(buf, size, "a %ldx%ldx%ld %s %s image", w, h, d, f, t);
  else if (dims == 2) snprintf(buf, size, "a %ldx%ld %s %s image", w, h, f, t);
  else snprintf(buf, size, "a %ld-pixel %s %s image", w, f, t);
  return buf;
}

void *pixel_out_buffer(lua_State *L, size_t n)
{
  void *p = lua_newuserdatauv(L, n ? n : 1, 0);
  memset(p, 0, n ? n : 1);
  return p;
}

/* {====== tables to C's element types */

typedef enum { E_U8, E_S8, E_U16, E_S16, E_U32, E_S32, E_F32 } Elem;

static Elem elem_of(GLenum type)
{
  switch (type) {
  case GL_BYTE: return E_S8;
  case GL_UNSIGNED_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
  case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
  case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    return E_U16;
  case GL_SHORT: return E_S16;
  case GL_UNSIGNED_INT: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
  case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
    return E_U32;
  case GL_INT: return E_S32;
  case GL_FLOAT: return E_F32;
  default: return E_U8;  /* GL_UNSIGNED_BYTE, GL_BITMAP, the packed bytes */
  }
}

#define MAX_NESTING 8

typedef struct {
  lua_State *L;
  int arg;
  GLenum type;
  Elem elem;
  unsigned char *out;
  size_t need, got;         /* elements */
  lua_Integer path[MAX_NESTING];
  int depth;
} Walk;

/* "data[3][2][1]" for the element being read. */
static const char *elem_path(Walk *w)
{
  luaL_Buffer b;
  luaL_buffinit(w->L, &b);
  luaL_addstring(&b, "data");
  for (int i = 0; i <= w->depth; i++) {
    char part[32];
    snprintf(part, sizeof part, "[%lld]", (long long)w->path[i]);
    luaL_addstring(&b, part);
  }
  luaL_pushresult(&b);
  return lua_tostring(w->L, -1);
}

static _Noreturn void elem_error(Walk *w, const char *fmt, const char *detail)
{
  const char *path = elem_path(w);
  luaL_argerror(w->L, w->arg, lua_pushfstring(w->L, fmt, path, detail));
  for (;;) {}  /* luaL_argerror does not return */
}

static void store(Walk *w)
{
  lua_State *L = w->L;
  size_t i = w->got++;
  if (w->elem == E_F32) {
    lua_Number v = lua_tonumber(L, -1);
    if (isnan(v)) elem_error(w, "%s is NaN%s; pass finite numbers", "");
    if (!(fabs(v) <= FLT_MAX)) elem_error(w, "%s is too large for a GLfloat%s; pass finite numbers", "");
    float f = (float)v;
    memcpy(w->out + i * 4, &f, 4);
    return;
  }
  lua_Integer n;
  if (lua_isinteger(L, -1)) n = lua_tointeger(L, -1);
  else {
    lua_Number v = lua_tonumber(L, -1);
    if (!lua_numbertointeger(v, &n) || (lua_Number)n != v)
      elem_error(w, "%s is %s, not an integer; this type takes whole numbers",
                 lua_pushfstring(L, "%f", v));
  }
  static const lua_Integer lo[] = {0, -128, 0, -32768, 0, INT32_MIN};
  static const lua_Integer hi[] = {255, 127, 65535, 32767, UINT32_MAX, INT32_MAX};
  if (n < lo[w->elem] || n > hi[w->elem]) {
    const char *t = enum_name(w->type, K_PIXEL);
    elem_error(w, "%s is %s", lua_pushfstring(L, "%I, which a %s element can't hold (%I to %I)", n, t ? t : "pixel",
                                              lo[w->elem], hi[w->elem]));
  }
  switch (w->elem) {
  case E_U8: case E_S8: w->out[i] = (unsigned char)(n & 0xff); break;
  case E_U16: case E_S16: { uint16_t s = (uint16_t)(n & 0xffff); memcpy(w->out + i * 2, &s, 2); break; }
  default: { uint32_t u = (uint32_t)(n & 0xffffffff); memcpy(w->out + i * 4, &u, 4); break; }
  }
}

static void walk(Walk *w, int t)
{
  lua_State *L = w->L;
  lua_Integer n = (lua_Integer)lua_rawlen(L, t);
  for (lua_Integer i = 1; i <= n && w->got < w->need; i++) {
    w->path[w->depth] = i;
    int ty = lua_rawgeti(L, t, i);
    if (ty == LUA_TNUMBER) store(w);
    else if (ty == LUA_TTABLE) {
      if (w->depth + 1 >= MAX_NESTING) elem_error(w, "%s nests tables deeper than any C array glsandbox reads%s", "");
      luaL_checkstack(L, 4, "nested pixel tables");
      w->depth++;
      walk(w, lua_gettop(L));
      w->depth--;
    } else {
      elem_error(w, "%s is %s, number expected", luaL_typename(L, -1));
    }
    lua_pop(L, 1);
  }
}

/* }====== */

const void *pixel_data_arg(lua_State *L, int arg, const char *fn, GLenum type, size_t bytes, const char *what)
{
  (void)fn;  /* luaL_argerror names the call */
  int t = lua_type(L, arg);
  if (bytes == 0 && t <= LUA_TNIL) return NULL;
  int packed, size = pixel_type_size(type, &packed);
  if (size == 0) size = 1;
  if (t == LUA_TSTRING) {
    size_t len;
    const char *s = lua_tolstring(L, arg, &len);
    if (len < bytes)
      luaL_argerror(L, arg, lua_pushfstring(L, "the string holds %I bytes, but %s needs %I with the "
                                            "pixel-store state in force", (lua_Integer)len, what,
                                            (lua_Integer)bytes));
    return s;
  }
  if (t != LUA_TTABLE)
    luaL_typeerror(L, arg, "table of pixel values or byte string");
  Walk w = {L, arg, type, elem_of(type), NULL, (bytes + (size_t)size - 1) / (size_t)size, 0, {0}, 0};
  if (type == GL_FLOAT) w.elem = E_F32;
  int top = lua_gettop(L);
  w.out = lua_newuserdatauv(L, w.need * (size_t)size + 1, 0);
  walk(&w, lua_absindex(L, arg));
  lua_settop(L, top + 1);
  if (w.got < w.need)
    luaL_argerror(L, arg, lua_pushfstring(L, "the table holds %I values, but %s needs %I with the pixel-store "
                                          "state in force", (lua_Integer)w.got, what, (lua_Integer)w.need));
  return w.out;
}

/* {====== the host's own readbacks */

static const GLenum transfer_names[14] = {
  GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE,
  GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS,
  GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET,
};
static const GLfloat transfer_defaults[14] = {1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};

static void set_pack(const PixelStore *ps)
{
  glPixelStorei(GL_PACK_SWAP_BYTES, ps->swap_bytes);
  glPixelStorei(GL_PACK_LSB_FIRST, ps->lsb_first);
  glPixelStorei(GL_PACK_ROW_LENGTH, ps->row_length);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, ps->image_height);
  glPixelStorei(GL_PACK_SKIP_ROWS, ps->skip_rows);
  glPixelStorei(GL_PACK_SKIP_PIXELS, ps->skip_pixels);
  glPixelStorei(GL_PACK_SKIP_IMAGES, ps->skip_images);
  glPixelStorei(GL_PACK_ALIGNMENT, ps->alignment);
}

int pixel_host_read(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void *out)
{
  PixelStore saved, tight = {0, 0, 0, 0, 0, 0, 0, 1};
  pixel_store_get(1, &saved);
  GLfloat transfer[14];
  int changed = 0;
  for (int i = 0; i < 14; i++) {
    glGetFloatv(transfer_names[i], &transfer[i]);
    if (transfer[i] != transfer_defaults[i]) changed = 1;
  }
  set_pack(&tight);
  if (changed)
    for (int i = 0; i < 14; i++) glPixelTransferf(transfer_names[i], transfer_defaults[i]);
  glReadPixels(x, y, w, h, format, type, out);
  GLenum e = glGetError();
  set_pack(&saved);
  if (changed)
    for (int i = 0; i < 14; i++) glPixelTransferf(transfer_names[i], transfer[i]);
  return e == GL_NO_ERROR ? 0 : -1;
}

/* }====== */
