/* Fixed-function state calls that do more than check their arguments:
 * warnings (glEnable, glStencilFunc), state the host tracks (the masks,
 * glClear, glPopAttrib) and checks GL itself lacks (glLineWidth, the
 * viewport's size). The plain state calls are generated from gl.xml into
 * gl_plain.c (bindings/generate/plain_calls.lua). */
#include "alpha_mask.h"
#include "check.h"
#include "draws.h"

#define CALL(fn, n) need_context(L, fn); check_nargs(L, n, fn)

static void warn_missing_buffer(lua_State *L, GLenum cap)
{
  BindState *B = bind_state(L);
  if (cap == GL_STENCIL_TEST && B->stencil_bits == 0)
    bind_warn(L, WARN_STENCIL_NO_BUFFER,
              "glEnable(GL_STENCIL_TEST) in a scene with no stencil buffer: the test always passes "
              "and nothing is tagged. Add GLUT_STENCIL to glutInitDisplayMode at the top of the script");
  if (cap == GL_DEPTH_TEST && B->depth_bits == 0)
    bind_warn(L, WARN_DEPTH_NO_BUFFER,
              "glEnable(GL_DEPTH_TEST) in a scene with no depth buffer: the test always passes. "
              "Add GLUT_DEPTH to glutInitDisplayMode at the top of the script");
}

static int l_glEnable(lua_State *L)
{
  CALL("glEnable", 1);
  GLenum cap = enum_check(L, 1, K_CAP);
  warn_missing_buffer(L, cap);
  glEnable(cap);
  gl_check(L, "glEnable");
  return 0;
}

/* GL clamps the reference to [0, 2^bits - 1] and masks with the buffer's
 * bits; say what the test will really compare. */
static void report_stencil_masking(lua_State *L, const char *fn, lua_Integer ref, lua_Integer mask)
{
  BindState *B = bind_state(L);
  if (B->stencil_bits == 0) return;
  lua_Integer top = ((lua_Integer)1 << B->stencil_bits) - 1;
  lua_Integer eff_ref = ref < 0 ? 0 : ref > top ? top : ref;
  if (eff_ref != ref)
    bind_warn(L, WARN_STENCIL_REF_MASKED,
              "%s: reference %lld does not fit the %d-bit stencil buffer; GL clamps it to %lld",
              fn, (long long)ref, B->stencil_bits, (long long)eff_ref);
  else if ((mask & ~top) != 0 && (mask & top) != top && (mask & 0xffffffff) != 0xffffffff)
    bind_warn(L, WARN_STENCIL_REF_MASKED,
              "%s: mask 0x%llx has bits beyond the %d-bit stencil buffer; the effective mask is 0x%llx",
              fn, (unsigned long long)mask, B->stencil_bits, (unsigned long long)(mask & top));
}

static int l_glStencilFunc(lua_State *L)
{
  CALL("glStencilFunc", 3);
  GLenum func = enum_check(L, 1, K_FUNC);
  lua_Integer ref = check_range(L, 2, INT32_MIN, INT32_MAX);
  lua_Integer mask = check_range(L, 3, INT32_MIN, UINT32_MAX);
  report_stencil_masking(L, "glStencilFunc", ref, mask);
  glStencilFunc(func, (GLint)ref, (GLuint)mask);
  gl_check(L, "glStencilFunc");
  return 0;
}

static int l_glColorMask(lua_State *L)
{
  CALL("glColorMask", 4);
  GLboolean r = check_glbool(L, 1), g = check_glbool(L, 2), b = check_glbool(L, 3), a = check_glbool(L, 4);
  BindState *B = bind_state(L);
  alpha_color_mask(B->alpha_bits, r, g, b, a);
  gl_check(L, "glColorMask");
  if (r && g && b) B->color_mask_off.line = 0;
  else caller_line(L, &B->color_mask_off);
  return 0;
}

static int l_glDepthMask(lua_State *L)
{
  CALL("glDepthMask", 1);
  GLboolean on = check_glbool(L, 1);
  glDepthMask(on);
  gl_check(L, "glDepthMask");
  BindState *B = bind_state(L);
  if (on) B->depth_mask_off.line = 0;
  else caller_line(L, &B->depth_mask_off);
  return 0;
}

static int l_glClear(lua_State *L)
{
  CALL("glClear", 1);
  GLbitfield bits = (GLbitfield)bits_check(L, 1, K_CLEAR_BIT);
  BindState *B = bind_state(L);
  /* The trace records the script's masks, not the forced ones. */
  draw_trace_clear(L, bits);
  int compiling = B->in_list && B->list_mode == GL_COMPILE;
  if (!compiling) force_state(B);
  glClear(bits);
  if (!compiling) unforce_state(B);
  gl_check(L, "glClear");
  if (!(B->in_list && B->list_mode == GL_COMPILE)) {  /* for the stencil-not-cleared warning */
    B->cleared_bits |= bits;
    caller_line(L, &B->clear_pos);
    if (B->phase != PHASE_DISPLAY && (bits & GL_STENCIL_BUFFER_BIT)) B->stencil_kept = 1;
  }
  return 0;
}

/* glViewport and glScissor: x, y, then a width and height that GL refuses
 * when negative. */
static int rect_call(lua_State *L, const char *fn, void (*call)(GLint, GLint, GLsizei, GLsizei))
{
  CALL(fn, 4);
  GLint x = (GLint)check_range(L, 1, INT32_MIN, INT32_MAX);
  GLint y = (GLint)check_range(L, 2, INT32_MIN, INT32_MAX);
  GLsizei w = (GLsizei)check_range(L, 3, 0, INT32_MAX);
  GLsizei h = (GLsizei)check_range(L, 4, 0, INT32_MAX);
  call(x, y, w, h);
  gl_check(L, fn);
  return 0;
}

static int l_glViewport(lua_State *L) { return rect_call(L, "glViewport", glViewport); }
static int l_glScissor(lua_State *L) { return rect_call(L, "glScissor", glScissor); }

static int l_glLineWidth(lua_State *L)
{
  CALL("glLineWidth", 1);
  lua_Number w = check_finite(L, 1);
  luaL_argcheck(L, w > 0, 1, "line width must be > 0");
  glLineWidth((GLfloat)w);
  gl_check(L, "glLineWidth");
  return 0;
}

static int l_glPointSize(lua_State *L)
{
  CALL("glPointSize", 1);
  lua_Number s = check_finite(L, 1);
  luaL_argcheck(L, s > 0, 1, "point size must be > 0");
  glPointSize((GLfloat)s);
  gl_check(L, "glPointSize");
  return 0;
}

static int l_glPopAttrib(lua_State *L)
{
  CALL("glPopAttrib", 0);
  glPopAttrib();
  gl_check(L, "glPopAttrib");
  /* GL_TRANSFORM_BIT brings back the matrix mode of the glPushAttrib. */
  BindState *B = bind_state(L);
  if (!(B->in_list && B->list_mode == GL_COMPILE)) resync_matrix_state(L, B);
  return 0;
}

static const luaL_Reg state_funcs[] = {
  {"glEnable", l_glEnable}, {"glStencilFunc", l_glStencilFunc},
  {"glColorMask", l_glColorMask}, {"glDepthMask", l_glDepthMask}, {"glClear", l_glClear},
  {"glViewport", l_glViewport}, {"glScissor", l_glScissor},
  {"glLineWidth", l_glLineWidth}, {"glPointSize", l_glPointSize}, {"glPopAttrib", l_glPopAttrib},
  {NULL, NULL}
};

void open_gl_state(lua_State *L)
{
  bind_register(L, state_funcs);
}
