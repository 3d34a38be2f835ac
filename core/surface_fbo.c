#include "surface_fbo.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>

static GLenum depth_stencil_format(const SurfaceFbo *f)
{
  if (f->depth_bits && f->stencil_bits) return GL_DEPTH24_STENCIL8;
  return f->depth_bits ? GL_DEPTH_COMPONENT24 : GL_STENCIL_INDEX8;
}

static GLenum depth_stencil_attachment(const SurfaceFbo *f)
{
  if (f->depth_bits && f->stencil_bits) return GL_DEPTH_STENCIL_ATTACHMENT;
  return f->depth_bits ? GL_DEPTH_ATTACHMENT : GL_STENCIL_ATTACHMENT;
}

static int storage(SurfaceFbo *f, int width, int height, char *err, size_t errlen)
{
  while (glGetError() != GL_NO_ERROR) {}
  glBindRenderbuffer(GL_RENDERBUFFER, f->color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGB8, width, height);
  if (f->depth_stencil) {
    glBindRenderbuffer(GL_RENDERBUFFER, f->depth_stencil);
    glRenderbufferStorage(GL_RENDERBUFFER, depth_stencil_format(f), width, height);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    snprintf(err, errlen, "%s for a %dx%d framebuffer", e == GL_OUT_OF_MEMORY ? "out of memory" : "GL refused storage",
             width, height);
    return -1;
  }
  return 0;
}

int surface_fbo_create(SurfaceFbo *f, int width, int height, int depth_bits, int stencil_bits,
                       char *err, size_t errlen)
{
  f->depth_bits = depth_bits;
  f->stencil_bits = stencil_bits;
  f->framebuffer = f->color = f->depth_stencil = 0;
  glGenFramebuffers(1, &f->framebuffer);
  glGenRenderbuffers(1, &f->color);
  if (depth_bits || stencil_bits) glGenRenderbuffers(1, &f->depth_stencil);
  if (!f->framebuffer || !f->color || ((depth_bits || stencil_bits) && !f->depth_stencil)) {
    snprintf(err, errlen, "glGenFramebuffers/glGenRenderbuffers failed");
    surface_fbo_destroy(f);
    return -1;
  }
  if (storage(f, width, height, err, errlen) != 0) {
    surface_fbo_destroy(f);
    return -1;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, f->framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f->color);
  if (f->depth_stencil)
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, depth_stencil_attachment(f), GL_RENDERBUFFER, f->depth_stencil);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    snprintf(err, errlen, "the %dx%d framebuffer (RGB, depth %d, stencil %d bits) is incomplete (0x%04x)", width,
             height, depth_bits, stencil_bits, status);
    surface_fbo_destroy(f);
    return -1;
  }
  glViewport(0, 0, width, height);
  glScissor(0, 0, width, height);
  return 0;
}

int surface_fbo_resize(SurfaceFbo *f, int width, int height, char *err, size_t errlen)
{
  return storage(f, width, height, err, errlen);
}

void surface_fbo_destroy(SurfaceFbo *f)
{
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (f->framebuffer) glDeleteFramebuffers(1, &f->framebuffer);
  if (f->color) glDeleteRenderbuffers(1, &f->color);
  if (f->depth_stencil) glDeleteRenderbuffers(1, &f->depth_stencil);
  f->framebuffer = f->color = f->depth_stencil = 0;
}
