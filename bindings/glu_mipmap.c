/* gluBuild1DMipmaps, gluBuild2DMipmaps and gluScaleImage from Mesa's
 * libGLU. GLU reads the image with GL's unpack state and writes
 * gluScaleImage's result with the pack state, as for C, so the data
 * arguments are pixel_data.h's: a byte string or a table, at least as long
 * as that state needs. Each mipmap level is charged to the memory budget
 * before GLU makes it. A GLU error is raised at the script's line with
 * gluErrorString's words. */
#include "check.h"
#include "pixel_data.h"
#include "textures.h"

#include <GL/glu.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

/* The power of two GLU scales a side to: the largest one not above it. */
static long glu_side(long n)
{
  long p = 1;
  while (p * 2 <= n) p *= 2;
  return p;
}

static void charge_levels(lua_State *L, const char *fn, GLenum target, GLint ifmt, long w, long h)
{
  if (w <= 0 || h <= 0) return;
  w = glu_side(w);
  h = glu_side(h);
  for (GLint level = 0;; level++) {
    long size[3] = {w, h, 1};
    textures_charge(L, fn, target, level, size, 0, ifmt);
    if (w == 1 && h == 1) break;
    if (w > 1) w /= 2;
    if (h > 1) h /= 2;
  }
}

static void glu_check(lua_State *L, const char *fn, GLint r)
{
  if (r != 0) luaL_error(L, "%s: GLU reports %s", fn, (const char *)gluErrorString((GLenum)r));
  gl_check(L, fn);
}

/* gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data) -> 0 */
static int l_gluBuild2DMipmaps(lua_State *L)
{
  CALL("gluBuild2DMipmaps", 7);
  GLenum target = (GLenum)check_range(L, 1, 0, UINT32_MAX);
  GLint ifmt = (GLint)check_range(L, 2, 1, INT32_MAX);
  long w = (long)check_range(L, 3, INT32_MIN, INT32_MAX), h = (long)check_range(L, 4, INT32_MIN, INT32_MAX);
  char what[128];
  size_t bytes = pixel_bytes_args(L, 5, 6, w, h, 1, 2, 0, what, sizeof what);
  GLenum format = (GLenum)lua_tointeger(L, 5), type = (GLenum)lua_tointeger(L, 6);
  const void *data = pixel_data_arg(L, 7, "gluBuild2DMipmaps", type, bytes, what);
  charge_levels(L, "gluBuild2DMipmaps", target, ifmt, w, h);
  glu_check(L, "gluBuild2DMipmaps", gluBuild2DMipmaps(target, ifmt, (GLsizei)w, (GLsizei)h, format, type, data));
  lua_pushinteger(L, 0);
  return 1;
}

/* gluBuild1DMipmaps(target, internalFormat, width, format, type, data) -> 0 */
static int l_gluBuild1DMipmaps(lua_State *L)
{
  CALL("gluBuild1DMipmaps", 6);
  GLenum target = (GLenum)check_range(L, 1, 0, UINT32_MAX);
  GLint ifmt = (GLint)check_range(L, 2, 1, INT32_MAX);
  long w = (long)check_range(L, 3, INT32_MIN, INT32_MAX);
  char what[128];
  size_t bytes = pixel_bytes_args(L, 4, 5, w, 1, 1, 1, 0, what, sizeof what);
  GLenum format = (GLenum)lua_tointeger(L, 4), type = (GLenum)lua_tointeger(L, 5);
  const void *data = pixel_data_arg(L, 6, "gluBuild1DMipmaps", type, bytes, what);
  charge_levels(L, "gluBuild1DMipmaps", target, ifmt, w, 1);
  glu_check(L, "gluBuild1DMipmaps", gluBuild1DMipmaps(target, ifmt, (GLsizei)w, format, type, data));
  lua_pushinteger(L, 0);
  return 1;
}

/* gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut) -> dataOut
 * (a byte string laid out with the pack state). */
static int l_gluScaleImage(lua_State *L)
{
  CALL("gluScaleImage", 8);
  long win = (long)check_range(L, 2, INT32_MIN, INT32_MAX), hin = (long)check_range(L, 3, INT32_MIN, INT32_MAX);
  char what[128];
  size_t in_bytes = pixel_bytes_args(L, 1, 4, win, hin, 1, 2, 0, what, sizeof what);
  GLenum format = (GLenum)lua_tointeger(L, 1), tin = (GLenum)lua_tointeger(L, 4);
  const void *in = pixel_data_arg(L, 5, "gluScaleImage", tin, in_bytes, what);
  long wout = (long)check_range(L, 6, INT32_MIN, INT32_MAX), hout = (long)check_range(L, 7, INT32_MIN, INT32_MAX);
  size_t out_bytes = pixel_bytes_args(L, 1, 8, wout, hout, 1, 2, 1, what, sizeof what);
  GLenum tout = (GLenum)lua_tointeger(L, 8);
  void *out = pixel_out_buffer(L, out_bytes);
  glu_check(L, "gluScaleImage", gluScaleImage(format, (GLint)win, (GLint)hin, tin, in, (GLint)wout, (GLint)hout, tout, out));
  lua_pushlstring(L, out, out_bytes);
  return 1;
}

static const luaL_Reg mipmap_funcs[] = {
  {"gluBuild1DMipmaps", l_gluBuild1DMipmaps}, {"gluBuild2DMipmaps", l_gluBuild2DMipmaps},
  {"gluScaleImage", l_gluScaleImage},
  {NULL, NULL}
};

void open_glu_mipmap(lua_State *L)
{
  bind_register(L, mipmap_funcs);
}
