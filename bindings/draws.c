/* Draws: every glBegin/glEnd pair, glRect, glCallList, vertex-array draw and
 * GLUT shape is one "draw", counted for step mode (draws past the limit are
 * skipped while state calls still run), checked for the state mistakes a
 * draw reveals, and recorded in the trace when one is asked for. */
#include "alpha_mask.h"
#include "check.h"
#include "draws.h"
#include "trace.h"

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

static void draw_warn(lua_State *L, unsigned once_bit, const char *fmt, ...)
{
  char msg[640];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  call_chain_append(L, msg, sizeof msg);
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
    call_chain_append(L, where, sizeof where);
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

static const GLenum FORCE_CAP[DRAW_FORCE_N] = {GL_STENCIL_TEST, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, 0, 0};

/* The grader's forced state for one draw (or glClear, which honours the
 * write masks), the script's saved to put back. */
void force_state(BindState *B)
{
  for (int i = 0; i < DRAW_FORCE_N; i++) {
    if (B->draw_force[i] == DRAW_AS_SCRIPT) continue;
    GLboolean want = B->draw_force[i] == DRAW_FORCE_ON;
    GLboolean *saved = B->forced_saved[i];
    if (FORCE_CAP[i]) {
      saved[0] = glIsEnabled(FORCE_CAP[i]);
      if (want) glEnable(FORCE_CAP[i]);
      else glDisable(FORCE_CAP[i]);
    } else if (i == FORCE_COLOR_WRITEMASK) {
      glGetBooleanv(GL_COLOR_WRITEMASK, saved);
      glColorMask(want, want, want, want);
    } else {
      glGetBooleanv(GL_DEPTH_WRITEMASK, saved);
      glDepthMask(want);
    }
    B->forced = 1;
  }
}

void unforce_state(BindState *B)
{
  if (!B->forced) return;
  B->forced = 0;
  for (int i = 0; i < DRAW_FORCE_N; i++) {
    if (B->draw_force[i] == DRAW_AS_SCRIPT) continue;
    const GLboolean *saved = B->forced_saved[i];
    if (FORCE_CAP[i]) {
      if (saved[0]) glEnable(FORCE_CAP[i]);
      else glDisable(FORCE_CAP[i]);
    } else if (i == FORCE_COLOR_WRITEMASK) {
      glColorMask(saved[0], saved[1], saved[2], saved[3]);
    } else {
      glDepthMask(saved[0]);
    }
  }
}

static int begin(lua_State *L, int runs_list)
{
  BindState *B = bind_state(L);
  if (B->in_list && B->list_mode == GL_COMPILE) return 1;  /* compiled, not drawn */
  int index = B->draw_count++;
  if (B->draw_limit >= 0 && index >= B->draw_limit) return 0;
  if (B->draw_only && (index >= B->ndraw_only || !B->draw_only[index])) return 0;
  warn_draw_state(L);
  selection_note_draw(&B->selections);
  /* Forced first: the trace reads the buffers the draw can write in the
   * state it really draws with. Forcing changes no pixel. */
  force_state(B);
  if (B->trace) trace_before_draw(B->trace, !runs_list);
  return 1;
}

int draw_begin(lua_State *L)
{
  return begin(L, 0);
}

int draw_begin_list(lua_State *L)
{
  return begin(L, 1);
}

void draw_record(lua_State *L, const char *call, GLenum primitive)
{
  BindState *B = bind_state(L);
  unforce_state(B);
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
