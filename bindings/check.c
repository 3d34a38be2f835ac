/* Argument and error checks shared by every binding. Each ends in
 * luaL_argerror or luaL_error, so the message starts with the script's
 * file:line (luaL_where) and names the call. */
#include "check.h"
#include "list_book.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

/* The calls that handle an open glBegin themselves: they are allowed
 * there, or refuse it in words of their own. */
static int handles_begin(const char *fn)
{
  static const char *const own[] = {"glBegin", "glEnd", "glRectf", "glNewList", "glEndList", "glCallList",
                                    "glArrayElement", NULL};
  if (strncmp(fn, "glMaterial", 10) == 0 || strncmp(fn, "glGet", 5) == 0 || strncmp(fn, "glut", 4) == 0) return 1;
  for (int i = 0; own[i]; i++)
    if (strcmp(fn, own[i]) == 0) return 1;
  return 0;
}

void need_context(lua_State *L, const char *fn)
{
  BindState *B = bind_state(L);
  if (B->phase == PHASE_LOAD) {
    if (B->main_loop)
      luaL_error(L, "%s after glutMainLoop(): in C glutMainLoop never returns, so nothing after it runs; "
                 "move this call above glutMainLoop()", fn);
    if (!B->has_context)
      luaL_error(L, "%s called at the top level of the script before the window exists: OpenGL calls "
                 "need the window's buffers. Call glutCreateWindow(title) first (as C's main() does "
                 "before init()), or put the call in init() or display()", fn);
    B->top_level_gl++;
  }
  /* Refused before GL sees the call: inside a glBegin that step mode
   * skipped, GL is not in glBegin and would carry it out (a glPushMatrix
   * the bindings then never counted), and inside a real one the error GL
   * records would wait for the next gl_check, the glEnd's. */
  if (B->in_begin && !handles_begin(fn)) gl_check(L, fn);
  if (B->in_list) list_charge(L, B, 1);
}

lua_Number check_finite(lua_State *L, int arg)
{
  lua_Number v = luaL_checknumber(L, arg);
  if (!isfinite(v))
    luaL_argerror(L, arg, isnan(v) ? "number is NaN; pass a finite number"
                                   : "number is infinite; pass a finite number");
  return v;
}

lua_Number opt_finite(lua_State *L, int arg, lua_Number def)
{
  return lua_isnoneornil(L, arg) ? def : check_finite(L, arg);
}

GLboolean check_glbool(lua_State *L, int arg)
{
  switch (lua_type(L, arg)) {
  case LUA_TBOOLEAN: return lua_toboolean(L, arg) ? GL_TRUE : GL_FALSE;
  case LUA_TNUMBER: return lua_tonumber(L, arg) != 0 ? GL_TRUE : GL_FALSE;
  default:
    return (GLboolean)luaL_typeerror(L, arg, "boolean (GL_TRUE or GL_FALSE)");
  }
}

lua_Integer check_range(lua_State *L, int arg, lua_Integer lo, lua_Integer hi)
{
  lua_Integer v = luaL_checkinteger(L, arg);
  if (v < lo || v > hi)
    luaL_argerror(L, arg, lua_pushfstring(L, "%I is out of range [%I, %I]", v, lo, hi));
  return v;
}

void check_nargs(lua_State *L, int n, const char *fn)
{
  int got = lua_gettop(L);
  if (got > n)
    luaL_error(L, "%s takes %d argument%s, got %d", fn, n, n == 1 ? "" : "s", got);
}

const char *gl_error_words(GLenum e)
{
  switch (e) {
  case GL_INVALID_ENUM: return "GL_INVALID_ENUM: an enum argument is not accepted by this call";
  case GL_INVALID_VALUE: return "GL_INVALID_VALUE: a numeric argument is out of range";
  case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION: the call is not allowed in the current state";
  case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW: the stack is full; every push needs a pop";
  case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW: the stack is empty; a pop without its push";
  case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY: OpenGL ran out of memory";
  default: return "an unknown GL error";
  }
}

void gl_check(lua_State *L, const char *fn)
{
  BindState *B = bind_state(L);
  if (B->in_begin) {
    /* glGetError is itself an error there, and GL would only report the
     * call at glEnd under glEnd's name. Between glBegin and glEnd GL takes
     * the per-vertex calls (which skip gl_check) and glMaterial. */
    if (strncmp(fn, "glMaterial", 10) != 0) begin_left_open(L, fn);
    return;
  }
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  /* Drain the rest so the next call starts clean; report the first. */
  for (int i = 0; i < 8 && glGetError() != GL_NO_ERROR; i++) {}
  luaL_error(L, "%s: %s", fn, gl_error_words(e));
}

_Noreturn void begin_left_open(lua_State *L, const char *fn)
{
  BindState *B = bind_state(L);
  ScriptPos call;
  caller_line(L, &call);
  const char *mode = enum_name(B->begin_mode, K_PRIMITIVE);
  char at[300];
  if (call.line <= 0) snprintf(at, sizeof at, "when");
  else if (strcmp(call.source, B->begin_pos.source) == 0) snprintf(at, sizeof at, "at line %d, where", call.line);
  else snprintf(at, sizeof at, "at %s:%d, where", call.source, call.line);
  char where[300] = "";
  if (B->begin_pos.line > 0) snprintf(where, sizeof where, "%s:%d: ", B->begin_pos.source, B->begin_pos.line);
  lua_pushfstring(L, "%sglBegin without glEnd: this glBegin(%s) is still open %s %s found it (only glVertex, glColor, "
                  "glNormal, glTexCoord and glMaterial go between glBegin and glEnd); add glEnd() after its last "
                  "vertex, before the %s", where, mode ? mode : "?", at, fn, fn);
  lua_error(L);
  abort();  /* lua_error does not return */
}

void check_number_table(lua_State *L, int arg, int n, GLdouble *out)
{
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_Integer len = luaL_len(L, arg);
  if (len != n)
    luaL_argerror(L, arg, lua_pushfstring(L, "table of %d numbers expected, got %I", n, len));
  for (int i = 0; i < n; i++) {
    int t = lua_geti(L, arg, i + 1);
    int ok;
    lua_Number v = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (t != LUA_TNUMBER || !ok)
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s, number expected", i + 1, lua_typename(L, t)));
    if (!isfinite(v))
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s; pass finite numbers", i + 1, isnan(v) ? "NaN" : "infinite"));
    out[i] = v;
  }
}

void check_float_table(lua_State *L, int arg, int min, int max, GLfloat *out, int *count)
{
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_Integer len = luaL_len(L, arg);
  if (len < min || len > max) {
    if (min == max)
      luaL_argerror(L, arg, lua_pushfstring(L, "table of %d numbers expected, got %I", min, len));
    luaL_argerror(L, arg, lua_pushfstring(L, "table of %d to %d numbers expected, got %I", min, max, len));
  }
  GLdouble tmp[16];
  lua_Integer n = len < 16 ? len : 16;  /* callers pass max <= 16 */
  for (lua_Integer i = 0; i < n; i++) {
    int t = lua_geti(L, arg, i + 1);
    int ok;
    tmp[i] = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (t != LUA_TNUMBER || !ok)
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s, number expected", (int)i + 1, lua_typename(L, t)));
    if (!isfinite(tmp[i]))
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s; pass finite numbers", (int)i + 1, isnan(tmp[i]) ? "NaN" : "infinite"));
    out[i] = (GLfloat)tmp[i];
  }
  *count = (int)n;
}

int opt_vec3_field(lua_State *L, int t, const char *key, double out[3], const char *who, int finite)
{
  t = lua_absindex(L, t);
  if (lua_getfield(L, t, key) == LUA_TNIL) {
    lua_pop(L, 1);
    return 0;
  }
  if (!lua_istable(L, -1)) luaL_error(L, "%s: %s must be {x, y, z}, like {0, 2, 5}", who, key);
  for (int i = 0; i < 3; i++) {
    lua_geti(L, -1, i + 1);
    int ok;
    out[i] = lua_tonumberx(L, -1, &ok);
    if (!ok || (finite && !isfinite(out[i])))
      luaL_error(L, "%s: %s[%d] must be a %snumber", who, key, i + 1, finite ? "finite " : "");
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return 1;
}

int caller_line(lua_State *L, ScriptPos *pos)
{
  lua_Debug ar;
  for (int level = 1; lua_getstack(L, level, &ar); level++) {
    if (!lua_getinfo(L, "Sl", &ar)) break;
    if (ar.currentline > 0) {
      if (pos) {
        /* A file's chunk name is its whole path; short_src would cut a long one. */
        const char *src = ar.source[0] == '@' || ar.source[0] == '=' ? ar.source + 1 : ar.short_src;
        snprintf(pos->source, sizeof pos->source, "%s", src);
        pos->line = ar.currentline;
      }
      return ar.currentline;
    }
  }
  if (pos) {
    snprintf(pos->source, sizeof pos->source, "?");
    pos->line = 0;
  }
  return 0;
}

/* " (in drawFloor(), called from line 81)": a draw's own line is inside a
 * helper; the student looks for the line in display() that reached it.
 * Nothing is added for a draw made in display() itself. */
void call_chain_append(lua_State *L, char *buf, size_t size)
{
  lua_Debug ar;
  int lines[4], nlines = 0;
  char name[64] = "";
  for (int level = 1; nlines < 4 && lua_getstack(L, level, &ar); level++) {
    if (!lua_getinfo(L, "Sln", &ar) || ar.currentline <= 0) continue;
    if (nlines == 0 && ar.name) snprintf(name, sizeof name, "%s", ar.name);
    lines[nlines++] = ar.currentline;
  }
  if (nlines < 2) return;
  size_t n = strlen(buf);
  int w = name[0] ? snprintf(buf + n, size - n, " (in %s(), called from line %d", name, lines[1])
                  : snprintf(buf + n, size - n, " (called from line %d", lines[1]);
  for (int i = 2; i < nlines && w > 0 && (size_t)w < size - n; i++) {
    n += (size_t)w;
    w = snprintf(buf + n, size - n, ", from line %d", lines[i]);
  }
  if (w > 0 && (size_t)w < size - n) {
    n += (size_t)w;
    snprintf(buf + n, size - n, ")");
  }
}

void bind_warn(lua_State *L, unsigned once_bit, const char *fmt, ...)
{
  BindState *B = bind_state(L);
  if (once_bit && (B->warned & once_bit)) return;
  B->warned |= once_bit;
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  ScriptPos pos;
  caller_line(L, &pos);
  bind_warn_at(B, pos.source, pos.line, msg);
}

void bind_warn_at(BindState *B, const char *source, int line, const char *msg)
{
  warn_log_emit(&B->warn_log, B->warn, B->warn_ud, source, line, msg);
}

lua_Number table_element(lua_State *L, int arg, lua_Integer i, int integer, lua_Integer lo, lua_Integer hi)
{
  int t = lua_geti(L, arg, i);
  int ok;
  lua_Number v = lua_tonumberx(L, -1, &ok);
  if (t != LUA_TNUMBER || !ok)
    luaL_argerror(L, arg, lua_pushfstring(L, "element %I is %s, number expected", i, lua_typename(L, t)));
  if (!isfinite(v))
    luaL_argerror(L, arg, lua_pushfstring(L, "element %I is %s; pass finite numbers", i, isnan(v) ? "NaN" : "infinite"));
  if (integer) {
    lua_Integer n;
    if (!lua_isinteger(L, -1) && !(lua_numbertointeger(v, &n) && (lua_Number)n == v))
      luaL_argerror(L, arg, lua_pushfstring(L, "element %I (%f) is not an integer", i, v));
    n = lua_isinteger(L, -1) ? lua_tointeger(L, -1) : (lua_Integer)v;
    if (n < lo || n > hi)
      luaL_argerror(L, arg, lua_pushfstring(L, "element %I (%I) is out of range [%I, %I]", i, n, lo, hi));
    v = (lua_Number)n;
  }
  lua_pop(L, 1);
  return v;
}

int bad_vertex_number(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok) return (int)luaL_checknumber(L, arg);  /* Lua's own wording */
  if (isnan(v)) return luaL_argerror(L, arg, "number is NaN; pass a finite number");
  if (isinf(v)) return luaL_argerror(L, arg, "number is infinite; pass a finite number");
  return luaL_argerror(L, arg, lua_pushfstring(L, "%f overflows a GLfloat; use the 'd' form of the call", v));
}

void vector_element_error(lua_State *L, int i)
{
  luaL_argerror(L, 1, lua_pushfstring(L, "element %d is %s, number expected", i, luaL_typename(L, -1)));
}

lua_Number vector_number(lua_State *L, int i, lua_Number lo, lua_Number hi, int integer)
{
  lua_Number v = lua_tonumber(L, -1);
  if (!isfinite(v))
    luaL_argerror(L, 1, lua_pushfstring(L, "element %d is %s; pass finite numbers", i, isnan(v) ? "NaN" : "infinite"));
  if (integer) {
    lua_Integer n;
    if (!lua_isinteger(L, -1) && !(lua_numbertointeger(v, &n) && (lua_Number)n == v))
      luaL_argerror(L, 1, lua_pushfstring(L, "element %d (%f) is not an integer", i, v));
    if (v < lo || v > hi)
      luaL_argerror(L, 1, lua_pushfstring(L, "element %d (%I) is out of range [%I, %I]", i, (lua_Integer)v,
                                          (lua_Integer)lo, (lua_Integer)hi));
  } else if (v < lo || v > hi) {
    luaL_argerror(L, 1, lua_pushfstring(L, "element %d (%f) overflows a GLfloat; use the 'd' form of the call", i, v));
  }
  return v;
}

GLboolean vector_glbool(lua_State *L)
{
  int t = lua_geti(L, 1, 1);
  GLboolean b = GL_FALSE;
  if (t == LUA_TBOOLEAN) b = lua_toboolean(L, -1) ? GL_TRUE : GL_FALSE;
  else if (t == LUA_TNUMBER) b = lua_tonumber(L, -1) != 0 ? GL_TRUE : GL_FALSE;
  else luaL_argerror(L, 1, lua_pushfstring(L, "element 1 is %s, boolean (GL_TRUE or GL_FALSE) expected", lua_typename(L, t)));
  lua_pop(L, 1);
  return b;
}
