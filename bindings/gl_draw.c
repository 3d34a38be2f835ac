/* Drawing: glBegin/glEnd with the per-vertex calls, and glRect (display
 * lists are gl_lists.c). Every glBegin/glEnd pair, glCallList and GLUT shape is one "draw":
 * counted for step mode (draws past the limit are skipped while state calls
 * still run), and recorded in the trace when one is asked for. */
#include "alpha_mask.h"
#include "bindings.h"
#include "trace.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* {====== draws */

static void trace_where(lua_State *L, Trace *t, int *source, int lines[TRACE_MAX_LINES], int *nlines)
{
  lua_Debug ar;
  int first = 1;
  for (int level = 1; *nlines < TRACE_MAX_LINES && lua_getstack(L, level, &ar); level++) {
    if (!lua_getinfo(L, "Sl", &ar) || ar.currentline <= 0) continue;
    if (first) {
      const char *src = ar.source[0] == '@' || ar.source[0] == '=' ? ar.source + 1 : ar.short_src;
      *source = trace_source(t, src);
      first = 0;
    }
    lines[(*nlines)++] = ar.currentline;
  }
}

void draw_trace_clear(lua_State *L, GLbitfield bits)
{
  BindState *B = bind_state(L);
  if (!B->trace || (B->in_list && B->list_mode == GL_COMPILE)) return;
  TraceClear *c = trace_clear(B->trace, bits);
  if (c) trace_where(L, B->trace, &c->source, c->lines, &c->nlines);
}

/* {====== teaching warnings: state mistakes a draw reveals, each once a scene */

/* " (in drawFloor(), called from line 81)": a draw's own line is inside a
 * helper; the student looks for the line in display() that reached it.
 * Nothing is added for a draw made in display() itself. */
static void append_call_chain(lua_State *L, char *buf, size_t size)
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

static void draw_warn(lua_State *L, unsigned once_bit, const char *fmt, ...)
{
  char msg[640];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  append_call_chain(L, msg, sizeof msg);
  bind_warn(L, once_bit, "%s", msg);
}

static void warn_mirrored_cull(lua_State *L)
{
  if (!glIsEnabled(GL_CULL_FACE)) return;
  GLfloat mv[16];
  GLint front;
  glGetFloatv(GL_MODELVIEW_MATRIX, mv);
  glGetIntegerv(GL_FRONT_FACE, &front);
  if (trace_det3(mv) < 0 && front == GL_CCW)
    draw_warn(L, WARN_MIRROR_CULL,
              "mirrored geometry (the modelview has a negative determinant) drawn with GL_CULL_FACE on "
              "and glFrontFace unchanged: mirroring flips the winding, so its front faces are culled. "
              "Call glFrontFace(GL_CW) around mirrored draws, or disable culling");
}

static int draw_writes_stencil(void)
{
  GLint mask = 0, ops[3] = {GL_KEEP, GL_KEEP, GL_KEEP};
  glGetIntegerv(GL_STENCIL_WRITEMASK, &mask);
  glGetIntegerv(GL_STENCIL_FAIL, &ops[0]);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &ops[1]);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &ops[2]);
  return mask != 0 && (ops[0] != GL_KEEP || ops[1] != GL_KEEP || ops[2] != GL_KEEP);
}

/* The stencil test reads values. A mask made once outside display() (in
 * init, reshape or the top level) and only read in display() is what the
 * script means; but a display() that writes the stencil without clearing
 * it leaves stale values to the next frame, and a buffer nobody cleared or
 * wrote holds whatever the window had. The warning points at the glClear
 * to fix, when there is one. */
static void warn_stencil_not_cleared(lua_State *L)
{
  BindState *B = bind_state(L);
  if (B->stencil_bits == 0 || (B->phase == PHASE_DISPLAY && (B->cleared_bits & GL_STENCIL_BUFFER_BIT))) return;
  if (!glIsEnabled(GL_STENCIL_TEST)) return;
  if (B->phase != PHASE_DISPLAY) {
    if (draw_writes_stencil()) B->stencil_kept = 1;
    return;
  }
  if (!B->display_wrote_stencil) B->display_wrote_stencil = draw_writes_stencil();
  if (!B->display_wrote_stencil && B->stencil_kept) return;
  int draw_line = caller_line(L, NULL);
  if (B->clear_pos.line > 0 && B->warn) {
    B->warned |= WARN_STENCIL_NOT_CLEARED;
    char where[160], msg[640];
    snprintf(where, sizeof where, "the draw at line %d", draw_line);
    append_call_chain(L, where, sizeof where);
    snprintf(msg, sizeof msg,
             "this glClear does not clear the stencil buffer, but %s uses the stencil test: "
             "it reads the values the last frame left. Add GL_STENCIL_BUFFER_BIT to this glClear",
             where);
    bind_warn_at(B, B->clear_pos.source, B->clear_pos.line, msg);
    return;
  }
  draw_warn(L, WARN_STENCIL_NOT_CLEARED,
            "this draw uses the stencil test, but nothing cleared the stencil buffer in this frame: "
            "the test reads the values the last frame left. Start display() with "
            "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)");
}

static int reads_dst_alpha(GLint factor)
{
  return factor == GL_DST_ALPHA || factor == GL_ONE_MINUS_DST_ALPHA || factor == GL_SRC_ALPHA_SATURATE;
}

/* A surface has alpha only with GLUT_ALPHA, headless as in a window;
 * without it destination alpha reads as 1, which a destination-alpha
 * blend rarely means. */
static void warn_dst_alpha(lua_State *L)
{
  BindState *B = bind_state(L);
  if ((B->display_mode & 8u /* GLUT_ALPHA */) || !glIsEnabled(GL_BLEND)) return;
  static const GLenum q[4] = {GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA, GL_BLEND_DST_ALPHA};
  for (int i = 0; i < 4; i++) {
    GLint f = GL_ONE;
    glGetIntegerv(q[i], &f);
    if (!reads_dst_alpha(f)) continue;
    const char *name = enum_name(f, K_BLEND_FACTOR);
    draw_warn(L, WARN_DST_ALPHA_NO_BUFFER,
              "this draw blends with %s, which reads the destination alpha, but glutInitDisplayMode "
              "asked for no alpha buffer: without one destination alpha is always 1, so %s acts as %s. "
              "Add GLUT_ALPHA to glutInitDisplayMode",
              name ? name : "a destination-alpha factor", name ? name : "it",
              f == GL_DST_ALPHA ? "GL_ONE" : "GL_ZERO");
    return;
  }
}

/* Colour masked off, depth not written and the stencil buffer not written:
 * the draw changes nothing, which is how a stencil pass without
 * glEnable(GL_STENCIL_TEST) looks. */
static void warn_writes_nothing(lua_State *L)
{
  BindState *B = bind_state(L);
  GLboolean color[4];
  alpha_color_writemask(B->alpha_bits, color);
  if (color[0] || color[1] || color[2] || color[3]) return;
  GLboolean depth_mask;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  if (B->depth_bits > 0 && glIsEnabled(GL_DEPTH_TEST) && depth_mask) return;
  const char *stencil_why, *hint;
  if (B->stencil_bits == 0) {
    stencil_why = "there is no stencil buffer";
    hint = "add GLUT_STENCIL to glutInitDisplayMode to tag pixels";
  } else if (!glIsEnabled(GL_STENCIL_TEST)) {
    stencil_why = "GL_STENCIL_TEST is off, so the stencil buffer is not written either";
    hint = "to tag pixels in the stencil buffer, call glEnable(GL_STENCIL_TEST) before this draw";
  } else {
    GLdouble mask;
    GLint op[3];
    glGetDoublev(GL_STENCIL_WRITEMASK, &mask);
    glGetIntegerv(GL_STENCIL_FAIL, &op[0]);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &op[1]);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &op[2]);
    unsigned bits = B->stencil_bits >= 32 ? ~0u : (1u << B->stencil_bits) - 1;
    if (((unsigned long long)mask & bits) == 0) {
      stencil_why = "the stencil write mask is 0";
      hint = "restore it with glStencilMask(0xFF) before this draw";
    } else if (op[0] == GL_KEEP && op[1] == GL_KEEP && op[2] == GL_KEEP) {
      stencil_why = "glStencilOp is GL_KEEP in all three cases";
      hint = "to write the reference value, use glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)";
    } else {
      return;
    }
  }
  draw_warn(L, WARN_DRAW_WRITES_NOTHING,
            "this draw changes no buffer: glColorMask has colour writes off, depth is not written (%s), "
            "and %s; %s",
            B->depth_bits == 0 ? "no depth buffer" : !glIsEnabled(GL_DEPTH_TEST) ? "GL_DEPTH_TEST is off" : "glDepthMask is off",
            stencil_why, hint);
}

/* GL keeps matrices in single precision: glScaled(1e30) twice, or a
 * frustum as thin as rounding, leaves infinities and NaN there, and the
 * draw vanishes without a GL error. */
static void warn_matrix_not_finite(lua_State *L)
{
  static const GLenum q[2] = {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX};
  static const char *const names[2] = {"modelview", "projection"};
  for (int k = 0; k < 2; k++) {
    GLfloat m[16];
    glGetFloatv(q[k], m);
    for (int i = 0; i < 16; i++) {
      if (isfinite(m[i])) continue;
      draw_warn(L, WARN_MATRIX_NOT_FINITE,
                "the %s matrix holds %s: a transform overflowed single precision (GL keeps matrices as "
                "floats), so this draw is lost. Use smaller factors, or start again from glLoadIdentity()",
                names[k], isnan(m[i]) ? "NaN" : "an infinity");
      return;
    }
  }
}

static void warn_draw_state(lua_State *L)
{
  BindState *B = bind_state(L);
  if (!(B->warned & WARN_MATRIX_NOT_FINITE)) warn_matrix_not_finite(L);
  if (!(B->warned & WARN_MIRROR_CULL)) warn_mirrored_cull(L);
  if (!(B->warned & WARN_STENCIL_NOT_CLEARED)) warn_stencil_not_cleared(L);
  if (!(B->warned & WARN_DST_ALPHA_NO_BUFFER)) warn_dst_alpha(L);
  if (!(B->warned & WARN_DRAW_WRITES_NOTHING)) warn_writes_nothing(L);
}

/* }====== */

int draw_begin(lua_State *L)
{
  BindState *B = bind_state(L);
  if (B->in_list && B->list_mode == GL_COMPILE) return 1;  /* compiled, not drawn */
  int index = B->draw_count++;
  if (B->draw_limit >= 0 && index >= B->draw_limit) return 0;
  warn_draw_state(L);
  if (B->trace) trace_before_draw(B->trace);
  return 1;
}

static void draw_record(lua_State *L, const char *call, GLenum primitive)
{
  BindState *B = bind_state(L);
  if (!B->trace || (B->in_list && B->list_mode == GL_COMPILE)) return;
  if (B->draw_limit >= 0 && B->draw_count > B->draw_limit) return;
  TraceDraw *d = trace_after_draw(B->trace);
  if (!d) return;
  alpha_color_writemask(B->alpha_bits, d->state.color_writemask);
  snprintf(d->call, sizeof d->call, "%s", call);
  d->primitive = primitive;
  trace_where(L, B->trace, &d->source, d->lines, &d->nlines);
  /* A glBegin/glEnd draw is named by its glBegin, where a student looks
   * for it; the rest of the call chain is the same for both. */
  if (strcmp(call, "glBegin") == 0 && d->nlines > 0 && B->begin_pos.line > 0) d->lines[0] = B->begin_pos.line;
}

void draw_end(lua_State *L, const char *call)
{
  draw_record(L, call, 0);
}

/* }====== */

/* {====== glBegin / glEnd */

static int l_glBegin(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glBegin");
  check_nargs(L, 1, "glBegin");
  GLenum mode = enum_check(L, 1, K_PRIMITIVE);
  if (B->in_begin) begin_left_open(L, "glBegin");
  B->skipping = !draw_begin(L);
  caller_line(L, &B->begin_pos);
  B->begin_mode = mode;
  if (!B->skipping) {
    gl_check(L, "glBegin");  /* anything pending belongs to earlier calls */
    silent_draw(L, "glBegin", 0);
    glBegin(mode);
  }
  B->in_begin = 1;
  return 0;
}

static int l_glEnd(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glEnd");
  check_nargs(L, 0, "glEnd");
  if (!B->in_begin)
    return luaL_error(L, "glEnd: no glBegin is open; each glEnd closes one glBegin");
  B->in_begin = 0;
  if (B->skipping) {
    B->skipping = 0;
    return 0;
  }
  glEnd();
  gl_check(L, "glEnd");
  draw_record(L, "glBegin", B->begin_mode);
  silent_end(L);
  return 0;
}

/* }====== */

/* {====== per-vertex calls: the hot path, kept to a type test and a compare
 * (and, only while a trace is recorded, the draw's box for the grader) */

static int bad_number(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok) return (int)luaL_checknumber(L, arg);  /* Lua's own wording */
  if (isnan(v)) return luaL_argerror(L, arg, "number is NaN; pass a finite number");
  if (isinf(v)) return luaL_argerror(L, arg, "number is infinite; pass a finite number");
  return luaL_argerror(L, arg, lua_pushfstring(L, "%f overflows a GLfloat; use the 'd' form of the call", v));
}

static inline GLfloat arg_f(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok || !(fabs(v) <= FLT_MAX)) bad_number(L, arg);
  return (GLfloat)v;
}

static inline GLdouble arg_d(lua_State *L, int arg)
{
  int ok;
  lua_Number v = lua_tonumberx(L, arg, &ok);
  if (!ok || !(fabs(v) <= DBL_MAX)) bad_number(L, arg);
  return v;
}

static inline GLint arg_i(lua_State *L, int arg)
{
  return (GLint)check_range(L, arg, INT32_MIN, INT32_MAX);
}

static inline GLubyte arg_ub(lua_State *L, int arg)
{
  return (GLubyte)check_range(L, arg, 0, 255);
}

static inline BindState *vertex_call(lua_State *L, int n, const char *fn)
{
  BindState *B = bind_state(L);
  if (!B->has_context) need_context(L, fn);
  if (B->in_list) list_charge(L, B, 1);
  if (lua_gettop(L) != n) {
    if (lua_gettop(L) > n) check_nargs(L, n, fn);
    luaL_checknumber(L, lua_gettop(L) + 1);  /* "number expected, got no value" */
  }
  return B;
}

/* Arguments are read left to right so the first bad one is the one named. */
#define A(T, i) arg_##T(L, i)

static int l_glVertex2f(lua_State *L) { BindState *B = vertex_call(L, 2, "glVertex2f"); GLfloat x = A(f, 1), y = A(f, 2); if (!B->skipping) { glVertex2f(x, y); if (B->trace) trace_vertex(B->trace, x, y, 0, 1); } return 0; }
static int l_glVertex3f(lua_State *L) { BindState *B = vertex_call(L, 3, "glVertex3f"); GLfloat x = A(f, 1), y = A(f, 2), z = A(f, 3); if (!B->skipping) { glVertex3f(x, y, z); if (B->trace) trace_vertex(B->trace, x, y, z, 1); } return 0; }
static int l_glVertex4f(lua_State *L) { BindState *B = vertex_call(L, 4, "glVertex4f"); GLfloat x = A(f, 1), y = A(f, 2), z = A(f, 3), w = A(f, 4); if (!B->skipping) { glVertex4f(x, y, z, w); if (B->trace) trace_vertex(B->trace, x, y, z, w); } return 0; }
static int l_glVertex2d(lua_State *L) { BindState *B = vertex_call(L, 2, "glVertex2d"); GLdouble x = A(d, 1), y = A(d, 2); if (!B->skipping) { glVertex2d(x, y); if (B->trace) trace_vertex(B->trace, x, y, 0, 1); } return 0; }
static int l_glVertex3d(lua_State *L) { BindState *B = vertex_call(L, 3, "glVertex3d"); GLdouble x = A(d, 1), y = A(d, 2), z = A(d, 3); if (!B->skipping) { glVertex3d(x, y, z); if (B->trace) trace_vertex(B->trace, x, y, z, 1); } return 0; }
static int l_glVertex4d(lua_State *L) { BindState *B = vertex_call(L, 4, "glVertex4d"); GLdouble x = A(d, 1), y = A(d, 2), z = A(d, 3), w = A(d, 4); if (!B->skipping) { glVertex4d(x, y, z, w); if (B->trace) trace_vertex(B->trace, x, y, z, w); } return 0; }
static int l_glVertex2i(lua_State *L) { BindState *B = vertex_call(L, 2, "glVertex2i"); GLint x = A(i, 1), y = A(i, 2); if (!B->skipping) { glVertex2i(x, y); if (B->trace) trace_vertex(B->trace, x, y, 0, 1); } return 0; }
static int l_glVertex3i(lua_State *L) { BindState *B = vertex_call(L, 3, "glVertex3i"); GLint x = A(i, 1), y = A(i, 2), z = A(i, 3); if (!B->skipping) { glVertex3i(x, y, z); if (B->trace) trace_vertex(B->trace, x, y, z, 1); } return 0; }

/* Current colour, normal and texture coordinate are state that outlives the
 * draw, so they are set even inside a skipped draw. */
static int l_glColor3f(lua_State *L) { vertex_call(L, 3, "glColor3f"); GLfloat r = A(f, 1), g = A(f, 2), b = A(f, 3); silent_color(L, "glColor3f", 3, r, g, b, 1); glColor3f(r, g, b); return 0; }
static int l_glColor4f(lua_State *L) { vertex_call(L, 4, "glColor4f"); GLfloat r = A(f, 1), g = A(f, 2), b = A(f, 3), a = A(f, 4); silent_color(L, "glColor4f", 4, r, g, b, a); glColor4f(r, g, b, a); return 0; }
static int l_glColor3d(lua_State *L) { vertex_call(L, 3, "glColor3d"); GLdouble r = A(d, 1), g = A(d, 2), b = A(d, 3); silent_color(L, "glColor3d", 3, r, g, b, 1); glColor3d(r, g, b); return 0; }
static int l_glColor4d(lua_State *L) { vertex_call(L, 4, "glColor4d"); GLdouble r = A(d, 1), g = A(d, 2), b = A(d, 3), a = A(d, 4); silent_color(L, "glColor4d", 4, r, g, b, a); glColor4d(r, g, b, a); return 0; }
static int l_glColor3ub(lua_State *L) { vertex_call(L, 3, "glColor3ub"); GLubyte r = A(ub, 1), g = A(ub, 2), b = A(ub, 3); glColor3ub(r, g, b); return 0; }
static int l_glColor4ub(lua_State *L) { vertex_call(L, 4, "glColor4ub"); GLubyte r = A(ub, 1), g = A(ub, 2), b = A(ub, 3), a = A(ub, 4); glColor4ub(r, g, b, a); return 0; }
static int l_glNormal3f(lua_State *L) { vertex_call(L, 3, "glNormal3f")->silent.normals_given = 1; GLfloat x = A(f, 1), y = A(f, 2), z = A(f, 3); glNormal3f(x, y, z); return 0; }
static int l_glNormal3d(lua_State *L) { vertex_call(L, 3, "glNormal3d")->silent.normals_given = 1; GLdouble x = A(d, 1), y = A(d, 2), z = A(d, 3); glNormal3d(x, y, z); return 0; }
static int l_glTexCoord1f(lua_State *L) { vertex_call(L, 1, "glTexCoord1f"); GLfloat s = A(f, 1); glTexCoord1f(s); return 0; }
static int l_glTexCoord2f(lua_State *L) { vertex_call(L, 2, "glTexCoord2f"); GLfloat s = A(f, 1), t = A(f, 2); glTexCoord2f(s, t); return 0; }
static int l_glTexCoord3f(lua_State *L) { vertex_call(L, 3, "glTexCoord3f"); GLfloat s = A(f, 1), t = A(f, 2), r = A(f, 3); glTexCoord3f(s, t, r); return 0; }
static int l_glTexCoord4f(lua_State *L) { vertex_call(L, 4, "glTexCoord4f"); GLfloat s = A(f, 1), t = A(f, 2), r = A(f, 3), q = A(f, 4); glTexCoord4f(s, t, r, q); return 0; }
static int l_glTexCoord2d(lua_State *L) { vertex_call(L, 2, "glTexCoord2d"); GLdouble s = A(d, 1), t = A(d, 2); glTexCoord2d(s, t); return 0; }

/* The "v" forms take a table, as C takes an array. */
static void vector_arg(lua_State *L, int n, const char *fn, GLfloat *out)
{
  int count;
  BindState *B = bind_state(L);
  if (!B->has_context) need_context(L, fn);
  if (B->in_list) list_charge(L, B, 1);
  check_nargs(L, 1, fn);
  check_float_table(L, 1, n, n, out, &count);
}

static int l_glVertex2fv(lua_State *L) { GLfloat v[2]; vector_arg(L, 2, "glVertex2fv", v); BindState *B = bind_state(L); if (!B->skipping) { glVertex2fv(v); if (B->trace) trace_vertex(B->trace, v[0], v[1], 0, 1); } return 0; }
static int l_glVertex3fv(lua_State *L) { GLfloat v[3]; vector_arg(L, 3, "glVertex3fv", v); BindState *B = bind_state(L); if (!B->skipping) { glVertex3fv(v); if (B->trace) trace_vertex(B->trace, v[0], v[1], v[2], 1); } return 0; }
static int l_glColor3fv(lua_State *L) { GLfloat v[3]; vector_arg(L, 3, "glColor3fv", v); silent_color(L, "glColor3fv", 3, v[0], v[1], v[2], 1); glColor3fv(v); return 0; }
static int l_glColor4fv(lua_State *L) { GLfloat v[4]; vector_arg(L, 4, "glColor4fv", v); silent_color(L, "glColor4fv", 4, v[0], v[1], v[2], v[3]); glColor4fv(v); return 0; }
static int l_glNormal3fv(lua_State *L) { GLfloat v[3]; vector_arg(L, 3, "glNormal3fv", v); bind_state(L)->silent.normals_given = 1; glNormal3fv(v); return 0; }

/* glRect{s,i,f,d}(x1, y1, x2, y2) and glRect{s,i,f,d}v(v1, v2), where
 * C's two-element arrays are tables of two numbers. Each form converts as
 * C does at its own type, and calls its own GL entry point. */
typedef enum { RECT_S, RECT_I, RECT_F, RECT_D } RectType;

static double rect_number(lua_State *L, int arg, RectType type)
{
  switch (type) {
  case RECT_S: return (double)check_range(L, arg, INT16_MIN, INT16_MAX);
  case RECT_I: return (double)arg_i(L, arg);
  case RECT_F: return (double)arg_f(L, arg);
  default: return arg_d(L, arg);
  }
}

/* One corner {x, y} of a "v" form, read into c[0..1]. */
static void rect_corner(lua_State *L, int arg, RectType type, double c[2])
{
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_Integer len = luaL_len(L, arg);
  if (len != 2) luaL_argerror(L, arg, lua_pushfstring(L, "table of 2 numbers {x, y} expected, got %I", len));
  for (int i = 0; i < 2; i++) {
    lua_geti(L, arg, i + 1);
    int top = lua_gettop(L);
    if (lua_type(L, top) != LUA_TNUMBER)
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s, number expected", i + 1, luaL_typename(L, top)));
    lua_Number v = lua_tonumber(L, top);
    lua_Integer n;
    if (!isfinite(v))
      luaL_argerror(L, arg, lua_pushfstring(L, "element %d is %s; pass finite numbers", i + 1,
                                            isnan(v) ? "NaN" : "infinite"));
    if (type == RECT_S || type == RECT_I) {
      lua_Integer lo = type == RECT_S ? INT16_MIN : INT32_MIN, hi = type == RECT_S ? INT16_MAX : INT32_MAX;
      if (!lua_isinteger(L, top) && !(lua_numbertointeger(v, &n) && (lua_Number)n == v))
        luaL_argerror(L, arg, lua_pushfstring(L, "element %d (%f) is not an integer", i + 1, v));
      n = lua_tointeger(L, top);
      if (n < lo || n > hi)
        luaL_argerror(L, arg, lua_pushfstring(L, "element %d (%I) is out of range [%I, %I]", i + 1, n, lo, hi));
      c[i] = (double)n;
    } else {
      if (type == RECT_F && !(fabs(v) <= FLT_MAX))
        luaL_argerror(L, arg, lua_pushfstring(L, "element %d (%f) overflows a GLfloat; use glRectdv", i + 1, v));
      c[i] = v;
    }
    lua_pop(L, 1);
  }
}

static int rect_call(lua_State *L, const char *fn, RectType type, int vector)
{
  BindState *B = bind_state(L);
  double c[4];
  need_context(L, fn);
  check_nargs(L, vector ? 2 : 4, fn);
  if (vector) {
    rect_corner(L, 1, type, c);
    rect_corner(L, 2, type, c + 2);
  } else {
    for (int i = 0; i < 4; i++) c[i] = rect_number(L, i + 1, type);
  }
  if (B->in_begin) begin_left_open(L, fn);
  if (!draw_begin(L)) return 0;
  silent_draw(L, fn, 0);
  if (vector) {
    GLshort s[4];
    GLint i4[4];
    GLfloat f[4];
    for (int k = 0; k < 4; k++) { s[k] = (GLshort)c[k]; i4[k] = (GLint)c[k]; f[k] = (GLfloat)c[k]; }
    switch (type) {
    case RECT_S: glRectsv(s, s + 2); break;
    case RECT_I: glRectiv(i4, i4 + 2); break;
    case RECT_F: glRectfv(f, f + 2); break;
    default: glRectdv(c, c + 2); break;
    }
  } else {
    switch (type) {
    case RECT_S: glRects((GLshort)c[0], (GLshort)c[1], (GLshort)c[2], (GLshort)c[3]); break;
    case RECT_I: glRecti((GLint)c[0], (GLint)c[1], (GLint)c[2], (GLint)c[3]); break;
    case RECT_F: glRectf((GLfloat)c[0], (GLfloat)c[1], (GLfloat)c[2], (GLfloat)c[3]); break;
    default: glRectd(c[0], c[1], c[2], c[3]); break;
    }
  }
  if (B->trace) {
    trace_vertex(B->trace, c[0], c[1], 0, 1);
    trace_vertex(B->trace, c[2], c[3], 0, 1);
  }
  gl_check(L, fn);
  draw_record(L, fn, GL_POLYGON);
  return 0;
}

static int l_glRects(lua_State *L) { return rect_call(L, "glRects", RECT_S, 0); }
static int l_glRecti(lua_State *L) { return rect_call(L, "glRecti", RECT_I, 0); }
static int l_glRectf(lua_State *L) { return rect_call(L, "glRectf", RECT_F, 0); }
static int l_glRectd(lua_State *L) { return rect_call(L, "glRectd", RECT_D, 0); }
static int l_glRectsv(lua_State *L) { return rect_call(L, "glRectsv", RECT_S, 1); }
static int l_glRectiv(lua_State *L) { return rect_call(L, "glRectiv", RECT_I, 1); }
static int l_glRectfv(lua_State *L) { return rect_call(L, "glRectfv", RECT_F, 1); }
static int l_glRectdv(lua_State *L) { return rect_call(L, "glRectdv", RECT_D, 1); }

/* }====== */

static const luaL_Reg draw_funcs[] = {
  {"glBegin", l_glBegin}, {"glEnd", l_glEnd},
  {"glVertex2f", l_glVertex2f}, {"glVertex3f", l_glVertex3f}, {"glVertex4f", l_glVertex4f},
  {"glVertex2d", l_glVertex2d}, {"glVertex3d", l_glVertex3d}, {"glVertex4d", l_glVertex4d},
  {"glVertex2i", l_glVertex2i}, {"glVertex3i", l_glVertex3i},
  {"glVertex2fv", l_glVertex2fv}, {"glVertex3fv", l_glVertex3fv},
  {"glColor3f", l_glColor3f}, {"glColor4f", l_glColor4f}, {"glColor3d", l_glColor3d},
  {"glColor4d", l_glColor4d}, {"glColor3ub", l_glColor3ub}, {"glColor4ub", l_glColor4ub},
  {"glColor3fv", l_glColor3fv}, {"glColor4fv", l_glColor4fv},
  {"glNormal3f", l_glNormal3f}, {"glNormal3d", l_glNormal3d}, {"glNormal3fv", l_glNormal3fv},
  {"glTexCoord1f", l_glTexCoord1f}, {"glTexCoord2f", l_glTexCoord2f},
  {"glTexCoord3f", l_glTexCoord3f}, {"glTexCoord4f", l_glTexCoord4f}, {"glTexCoord2d", l_glTexCoord2d},
  {"glRects", l_glRects}, {"glRecti", l_glRecti}, {"glRectf", l_glRectf}, {"glRectd", l_glRectd},
  {"glRectsv", l_glRectsv}, {"glRectiv", l_glRectiv}, {"glRectfv", l_glRectfv}, {"glRectdv", l_glRectdv},
  {NULL, NULL}
};

void open_gl_draw(lua_State *L)
{
  lua_pushglobaltable(L);
  luaL_setfuncs(L, draw_funcs, 0);
  lua_pop(L, 1);
}
