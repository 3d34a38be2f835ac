-- The GL calls whose bindings are generated whole (bindings/gl_plain.c):
-- those whose Lua form is their C form and whose binding does nothing but
-- check its arguments, make the call and report GL's error. Every
-- parameter's check follows from its gl.xml type and group:
--   GLenum of group G      enum_check against the kind whose groups hold G
--   GLbitfield of group G  bits_check against that kind
--   GLint, GLuint          an integer in C's range (a GLuint takes -1 as C
--                          converts it, so glStencilMask(-1) is ~0)
--   GLfloat, GLdouble      a finite number
--   GLboolean              GL_TRUE/GL_FALSE or 1/0
-- and a GLboolean result is returned as a Lua boolean. A call that warns,
-- tracks state for the host or takes tables stays hand-written.
return {
  "glDisable", "glIsEnabled",
  "glStencilOp", "glStencilMask", "glClearStencil",
  "glDepthFunc", "glDepthRange", "glClearDepth",
  "glCullFace", "glFrontFace",
  "glBlendFunc", "glBlendFuncSeparate", "glBlendEquation", "glBlendColor",
  "glClearColor", "glPolygonMode", "glPolygonOffset", "glShadeModel", "glHint",
  "glAlphaFunc", "glLogicOp", "glPushAttrib", "glFlush", "glFinish",
  "glColorMaterial",
}
