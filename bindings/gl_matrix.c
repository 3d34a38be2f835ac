/* Matrix stacks and transforms, glFrustum/glOrtho and the glu* helpers.
 *
 * The bindings track each stack's depth and the line of every open
 * glPushMatrix, so an overflow, an underflow or a push left open at the end
 * of display() is reported at the script line that caused it. */
#include "check.h"
#include "../core/camera.h"
#include "../core/glu.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

static const char *const stack_names[3] = {"GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"};

static int stack_index(GLenum mode)
{
  return mode == GL_PROJECTION ? STACK_PROJECTION : mode == GL_TEXTURE ? STACK_TEXTURE : STACK_MODELVIEW;
}

static int compiling_only(const BindState *B)
{
  return B->in_list && B->list_mode == GL_COMPILE;
}

/* A transform at a stack's base level takes that stack from the host's
 * camera; a load there in display() replaces the camera every frame. */
static void note_write(lua_State *L, int replaces)
{
  BindState *B = bind_state(L);
  if (compiling_only(B)) return;
  int s = stack_index(B->matrix_mode);
  if (B->stacks[s].depth > 1) return;
  B->owned_stacks |= 1u << s;
  if (replaces && B->phase == PHASE_DISPLAY && !(B->display_owned & (1u << s))) {
    B->display_owned |= 1u << s;
    if (s == STACK_MODELVIEW) caller_line(L, &B->display_view_pos);
  }
}

static GLfloat check_float(lua_State *L, int arg)
{
  lua_Number v = check_finite(L, arg);
  if (fabs(v) > FLT_MAX)
    luaL_argerror(L, arg, lua_pushfstring(L, "%f overflows a GLfloat; use the 'd' form of the call", v));
  return (GLfloat)v;
}

static int l_glMatrixMode(lua_State *L)
{
  CALL("glMatrixMode", 1);
  BindState *B = bind_state(L);
  GLenum mode = enum_check(L, 1, K_MATRIX_MODE);
  glMatrixMode(mode);
  gl_check(L, "glMatrixMode");
  if (!compiling_only(B)) B->matrix_mode = mode;
  return 0;
}

static int l_glLoadIdentity(lua_State *L)
{
  CALL("glLoadIdentity", 0);
  note_write(L, 1);
  glLoadIdentity();
  gl_check(L, "glLoadIdentity");
  return 0;
}

static int l_glPushMatrix(lua_State *L)
{
  CALL("glPushMatrix", 0);
  BindState *B = bind_state(L);
  if (!compiling_only(B)) {
    PushStack *st = &B->stacks[stack_index(B->matrix_mode)];
    int max = st->max;
    if (st->depth >= max) {
      int open = st->depth - 1 < MAX_TRACKED_PUSHES ? st->pos[st->depth - 1].line : 0;
      return luaL_error(L, "glPushMatrix: GL_STACK_OVERFLOW: the %s stack is full (%d matrices); "
                        "every glPushMatrix needs a glPopMatrix (the newest open push is at line %d)",
                        stack_names[stack_index(B->matrix_mode)], max, open);
    }
    glPushMatrix();
    gl_check(L, "glPushMatrix");
    if (st->depth < MAX_TRACKED_PUSHES) caller_line(L, &st->pos[st->depth]);
    st->depth++;
    return 0;
  }
  glPushMatrix();
  gl_check(L, "glPushMatrix");
  return 0;
}

static int l_glPopMatrix(lua_State *L)
{
  CALL("glPopMatrix", 0);
  BindState *B = bind_state(L);
  if (!compiling_only(B)) {
    PushStack *st = &B->stacks[stack_index(B->matrix_mode)];
    if (st->depth <= 1)
      return luaL_error(L, "glPopMatrix: GL_STACK_UNDERFLOW: nothing to pop on the %s stack; "
                        "this glPopMatrix has no matching glPushMatrix",
                        stack_names[stack_index(B->matrix_mode)]);
    glPopMatrix();
    gl_check(L, "glPopMatrix");
    st->depth--;
    return 0;
  }
  glPopMatrix();
  gl_check(L, "glPopMatrix");
  return 0;
}

/* The f and d forms of each transform share one body: the f form refuses
 * numbers a GLfloat can't hold, as a C compiler's conversion would not. */
typedef void (*Transform3f)(GLfloat, GLfloat, GLfloat);
typedef void (*Transform3d)(GLdouble, GLdouble, GLdouble);

static int transform3(lua_State *L, const char *fn, Transform3f ff, Transform3d fd)
{
  CALL(fn, 3);
  GLdouble v[3];
  for (int i = 0; i < 3; i++) v[i] = ff ? check_float(L, i + 1) : check_finite(L, i + 1);
  note_write(L, 0);
  if (ff) ff((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2]);
  else fd(v[0], v[1], v[2]);
  gl_check(L, fn);
  return 0;
}

static int l_glTranslatef(lua_State *L) { return transform3(L, "glTranslatef", glTranslatef, NULL); }
static int l_glTranslated(lua_State *L) { return transform3(L, "glTranslated", NULL, glTranslated); }
static int l_glScalef(lua_State *L) { return transform3(L, "glScalef", glScalef, NULL); }
static int l_glScaled(lua_State *L) { return transform3(L, "glScaled", NULL, glScaled); }

static int rotate(lua_State *L, const char *fn, int as_float)
{
  CALL(fn, 4);
  GLdouble v[4];
  for (int i = 0; i < 4; i++) v[i] = as_float ? check_float(L, i + 1) : check_finite(L, i + 1);
  note_write(L, 0);
  if (as_float) glRotatef((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]);
  else glRotated(v[0], v[1], v[2], v[3]);
  gl_check(L, fn);
  return 0;
}

static int l_glRotatef(lua_State *L) { return rotate(L, "glRotatef", 1); }
static int l_glRotated(lua_State *L) { return rotate(L, "glRotated", 0); }

/* glLoadMatrix and glMultMatrix take a table of 16, column-major as in C. */
static int matrix_call(lua_State *L, const char *fn, void (*callf)(const GLfloat *), void (*calld)(const GLdouble *))
{
  CALL(fn, 1);
  GLdouble m[16];
  GLfloat f[16];
  check_number_table(L, 1, 16, m);
  for (int i = 0; i < 16; i++) {
    if (callf && fabs(m[i]) > FLT_MAX)
      luaL_argerror(L, 1, lua_pushfstring(L, "element %d overflows a GLfloat; use the 'd' form of the call", i + 1));
    f[i] = (GLfloat)m[i];
  }
  note_write(L, strncmp(fn, "glLoad", 6) == 0);
  if (callf) callf(f);
  else calld(m);
  gl_check(L, fn);
  return 0;
}

static int l_glLoadMatrixf(lua_State *L) { return matrix_call(L, "glLoadMatrixf", glLoadMatrixf, NULL); }
static int l_glLoadMatrixd(lua_State *L) { return matrix_call(L, "glLoadMatrixd", NULL, glLoadMatrixd); }
static int l_glMultMatrixf(lua_State *L) { return matrix_call(L, "glMultMatrixf", glMultMatrixf, NULL); }
static int l_glMultMatrixd(lua_State *L) { return matrix_call(L, "glMultMatrixd", NULL, glMultMatrixd); }

static void check_six(lua_State *L, GLdouble v[6])
{
  for (int i = 0; i < 6; i++) v[i] = check_finite(L, i + 1);
}

static int l_glFrustum(lua_State *L)
{
  CALL("glFrustum", 6);
  GLdouble v[6];
  Mat4 m;
  check_six(L, v);
  const char *err = mat_frustum(m, v[0], v[1], v[2], v[3], v[4], v[5]);
  if (err) return luaL_error(L, "glFrustum: %s (GL would raise GL_INVALID_VALUE)", err);
  note_write(L, 0);
  glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]);
  gl_check(L, "glFrustum");
  return 0;
}

static int l_glOrtho(lua_State *L)
{
  CALL("glOrtho", 6);
  GLdouble v[6];
  Mat4 m;
  check_six(L, v);
  const char *err = mat_ortho(m, v[0], v[1], v[2], v[3], v[4], v[5]);
  if (err) return luaL_error(L, "glOrtho: %s (GL would raise GL_INVALID_VALUE)", err);
  note_write(L, 0);
  glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
  gl_check(L, "glOrtho");
  return 0;
}

static int l_gluOrtho2D(lua_State *L)
{
  CALL("gluOrtho2D", 4);
  GLdouble v[6] = {check_finite(L, 1), check_finite(L, 2), check_finite(L, 3), check_finite(L, 4), -1, 1};
  Mat4 m;
  const char *err = mat_ortho(m, v[0], v[1], v[2], v[3], v[4], v[5]);
  if (err) return luaL_error(L, "gluOrtho2D: %s", err);
  note_write(L, 0);
  glu_ortho2d(v[0], v[1], v[2], v[3]);
  gl_check(L, "gluOrtho2D");
  return 0;
}

static int l_gluPerspective(lua_State *L)
{
  CALL("gluPerspective", 4);
  GLdouble fovy = check_finite(L, 1), aspect = check_finite(L, 2);
  GLdouble n = check_finite(L, 3), f = check_finite(L, 4);
  /* Check before touching the stack: an error must leave GL as it was. */
  Mat4 m;
  const char *err = mat_perspective(m, fovy, aspect, n, f);
  if (err) return luaL_error(L, "gluPerspective: %s", err);
  note_write(L, 0);
  glu_perspective(fovy, aspect, n, f);
  gl_check(L, "gluPerspective");
  return 0;
}

static int l_gluLookAt(lua_State *L)
{
  CALL("gluLookAt", 9);
  GLdouble v[9];
  for (int i = 0; i < 9; i++) v[i] = check_finite(L, i + 1);
  Mat4 m;
  const char *err = mat_look_at(m, v, v + 3, v + 6);
  if (err) return luaL_error(L, "gluLookAt: %s", err);
  note_write(L, 0);
  glu_look_at(v, v + 3, v + 6);
  gl_check(L, "gluLookAt");
  return 0;
}

static const luaL_Reg matrix_funcs[] = {
  {"glMatrixMode", l_glMatrixMode}, {"glLoadIdentity", l_glLoadIdentity},
  {"glPushMatrix", l_glPushMatrix}, {"glPopMatrix", l_glPopMatrix},
  {"glTranslatef", l_glTranslatef}, {"glTranslated", l_glTranslated},
  {"glScalef", l_glScalef}, {"glScaled", l_glScaled},
  {"glRotatef", l_glRotatef}, {"glRotated", l_glRotated},
  {"glLoadMatrixf", l_glLoadMatrixf}, {"glLoadMatrixd", l_glLoadMatrixd},
  {"glMultMatrixf", l_glMultMatrixf}, {"glMultMatrixd", l_glMultMatrixd},
  {"glFrustum", l_glFrustum}, {"glOrtho", l_glOrtho},
  {"gluOrtho2D", l_gluOrtho2D}, {"gluPerspective", l_gluPerspective}, {"gluLookAt", l_gluLookAt},
  {NULL, NULL}
};

void open_gl_matrix(lua_State *L)
{
  bind_register(L, matrix_funcs);
}
