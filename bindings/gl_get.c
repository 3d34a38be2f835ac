/* glGet* returning Lua values, glGetError and glGetString.
 * One value comes back as itself, several as a table (a matrix is 16
 * numbers, column-major, as GL returns it). */
#include "alpha_mask.h"
#include "check.h"

/* glGetBooleanv converts as C does (any non-zero value is GL_TRUE). The
 * other three return the state in its own Lua type, whichever is called:
 * a boolean state comes back as a Lua boolean (C's 1 would be truthy and
 * never == GL_TRUE), integers and enums as integers, a mask as its
 * unsigned value (glGetIntegerv would clamp 0xFFFFFFFF to INT_MAX), and
 * everything else as numbers. A list whose length is another state's
 * value comes back as a table of that many values, even of 0 or 1. */
/* Without GLUT_ALPHA the surface's alpha is hidden (alpha_mask.h): the
 * states that would show it answer as GL does for a buffer without alpha,
 * and the colour mask as the script set it. */
static void hide_alpha(const BindState *B, GLenum pname, GetType type, GLint *iv, GLboolean *bv, GLdouble *dv)
{
  if (B->alpha_bits > 0) return;
  double value;
  int at = 0;
  if (pname == GL_ALPHA_BITS) {
    value = 0;
  } else if (pname == GL_INDEX_WRITEMASK) {
    value = 0xFFFFFFFFu;
  } else if (pname == GL_COLOR_WRITEMASK) {
    GLboolean mask[4];
    alpha_color_writemask(B->alpha_bits, mask);
    value = mask[3];
    at = 3;
  } else {
    return;
  }
  if (type == GET_BOOL) bv[at] = value != 0;
  else if (type == GET_INT || type == GET_ENUM) iv[at] = value > INT32_MAX ? INT32_MAX : (GLint)value;
  else dv[at] = value;
}

static void push_values(lua_State *L, const GlGet *g, GLenum as)
{
  GLint iv_fixed[GET_MAX_VALUES];
  GLboolean bv_fixed[GET_MAX_VALUES];
  GLdouble dv_fixed[GET_MAX_VALUES];
  GLint *iv = iv_fixed;
  GLboolean *bv = bv_fixed;
  GLdouble *dv = dv_fixed;
  int n = g->count;
  int as_list = n > 1;
  if (n == 0) {
    /* A list as long as another state says (GL_COMPRESSED_TEXTURE_FORMATS):
     * always a table, in buffers Lua frees if an error unwinds. */
    GLint len = 0;
    glGetIntegerv(g->counted_by, &len);
    n = len > 0 ? len : 0;
    as_list = 1;
    size_t each = sizeof(GLdouble) > sizeof(GLint) ? sizeof(GLdouble) : sizeof(GLint);
    void *buf = lua_newuserdatauv(L, (size_t)(n > 0 ? n : 1) * each, 0);
    iv = buf;
    bv = buf;
    dv = buf;
  }
  GetType type = as == GL_BOOL ? GET_BOOL : g->type;
  if (type == GET_BOOL) glGetBooleanv(g->pname, bv);
  else if (type == GET_INT || type == GET_ENUM) glGetIntegerv(g->pname, iv);
  else glGetDoublev(g->pname, dv);  /* a uint32 mask is exact in a double */
  hide_alpha(bind_state(L), g->pname, type, iv, bv, dv);
  if (as_list) lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    if (type == GET_BOOL) lua_pushboolean(L, bv[i]);
    else if (type == GET_INT || type == GET_ENUM) lua_pushinteger(L, iv[i]);
    else if (type == GET_MASK) lua_pushinteger(L, (lua_Integer)dv[i]);
    else lua_pushnumber(L, dv[i]);
    if (as_list) lua_rawseti(L, -2, i + 1);
  }
  if (g->count == 0) lua_remove(L, -2);  /* the buffer */
}

static int get_as(lua_State *L, const char *fn, GLenum as)
{
  need_context(L, fn);
  check_nargs(L, 1, fn);
  if (bind_state(L)->in_begin) begin_left_open(L, fn);
  GLenum pname = enum_check(L, 1, K_GET);
  const GlGet *g = get_find(pname);
  if (!g) return luaL_argerror(L, 1, "not a state name glsandbox can read");
  push_values(L, g, as);
  gl_check(L, fn);
  return 1;
}

static int l_glGetIntegerv(lua_State *L) { return get_as(L, "glGetIntegerv", GL_INT); }
static int l_glGetBooleanv(lua_State *L) { return get_as(L, "glGetBooleanv", GL_BOOL); }
static int l_glGetFloatv(lua_State *L) { return get_as(L, "glGetFloatv", GL_FLOAT); }
static int l_glGetDoublev(lua_State *L) { return get_as(L, "glGetDoublev", GL_DOUBLE); }

static int l_glGetError(lua_State *L)
{
  need_context(L, "glGetError");
  check_nargs(L, 0, "glGetError");
  /* The bindings raise GL errors as they happen, so this is GL_NO_ERROR
   * unless a call outside the bindings' checks left one. */
  if (bind_state(L)->in_begin) {
    lua_pushinteger(L, GL_INVALID_OPERATION);
    return 1;
  }
  lua_pushinteger(L, glGetError());
  return 1;
}

static int l_glGetString(lua_State *L)
{
  need_context(L, "glGetString");
  check_nargs(L, 1, "glGetString");
  const GLubyte *s = glGetString(enum_check(L, 1, K_STRING));
  gl_check(L, "glGetString");
  if (s) lua_pushstring(L, (const char *)s);
  else lua_pushnil(L);
  return 1;
}

static const luaL_Reg get_funcs[] = {
  {"glGetIntegerv", l_glGetIntegerv}, {"glGetBooleanv", l_glGetBooleanv},
  {"glGetFloatv", l_glGetFloatv}, {"glGetDoublev", l_glGetDoublev},
  {"glGetError", l_glGetError}, {"glGetString", l_glGetString},
  {NULL, NULL}
};

void open_gl_get(lua_State *L)
{
  bind_register(L, get_funcs);
}
