/* Line and polygon stipple: glLineStipple, glPolygonStipple and
 * glGetPolygonStipple. The polygon mask is 32x32 bits, 128 bytes, given as
 * a string of 128 bytes or a table of 128 integers 0..255 (C's GLubyte
 * mask[128]); glGetPolygonStipple returns it as a 128-byte string. The
 * state is GL's, kept by glPushAttrib(GL_LINE_BIT / GL_POLYGON_STIPPLE_BIT). */
#include "check.h"

#include <string.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)
#define MASK_BYTES 128

static int l_glLineStipple(lua_State *L)
{
  CALL("glLineStipple", 2);
  GLint factor = (GLint)check_range(L, 1, INT32_MIN, INT32_MAX);
  GLushort pattern = (GLushort)check_range(L, 2, 0, UINT16_MAX);
  glLineStipple(factor, pattern);
  gl_check(L, "glLineStipple");
  return 0;
}

/* GL reads and writes the mask through the pixel-store state, as it reads
 * an image: a row length, skip or alignment the script set for images
 * would make it reach past the 128 bytes. Those are set to what makes the
 * mask 32 rows of 4 bytes; GL_UNPACK_LSB_FIRST and the byte swap, which
 * change no size, stay the script's. */
static void mask_layout(GLenum row_length, GLenum skip_rows, GLenum skip_pixels, GLenum alignment)
{
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(row_length, 0);
  glPixelStorei(skip_rows, 0);
  glPixelStorei(skip_pixels, 0);
  glPixelStorei(alignment, 4);
}

static int l_glPolygonStipple(lua_State *L)
{
  CALL("glPolygonStipple", 1);
  GLubyte mask[MASK_BYTES];
  if (lua_type(L, 1) == LUA_TSTRING) {
    size_t len;
    const char *s = lua_tolstring(L, 1, &len);
    if (len != MASK_BYTES)
      luaL_argerror(L, 1, lua_pushfstring(L, "a mask is 32x32 bits, 128 bytes: this string has %d", (int)len));
    memcpy(mask, s, MASK_BYTES);
  } else if (lua_type(L, 1) == LUA_TTABLE) {
    lua_Integer len = luaL_len(L, 1);
    if (len != MASK_BYTES)
      luaL_argerror(L, 1, lua_pushfstring(L, "a mask is 32x32 bits, 128 bytes: this table has %I", len));
    for (int i = 0; i < MASK_BYTES; i++) mask[i] = (GLubyte)table_element(L, 1, i + 1, 1, 0, 255);
  } else {
    return luaL_typeerror(L, 1, "string of 128 bytes or table of 128 integers 0..255");
  }
  mask_layout(GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT);
  glPolygonStipple(mask);
  glPopClientAttrib();
  gl_check(L, "glPolygonStipple");
  return 0;
}

static int l_glGetPolygonStipple(lua_State *L)
{
  CALL("glGetPolygonStipple", 0);
  GLubyte mask[MASK_BYTES];
  memset(mask, 0, sizeof mask);
  mask_layout(GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT);
  glGetPolygonStipple(mask);
  glPopClientAttrib();
  gl_check(L, "glGetPolygonStipple");
  lua_pushlstring(L, (const char *)mask, MASK_BYTES);
  return 1;
}

static const luaL_Reg stipple_funcs[] = {
  {"glLineStipple", l_glLineStipple}, {"glPolygonStipple", l_glPolygonStipple},
  {"glGetPolygonStipple", l_glGetPolygonStipple},
  {NULL, NULL}
};

void open_gl_stipple(lua_State *L)
{
  bind_register(L, stipple_funcs);
}
