/* Pixel storage, transfer and the pixel operations: glPixelStore,
 * glPixelTransfer, glPixelMap, glPixelZoom, glDrawPixels, glReadPixels,
 * glCopyPixels, glBitmap, glRasterPos and glWindowPos.
 *
 * Image data goes in as a byte string or a table (pixel_data.h) and comes
 * out as a byte string: what glReadPixels returns, glDrawPixels and
 * glTexImage2D take back unchanged, as C hands the same array to both. */
#include "check.h"
#include "draws.h"
#include "gl_span.h"
#include "list_book.h"
#include "pixel_data.h"

#include <stdio.h>
#include <string.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

/* {====== glPixelStore, glPixelTransfer, glPixelZoom */

static GLint int_or_bool(lua_State *L, int arg)
{
  if (lua_isboolean(L, arg)) return check_glbool(L, arg);
  return (GLint)check_range(L, arg, INT32_MIN, INT32_MAX);
}

static int l_glPixelStorei(lua_State *L)
{
  CALL("glPixelStorei", 2);
  GLenum pname = (GLenum)check_range(L, 1, 0, UINT32_MAX);
  glPixelStorei(pname, int_or_bool(L, 2));
  gl_check(L, "glPixelStorei");
  return 0;
}

static int l_glPixelStoref(lua_State *L)
{
  CALL("glPixelStoref", 2);
  GLenum pname = (GLenum)check_range(L, 1, 0, UINT32_MAX);
  glPixelStoref(pname, lua_isboolean(L, 2) ? check_glbool(L, 2) : (GLfloat)check_finite(L, 2));
  gl_check(L, "glPixelStoref");
  return 0;
}

static int l_glPixelTransferi(lua_State *L)
{
  CALL("glPixelTransferi", 2);
  GLenum pname = (GLenum)check_range(L, 1, 0, UINT32_MAX);
  glPixelTransferi(pname, int_or_bool(L, 2));
  gl_check(L, "glPixelTransferi");
  return 0;
}

static int l_glPixelTransferf(lua_State *L)
{
  CALL("glPixelTransferf", 2);
  GLenum pname = (GLenum)check_range(L, 1, 0, UINT32_MAX);
  glPixelTransferf(pname, lua_isboolean(L, 2) ? check_glbool(L, 2) : (GLfloat)check_finite(L, 2));
  gl_check(L, "glPixelTransferf");
  return 0;
}

static int l_glPixelZoom(lua_State *L)
{
  CALL("glPixelZoom", 2);
  glPixelZoom((GLfloat)check_finite(L, 1), (GLfloat)check_finite(L, 2));
  gl_check(L, "glPixelZoom");
  return 0;
}

/* }====== */

/* {====== glPixelMap: glPixelMapfv(map, mapsize, values), glGetPixelMapfv(map) -> values */

typedef enum { MAP_F, MAP_UI, MAP_US } MapType;

static GLenum check_map(lua_State *L, int arg)
{
  lua_Integer m = luaL_checkinteger(L, arg);
  if (m < GL_PIXEL_MAP_I_TO_I || m > GL_PIXEL_MAP_A_TO_A)
    luaL_argerror(L, arg, "not a pixel map (GL_PIXEL_MAP_I_TO_I ... GL_PIXEL_MAP_A_TO_A)");
  return (GLenum)m;
}

static int pixel_map(lua_State *L, const char *fn, MapType type)
{
  CALL(fn, 3);
  GLenum map = check_map(L, 1);
  GLint max = 256;
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &max);
  lua_Integer size = check_range(L, 2, 0, max);
  luaL_checktype(L, 3, LUA_TTABLE);
  lua_Integer len = luaL_len(L, 3);
  if (len < size)
    luaL_argerror(L, 3, lua_pushfstring(L, "the table holds %I values, but mapsize is %I", len, size));
  size_t esize = type == MAP_US ? sizeof(GLushort) : 4;
  unsigned char *v = lua_newuserdatauv(L, (size_t)size * esize + 1, 0);
  for (lua_Integer i = 0; i < size; i++) {
    if (type == MAP_F) {
      GLfloat f = (GLfloat)table_element(L, 3, i + 1, 0, 0, 0);
      memcpy(v + i * 4, &f, 4);
    } else if (type == MAP_US) {
      GLushort u = (GLushort)table_element(L, 3, i + 1, 1, 0, 65535);
      memcpy(v + i * 2, &u, 2);
    } else {
      GLuint u = (GLuint)table_element(L, 3, i + 1, 1, 0, UINT32_MAX);
      memcpy(v + i * 4, &u, 4);
    }
  }
  switch (type) {
  case MAP_F: glPixelMapfv(map, (GLsizei)size, (const GLfloat *)(void *)v); break;
  case MAP_UI: glPixelMapuiv(map, (GLsizei)size, (const GLuint *)(void *)v); break;
  default: glPixelMapusv(map, (GLsizei)size, (const GLushort *)(void *)v); break;
  }
  gl_check(L, fn);
  return 0;
}

static int l_glPixelMapfv(lua_State *L) { return pixel_map(L, "glPixelMapfv", MAP_F); }
static int l_glPixelMapuiv(lua_State *L) { return pixel_map(L, "glPixelMapuiv", MAP_UI); }
static int l_glPixelMapusv(lua_State *L) { return pixel_map(L, "glPixelMapusv", MAP_US); }

static int get_pixel_map(lua_State *L, const char *fn, MapType type)
{
  CALL(fn, 1);
  GLenum map = check_map(L, 1);
  GLint size = 0;
  glGetIntegerv(map - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &size);
  if (size < 0) size = 0;
  unsigned char *v = pixel_out_buffer(L, (size_t)size * 4);
  /* Pack state does not apply to the pixel maps (no pixel-buffer object is bound). */
  switch (type) {
  case MAP_F: glGetPixelMapfv(map, (GLfloat *)(void *)v); break;
  case MAP_UI: glGetPixelMapuiv(map, (GLuint *)(void *)v); break;
  default: glGetPixelMapusv(map, (GLushort *)(void *)v); break;
  }
  gl_check(L, fn);
  lua_createtable(L, size, 0);
  for (GLint i = 0; i < size; i++) {
    if (type == MAP_F) { GLfloat f; memcpy(&f, v + i * 4, 4); lua_pushnumber(L, f); }
    else if (type == MAP_UI) { GLuint u; memcpy(&u, v + i * 4, 4); lua_pushinteger(L, u); }
    else { GLushort s; memcpy(&s, v + i * 2, 2); lua_pushinteger(L, s); }
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

static int l_glGetPixelMapfv(lua_State *L) { return get_pixel_map(L, "glGetPixelMapfv", MAP_F); }
static int l_glGetPixelMapuiv(lua_State *L) { return get_pixel_map(L, "glGetPixelMapuiv", MAP_UI); }
static int l_glGetPixelMapusv(lua_State *L) { return get_pixel_map(L, "glGetPixelMapusv", MAP_US); }

/* }====== */

/* {====== glDrawPixels, glReadPixels, glCopyPixels, glBitmap */

static long check_size(lua_State *L, int arg)
{
  return (long)check_range(L, arg, INT32_MIN, INT32_MAX);
}

static int l_glDrawPixels(lua_State *L)
{
  CALL("glDrawPixels", 5);
  long w = check_size(L, 1), h = check_size(L, 2);
  char what[128];
  size_t bytes = pixel_bytes_args(L, 3, 4, w, h, 1, 2, 0, what, sizeof what);
  const void *data = pixel_data_arg(L, 5, "glDrawPixels", (GLenum)lua_tointeger(L, 4), bytes, what);
  glDrawPixels((GLsizei)w, (GLsizei)h, (GLenum)lua_tointeger(L, 3), (GLenum)lua_tointeger(L, 4), data);
  gl_check(L, "glDrawPixels");
  return 0;
}

static int l_glReadPixels(lua_State *L)
{
  CALL("glReadPixels", 6);
  GLint x = (GLint)check_range(L, 1, INT32_MIN, INT32_MAX), y = (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  long w = check_size(L, 3), h = check_size(L, 4);
  check_gl_span(L, "glReadPixels", 1, "x", 3, "width");
  check_gl_span(L, "glReadPixels", 2, "y", 4, "height");
  char what[128];
  size_t bytes = pixel_bytes_args(L, 5, 6, w, h, 1, 2, 1, what, sizeof what);
  void *out = pixel_out_buffer(L, bytes);
  glReadPixels(x, y, (GLsizei)w, (GLsizei)h, (GLenum)lua_tointeger(L, 5), (GLenum)lua_tointeger(L, 6), out);
  gl_check(L, "glReadPixels");
  lua_pushlstring(L, out, bytes);
  return 1;
}

static int l_glCopyPixels(lua_State *L)
{
  CALL("glCopyPixels", 5);
  GLint x = (GLint)check_range(L, 1, INT32_MIN, INT32_MAX), y = (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  long w = check_size(L, 3), h = check_size(L, 4);
  check_gl_span(L, "glCopyPixels", 1, "x", 3, "width");
  check_gl_span(L, "glCopyPixels", 2, "y", 4, "height");
  GLenum type = (GLenum)check_range(L, 5, 0, UINT32_MAX);
  glCopyPixels(x, y, (GLsizei)w, (GLsizei)h, type);
  gl_check(L, "glCopyPixels");
  return 0;
}

static int l_glBitmap(lua_State *L)
{
  CALL("glBitmap", 7);
  long w = check_size(L, 1), h = check_size(L, 2);
  GLfloat xo = (GLfloat)check_finite(L, 3), yo = (GLfloat)check_finite(L, 4);
  GLfloat xm = (GLfloat)check_finite(L, 5), ym = (GLfloat)check_finite(L, 6);
  PixelStore ps;
  pixel_store_get(0, &ps);
  size_t bytes;
  const char *why;
  char what[96];
  snprintf(what, sizeof what, "a %ldx%ld bitmap", w, h);
  if (pixel_extent(GL_COLOR_INDEX, GL_BITMAP, w, h, 1, 2, &ps, &bytes, &why) != 0) pixel_too_large(L, why, what, 0);
  const void *data = pixel_data_arg(L, 7, "glBitmap", GL_BITMAP, bytes, what);
  glBitmap((GLsizei)w, (GLsizei)h, xo, yo, xm, ym, data);
  gl_check(L, "glBitmap");
  return 0;
}

/* }====== */

/* {====== glRasterPos and glWindowPos: one closure per name, its count and
 * type in upvalues. */

typedef enum { P_S, P_I, P_F, P_D } PosType;

static double pos_value(lua_State *L, int arg, PosType t)
{
  switch (t) {
  case P_S: return (double)check_range(L, arg, -32768, 32767);
  case P_I: return (double)check_range(L, arg, INT32_MIN, INT32_MAX);
  default: return check_finite(L, arg);
  }
}

static int raster_pos(lua_State *L)
{
  int n = (int)lua_tointeger(L, lua_upvalueindex(1));
  PosType t = (PosType)lua_tointeger(L, lua_upvalueindex(2));
  int window = lua_toboolean(L, lua_upvalueindex(3));
  int vector = lua_toboolean(L, lua_upvalueindex(4));
  const char *fn = lua_tostring(L, lua_upvalueindex(5));
  CALL(fn, vector ? 1 : n);
  double v[4] = {0, 0, 0, 1};
  if (vector) {
    luaL_checktype(L, 1, LUA_TTABLE);
    if (luaL_len(L, 1) != n)
      luaL_argerror(L, 1, lua_pushfstring(L, "table of %d numbers expected, got %I", n, luaL_len(L, 1)));
    for (int i = 0; i < n; i++)
      v[i] = t == P_S ? table_element(L, 1, i + 1, 1, -32768, 32767)
           : t == P_I ? table_element(L, 1, i + 1, 1, INT32_MIN, INT32_MAX) : table_element(L, 1, i + 1, 0, 0, 0);
  } else {
    for (int i = 0; i < n; i++) v[i] = pos_value(L, i + 1, t);
  }
  /* The double forms carry every value the others take exactly. */
  if (window) {
    if (n == 2) glWindowPos2d(v[0], v[1]);
    else glWindowPos3d(v[0], v[1], v[2]);
  } else {
    if (t == P_F) glRasterPos4f((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]);
    else glRasterPos4d(v[0], v[1], v[2], v[3]);
  }
  gl_check(L, fn);
  return 0;
}

static void open_raster_pos(lua_State *L)
{
  static const char types[] = "sifd";
  char name[24];
  for (int window = 0; window < 2; window++)
    for (int n = 2; n <= (window ? 3 : 4); n++)
      for (int t = 0; t < 4; t++)
        for (int vector = 0; vector < 2; vector++) {
          snprintf(name, sizeof name, "gl%sPos%d%c%s", window ? "Window" : "Raster", n, types[t], vector ? "v" : "");
          lua_pushinteger(L, n);
          lua_pushinteger(L, t);
          lua_pushboolean(L, window);
          lua_pushboolean(L, vector);
          lua_pushstring(L, name);
          lua_pushcclosure(L, raster_pos, 5);
          lua_setfield(L, -2, name);
        }
}

/* }====== */

static const luaL_Reg pixel_funcs[] = {
  {"glPixelStorei", l_glPixelStorei}, {"glPixelStoref", l_glPixelStoref},
  {"glPixelTransferi", l_glPixelTransferi}, {"glPixelTransferf", l_glPixelTransferf},
  {"glPixelZoom", l_glPixelZoom},
  {"glPixelMapfv", l_glPixelMapfv}, {"glPixelMapuiv", l_glPixelMapuiv}, {"glPixelMapusv", l_glPixelMapusv},
  {"glGetPixelMapfv", l_glGetPixelMapfv}, {"glGetPixelMapuiv", l_glGetPixelMapuiv},
  {"glGetPixelMapusv", l_glGetPixelMapusv},
  {"glDrawPixels", l_glDrawPixels}, {"glReadPixels", l_glReadPixels}, {"glCopyPixels", l_glCopyPixels},
  {"glBitmap", l_glBitmap},
  {NULL, NULL}
};

void open_gl_pixels(lua_State *L)
{
  lua_pushglobaltable(L);
  luaL_setfuncs(L, pixel_funcs, 0);
  open_raster_pos(L);
  lua_pop(L, 1);
}
