/* Textures: images (glTexImage, glTexSubImage, glCopyTex*, glGetTexImage),
 * texture objects, parameters, the environment with its combiner,
 * coordinate generation and multitexture.
 *
 * Image data is pixel_data.h's: a byte string or a table, read with the
 * unpack state in force as C's array is. The C out-parameters are returns:
 * glGenTextures(n) returns n names, glGetTexParameteriv one value or, for
 * a vector parameter, a table. */
#include "check.h"
#include "draws.h"
#include "gl_span.h"
#include "list_book.h"
#include "pixel_data.h"
#include "textures.h"
#include "texture_warnings.h"

#include <stdio.h>
#include <string.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

static GLint int_arg(lua_State *L, int arg)
{
  return (GLint)check_range(L, arg, INT32_MIN, INT32_MAX);
}

static GLenum enum_arg(lua_State *L, int arg)
{
  return (GLenum)check_range(L, arg, 0, UINT32_MAX);
}

static long size_arg(lua_State *L, int arg)
{
  return (long)check_range(L, arg, INT32_MIN, INT32_MAX);
}

/* An internal format: a GL constant (GL_RGBA) or, as GL 1.0 allowed, the
 * number of components 1..4. */
static GLint internal_format_arg(lua_State *L, int arg)
{
  return (GLint)check_range(L, arg, 1, INT32_MAX);
}

/* {====== images */

/* glTexImage1D/2D/3D: the data argument is last, after format and type. */
static int tex_image(lua_State *L, const char *fn, int dims)
{
  CALL(fn, 7 + dims);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2);
  GLint ifmt = internal_format_arg(L, 3);
  long size[3] = {1, 1, 1};
  for (int i = 0; i < dims; i++) size[i] = size_arg(L, 4 + i);
  GLint border = int_arg(L, 4 + dims);
  int fa = 5 + dims, ta = 6 + dims, da = 7 + dims;
  char what[128];
  /* A proxy target reads no pixels: C passes NULL. */
  int proxy = target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
              target == GL_PROXY_TEXTURE_CUBE_MAP;
  size_t bytes = pixel_bytes_args(L, fa, ta, size[0], size[1], size[2], dims, 0, what, sizeof what);
  GLenum format = (GLenum)lua_tointeger(L, fa), type = (GLenum)lua_tointeger(L, ta);
  /* nil is C's NULL: storage with undefined contents, as in C. */
  const void *data = proxy || lua_isnoneornil(L, da) ? NULL : pixel_data_arg(L, da, fn, type, bytes, what);
  textures_charge(L, fn, target, level, size, border, ifmt);
  switch (dims) {
  case 1: glTexImage1D(target, level, ifmt, (GLsizei)size[0], border, format, type, data); break;
  case 2: glTexImage2D(target, level, ifmt, (GLsizei)size[0], (GLsizei)size[1], border, format, type, data); break;
  default:
    glTexImage3D(target, level, ifmt, (GLsizei)size[0], (GLsizei)size[1], (GLsizei)size[2], border, format, type, data);
    break;
  }
  gl_check(L, fn);
  if (level == 0) texture_warn_size(L, fn, target, size, dims, border);
  return 0;
}

static int l_glTexImage1D(lua_State *L) { return tex_image(L, "glTexImage1D", 1); }
static int l_glTexImage2D(lua_State *L) { return tex_image(L, "glTexImage2D", 2); }
static int l_glTexImage3D(lua_State *L) { return tex_image(L, "glTexImage3D", 3); }

/* glTexSubImage1D/2D/3D(target, level, offsets..., sizes..., format, type, data) */
static int tex_sub_image(lua_State *L, const char *fn, int dims)
{
  CALL(fn, 5 + 2 * dims);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2);
  GLint off[3] = {0, 0, 0};
  long size[3] = {1, 1, 1};
  for (int i = 0; i < dims; i++) off[i] = int_arg(L, 3 + i);
  for (int i = 0; i < dims; i++) size[i] = size_arg(L, 3 + dims + i);
  static const char *const offsets[3] = {"xoffset", "yoffset", "zoffset"}, *const sizes[3] = {"width", "height", "depth"};
  for (int i = 0; i < dims; i++) check_gl_span(L, fn, 3 + i, offsets[i], 3 + dims + i, sizes[i]);
  int fa = 3 + 2 * dims, ta = 4 + 2 * dims, da = 5 + 2 * dims;
  char what[128];
  size_t bytes = pixel_bytes_args(L, fa, ta, size[0], size[1], size[2], dims, 0, what, sizeof what);
  GLenum format = (GLenum)lua_tointeger(L, fa), type = (GLenum)lua_tointeger(L, ta);
  const void *data = pixel_data_arg(L, da, fn, type, bytes, what);
  switch (dims) {
  case 1: glTexSubImage1D(target, level, off[0], (GLsizei)size[0], format, type, data); break;
  case 2: glTexSubImage2D(target, level, off[0], off[1], (GLsizei)size[0], (GLsizei)size[1], format, type, data); break;
  default:
    glTexSubImage3D(target, level, off[0], off[1], off[2], (GLsizei)size[0], (GLsizei)size[1], (GLsizei)size[2],
                    format, type, data);
    break;
  }
  gl_check(L, fn);
  return 0;
}

static int l_glTexSubImage1D(lua_State *L) { return tex_sub_image(L, "glTexSubImage1D", 1); }
static int l_glTexSubImage2D(lua_State *L) { return tex_sub_image(L, "glTexSubImage2D", 2); }
static int l_glTexSubImage3D(lua_State *L) { return tex_sub_image(L, "glTexSubImage3D", 3); }

static int l_glCopyTexImage1D(lua_State *L)
{
  CALL("glCopyTexImage1D", 7);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2), ifmt = internal_format_arg(L, 3), x = int_arg(L, 4), y = int_arg(L, 5);
  long size[3] = {size_arg(L, 6), 1, 1};
  GLint border = int_arg(L, 7);
  check_gl_span(L, "glCopyTexImage1D", 4, "x", 6, "width");
  textures_charge(L, "glCopyTexImage1D", target, level, size, border, ifmt);
  glCopyTexImage1D(target, level, (GLenum)ifmt, x, y, (GLsizei)size[0], border);
  gl_check(L, "glCopyTexImage1D");
  return 0;
}

static int l_glCopyTexImage2D(lua_State *L)
{
  CALL("glCopyTexImage2D", 8);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2), ifmt = internal_format_arg(L, 3), x = int_arg(L, 4), y = int_arg(L, 5);
  long size[3] = {size_arg(L, 6), size_arg(L, 7), 1};
  GLint border = int_arg(L, 8);
  check_gl_span(L, "glCopyTexImage2D", 4, "x", 6, "width");
  check_gl_span(L, "glCopyTexImage2D", 5, "y", 7, "height");
  textures_charge(L, "glCopyTexImage2D", target, level, size, border, ifmt);
  glCopyTexImage2D(target, level, (GLenum)ifmt, x, y, (GLsizei)size[0], (GLsizei)size[1], border);
  gl_check(L, "glCopyTexImage2D");
  return 0;
}

static int l_glCopyTexSubImage1D(lua_State *L)
{
  CALL("glCopyTexSubImage1D", 6);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2), xo = int_arg(L, 3), x = int_arg(L, 4), y = int_arg(L, 5);
  GLsizei w = (GLsizei)size_arg(L, 6);
  check_gl_span(L, "glCopyTexSubImage1D", 3, "xoffset", 6, "width");
  check_gl_span(L, "glCopyTexSubImage1D", 4, "x", 6, "width");
  check_gl_span(L, "glCopyTexSubImage1D", 5, "y", 0, NULL);
  glCopyTexSubImage1D(target, level, xo, x, y, w);
  gl_check(L, "glCopyTexSubImage1D");
  return 0;
}

static int l_glCopyTexSubImage2D(lua_State *L)
{
  CALL("glCopyTexSubImage2D", 8);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2), xo = int_arg(L, 3), yo = int_arg(L, 4), x = int_arg(L, 5), y = int_arg(L, 6);
  GLsizei w = (GLsizei)size_arg(L, 7), h = (GLsizei)size_arg(L, 8);
  check_gl_span(L, "glCopyTexSubImage2D", 3, "xoffset", 7, "width");
  check_gl_span(L, "glCopyTexSubImage2D", 4, "yoffset", 8, "height");
  check_gl_span(L, "glCopyTexSubImage2D", 5, "x", 7, "width");
  check_gl_span(L, "glCopyTexSubImage2D", 6, "y", 8, "height");
  glCopyTexSubImage2D(target, level, xo, yo, x, y, w, h);
  gl_check(L, "glCopyTexSubImage2D");
  return 0;
}

static int l_glCopyTexSubImage3D(lua_State *L)
{
  CALL("glCopyTexSubImage3D", 9);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2), xo = int_arg(L, 3), yo = int_arg(L, 4), zo = int_arg(L, 5);
  GLint x = int_arg(L, 6), y = int_arg(L, 7);
  GLsizei w = (GLsizei)size_arg(L, 8), h = (GLsizei)size_arg(L, 9);
  check_gl_span(L, "glCopyTexSubImage3D", 3, "xoffset", 8, "width");
  check_gl_span(L, "glCopyTexSubImage3D", 4, "yoffset", 9, "height");
  check_gl_span(L, "glCopyTexSubImage3D", 5, "zoffset", 0, NULL);
  check_gl_span(L, "glCopyTexSubImage3D", 6, "x", 8, "width");
  check_gl_span(L, "glCopyTexSubImage3D", 7, "y", 9, "height");
  glCopyTexSubImage3D(target, level, xo, yo, zo, x, y, w, h);
  gl_check(L, "glCopyTexSubImage3D");
  return 0;
}

static int target_dims(GLenum target)
{
  switch (target) {
  case GL_TEXTURE_1D: return 1;
  case GL_TEXTURE_3D: return 3;
  default: return 2;
  }
}

/* glGetTexImage(target, level, format, type) -> the level's pixels as a
 * byte string, laid out with the pack state in force. */
static int l_glGetTexImage(lua_State *L)
{
  CALL("glGetTexImage", 4);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2);
  GLint w = 0, h = 0, d = 0;
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
  gl_check(L, "glGetTexImage");
  char what[128];
  int dims = target_dims(target);
  size_t bytes = pixel_bytes_args(L, 3, 4, w, h, d, dims, 1, what, sizeof what);
  void *out = pixel_out_buffer(L, bytes);
  glGetTexImage(target, level, (GLenum)lua_tointeger(L, 3), (GLenum)lua_tointeger(L, 4), out);
  gl_check(L, "glGetTexImage");
  lua_pushlstring(L, out, bytes);
  return 1;
}

/* }====== */

/* {====== texture objects */

static GLuint name_arg(lua_State *L, int arg)
{
  return (GLuint)check_range(L, arg, 0, TEXTURE_MAX_NAME);
}

/* glGenTextures(n) -> n names, as multiple results. */
static int l_glGenTextures(lua_State *L)
{
  CALL("glGenTextures", 1);
  lua_Integer n = check_range(L, 1, 0, 4096);
  luaL_checkstack(L, (int)n + 2, "glGenTextures");
  GLuint *names = pixel_out_buffer(L, (size_t)n * sizeof(GLuint));
  glGenTextures((GLsizei)n, names);
  gl_check(L, "glGenTextures");
  for (lua_Integer i = 0; i < n; i++) {
    if (names[i] > TEXTURE_MAX_NAME) {
      glDeleteTextures((GLsizei)n, names);
      luaL_error(L, "glGenTextures: the scene holds more texture names than glsandbox allows (%d); delete "
                 "textures it no longer uses with glDeleteTextures", TEXTURE_MAX_NAME);
    }
    textures_note_name(names[i]);
  }
  for (lua_Integer i = 0; i < n; i++) lua_pushinteger(L, names[i]);
  return (int)n;
}

/* The names argument of glDeleteTextures and friends: a table of n names,
 * or with n == 1 the name itself (C's &tex). Returned as userdata. */
static GLuint *names_arg(lua_State *L, int arg, lua_Integer n)
{
  GLuint *names = pixel_out_buffer(L, (size_t)n * sizeof(GLuint));
  if (n == 1 && lua_type(L, arg) == LUA_TNUMBER) {
    names[0] = name_arg(L, arg);
    return names;
  }
  luaL_checktype(L, arg, LUA_TTABLE);
  if (luaL_len(L, arg) < n)
    luaL_argerror(L, arg, lua_pushfstring(L, "the table holds %I names, but n is %I", luaL_len(L, arg), n));
  for (lua_Integer i = 0; i < n; i++) names[i] = (GLuint)table_element(L, arg, i + 1, 1, 0, TEXTURE_MAX_NAME);
  return names;
}

static int l_glDeleteTextures(lua_State *L)
{
  CALL("glDeleteTextures", 2);
  lua_Integer n = check_range(L, 1, 0, 4096);
  GLuint *names = names_arg(L, 2, n);
  glDeleteTextures((GLsizei)n, names);
  gl_check(L, "glDeleteTextures");
  for (lua_Integer i = 0; i < n; i++) textures_forget(L, names[i]);
  return 0;
}

static int l_glBindTexture(lua_State *L)
{
  CALL("glBindTexture", 2);
  GLenum target = enum_arg(L, 1);
  GLuint name = name_arg(L, 2);
  glBindTexture(target, name);
  gl_check(L, "glBindTexture");
  textures_note_name(name);
  return 0;
}

static int l_glIsTexture(lua_State *L)
{
  CALL("glIsTexture", 1);
  lua_Integer name = check_range(L, 1, 0, UINT32_MAX);
  GLboolean r = glIsTexture((GLuint)name);
  gl_check(L, "glIsTexture");
  lua_pushboolean(L, r);
  return 1;
}

static int l_glPrioritizeTextures(lua_State *L)
{
  CALL("glPrioritizeTextures", 3);
  lua_Integer n = check_range(L, 1, 0, 4096);
  GLuint *names = names_arg(L, 2, n);
  GLfloat *prio = pixel_out_buffer(L, (size_t)n * sizeof(GLfloat));
  if (n == 1 && lua_type(L, 3) == LUA_TNUMBER) prio[0] = (GLfloat)check_finite(L, 3);
  else {
    luaL_checktype(L, 3, LUA_TTABLE);
    if (luaL_len(L, 3) < n)
      luaL_argerror(L, 3, lua_pushfstring(L, "the table holds %I priorities, but n is %I", luaL_len(L, 3), n));
    for (lua_Integer i = 0; i < n; i++) prio[i] = (GLfloat)table_element(L, 3, i + 1, 0, 0, 0);
  }
  glPrioritizeTextures((GLsizei)n, names, prio);
  gl_check(L, "glPrioritizeTextures");
  return 0;
}

/* glAreTexturesResident(n, textures) -> all, residences: C fills
 * residences only when not all are resident; here it is always filled. */
static int l_glAreTexturesResident(lua_State *L)
{
  CALL("glAreTexturesResident", 2);
  lua_Integer n = check_range(L, 1, 0, 4096);
  GLuint *names = names_arg(L, 2, n);
  GLboolean *res = pixel_out_buffer(L, (size_t)n);
  memset(res, GL_TRUE, (size_t)n);
  GLboolean all = glAreTexturesResident((GLsizei)n, names, res);
  gl_check(L, "glAreTexturesResident");
  lua_pushboolean(L, all);
  lua_createtable(L, (int)n, 0);
  for (lua_Integer i = 0; i < n; i++) {
    lua_pushboolean(L, all || res[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 2;
}

/* }====== */

/* {====== parameters: glTexParameter, glTexEnv, glTexGen and their gets */

typedef enum { V_I, V_F, V_D } ValType;

/* How many values a parameter takes: the colours and planes 4, the rest 1. */
static int param_count(GLenum pname)
{
  switch (pname) {
  case GL_TEXTURE_BORDER_COLOR: case GL_TEXTURE_ENV_COLOR: case GL_OBJECT_PLANE: case GL_EYE_PLANE:
    return 4;
  default:
    return 1;
  }
}

/* A scalar parameter: a number, a GL constant or GL_TRUE/GL_FALSE. */
static double scalar_arg(lua_State *L, int arg, ValType t)
{
  if (lua_isboolean(L, arg)) return check_glbool(L, arg);
  if (t == V_I) return (double)check_range(L, arg, INT32_MIN, UINT32_MAX);
  return check_finite(L, arg);
}

static void vector_arg(lua_State *L, int arg, GLenum pname, ValType t, double v[4])
{
  int n = param_count(pname);
  if (n == 1 && lua_type(L, arg) != LUA_TTABLE) {
    v[0] = scalar_arg(L, arg, t);
    return;
  }
  luaL_checktype(L, arg, LUA_TTABLE);
  if (luaL_len(L, arg) != n)
    luaL_argerror(L, arg, lua_pushfstring(L, "table of %d numbers expected, got %I", n, luaL_len(L, arg)));
  for (int i = 0; i < n; i++)
    v[i] = t == V_I ? table_element(L, arg, i + 1, 1, INT32_MIN, UINT32_MAX) : table_element(L, arg, i + 1, 0, 0, 0);
}

static void scalar_only(lua_State *L, GLenum pname, const char *fn)
{
  if (param_count(pname) != 1)
    luaL_argerror(L, 2, lua_pushfstring(L, "%s takes 4 values: use %sv with a table",
                                        enum_name(pname, 0) ? enum_name(pname, 0) : "this parameter", fn));
}

typedef enum { P_TEX, P_ENV, P_GEN } ParamCall;

static void set_param(ParamCall c, GLenum target, GLenum pname, ValType t, const double *v)
{
  GLint iv[4];
  GLfloat fv[4];
  for (int i = 0; i < 4; i++) {
    /* Integer forms take colours as C does: integers mapped to [-1, 1]. */
    iv[i] = (GLint)v[i];
    fv[i] = (GLfloat)v[i];
  }
  switch (c) {
  case P_TEX:
    if (t == V_I) glTexParameteriv(target, pname, iv);
    else glTexParameterfv(target, pname, fv);
    break;
  case P_ENV:
    if (t == V_I) glTexEnviv(target, pname, iv);
    else glTexEnvfv(target, pname, fv);
    break;
  default:
    if (t == V_I) glTexGeniv(target, pname, iv);
    else if (t == V_F) glTexGenfv(target, pname, fv);
    else glTexGendv(target, pname, v);
    break;
  }
}

static int param_call(lua_State *L)
{
  ParamCall c = (ParamCall)lua_tointeger(L, lua_upvalueindex(1));
  ValType t = (ValType)lua_tointeger(L, lua_upvalueindex(2));
  int vector = lua_toboolean(L, lua_upvalueindex(3));
  const char *fn = lua_tostring(L, lua_upvalueindex(4));
  CALL(fn, 3);
  GLenum target = enum_arg(L, 1), pname = enum_arg(L, 2);
  double v[4] = {0, 0, 0, 0};
  if (vector) vector_arg(L, 3, pname, t, v);
  else {
    char base[24];
    snprintf(base, sizeof base, "%s", fn);
    scalar_only(L, pname, base);
    v[0] = scalar_arg(L, 3, t);
  }
  set_param(c, target, pname, t, v);
  gl_check(L, fn);
  return 0;
}

static int get_param_call(lua_State *L)
{
  ParamCall c = (ParamCall)lua_tointeger(L, lua_upvalueindex(1));
  ValType t = (ValType)lua_tointeger(L, lua_upvalueindex(2));
  const char *fn = lua_tostring(L, lua_upvalueindex(4));
  CALL(fn, 2);
  GLenum target = enum_arg(L, 1), pname = enum_arg(L, 2);
  GLint iv[16] = {0};
  GLfloat fv[16] = {0};
  GLdouble dv[16] = {0};
  switch (c) {
  case P_TEX:
    if (t == V_I) glGetTexParameteriv(target, pname, iv);
    else glGetTexParameterfv(target, pname, fv);
    break;
  case P_ENV:
    if (t == V_I) glGetTexEnviv(target, pname, iv);
    else glGetTexEnvfv(target, pname, fv);
    break;
  default:
    if (t == V_I) glGetTexGeniv(target, pname, iv);
    else if (t == V_F) glGetTexGenfv(target, pname, fv);
    else glGetTexGendv(target, pname, dv);
    break;
  }
  gl_check(L, fn);
  int n = param_count(pname);
  if (n > 1) lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    if (t == V_I) lua_pushinteger(L, iv[i]);
    else lua_pushnumber(L, t == V_F ? fv[i] : dv[i]);
    if (n > 1) lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

/* glGetTexLevelParameteriv/fv(target, level, pname) -> the value. */
static int get_level_param(lua_State *L, const char *fn, ValType t)
{
  CALL(fn, 3);
  GLenum target = enum_arg(L, 1);
  GLint level = int_arg(L, 2);
  GLenum pname = enum_arg(L, 3);
  GLint iv[4] = {0};
  GLfloat fv[4] = {0};
  if (t == V_I) glGetTexLevelParameteriv(target, level, pname, iv);
  else glGetTexLevelParameterfv(target, level, pname, fv);
  gl_check(L, fn);
  if (t == V_I) lua_pushinteger(L, iv[0]);
  else lua_pushnumber(L, fv[0]);
  return 1;
}

static int l_glGetTexLevelParameteriv(lua_State *L) { return get_level_param(L, "glGetTexLevelParameteriv", V_I); }
static int l_glGetTexLevelParameterfv(lua_State *L) { return get_level_param(L, "glGetTexLevelParameterfv", V_F); }

static void open_param_calls(lua_State *L)
{
  static const struct { const char *stem; ParamCall c; const char *types; } calls[] = {
    {"TexParameter", P_TEX, "if"}, {"TexEnv", P_ENV, "if"}, {"TexGen", P_GEN, "ifd"},
  };
  char name[40];
  for (size_t k = 0; k < sizeof calls / sizeof calls[0]; k++)
    for (const char *ty = calls[k].types; *ty; ty++) {
      ValType t = *ty == 'i' ? V_I : *ty == 'f' ? V_F : V_D;
      for (int form = 0; form < 3; form++) {  /* scalar, vector, get */
        if (form == 0) snprintf(name, sizeof name, "gl%s%c", calls[k].stem, *ty);
        else if (form == 1) snprintf(name, sizeof name, "gl%s%cv", calls[k].stem, *ty);
        else snprintf(name, sizeof name, "glGet%s%cv", calls[k].stem, *ty);
        lua_pushinteger(L, calls[k].c);
        lua_pushinteger(L, t);
        lua_pushboolean(L, form == 1);
        lua_pushstring(L, name);
        lua_pushcclosure(L, form == 2 ? get_param_call : param_call, 4);
        lua_setfield(L, -2, name);
      }
    }
}

/* }====== */

/* {====== multitexture */

static int l_glActiveTexture(lua_State *L)
{
  CALL("glActiveTexture", 1);
  glActiveTexture(enum_arg(L, 1));
  gl_check(L, "glActiveTexture");
  return 0;
}

static int l_glClientActiveTexture(lua_State *L)
{
  CALL("glClientActiveTexture", 1);
  glClientActiveTexture(enum_arg(L, 1));
  gl_check(L, "glClientActiveTexture");
  return 0;
}

/* GL_MAX_TEXTURE_UNITS, read outside glBegin (glGet is refused inside). */
static GLint max_units;

/* glMultiTexCoord{1,2,3,4}{s,i,f,d}[v](target, ...): a per-vertex call,
 * allowed between glBegin and glEnd, where GL could not report a bad
 * target until glEnd: the target is checked here. */
static int multi_tex_coord(lua_State *L)
{
  int n = (int)lua_tointeger(L, lua_upvalueindex(1));
  int t = (int)lua_tointeger(L, lua_upvalueindex(2));  /* 0 s, 1 i, 2 f, 3 d */
  int vector = lua_toboolean(L, lua_upvalueindex(3));
  const char *fn = lua_tostring(L, lua_upvalueindex(4));
  BindState *B = bind_state(L);
  if (!B->has_context || B->phase == PHASE_LOAD) need_context(L, fn);
  else if (B->in_list) list_charge(L, B, 1);
  check_nargs(L, vector ? 2 : n + 1, fn);
  if (max_units == 0 && !B->in_begin) glGetIntegerv(GL_MAX_TEXTURE_UNITS, &max_units);
  lua_Integer unit = luaL_checkinteger(L, 1);
  GLint units = max_units > 0 ? max_units : 8;
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + units)
    luaL_argerror(L, 1, lua_pushfstring(L, "not a texture unit: GL_TEXTURE0 to GL_TEXTURE%d", units - 1));
  double v[4] = {0, 0, 0, 1};
  if (vector) {
    luaL_checktype(L, 2, LUA_TTABLE);
    if (luaL_len(L, 2) != n)
      luaL_argerror(L, 2, lua_pushfstring(L, "table of %d numbers expected, got %I", n, luaL_len(L, 2)));
  }
  static const lua_Integer lo[2] = {-32768, INT32_MIN}, hi[2] = {32767, INT32_MAX};
  for (int i = 0; i < n; i++) {
    if (vector) v[i] = table_element(L, 2, i + 1, t < 2, t < 2 ? lo[t] : 0, t < 2 ? hi[t] : 0);
    else if (t < 2) v[i] = (double)check_range(L, i + 2, lo[t], hi[t]);
    else v[i] = check_finite(L, i + 2);
  }
  if (t == 2) glMultiTexCoord4f((GLenum)unit, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]);
  else glMultiTexCoord4d((GLenum)unit, v[0], v[1], v[2], v[3]);
  B->silent.texcoords_given = 1;
  return 0;
}

static void open_multi_tex_coord(lua_State *L)
{
  static const char types[] = "sifd";
  char name[32];
  for (int n = 1; n <= 4; n++)
    for (int t = 0; t < 4; t++)
      for (int vector = 0; vector < 2; vector++) {
        snprintf(name, sizeof name, "glMultiTexCoord%d%c%s", n, types[t], vector ? "v" : "");
        lua_pushinteger(L, n);
        lua_pushinteger(L, t);
        lua_pushboolean(L, vector);
        lua_pushstring(L, name);
        lua_pushcclosure(L, multi_tex_coord, 4);
        lua_setfield(L, -2, name);
      }
}

/* }====== */

static const luaL_Reg texture_funcs[] = {
  {"glTexImage1D", l_glTexImage1D}, {"glTexImage2D", l_glTexImage2D}, {"glTexImage3D", l_glTexImage3D},
  {"glTexSubImage1D", l_glTexSubImage1D}, {"glTexSubImage2D", l_glTexSubImage2D},
  {"glTexSubImage3D", l_glTexSubImage3D},
  {"glCopyTexImage1D", l_glCopyTexImage1D}, {"glCopyTexImage2D", l_glCopyTexImage2D},
  {"glCopyTexSubImage1D", l_glCopyTexSubImage1D}, {"glCopyTexSubImage2D", l_glCopyTexSubImage2D},
  {"glCopyTexSubImage3D", l_glCopyTexSubImage3D},
  {"glGetTexImage", l_glGetTexImage},
  {"glGenTextures", l_glGenTextures}, {"glDeleteTextures", l_glDeleteTextures},
  {"glBindTexture", l_glBindTexture}, {"glIsTexture", l_glIsTexture},
  {"glPrioritizeTextures", l_glPrioritizeTextures}, {"glAreTexturesResident", l_glAreTexturesResident},
  {"glGetTexLevelParameteriv", l_glGetTexLevelParameteriv},
  {"glGetTexLevelParameterfv", l_glGetTexLevelParameterfv},
  {"glActiveTexture", l_glActiveTexture}, {"glClientActiveTexture", l_glClientActiveTexture},
  {NULL, NULL}
};

void open_gl_textures(lua_State *L)
{
  lua_pushglobaltable(L);
  luaL_setfuncs(L, texture_funcs, 0);
  open_param_calls(L);
  open_multi_tex_coord(L);
  lua_pop(L, 1);
}
