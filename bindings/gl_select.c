/* Selection and feedback: glSelectBuffer, glFeedbackBuffer, glRenderMode,
 * the name stack, glPassThrough, and GLU's gluPickMatrix, gluProject and
 * gluUnProject.
 *
 * GL writes the hit records and the feedback tokens into memory it was
 * given earlier, so the buffers are host memory a script can't reach or
 * drop: Lua userdata (charged to the memory budget like any allocation)
 * held in the registry until the next glSelectBuffer/glFeedbackBuffer
 * replaces it. GL refuses a new buffer while it writes the old one (in its
 * mode), so the old one is only let go once GL took the new one. Leaving
 * the mode, glRenderMode returns GL's count and a table of the values in
 * the buffer, in order, as a C program reads them from its array. When the
 * Lua state closes with GL still in a mode (the script ended inside it),
 * the buffer's __gc leaves the mode and takes the buffer from GL before the
 * memory goes, and a later scene that enters a mode without a buffer of its
 * own is refused: GL must never write to freed memory. */
#include "check.h"
#include "glu_util.h"

#include <GL/glu.h>
#include <math.h>
#include <string.h>

#define SELECT_META "glsandbox.SelectBuffer"
#define FEEDBACK_META "glsandbox.FeedbackBuffer"
/* 2^24 values, 64 MiB: past the memory budget's default anyway. */
#define MAX_BUFFER_VALUES (1 << 24)

typedef struct {
  GLsizei size;
  int feedback;             /* GLfloat values, else GLuint */
  union {
    GLuint u;
    GLfloat f;
  } v[];
} HitBuffer;

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

/* The buffer GL holds, select [0] and feedback [1], is kept at its own
 * registry key: the metatables' names are taken by luaL_newmetatable. */
static const char held_keys[2];

static HitBuffer *registered(lua_State *L, int feedback)
{
  lua_rawgetp(L, LUA_REGISTRYINDEX, &held_keys[feedback != 0]);
  HitBuffer *b = lua_touserdata(L, -1);
  lua_pop(L, 1);  /* the registry keeps it alive */
  return b;
}

static GLint render_mode(void)
{
  GLint mode = GL_RENDER;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  return mode;
}

/* A buffer GL has let go (replaced) is only memory. The one GL holds is
 * collected when the Lua state closes: GL leaves its mode and forgets the
 * buffer before the memory goes. */
static int buffer_gc(lua_State *L)
{
  HitBuffer *b = lua_touserdata(L, 1);
  BindState *B = bind_state(L);
  if (!b || b->size < 0 || !B || !B->has_context) return 0;
  if (registered(L, b->feedback) != b) return 0;
  if (render_mode() == (b->feedback ? GL_FEEDBACK : GL_SELECT)) glRenderMode(GL_RENDER);
  if (b->feedback) glFeedbackBuffer(0, GL_2D, NULL);
  else glSelectBuffer(0, NULL);
  while (glGetError() != GL_NO_ERROR) {}
  b->size = -1;
  return 0;
}

static HitBuffer *new_buffer(lua_State *L, lua_Integer size, int feedback)
{
  if (size < 1 || size > MAX_BUFFER_VALUES)
    luaL_argerror(L, 1, lua_pushfstring(L, "the size must be 1 to %d values, got %I", MAX_BUFFER_VALUES, size));
  HitBuffer *b = NULL;
  size_t bytes = sizeof(HitBuffer) + (size_t)size * sizeof b->v[0];
  b = lua_newuserdatauv(L, bytes, 0);
  memset(b, 0, bytes);
  b->size = -1;  /* not GL's until it takes it */
  b->feedback = feedback;
  luaL_setmetatable(L, feedback ? FEEDBACK_META : SELECT_META);
  return b;
}

/* GL took the new buffer: the registry lets the old one go. */
static void keep_buffer(lua_State *L, HitBuffer *b, lua_Integer size)
{
  b->size = (GLsizei)size;
  lua_rawsetp(L, LUA_REGISTRYINDEX, &held_keys[b->feedback != 0]);
}

static int l_glSelectBuffer(lua_State *L)
{
  CALL("glSelectBuffer", 1);
  lua_Integer size = luaL_checkinteger(L, 1);
  HitBuffer *b = new_buffer(L, size, 0);
  if (render_mode() == GL_SELECT)
    return luaL_error(L, "glSelectBuffer: GL is in GL_SELECT mode and writing the buffer it has "
                      "(GL_INVALID_OPERATION); call glRenderMode(GL_RENDER) first");
  glSelectBuffer((GLsizei)size, &b->v[0].u);
  gl_check(L, "glSelectBuffer");
  keep_buffer(L, b, size);
  return 0;
}

static const GluName feedback_types[] = {
  {"GL_2D", GL_2D}, {"GL_3D", GL_3D}, {"GL_3D_COLOR", GL_3D_COLOR}, {"GL_3D_COLOR_TEXTURE", GL_3D_COLOR_TEXTURE},
  {"GL_4D_COLOR_TEXTURE", GL_4D_COLOR_TEXTURE}, {NULL, 0}};

static int l_glFeedbackBuffer(lua_State *L)
{
  CALL("glFeedbackBuffer", 2);
  lua_Integer size = luaL_checkinteger(L, 1);
  GLenum type = glu_check_name(L, 2, feedback_types, "glFeedbackBuffer");
  HitBuffer *b = new_buffer(L, size, 1);
  if (render_mode() == GL_FEEDBACK)
    return luaL_error(L, "glFeedbackBuffer: GL is in GL_FEEDBACK mode and writing the buffer it has "
                      "(GL_INVALID_OPERATION); call glRenderMode(GL_RENDER) first");
  glFeedbackBuffer((GLsizei)size, type, &b->v[0].f);
  gl_check(L, "glFeedbackBuffer");
  keep_buffer(L, b, size);
  return 0;
}

static const GluName render_modes[] = {
  {"GL_RENDER", GL_RENDER}, {"GL_SELECT", GL_SELECT}, {"GL_FEEDBACK", GL_FEEDBACK}, {NULL, 0}};

/* The words of the hit records GL wrote: count records of 3 + names each.
 * A record that would run past the end (GL never writes one) stops it. */
static lua_Integer hit_words(const HitBuffer *b, GLint hits)
{
  lua_Integer at = 0;
  for (GLint i = 0; i < hits && at < b->size; i++) at += 3 + (lua_Integer)b->v[at].u;
  return at < b->size ? at : b->size;
}

/* Keeps what leaving GL_SELECT returned, for gs.render's extras. */
static void log_selection(lua_State *L, const HitBuffer *b, GLint hits, lua_Integer words)
{
  SelectionLog *log = &bind_state(L)->selections;
  if (log->count >= MAX_SELECTIONS) {
    log->dropped++;
    return;
  }
  Selection *sel = &log->item[log->count++];
  ScriptPos at;
  caller_line(L, &at);
  memcpy(sel->source, at.source, sizeof sel->source);
  sel->line = at.line;
  sel->hits = hits;
  sel->cut = words > SELECTION_WORDS;
  sel->nwords = (int)(sel->cut ? SELECTION_WORDS : words);
  for (int i = 0; i < sel->nwords; i++) sel->words[i] = b->v[i].u;
  sel->drew = log->drew;
  memcpy(sel->projection, log->projection, sizeof sel->projection);
  memcpy(sel->viewport, log->viewport, sizeof sel->viewport);
}

/* Entering GL_SELECT (again): the next draw's projection is the new
 * selection's; in any other mode no draw is. After the log took the last. */
static void await_first_draw(lua_State *L, GLenum mode)
{
  SelectionLog *log = &bind_state(L)->selections;
  log->awaiting_draw = mode == GL_SELECT;
  log->drew = 0;
}

static int l_glRenderMode(lua_State *L)
{
  CALL("glRenderMode", 1);
  if (bind_state(L)->in_begin) begin_left_open(L, "glRenderMode");
  GLenum mode = glu_check_name(L, 1, render_modes, "glRenderMode");
  if (mode != GL_RENDER && !registered(L, mode == GL_FEEDBACK))
    return luaL_error(L, "glRenderMode(%s) before %s: GL has no buffer to write into "
                      "(GL_INVALID_OPERATION); call %s(size%s) first", glu_name_of(render_modes, mode),
                      mode == GL_SELECT ? "glSelectBuffer" : "glFeedbackBuffer",
                      mode == GL_SELECT ? "glSelectBuffer" : "glFeedbackBuffer", mode == GL_SELECT ? "" : ", type");
  GLint leaving = render_mode();
  GLint r = glRenderMode(mode);
  gl_check(L, "glRenderMode");
  lua_pushinteger(L, r);
  HitBuffer *b = leaving == GL_SELECT ? registered(L, 0) : leaving == GL_FEEDBACK ? registered(L, 1) : NULL;
  if (!b) {
    lua_newtable(L);
    await_first_draw(L, mode);
    return 2;
  }
  lua_Integer n = r < 0 ? b->size : leaving == GL_SELECT ? hit_words(b, r) : (r < b->size ? r : b->size);
  if (leaving == GL_SELECT) log_selection(L, b, r, n);
  lua_createtable(L, (int)n, 0);
  for (lua_Integer i = 0; i < n; i++) {
    if (b->feedback) lua_pushnumber(L, b->v[i].f);
    else lua_pushinteger(L, b->v[i].u);
    lua_rawseti(L, -2, i + 1);
  }
  if (r < 0)
    bind_warn(L, 0, "glRenderMode: the %s buffer overflowed, so GL returned -1 and the values are only those "
              "that fitted in its %d; ask %s for more", leaving == GL_SELECT ? "selection" : "feedback", (int)b->size,
              leaving == GL_SELECT ? "glSelectBuffer" : "glFeedbackBuffer");
  await_first_draw(L, mode);
  return 2;
}

static int l_glInitNames(lua_State *L)
{
  CALL("glInitNames", 0);
  glInitNames();
  gl_check(L, "glInitNames");
  return 0;
}

static GLuint check_name(lua_State *L, int arg)
{
  return (GLuint)check_range(L, arg, 0, 0xFFFFFFFF);
}

static int l_glPushName(lua_State *L)
{
  CALL("glPushName", 1);
  glPushName(check_name(L, 1));
  gl_check(L, "glPushName");
  return 0;
}

static int l_glPopName(lua_State *L)
{
  CALL("glPopName", 0);
  glPopName();
  gl_check(L, "glPopName");
  return 0;
}

static int l_glLoadName(lua_State *L)
{
  CALL("glLoadName", 1);
  GLuint name = check_name(L, 1);
  if (render_mode() == GL_SELECT) {
    GLint depth = 0;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    if (depth == 0)
      return luaL_error(L, "glLoadName: the name stack is empty, so there is no name to replace "
                        "(GL_INVALID_OPERATION); call glPushName first (glInitNames empties the stack)");
  }
  glLoadName(name);
  gl_check(L, "glLoadName");
  return 0;
}

static int l_glPassThrough(lua_State *L)
{
  CALL("glPassThrough", 1);
  glPassThrough((GLfloat)check_finite(L, 1));
  gl_check(L, "glPassThrough");
  return 0;
}

static void check_viewport(lua_State *L, int arg, GLint out[4])
{
  GLdouble v[4];
  check_number_table(L, arg, 4, v);
  for (int i = 0; i < 4; i++) {
    if (v[i] != floor(v[i]) || fabs(v[i]) > 1e9)
      luaL_argerror(L, arg, "the viewport is 4 integers {x, y, width, height}, as glGetIntegerv(GL_VIEWPORT) gives");
    out[i] = (GLint)v[i];
  }
}

static int l_gluPickMatrix(lua_State *L)
{
  CALL("gluPickMatrix", 5);
  GLdouble x = check_finite(L, 1), y = check_finite(L, 2), w = check_finite(L, 3), h = check_finite(L, 4);
  GLint view[4];
  check_viewport(L, 5, view);
  if (w <= 0 || h <= 0)
    return luaL_error(L, "gluPickMatrix: the pick region's width and height must be > 0 (GLU would do nothing)");
  gluPickMatrix(x, y, w, h, view);
  gl_check(L, "gluPickMatrix");
  return 0;
}

/* gluProject and gluUnProject: three coordinates in, three out, or GLU's
 * GL_FALSE (false) alone when the matrices are singular or w is 0. */
static int project(lua_State *L, const char *fn, int un)
{
  check_nargs(L, 6, fn);
  GLdouble p[3] = {check_finite(L, 1), check_finite(L, 2), check_finite(L, 3)};
  GLdouble model[16], proj[16], out[3];
  check_number_table(L, 4, 16, model);
  check_number_table(L, 5, 16, proj);
  GLint view[4];
  check_viewport(L, 6, view);
  GLint ok = un ? gluUnProject(p[0], p[1], p[2], model, proj, view, &out[0], &out[1], &out[2])
                : gluProject(p[0], p[1], p[2], model, proj, view, &out[0], &out[1], &out[2]);
  if (ok != GL_TRUE) {
    lua_pushboolean(L, 0);
    return 1;
  }
  for (int i = 0; i < 3; i++) lua_pushnumber(L, out[i]);
  return 3;
}

static int l_gluProject(lua_State *L) { return project(L, "gluProject", 0); }
static int l_gluUnProject(lua_State *L) { return project(L, "gluUnProject", 1); }

static const luaL_Reg select_funcs[] = {
  {"glSelectBuffer", l_glSelectBuffer}, {"glFeedbackBuffer", l_glFeedbackBuffer}, {"glRenderMode", l_glRenderMode},
  {"glInitNames", l_glInitNames}, {"glPushName", l_glPushName}, {"glPopName", l_glPopName},
  {"glLoadName", l_glLoadName}, {"glPassThrough", l_glPassThrough}, {"gluPickMatrix", l_gluPickMatrix},
  {"gluProject", l_gluProject}, {"gluUnProject", l_gluUnProject},
  {NULL, NULL}
};

void open_gl_select(lua_State *L)
{
  static const char *const metas[] = {SELECT_META, FEEDBACK_META};
  for (int i = 0; i < 2; i++) {
    luaL_newmetatable(L, metas[i]);
    lua_pushcfunction(L, buffer_gc);
    lua_setfield(L, -2, "__gc");
    lua_pushboolean(L, 0);
    lua_setfield(L, -2, "__metatable");
    lua_pop(L, 1);
  }
  bind_register(L, select_funcs);
}
