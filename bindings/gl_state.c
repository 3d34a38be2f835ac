/* Fixed-function state: capabilities, stencil, depth, colour masks, culling,
 * blending, clearing and rasterisation settings. */
#include "bindings.h"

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

static int l_glDisable(lua_State *L)
{
  CALL("glDisable", 1);
  glDisable(enum_check(L, 1, K_CAP));
  gl_check(L, "glDisable");
  return 0;
}

static int l_glIsEnabled(lua_State *L)
{
  CALL("glIsEnabled", 1);
  GLboolean on = glIsEnabled(enum_check(L, 1, K_CAP));
  gl_check(L, "glIsEnabled");
  lua_pushboolean(L, on);
  return 1;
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

static int l_glStencilOp(lua_State *L)
{
  CALL("glStencilOp", 3);
  GLenum sfail = enum_check(L, 1, K_STENCIL_OP);
  GLenum dpfail = enum_check(L, 2, K_STENCIL_OP);
  GLenum dppass = enum_check(L, 3, K_STENCIL_OP);
  glStencilOp(sfail, dpfail, dppass);
  gl_check(L, "glStencilOp");
  return 0;
}

static int l_glStencilMask(lua_State *L)
{
  CALL("glStencilMask", 1);
  glStencilMask((GLuint)check_range(L, 1, INT32_MIN, UINT32_MAX));
  gl_check(L, "glStencilMask");
  return 0;
}

static int l_glClearStencil(lua_State *L)
{
  CALL("glClearStencil", 1);
  glClearStencil((GLint)check_range(L, 1, INT32_MIN, INT32_MAX));
  gl_check(L, "glClearStencil");
  return 0;
}

static int l_glColorMask(lua_State *L)
{
  CALL("glColorMask", 4);
  GLboolean r = check_glbool(L, 1), g = check_glbool(L, 2), b = check_glbool(L, 3), a = check_glbool(L, 4);
  glColorMask(r, g, b, a);
  gl_check(L, "glColorMask");
  BindState *B = bind_state(L);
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

static int l_glDepthFunc(lua_State *L)
{
  CALL("glDepthFunc", 1);
  glDepthFunc(enum_check(L, 1, K_FUNC));
  gl_check(L, "glDepthFunc");
  return 0;
}

static int l_glDepthRange(lua_State *L)
{
  CALL("glDepthRange", 2);
  glDepthRange(check_finite(L, 1), check_finite(L, 2));
  gl_check(L, "glDepthRange");
  return 0;
}

static int l_glClearDepth(lua_State *L)
{
  CALL("glClearDepth", 1);
  glClearDepth(check_finite(L, 1));
  gl_check(L, "glClearDepth");
  return 0;
}

static int l_glCullFace(lua_State *L)
{
  CALL("glCullFace", 1);
  glCullFace(enum_check(L, 1, K_FACE));
  gl_check(L, "glCullFace");
  return 0;
}

static int l_glFrontFace(lua_State *L)
{
  CALL("glFrontFace", 1);
  glFrontFace(enum_check(L, 1, K_WINDING));
  gl_check(L, "glFrontFace");
  return 0;
}

static int l_glBlendFunc(lua_State *L)
{
  CALL("glBlendFunc", 2);
  GLenum src = enum_check(L, 1, K_BLEND_FACTOR);
  GLenum dst = enum_check(L, 2, K_BLEND_FACTOR);
  glBlendFunc(src, dst);
  gl_check(L, "glBlendFunc");
  return 0;
}

static int l_glBlendFuncSeparate(lua_State *L)
{
  CALL("glBlendFuncSeparate", 4);
  GLenum f[4];
  for (int i = 0; i < 4; i++) f[i] = enum_check(L, i + 1, K_BLEND_FACTOR);
  glBlendFuncSeparate(f[0], f[1], f[2], f[3]);
  gl_check(L, "glBlendFuncSeparate");
  return 0;
}

static int l_glBlendEquation(lua_State *L)
{
  CALL("glBlendEquation", 1);
  glBlendEquation(enum_check(L, 1, K_BLEND_EQ));
  gl_check(L, "glBlendEquation");
  return 0;
}

static int l_glBlendColor(lua_State *L)
{
  CALL("glBlendColor", 4);
  glBlendColor((GLfloat)check_finite(L, 1), (GLfloat)check_finite(L, 2),
               (GLfloat)check_finite(L, 3), (GLfloat)check_finite(L, 4));
  gl_check(L, "glBlendColor");
  return 0;
}

static int l_glClearColor(lua_State *L)
{
  CALL("glClearColor", 4);
  glClearColor((GLfloat)check_finite(L, 1), (GLfloat)check_finite(L, 2),
               (GLfloat)check_finite(L, 3), (GLfloat)check_finite(L, 4));
  gl_check(L, "glClearColor");
  return 0;
}

static int l_glClear(lua_State *L)
{
  CALL("glClear", 1);
  GLbitfield bits = (GLbitfield)bits_check(L, 1, K_CLEAR_BIT);
  glClear(bits);
  gl_check(L, "glClear");
  BindState *B = bind_state(L);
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

static int l_glPolygonMode(lua_State *L)
{
  CALL("glPolygonMode", 2);
  GLenum face = enum_check(L, 1, K_FACE);
  glPolygonMode(face, enum_check(L, 2, K_POLYGON_MODE));
  gl_check(L, "glPolygonMode");
  return 0;
}

static int l_glPolygonOffset(lua_State *L)
{
  CALL("glPolygonOffset", 2);
  glPolygonOffset((GLfloat)check_finite(L, 1), (GLfloat)check_finite(L, 2));
  gl_check(L, "glPolygonOffset");
  return 0;
}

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

static int l_glShadeModel(lua_State *L)
{
  CALL("glShadeModel", 1);
  glShadeModel(enum_check(L, 1, K_SHADE_MODEL));
  gl_check(L, "glShadeModel");
  return 0;
}

static int l_glHint(lua_State *L)
{
  CALL("glHint", 2);
  GLenum target = enum_check(L, 1, K_HINT_TARGET);
  glHint(target, enum_check(L, 2, K_HINT_MODE));
  gl_check(L, "glHint");
  return 0;
}

static int l_glAlphaFunc(lua_State *L)
{
  CALL("glAlphaFunc", 2);
  GLenum func = enum_check(L, 1, K_FUNC);
  glAlphaFunc(func, (GLfloat)check_finite(L, 2));
  gl_check(L, "glAlphaFunc");
  return 0;
}

static int l_glLogicOp(lua_State *L)
{
  CALL("glLogicOp", 1);
  glLogicOp(enum_check(L, 1, K_LOGIC_OP));
  gl_check(L, "glLogicOp");
  return 0;
}

static int l_glPushAttrib(lua_State *L)
{
  CALL("glPushAttrib", 1);
  glPushAttrib((GLbitfield)bits_check(L, 1, K_ATTRIB_BIT));
  gl_check(L, "glPushAttrib");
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

static int l_glFlush(lua_State *L)
{
  CALL("glFlush", 0);
  glFlush();
  return 0;
}

static int l_glFinish(lua_State *L)
{
  CALL("glFinish", 0);
  glFinish();
  return 0;
}

static const luaL_Reg state_funcs[] = {
  {"glEnable", l_glEnable}, {"glDisable", l_glDisable}, {"glIsEnabled", l_glIsEnabled},
  {"glStencilFunc", l_glStencilFunc}, {"glStencilOp", l_glStencilOp},
  {"glStencilMask", l_glStencilMask}, {"glClearStencil", l_glClearStencil},
  {"glColorMask", l_glColorMask}, {"glDepthMask", l_glDepthMask},
  {"glDepthFunc", l_glDepthFunc}, {"glDepthRange", l_glDepthRange},
  {"glClearDepth", l_glClearDepth}, {"glCullFace", l_glCullFace},
  {"glFrontFace", l_glFrontFace}, {"glBlendFunc", l_glBlendFunc},
  {"glBlendFuncSeparate", l_glBlendFuncSeparate}, {"glBlendEquation", l_glBlendEquation},
  {"glBlendColor", l_glBlendColor}, {"glClearColor", l_glClearColor}, {"glClear", l_glClear},
  {"glViewport", l_glViewport}, {"glScissor", l_glScissor},
  {"glPolygonMode", l_glPolygonMode}, {"glPolygonOffset", l_glPolygonOffset},
  {"glLineWidth", l_glLineWidth}, {"glPointSize", l_glPointSize},
  {"glShadeModel", l_glShadeModel}, {"glHint", l_glHint}, {"glAlphaFunc", l_glAlphaFunc},
  {"glLogicOp", l_glLogicOp}, {"glPushAttrib", l_glPushAttrib}, {"glPopAttrib", l_glPopAttrib},
  {"glFlush", l_glFlush}, {"glFinish", l_glFinish},
  {NULL, NULL}
};

void open_gl_state(lua_State *L)
{
  lua_pushglobaltable(L);
  luaL_setfuncs(L, state_funcs, 0);
  lua_pop(L, 1);
}
