/* glListBase and glCallLists with every type GL takes: GL_BYTE,
 * GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
 * GL_FLOAT, GL_2_BYTES, GL_3_BYTES and GL_4_BYTES. The names are a table
 * of the C array's elements or, for the byte types, a string (C's
 * glCallLists(strlen(s), GL_UNSIGNED_BYTE, s), the classic way to draw
 * text with one list per character).
 *
 * Outside glNewList the call is GL's own, one draw. Inside one, each name
 * (the base added) goes through glCallList, so the checks that keep Mesa
 * from crashing in glEndList see every list called; the base is then the
 * one in force when the list is compiled. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "../core/sandbox.h"

#include <math.h>
#include <string.h>

static int l_glListBase(lua_State *L)
{
  need_context(L, "glListBase");
  check_nargs(L, 1, "glListBase");
  glListBase((GLuint)check_range(L, 1, INT32_MIN, UINT32_MAX));
  gl_check(L, "glListBase");
  return 0;
}

/* Bytes one name takes in C's array; 0 for a type GL refuses. */
static int name_bytes(GLenum type)
{
  switch (type) {
  case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
  case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: return 2;
  case GL_3_BYTES: return 3;
  case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
  default: return 0;
  }
}

/* The names as GL would read them, without the base. */
static long long name_at(const unsigned char *p, GLenum type, lua_Integer i)
{
  switch (type) {
  case GL_BYTE: return (signed char)p[i];
  case GL_UNSIGNED_BYTE: return p[i];
  case GL_SHORT: { int16_t v; memcpy(&v, p + i * 2, 2); return v; }
  case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, p + i * 2, 2); return v; }
  case GL_INT: { int32_t v; memcpy(&v, p + i * 4, 4); return v; }
  case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, p + i * 4, 4); return v; }
  case GL_FLOAT: { float v; memcpy(&v, p + i * 4, 4); return (long long)v; }
  case GL_2_BYTES: return p[i * 2] * 256LL + p[i * 2 + 1];
  case GL_3_BYTES: return (p[i * 3] * 256LL + p[i * 3 + 1]) * 256 + p[i * 3 + 2];
  default: return ((p[i * 4] * 256LL + p[i * 4 + 1]) * 256 + p[i * 4 + 2]) * 256 + p[i * 4 + 3];
  }
}

/* A table's elements in C's type: bytes for GL_n_BYTES, else one a name. */
static void *table_names(lua_State *L, int arg, GLenum type, lua_Integer n)
{
  int size = name_bytes(type);
  int bytes_each = type == GL_2_BYTES || type == GL_3_BYTES || type == GL_4_BYTES;
  lua_Integer count = bytes_each ? n * size : n;
  if (luaL_len(L, arg) < count)
    luaL_argerror(L, arg, lua_pushfstring(L, "the table holds %I values, but %I are needed", luaL_len(L, arg), count));
  unsigned char *p = lua_newuserdatauv(L, (size_t)(n * size) + 1, 0);
  for (lua_Integer i = 0; i < count; i++) {
    if (bytes_each || type == GL_UNSIGNED_BYTE) p[i] = (unsigned char)table_element(L, arg, i + 1, 1, 0, 255);
    else if (type == GL_BYTE) p[i] = (unsigned char)(signed char)table_element(L, arg, i + 1, 1, -128, 127);
    else if (type == GL_SHORT) { int16_t v = (int16_t)table_element(L, arg, i + 1, 1, -32768, 32767); memcpy(p + i * 2, &v, 2); }
    else if (type == GL_UNSIGNED_SHORT) { uint16_t v = (uint16_t)table_element(L, arg, i + 1, 1, 0, 65535); memcpy(p + i * 2, &v, 2); }
    else if (type == GL_INT) { int32_t v = (int32_t)table_element(L, arg, i + 1, 1, INT32_MIN, INT32_MAX); memcpy(p + i * 4, &v, 4); }
    else if (type == GL_UNSIGNED_INT) { uint32_t v = (uint32_t)table_element(L, arg, i + 1, 1, 0, UINT32_MAX); memcpy(p + i * 4, &v, 4); }
    else { float v = (float)table_element(L, arg, i + 1, 0, 0, 0); memcpy(p + i * 4, &v, 4); }
  }
  return p;
}

static int l_glCallLists(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glCallLists");
  check_nargs(L, 3, "glCallLists");
  lua_Integer n = check_range(L, 1, 0, MAX_LIST_ITEMS);
  GLenum type = (GLenum)check_range(L, 2, 0, UINT32_MAX);
  int size = name_bytes(type);
  if (size == 0)
    return luaL_argerror(L, 2, "a list-name type expected: GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, "
                               "GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES or GL_4_BYTES");
  if (B->in_begin) return luaL_error(L, "glCallLists: call it outside glBegin/glEnd here, so its draws are counted");
  const unsigned char *names;
  if (lua_type(L, 3) == LUA_TSTRING) {
    size_t len;
    names = (const unsigned char *)lua_tolstring(L, 3, &len);
    if (len < (size_t)(n * size))
      return luaL_argerror(L, 3, lua_pushfstring(L, "the string holds %I bytes, but %I names of this type need %I",
                                                 (lua_Integer)len, n, n * size));
  } else {
    luaL_checktype(L, 3, LUA_TTABLE);
    names = table_names(L, 3, type, n);
  }
  if (n == 0) return 0;
  if (B->in_list) {
    GLint base = 0;
    glGetIntegerv(GL_LIST_BASE, &base);
    lua_pushvalue(L, lua_upvalueindex(1));  /* glCallList, as the bindings registered it */
    int call = lua_gettop(L);
    for (lua_Integer i = 0; i < n; i++) {
      long long name = (long long)(GLuint)base + name_at(names, type, i);
      if (name < 1 || name > UINT32_MAX) continue;  /* GL calls no list there either */
      lua_pushvalue(L, call);
      lua_pushinteger(L, (lua_Integer)name);
      lua_call(L, 1, 0);
    }
    return 0;
  }
  if (!draw_begin_list(L)) return 0;
  sandbox_note_position(L);
  glCallLists((GLsizei)n, type, names);
  gl_check(L, "glCallLists");
  resync_matrix_state(L, B);
  draw_end(L, "glCallLists");
  return 0;
}

void open_gl_call_lists(lua_State *L)
{
  static const luaL_Reg funcs[] = {{"glListBase", l_glListBase}, {NULL, NULL}};
  bind_register(L, funcs);
  lua_pushglobaltable(L);
  lua_getfield(L, -1, "glCallList");
  lua_pushcclosure(L, l_glCallLists, 1);
  lua_setfield(L, -2, "glCallLists");
  lua_pop(L, 1);
}
