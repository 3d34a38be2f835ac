/* Client-side vertex arrays: gl*Pointer takes a Lua table where C passes a
 * pointer, glDrawArrays/glDrawElements/glArrayElement read it.
 *
 * The table is read at the draw, as C's memory would be: a script that
 * changes its table between draws sees the change. At the draw the range of
 * vertices used is converted into a scratch buffer of the C type (allocated
 * through Lua, so it counts against the memory budget) and GL is pointed at
 * it for that one draw; between draws GL holds a token pointer per table
 * (the table's own address, never dereferenced), so glGet of the pointer
 * state and glPushClientAttrib/glPopClientAttrib keep working: after a pop
 * the token GL restored names the table again.
 *
 * Layout rule: the table is the C array as a flat list of numbers of the
 * C type (stride in bytes as in C, 0 = tightly packed, a multiple of the
 * type's size), or one table per vertex {x, y, z} (stride 0 only). */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "trace.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { A_VERTEX, A_COLOR, A_NORMAL, A_TEXCOORD, A_INDEX, A_EDGE, A_N };
#define SCRATCH_INDICES A_N   /* the rebased indices of glDrawElements */

static const char *const array_call[A_N] = {"glVertexPointer", "glColorPointer", "glNormalPointer",
                                            "glTexCoordPointer", "glIndexPointer", "glEdgeFlagPointer"};
static const char *const array_cap_name[A_N] = {"GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
                                                "GL_TEXTURE_COORD_ARRAY", "GL_INDEX_ARRAY", "GL_EDGE_FLAG_ARRAY"};
static const char *const array_words[A_N] = {"vertex array", "color array", "normal array",
                                             "texture coordinate array", "index array", "edge flag array"};
static const GLenum array_cap[A_N] = {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY,
                                      GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY};
static const GLenum array_pointer_get[A_N] = {GL_VERTEX_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                                              GL_NORMAL_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER,
                                              GL_INDEX_ARRAY_POINTER, GL_EDGE_FLAG_ARRAY_POINTER};

typedef struct {
  int enabled;
  GLint size;
  GLenum type;
  GLsizei stride;           /* bytes, as given */
  const void *token;        /* what GL holds between draws; NULL: no table given */
  int inter_per, inter_off; /* glInterleavedArrays: numbers a vertex, this array's first; 0, 0 otherwise */
} ArrayRec;

typedef struct {
  ArrayRec a[A_N];
  void *scratch[A_N + 1];
  size_t scratch_cap[A_N + 1];
} Arrays;

static const char ARRAYS_KEY[] = "glsandbox.arrays";          /* the Arrays userdata */
static const char TABLES_KEY[] = "glsandbox.arrays.tables";   /* [kind] = {[token] = table} */
static const char SCRATCH_KEY[] = "glsandbox.arrays.scratch"; /* [kind] = scratch userdata */
static const char INTER_KEY[] = "glsandbox.arrays.inter";     /* [kind] = {[token] = per * 256 + off} */

static Arrays *arrays(lua_State *L)
{
  if (lua_getfield(L, LUA_REGISTRYINDEX, ARRAYS_KEY) != LUA_TUSERDATA) {
    lua_pop(L, 1);
    Arrays *A = lua_newuserdatauv(L, sizeof *A, 0);
    memset(A, 0, sizeof *A);
    for (int k = 0; k < A_N; k++) A->a[k].type = GL_FLOAT;
    A->a[A_VERTEX].size = A->a[A_COLOR].size = A->a[A_TEXCOORD].size = 4;
    A->a[A_NORMAL].size = 3;
    A->a[A_INDEX].size = A->a[A_EDGE].size = 1;
    A->a[A_EDGE].type = GL_UNSIGNED_BYTE;
    lua_setfield(L, LUA_REGISTRYINDEX, ARRAYS_KEY);
    lua_newtable(L);
    lua_setfield(L, LUA_REGISTRYINDEX, TABLES_KEY);
    lua_newtable(L);
    lua_setfield(L, LUA_REGISTRYINDEX, SCRATCH_KEY);
    lua_newtable(L);
    lua_setfield(L, LUA_REGISTRYINDEX, INTER_KEY);
    lua_getfield(L, LUA_REGISTRYINDEX, ARRAYS_KEY);
  }
  Arrays *A = lua_touserdata(L, -1);
  lua_pop(L, 1);
  return A;
}

/* Pushes the table GL's token names for kind k, or nil. */
static int push_table(lua_State *L, int k, const void *token)
{
  if (!token) { lua_pushnil(L); return LUA_TNIL; }
  lua_getfield(L, LUA_REGISTRYINDEX, TABLES_KEY);
  if (lua_geti(L, -1, k) != LUA_TTABLE) { lua_pop(L, 2); lua_pushnil(L); return LUA_TNIL; }
  lua_rawgetp(L, -1, token);
  lua_replace(L, -3);
  lua_pop(L, 1);
  return lua_type(L, -1);
}

static void *scratch(lua_State *L, Arrays *A, int slot, size_t bytes)
{
  if (bytes == 0) bytes = 1;
  if (A->scratch_cap[slot] < bytes) {
    size_t cap = bytes < 256 ? 256 : bytes + bytes / 2;
    lua_getfield(L, LUA_REGISTRYINDEX, SCRATCH_KEY);
    A->scratch[slot] = lua_newuserdatauv(L, cap, 0);
    A->scratch_cap[slot] = cap;
    lua_seti(L, -2, slot);
    lua_pop(L, 1);
  }
  return A->scratch[slot];
}

static size_t type_size(GLenum type)
{
  switch (type) {
  case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
  case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
  case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
  case GL_DOUBLE: return 8;
  default: return 0;
  }
}

static const char *type_name(GLenum type)
{
  switch (type) {
  case GL_BYTE: return "GL_BYTE";
  case GL_UNSIGNED_BYTE: return "GL_UNSIGNED_BYTE";
  case GL_SHORT: return "GL_SHORT";
  case GL_UNSIGNED_SHORT: return "GL_UNSIGNED_SHORT";
  case GL_INT: return "GL_INT";
  case GL_UNSIGNED_INT: return "GL_UNSIGNED_INT";
  case GL_FLOAT: return "GL_FLOAT";
  case GL_DOUBLE: return "GL_DOUBLE";
  default: return "?";
  }
}

/* The types GL accepts per array, as its gl*Pointer man pages list them. */
static int type_allowed(int k, GLenum t)
{
  switch (k) {
  case A_VERTEX: case A_TEXCOORD: return t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE;
  case A_COLOR: return type_size(t) != 0;
  case A_NORMAL: return t == GL_BYTE || t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE;
  case A_INDEX: return t == GL_UNSIGNED_BYTE || t == GL_SHORT || t == GL_INT || t == GL_FLOAT || t == GL_DOUBLE;
  default: return t == GL_UNSIGNED_BYTE;
  }
}

static const char *allowed_words(int k)
{
  switch (k) {
  case A_VERTEX: case A_TEXCOORD: return "GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE";
  case A_COLOR: return "GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT or GL_DOUBLE";
  case A_NORMAL: return "GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE";
  default: return "GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE";
  }
}

/* The real pointer call, for kind k. */
static void gl_pointer(int k, GLint size, GLenum type, GLsizei stride, const void *p)
{
  switch (k) {
  case A_VERTEX: glVertexPointer(size, type, stride, p); break;
  case A_COLOR: glColorPointer(size, type, stride, p); break;
  case A_NORMAL: glNormalPointer(type, stride, p); break;
  case A_TEXCOORD: glTexCoordPointer(size, type, stride, p); break;
  case A_INDEX: glIndexPointer(type, stride, p); break;
  default: glEdgeFlagPointer(stride, p); break;
  }
}

/* {====== gl*Pointer */

/* Keeps the table at table_arg under its token for array k (the table's
 * address plus byte_off), with its interleaved layout (inter, 0: none).
 * With nothing pushed by glPushClientAttrib no older token can come back,
 * so the older tables are let go. */
static const void *keep_table(lua_State *L, int k, int table_arg, size_t byte_off, lua_Integer inter)
{
  const void *token = (const void *)((uintptr_t)lua_topointer(L, table_arg) + byte_off);
  GLint depth = 0;
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
  static const char *const keys[2] = {TABLES_KEY, INTER_KEY};
  for (int m = 0; m < 2; m++) {
    lua_getfield(L, LUA_REGISTRYINDEX, keys[m]);
    if (depth == 0 || lua_geti(L, -1, k) != LUA_TTABLE) {
      if (depth != 0) lua_pop(L, 1);
      lua_newtable(L);
      lua_pushvalue(L, -1);
      lua_seti(L, -3, k);
    }
    if (m == 0) lua_pushvalue(L, table_arg);
    else if (inter) lua_pushinteger(L, inter);
    else lua_pushnil(L);
    lua_rawsetp(L, -2, token);
    lua_pop(L, 2);
  }
  return token;
}

static int set_pointer(lua_State *L, int k, GLint size, int size_arg, int type_arg, int stride_arg, int table_arg)
{
  BindState *B = bind_state(L);
  const char *fn = array_call[k];
  need_context(L, fn);
  Arrays *A = arrays(L);
  GLenum type = GL_UNSIGNED_BYTE;
  if (type_arg) {
    lua_Integer t = luaL_checkinteger(L, type_arg);
    if (t < 0 || t > 0xFFFF || !type_allowed(k, (GLenum)t))
      return luaL_argerror(L, type_arg, lua_pushfstring(L, "type must be %s (GL_INVALID_ENUM)", allowed_words(k)));
    type = (GLenum)t;
  }
  if (size_arg) {
    lua_Integer lo = k == A_COLOR ? 3 : k == A_VERTEX ? 2 : 1;
    lua_Integer s = luaL_checkinteger(L, size_arg);
    if (s < lo || s > 4)
      return luaL_argerror(L, size_arg, lua_pushfstring(L, "size %I must be %I to 4 (GL_INVALID_VALUE)", s, lo));
    size = (GLint)s;
  }
  lua_Integer stride = luaL_checkinteger(L, stride_arg);
  size_t esz = k == A_EDGE ? 1 : type_size(type);
  if (stride < 0 || stride > INT32_MAX)
    return luaL_argerror(L, stride_arg, lua_pushfstring(L, "stride %I is negative (GL_INVALID_VALUE)", stride));
  if (stride % (lua_Integer)esz != 0)
    return luaL_argerror(L, stride_arg, lua_pushfstring(L,
      "stride %I bytes is not a multiple of the %s size (%d bytes): in a Lua table each vertex starts at a whole element",
      stride, type_name(type), (int)esz));
  if (stride != 0 && stride < (lua_Integer)(esz * (size_t)size))
    return luaL_argerror(L, stride_arg, lua_pushfstring(L,
      "stride %I bytes is less than one vertex (%d bytes): vertices would overlap; pass 0 for tightly packed",
      stride, (int)(esz * (size_t)size)));
  luaL_checktype(L, table_arg, LUA_TTABLE);
  if (B->in_begin) begin_left_open(L, fn);
  const void *token = keep_table(L, k, table_arg, 0, 0);
  gl_pointer(k, size, type, (GLsizei)stride, token);
  gl_check(L, fn);
  ArrayRec *r = &A->a[k];
  r->size = size;
  r->type = type;
  r->stride = (GLsizei)stride;
  r->token = token;
  r->inter_per = r->inter_off = 0;
  return 0;
}

static int l_glVertexPointer(lua_State *L) { check_nargs(L, 4, "glVertexPointer"); return set_pointer(L, A_VERTEX, 0, 1, 2, 3, 4); }
static int l_glColorPointer(lua_State *L) { check_nargs(L, 4, "glColorPointer"); return set_pointer(L, A_COLOR, 0, 1, 2, 3, 4); }
static int l_glTexCoordPointer(lua_State *L) { check_nargs(L, 4, "glTexCoordPointer"); return set_pointer(L, A_TEXCOORD, 0, 1, 2, 3, 4); }
static int l_glNormalPointer(lua_State *L) { check_nargs(L, 3, "glNormalPointer"); return set_pointer(L, A_NORMAL, 3, 0, 1, 2, 3); }
static int l_glIndexPointer(lua_State *L) { check_nargs(L, 3, "glIndexPointer"); return set_pointer(L, A_INDEX, 1, 0, 1, 2, 3); }
static int l_glEdgeFlagPointer(lua_State *L) { check_nargs(L, 2, "glEdgeFlagPointer"); return set_pointer(L, A_EDGE, 1, 0, 0, 1, 2); }

/* glInterleavedArrays(format, stride, t): t holds each vertex's numbers in
 * the format's order (GL_T2F_C4UB_V3F: s, t, r, g, b, a, x, y, z); stride
 * 0 or the format's own size in bytes, as C's struct would have it. */
static const struct {
  GLenum format;
  int tc, cc, ub, nn, vc;
} FORMATS[] = {
  {GL_V2F, 0, 0, 0, 0, 2}, {GL_V3F, 0, 0, 0, 0, 3}, {GL_C4UB_V2F, 0, 4, 1, 0, 2}, {GL_C4UB_V3F, 0, 4, 1, 0, 3},
  {GL_C3F_V3F, 0, 3, 0, 0, 3}, {GL_N3F_V3F, 0, 0, 0, 3, 3}, {GL_C4F_N3F_V3F, 0, 4, 0, 3, 3},
  {GL_T2F_V3F, 2, 0, 0, 0, 3}, {GL_T4F_V4F, 4, 0, 0, 0, 4}, {GL_T2F_C4UB_V3F, 2, 4, 1, 0, 3},
  {GL_T2F_C3F_V3F, 2, 3, 0, 0, 3}, {GL_T2F_N3F_V3F, 2, 0, 0, 3, 3}, {GL_T2F_C4F_N3F_V3F, 2, 4, 0, 3, 3},
  {GL_T4F_C4F_N3F_V4F, 4, 4, 0, 3, 4},
};

static int l_glInterleavedArrays(lua_State *L)
{
  BindState *B = bind_state(L);
  const char *fn = "glInterleavedArrays";
  need_context(L, fn);
  check_nargs(L, 3, fn);
  Arrays *A = arrays(L);
  lua_Integer format = luaL_checkinteger(L, 1);
  size_t f = 0, nf = sizeof FORMATS / sizeof FORMATS[0];
  while (f < nf && (lua_Integer)FORMATS[f].format != format) f++;
  if (f == nf) return luaL_argerror(L, 1, "format must be one of GL_V2F .. GL_T4F_C4F_N3F_V4F (GL_INVALID_ENUM)");
  int tc = FORMATS[f].tc, cc = FORMATS[f].cc, nn = FORMATS[f].nn, vc = FORMATS[f].vc;
  int cbytes = FORMATS[f].ub ? cc : 4 * cc;
  int size = 4 * tc + cbytes + 4 * nn + 4 * vc;
  lua_Integer stride = luaL_checkinteger(L, 2);
  if (stride < 0) return luaL_argerror(L, 2, lua_pushfstring(L, "stride %I is negative (GL_INVALID_VALUE)", stride));
  if (stride != 0 && stride != size)
    return luaL_argerror(L, 2, lua_pushfstring(L,
      "stride %I: a Lua table holds no padding, so the stride is 0 or the format's size (%d bytes)", stride, size));
  luaL_checktype(L, 3, LUA_TTABLE);
  if (B->in_begin) begin_left_open(L, fn);
  int per = tc + cc + nn + vc;
  struct { int k, n, on; GLenum type; int byte_off, off; } parts[4] = {
    {A_TEXCOORD, tc, tc > 0, GL_FLOAT, 0, 0},
    {A_COLOR, cc, cc > 0, FORMATS[f].ub ? GL_UNSIGNED_BYTE : GL_FLOAT, 4 * tc, tc},
    {A_NORMAL, 3, nn > 0, GL_FLOAT, 4 * tc + cbytes, tc + cc},
    {A_VERTEX, vc, 1, GL_FLOAT, 4 * tc + cbytes + 4 * nn, tc + cc + nn},
  };
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  glDisableClientState(GL_INDEX_ARRAY);
  A->a[A_EDGE].enabled = A->a[A_INDEX].enabled = 0;
  for (int j = 0; j < 4; j++) {
    ArrayRec *r = &A->a[parts[j].k];
    r->enabled = parts[j].on;
    if (!parts[j].on) { glDisableClientState(array_cap[parts[j].k]); continue; }
    glEnableClientState(array_cap[parts[j].k]);
    const void *token = keep_table(L, parts[j].k, 3, (size_t)parts[j].byte_off, (lua_Integer)per * 256 + parts[j].off);
    r->size = parts[j].n;
    r->type = parts[j].type;
    r->stride = size;
    r->token = token;
    r->inter_per = per;
    r->inter_off = parts[j].off;
    gl_pointer(parts[j].k, r->size, r->type, size, token);
  }
  gl_check(L, fn);
  return 0;
}

/* }====== */

/* {====== glEnableClientState / glDisableClientState / client attribs */

static int array_kind(lua_State *L, int arg, const char *fn)
{
  lua_Integer cap = luaL_checkinteger(L, arg);
  for (int k = 0; k < A_N; k++)
    if ((lua_Integer)array_cap[k] == cap) return k;
  (void)fn;
  return luaL_argerror(L, arg, "array must be GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, "
                               "GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY or GL_EDGE_FLAG_ARRAY (GL_INVALID_ENUM)");
}

static int client_state(lua_State *L, const char *fn, int on)
{
  BindState *B = bind_state(L);
  need_context(L, fn);
  check_nargs(L, 1, fn);
  int k = array_kind(L, 1, fn);
  if (B->in_begin) begin_left_open(L, fn);
  if (on) glEnableClientState(array_cap[k]); else glDisableClientState(array_cap[k]);
  gl_check(L, fn);
  arrays(L)->a[k].enabled = on;
  return 0;
}

static int l_glEnableClientState(lua_State *L) { return client_state(L, "glEnableClientState", 1); }
static int l_glDisableClientState(lua_State *L) { return client_state(L, "glDisableClientState", 0); }

static int l_glPushClientAttrib(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glPushClientAttrib");
  check_nargs(L, 1, "glPushClientAttrib");
  lua_Integer mask = luaL_checkinteger(L, 1);
  if (mask < 0 || mask > 0xFFFFFFFF) return luaL_argerror(L, 1, "mask must be GL_CLIENT_*_BIT values or'd together");
  if (B->in_begin) begin_left_open(L, "glPushClientAttrib");
  glPushClientAttrib((GLbitfield)mask);
  gl_check(L, "glPushClientAttrib");
  return 0;
}

/* After a pop GL's array state is what was pushed: read it back. */
static int l_glPopClientAttrib(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glPopClientAttrib");
  check_nargs(L, 0, "glPopClientAttrib");
  if (B->in_begin) begin_left_open(L, "glPopClientAttrib");
  glPopClientAttrib();
  gl_check(L, "glPopClientAttrib");
  Arrays *A = arrays(L);
  static const GLenum gets[A_N][3] = {
    {GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE},
    {GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE},
    {0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE},
    {GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE},
    {0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE},
    {0, 0, GL_EDGE_FLAG_ARRAY_STRIDE},
  };
  for (int k = 0; k < A_N; k++) {
    ArrayRec *r = &A->a[k];
    GLint v = 0;
    r->enabled = glIsEnabled(array_cap[k]) == GL_TRUE;
    if (gets[k][0]) { glGetIntegerv(gets[k][0], &v); r->size = v; }
    if (gets[k][1]) { glGetIntegerv(gets[k][1], &v); r->type = (GLenum)v; }
    glGetIntegerv(gets[k][2], &v);
    r->stride = v;
    GLvoid *p = NULL;
    glGetPointerv(array_pointer_get[k], &p);
    r->token = p;
    if (push_table(L, k, p) != LUA_TTABLE) r->token = NULL;
    lua_pop(L, 1);
    lua_Integer inter = 0;
    if (p) {
      lua_getfield(L, LUA_REGISTRYINDEX, INTER_KEY);
      if (lua_geti(L, -1, k) == LUA_TTABLE) {
        lua_rawgetp(L, -1, p);
        inter = lua_tointeger(L, -1);
        lua_pop(L, 1);
      }
      lua_pop(L, 2);
    }
    r->inter_per = (int)(inter / 256);
    r->inter_off = (int)(inter % 256);
  }
  gl_check(L, "glPopClientAttrib");
  return 0;
}

/* }====== */

/* {====== reading the tables at the draw */

typedef struct {
  int k;
  int nested;
  lua_Integer per_vertex;   /* elements from one vertex to the next (flat tables) */
  lua_Integer offset;       /* elements before this array's first (glInterleavedArrays) */
  lua_Integer nverts;       /* vertices the table holds */
  int tab;                  /* stack index of the table */
} Source;

/* Every enabled array's table, pushed; fills src and returns how many. */
static int gather(lua_State *L, Arrays *A, const char *fn, Source src[A_N])
{
  int n = 0;
  for (int k = 0; k < A_N; k++) {
    ArrayRec *r = &A->a[k];
    if (!r->enabled) continue;
    if (push_table(L, k, r->token) != LUA_TTABLE)
      luaL_error(L, "%s: %s is enabled but no table was given to %s; call %s first "
                 "(in C, GL would read a NULL pointer), or glDisableClientState(%s)",
                 fn, array_cap_name[k], array_call[k], array_call[k], array_cap_name[k]);
    Source *s = &src[n++];
    s->k = k;
    s->tab = lua_gettop(L);
    size_t esz = k == A_EDGE ? 1 : type_size(r->type);
    lua_Integer len = luaL_len(L, s->tab);
    s->nested = lua_geti(L, s->tab, 1) == LUA_TTABLE;
    lua_pop(L, 1);
    s->offset = r->inter_off;
    if (r->inter_per) {
      if (s->nested)
        luaL_error(L, "%s: the table given to glInterleavedArrays holds tables; it takes each vertex's numbers "
                   "one after another, in the format's order", fn);
      s->per_vertex = r->inter_per;
      s->nverts = len < r->inter_off + r->size ? 0 : (len - r->inter_off - r->size) / s->per_vertex + 1;
    } else if (s->nested) {
      if (r->stride != 0 && (size_t)r->stride != esz * (size_t)r->size)
        luaL_error(L, "%s: the table given to %s holds one table per vertex, so its stride must be 0 (it is %d)",
                   fn, array_call[k], (int)r->stride);
      s->per_vertex = r->size;
      s->nverts = len;
    } else {
      s->per_vertex = r->stride ? (lua_Integer)((size_t)r->stride / esz) : r->size;
      s->nverts = len < r->size ? 0 : (len - r->size) / s->per_vertex + 1;
    }
  }
  return n;
}

static void past_end(lua_State *L, const char *fn, const Source *s, const char *what, lua_Integer i)
{
  luaL_error(L, "%s: %s %I%s is past the end of the %s (%I vertices in the table given to %s)",
             fn, "index", i, what, array_words[s->k], s->nverts, array_call[s->k]);
}

/* Element c of vertex v of s, checked for the array's type. */
static lua_Number element(lua_State *L, const char *fn, const ArrayRec *r, const Source *s, lua_Integer v, int c)
{
  lua_Integer at;
  int t;
  if (s->nested) {
    if (lua_geti(L, s->tab, v + 1) != LUA_TTABLE)
      luaL_error(L, "%s: vertex %I of the table given to %s is %s, a table {..} of %d numbers expected",
                 fn, v, array_call[s->k], luaL_typename(L, -1), (int)r->size);
    t = lua_geti(L, -1, c + 1);
    lua_remove(L, -2);
    at = c + 1;
  } else {
    at = v * s->per_vertex + s->offset + c + 1;
    t = lua_geti(L, s->tab, at);
  }
  lua_Number x;
  if (s->k == A_EDGE && t == LUA_TBOOLEAN) x = lua_toboolean(L, -1);
  else if (t != LUA_TNUMBER)
    return luaL_error(L, "%s: element %I of vertex %I in the table given to %s is %s, a number expected",
                      fn, at, v, array_call[s->k], luaL_typename(L, -1));
  else x = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (isnan(x) || isinf(x))
    return luaL_error(L, "%s: element %I of vertex %I in the table given to %s is %s; pass finite numbers",
                      fn, at, v, array_call[s->k], isnan(x) ? "NaN" : "infinite");
  GLenum type = s->k == A_EDGE ? GL_UNSIGNED_BYTE : r->type;
  if (type != GL_FLOAT && type != GL_DOUBLE) {
    double lo = 0, hi = 0;
    switch (type) {
    case GL_BYTE: lo = INT8_MIN; hi = INT8_MAX; break;
    case GL_UNSIGNED_BYTE: hi = UINT8_MAX; break;
    case GL_SHORT: lo = INT16_MIN; hi = INT16_MAX; break;
    case GL_UNSIGNED_SHORT: hi = UINT16_MAX; break;
    case GL_INT: lo = INT32_MIN; hi = INT32_MAX; break;
    default: hi = UINT32_MAX; break;
    }
    if (x != floor(x) || x < lo || x > hi) {
      const char *shown = x == floor(x) && fabs(x) < 1e18 ? lua_pushfstring(L, "%I", (lua_Integer)x)
                                                           : lua_pushfstring(L, "%f", x);
      return luaL_error(L, "%s: element %I of vertex %I in the table given to %s is %s, not a %s (an integer in [%I, %I])",
                        fn, at, v, array_call[s->k], shown, type_name(type), (lua_Integer)lo, (lua_Integer)hi);
    }
  } else if (type == GL_FLOAT && fabs(x) > FLT_MAX) {
    return luaL_error(L, "%s: element %I of vertex %I in the table given to %s is %f, past a GLfloat; use GL_DOUBLE",
                      fn, at, v, array_call[s->k], x);
  }
  return x;
}

static void store(void *dst, GLenum type, lua_Number x)
{
  switch (type) {
  case GL_BYTE: { GLbyte v = (GLbyte)x; memcpy(dst, &v, 1); break; }
  case GL_UNSIGNED_BYTE: { GLubyte v = (GLubyte)x; memcpy(dst, &v, 1); break; }
  case GL_SHORT: { GLshort v = (GLshort)x; memcpy(dst, &v, 2); break; }
  case GL_UNSIGNED_SHORT: { GLushort v = (GLushort)x; memcpy(dst, &v, 2); break; }
  case GL_INT: { GLint v = (GLint)x; memcpy(dst, &v, 4); break; }
  case GL_UNSIGNED_INT: { GLuint v = (GLuint)x; memcpy(dst, &v, 4); break; }
  case GL_FLOAT: { GLfloat v = (GLfloat)x; memcpy(dst, &v, 4); break; }
  default: memcpy(dst, &x, 8); break;
  }
}

/* Vertices lo..hi of every source, converted tightly packed into scratch
 * (vertex lo at its start) and GL pointed there. */
static void convert(lua_State *L, Arrays *A, const char *fn, Source *src, int n, lua_Integer lo, lua_Integer hi)
{
  for (int j = 0; j < n; j++) {
    Source *s = &src[j];
    ArrayRec *r = &A->a[s->k];
    GLenum type = s->k == A_EDGE ? GL_UNSIGNED_BYTE : r->type;
    size_t esz = type_size(type), vsz = esz * (size_t)r->size;
    size_t count = hi >= lo ? (size_t)(hi - lo + 1) : 0;
    unsigned char *p = scratch(L, A, s->k, count * vsz);
    for (lua_Integer v = lo; v <= hi; v++) {
      for (int c = 0; c < r->size; c++)
        store(p + (size_t)(v - lo) * vsz + (size_t)c * esz, type, element(L, fn, r, s, v, c));
    }
  }
  /* Pointed at only once every table converted: a refused element leaves
   * GL holding the tokens, never a scratch buffer that may be regrown. */
  for (int j = 0; j < n; j++) {
    ArrayRec *r = &A->a[src[j].k];
    gl_pointer(src[j].k, r->size, src[j].k == A_EDGE ? GL_UNSIGNED_BYTE : r->type, 0, A->scratch[src[j].k]);
  }
}

/* GL points at the tokens again, so glGet answers what the script set. */
static void restore(Arrays *A, const Source *src, int n)
{
  for (int j = 0; j < n; j++) {
    const ArrayRec *r = &A->a[src[j].k];
    gl_pointer(src[j].k, r->size, r->type, r->stride, r->token);
  }
}

/* }====== */

/* {====== draws */

static void check_count(lua_State *L, int arg, const char *what, lua_Integer v)
{
  if (v < 0) luaL_argerror(L, arg, lua_pushfstring(L, "%s %I is negative (GL_INVALID_VALUE)", what, v));
}

/* One draw of vertices lo..hi (of the tables) through fn's real call. */
typedef struct {
  GLenum mode;
  lua_Integer lo, hi;       /* the range converted; hi < lo: none */
  GLsizei count;
  const GLuint *indices;    /* rebased to lo; NULL: glDrawArrays of lo..hi */
} Draw;

static void run_draw(lua_State *L, const char *fn, const Draw *d, Source *src, int n)
{
  BindState *B = bind_state(L);
  Arrays *A = arrays(L);
  if (B->in_list) list_charge(L, B, d->count);
  gl_check(L, fn);
  /* Converted (and refused) before the draw counts, whether or not step
   * mode lets it through; GL's enables follow the script's, whatever a
   * shape or an earlier scene did with them. */
  convert(L, A, fn, src, n, d->lo, d->hi);
  for (int k = 0; k < A_N; k++)
    if (A->a[k].enabled) glEnableClientState(array_cap[k]); else glDisableClientState(array_cap[k]);
  if (!draw_begin(L)) {
    restore(A, src, n);
    return;
  }
  silent_draw(L, fn, A->a[A_NORMAL].enabled);
  for (int j = 0; j < n && B->trace; j++) {
    if (src[j].k != A_VERTEX) continue;
    const ArrayRec *r = &A->a[A_VERTEX];
    for (lua_Integer v = d->lo; v <= d->hi; v++) {
      double xyzw[4] = {0, 0, 0, 1};
      for (int c = 0; c < r->size; c++) xyzw[c] = element(L, fn, r, &src[j], v, c);
      trace_vertex(B->trace, xyzw[0], xyzw[1], xyzw[2], xyzw[3]);
    }
  }
  if (d->count > 0) {
    if (d->indices) glDrawElements(d->mode, d->count, GL_UNSIGNED_INT, d->indices);
    else glDrawArrays(d->mode, 0, d->count);
  }
  restore(A, src, n);
  gl_check(L, fn);
  draw_record(L, fn, d->mode);
  silent_end(L);
}

static void check_range_in(lua_State *L, const char *fn, Source *src, int n, lua_Integer hi, const char *what)
{
  for (int j = 0; j < n; j++)
    if (hi >= src[j].nverts) past_end(L, fn, &src[j], what, hi);
}

static int l_glDrawArrays(lua_State *L)
{
  BindState *B = bind_state(L);
  const char *fn = "glDrawArrays";
  need_context(L, fn);
  check_nargs(L, 3, fn);
  GLenum mode = enum_check(L, 1, K_PRIMITIVE);
  lua_Integer first = luaL_checkinteger(L, 2), count = luaL_checkinteger(L, 3);
  check_count(L, 2, "first", first);
  check_count(L, 3, "count", count);
  if (count > INT32_MAX || first > INT32_MAX - count) return luaL_argerror(L, 3, "first + count is past the largest GLint");
  if (B->in_begin) begin_left_open(L, fn);
  Source src[A_N];
  int n = gather(L, arrays(L), fn, src);
  char what[64];
  snprintf(what, sizeof what, " (first + count - 1)");
  if (count > 0) check_range_in(L, fn, src, n, first + count - 1, what);
  Draw d = {mode, first, first + count - 1, (GLsizei)count, NULL};
  run_draw(L, fn, &d, src, n);
  return 0;
}

static int l_glMultiDrawArrays(lua_State *L)
{
  BindState *B = bind_state(L);
  const char *fn = "glMultiDrawArrays";
  need_context(L, fn);
  check_nargs(L, 3, fn);
  GLenum mode = enum_check(L, 1, K_PRIMITIVE);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_checktype(L, 3, LUA_TTABLE);
  lua_Integer nf = luaL_len(L, 2), nc = luaL_len(L, 3);
  if (nf != nc)
    return luaL_argerror(L, 3, lua_pushfstring(L, "%I counts for %I firsts: C's drawcount is one length for both", nc, nf));
  if (B->in_begin) begin_left_open(L, fn);
  Source src[A_N];
  int n = gather(L, arrays(L), fn, src);
  for (lua_Integer i = 1; i <= nf; i++) {
    lua_Integer first = (lua_Integer)table_element(L, 2, i, 1, 0, INT32_MAX);
    lua_Integer count = (lua_Integer)table_element(L, 3, i, 1, 0, INT32_MAX);
    if (first > INT32_MAX - count) return luaL_argerror(L, 3, "first + count is past the largest GLint");
    char what[64];
    snprintf(what, sizeof what, " (firsts[%d] + counts[%d] - 1)", (int)i, (int)i);
    if (count > 0) check_range_in(L, fn, src, n, first + count - 1, what);
  }
  /* Each part is one draw in the trace and step mode, as the glDrawArrays
   * calls it stands for would be. */
  for (lua_Integer i = 1; i <= nf; i++) {
    lua_Integer first = (lua_Integer)table_element(L, 2, i, 1, 0, INT32_MAX);
    lua_Integer count = (lua_Integer)table_element(L, 3, i, 1, 0, INT32_MAX);
    Draw d = {mode, first, first + count - 1, (GLsizei)count, NULL};
    run_draw(L, fn, &d, src, n);
  }
  return 0;
}

static int elements(lua_State *L, const char *fn, int mode_arg, int count_arg, int type_arg, int idx_arg,
                    lua_Integer start, lua_Integer end)
{
  BindState *B = bind_state(L);
  GLenum mode = enum_check(L, mode_arg, K_PRIMITIVE);
  lua_Integer count = luaL_checkinteger(L, count_arg);
  check_count(L, count_arg, "count", count);
  lua_Integer type = luaL_checkinteger(L, type_arg);
  lua_Integer maxv;
  if (type == GL_UNSIGNED_BYTE) maxv = UINT8_MAX;
  else if (type == GL_UNSIGNED_SHORT) maxv = UINT16_MAX;
  else if (type == GL_UNSIGNED_INT) maxv = UINT32_MAX;
  else return luaL_argerror(L, type_arg, "type must be GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT (GL_INVALID_ENUM)");
  luaL_checktype(L, idx_arg, LUA_TTABLE);
  lua_Integer len = luaL_len(L, idx_arg);
  if (count > len)
    return luaL_argerror(L, count_arg, lua_pushfstring(L,
      "count %I is more than the %I indices in the table; C would read past the end of the array", count, len));
  if (B->in_begin) begin_left_open(L, fn);
  Arrays *A = arrays(L);
  Source src[A_N];
  int n = gather(L, A, fn, src);
  lua_Integer lo = count ? maxv : 0, hi = -1;
  for (lua_Integer i = 1; i <= count; i++) {
    lua_Integer v = (lua_Integer)table_element(L, idx_arg, i, 1, 0, maxv);
    char what[64];
    snprintf(what, sizeof what, " (indices[%d])", (int)i);
    for (int j = 0; j < n; j++)
      if (v >= src[j].nverts) past_end(L, fn, &src[j], what, v);
    if (start >= 0 && (v < start || v > end))
      luaL_error(L, "%s: index %I (indices[%I]) is outside start..end = %I..%I; GL's result is undefined",
                 fn, v, i, start, end);
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  GLuint *idx = scratch(L, A, SCRATCH_INDICES, (size_t)count * sizeof(GLuint));
  for (lua_Integer i = 1; i <= count; i++) {
    lua_geti(L, idx_arg, i);
    idx[i - 1] = (GLuint)(lua_tointeger(L, -1) - lo);
    lua_pop(L, 1);
  }
  Draw d = {mode, lo, hi, (GLsizei)count, idx};
  run_draw(L, fn, &d, src, n);
  return 0;
}

static int l_glDrawElements(lua_State *L)
{
  need_context(L, "glDrawElements");
  check_nargs(L, 4, "glDrawElements");
  return elements(L, "glDrawElements", 1, 2, 3, 4, -1, -1);
}

static int l_glDrawRangeElements(lua_State *L)
{
  need_context(L, "glDrawRangeElements");
  check_nargs(L, 6, "glDrawRangeElements");
  lua_Integer start = luaL_checkinteger(L, 2), end = luaL_checkinteger(L, 3);
  check_count(L, 2, "start", start);
  if (end < start) return luaL_argerror(L, 3, lua_pushfstring(L, "end %I is less than start %I (GL_INVALID_VALUE)", end, start));
  return elements(L, "glDrawRangeElements", 1, 4, 5, 6, start, end);
}

/* One vertex's values of array k, sent as the typed immediate call C's
 * glArrayElement amounts to (GL refuses pointer changes inside glBegin). */
#define TEXCOORD(T, SUF, CT) \
  case T: switch (size) { case 1: glTexCoord1##SUF##v((const CT *)p); break; \
                          case 2: glTexCoord2##SUF##v((const CT *)p); break; \
                          case 3: glTexCoord3##SUF##v((const CT *)p); break; \
                          default: glTexCoord4##SUF##v((const CT *)p); break; } break;
static void emit_element(int k, GLint size, GLenum type, const void *p)
{
  switch (k) {
  case A_VERTEX:
    switch (type) {
    case GL_SHORT: size == 2 ? glVertex2sv(p) : size == 3 ? glVertex3sv(p) : glVertex4sv(p); break;
    case GL_INT: size == 2 ? glVertex2iv(p) : size == 3 ? glVertex3iv(p) : glVertex4iv(p); break;
    case GL_FLOAT: size == 2 ? glVertex2fv(p) : size == 3 ? glVertex3fv(p) : glVertex4fv(p); break;
    default: size == 2 ? glVertex2dv(p) : size == 3 ? glVertex3dv(p) : glVertex4dv(p); break;
    }
    break;
  case A_TEXCOORD:
    switch (type) {
    TEXCOORD(GL_SHORT, s, GLshort) TEXCOORD(GL_INT, i, GLint)
    TEXCOORD(GL_FLOAT, f, GLfloat) TEXCOORD(GL_DOUBLE, d, GLdouble)
    default: break;
    }
    break;
  case A_COLOR:
#define COLOR(T, SUF, CT) case T: size == 3 ? glColor3##SUF##v((const CT *)p) : glColor4##SUF##v((const CT *)p); break;
    switch (type) {
    COLOR(GL_BYTE, b, GLbyte) COLOR(GL_UNSIGNED_BYTE, ub, GLubyte) COLOR(GL_SHORT, s, GLshort)
    COLOR(GL_UNSIGNED_SHORT, us, GLushort) COLOR(GL_INT, i, GLint) COLOR(GL_UNSIGNED_INT, ui, GLuint)
    COLOR(GL_FLOAT, f, GLfloat)
    default: size == 3 ? glColor3dv(p) : glColor4dv(p); break;
    }
#undef COLOR
    break;
  case A_NORMAL:
    switch (type) {
    case GL_BYTE: glNormal3bv(p); break;
    case GL_SHORT: glNormal3sv(p); break;
    case GL_INT: glNormal3iv(p); break;
    case GL_FLOAT: glNormal3fv(p); break;
    default: glNormal3dv(p); break;
    }
    break;
  case A_INDEX:
    switch (type) {
    case GL_UNSIGNED_BYTE: glIndexubv(p); break;
    case GL_SHORT: glIndexsv(p); break;
    case GL_INT: glIndexiv(p); break;
    case GL_FLOAT: glIndexfv(p); break;
    default: glIndexdv(p); break;
    }
    break;
  default: glEdgeFlagv(p); break;
  }
}
#undef TEXCOORD

/* glArrayElement(i) inside glBegin/glEnd: vertex i of each enabled array,
 * converted to its C type; the vertex last, as GL sends it. */
static int l_glArrayElement(lua_State *L)
{
  BindState *B = bind_state(L);
  const char *fn = "glArrayElement";
  need_context(L, fn);
  check_nargs(L, 1, fn);
  lua_Integer i = luaL_checkinteger(L, 1);
  check_count(L, 1, "i", i);
  if (!B->in_begin)
    return luaL_error(L, "glArrayElement: call it between glBegin and glEnd (outside, GL's result is undefined)");
  Arrays *A = arrays(L);
  Source src[A_N];
  int n = gather(L, A, fn, src);
  for (int j = 0; j < n; j++)
    if (i >= src[j].nverts) past_end(L, fn, &src[j], "", i);
  if (B->skipping) return 0;
  /* GL's order: edge flag, texture coordinate, color, index, normal, vertex. */
  static const int order[A_N] = {A_EDGE, A_TEXCOORD, A_COLOR, A_INDEX, A_NORMAL, A_VERTEX};
  for (int o = 0; o < A_N; o++)
    for (int j = 0; j < n; j++) {
      if (src[j].k != order[o]) continue;
      const ArrayRec *r = &A->a[src[j].k];
      GLenum type = src[j].k == A_EDGE ? GL_UNSIGNED_BYTE : r->type;
      unsigned char buf[4 * sizeof(GLdouble)];
      size_t esz = type_size(type);
      double xyzw[4] = {0, 0, 0, 1};
      for (int c = 0; c < r->size; c++) {
        lua_Number x = element(L, fn, r, &src[j], i, c);
        store(buf + (size_t)c * esz, type, x);
        xyzw[c] = x;
      }
      if (src[j].k == A_VERTEX && B->trace) trace_vertex(B->trace, xyzw[0], xyzw[1], xyzw[2], xyzw[3]);
      emit_element(src[j].k, r->size, type, buf);
    }
  return 0;
}

/* }====== */

static const luaL_Reg arrays_funcs[] = {
  {"glEnableClientState", l_glEnableClientState}, {"glDisableClientState", l_glDisableClientState},
  {"glPushClientAttrib", l_glPushClientAttrib}, {"glPopClientAttrib", l_glPopClientAttrib},
  {"glVertexPointer", l_glVertexPointer}, {"glColorPointer", l_glColorPointer},
  {"glNormalPointer", l_glNormalPointer}, {"glTexCoordPointer", l_glTexCoordPointer},
  {"glIndexPointer", l_glIndexPointer}, {"glEdgeFlagPointer", l_glEdgeFlagPointer},
  {"glInterleavedArrays", l_glInterleavedArrays},
  {"glDrawArrays", l_glDrawArrays}, {"glMultiDrawArrays", l_glMultiDrawArrays},
  {"glDrawElements", l_glDrawElements}, {"glDrawRangeElements", l_glDrawRangeElements},
  {"glArrayElement", l_glArrayElement},
  {NULL, NULL}
};

void open_gl_arrays(lua_State *L)
{
  bind_register(L, arrays_funcs);
}
