/* Headless backend on EGL: Mesa's surfaceless platform, or an EGL device
 * (a GPU, where there is one), with no display server.
 *
 * The scene renders into a pbuffer whose config has exactly the depth and
 * stencil bits asked for and RGBA8, as OSMesa's OSMESA_RGBA, so both read
 * back the same; without GLUT_ALPHA the scene hides the alpha itself
 * (bindings/alpha_mask.h). Measured on llvmpipe: a framebuffer
 * object instead differs from OSMesa by one level in 11653 pixels of
 * examples/reflection/step1 (Mesa stores window-system buffers top row
 * first and FBOs bottom row first, so the rasteriser walks the triangles the
 * other way and the interpolants round differently), while a pbuffer gives
 * the same pixels. Where no config has the exact bits (the surfaceless
 * platform has none with stencil but no depth), the scene renders into an
 * FBO with exactly those attachments on a context with no surface.
 *
 * This executable's gl* symbols come from libOpenGL (glvnd), which reaches
 * whichever vendor made the context current. It must not link libOSMesa:
 * its gl* reach only Mesa's own dispatch (see the Makefile). */
#include "backend.h"
#include "egl_platform.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The largest size asked of any backend (options.lua's limit); a device
 * whose GL_MAX_RENDERBUFFER_SIZE is smaller is refused in surface_open. */
#define EGL_BACKEND_MAX_SIZE 16384

struct Surface {
  EGLContext ctx;
  EGLConfig config;    /* the pbuffer's, or none for the FBO */
  EGLSurface pbuffer;  /* EGL_NO_SURFACE when rendering into the FBO */
  GLuint fbo, color, depth_stencil;
  int width, height;
  int depth_bits, stencil_bits, alpha, reusable;
};

static struct {
  int tried, ok;
  EGLDisplay display;
  char where[160];   /* "surfaceless platform" or "device 0 of 2 (hardware)" */
  char failure[320]; /* why it could not initialise, when !ok */
} egl;

static Surface *kept;

static int has_extension(const char *list, const char *name)
{
  size_t n = strlen(name);
  for (const char *p = list; p && (p = strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

static const char *egl_error_name(EGLint e)
{
  switch (e) {
  case EGL_SUCCESS: return "EGL_SUCCESS";
  case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
  case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
  case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
  case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
  case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
  case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
  case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
  case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
  default: return "an EGL error";
  }
}

/* Mesa names its software drivers swrast and kms_swrast; any other driver
 * name, or a driver that can't be asked, is taken as hardware. */
static int display_is_hardware(EGLDisplay d)
{
  if (!has_extension(eglQueryString(d, EGL_EXTENSIONS), "EGL_MESA_query_driver")) return 1;
  PFNEGLGETDISPLAYDRIVERNAMEPROC driver_name =
    (PFNEGLGETDISPLAYDRIVERNAMEPROC)eglGetProcAddress("eglGetDisplayDriverName");
  const char *name = driver_name ? driver_name(d) : NULL;
  return !(name && (strcmp(name, "swrast") == 0 || strcmp(name, "kms_swrast") == 0));
}

static EGLDisplay open_display(PFNEGLGETPLATFORMDISPLAYEXTPROC get_display, EGLenum platform, void *native)
{
  EGLDisplay d = get_display(platform, native, NULL);
  if (d == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
  EGLint major, minor;
  if (!eglInitialize(d, &major, &minor)) return EGL_NO_DISPLAY;
  return d;
}

#define MAX_DEVICES 16

/* Opens the display once per process, on the platform egl_platform.c
 * picks, and only when the first scene needs it. */
static int init_display(void)
{
  if (egl.tried) return egl.ok;
  egl.tried = 1;
  EglPlatformAsk ask;
  const char *asked = getenv("GLSANDBOX_EGL_PLATFORM");
  if (egl_platform_parse(asked, &ask) != 0) {
    snprintf(egl.failure, sizeof egl.failure,
             "GLSANDBOX_EGL_PLATFORM='%s' is not one of auto, surfaceless, device", asked);
    return 0;
  }
  const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
    (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  if (!client || !has_extension(client, "EGL_EXT_platform_base") || !get_display) {
    snprintf(egl.failure, sizeof egl.failure, "libEGL has no EGL_EXT_platform_base");
    return 0;
  }

  EGLDisplay surfaceless = EGL_NO_DISPLAY;
  if (ask != EGL_ASK_DEVICE && has_extension(client, "EGL_MESA_platform_surfaceless"))
    surfaceless = open_display(get_display, EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY);
  int surfaceless_hw = surfaceless != EGL_NO_DISPLAY && display_is_hardware(surfaceless);

  EGLDeviceEXT devices[MAX_DEVICES];
  int hardware[MAX_DEVICES];
  EGLint ndevices = 0;
  if (egl_platform_needs_devices(ask, surfaceless != EGL_NO_DISPLAY, surfaceless_hw) &&
      has_extension(client, "EGL_EXT_platform_device") && has_extension(client, "EGL_EXT_device_enumeration")) {
    PFNEGLQUERYDEVICESEXTPROC query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC device_string =
      (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    if (query_devices && device_string && query_devices(MAX_DEVICES, devices, &ndevices)) {
      for (EGLint i = 0; i < ndevices; i++)
        hardware[i] = !has_extension(device_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software");
    } else {
      ndevices = 0;
    }
  }

  EglPlatformsFound found = {surfaceless != EGL_NO_DISPLAY, surfaceless_hw, ndevices, hardware};
  char why[200];
  int use = egl_platform_choose(ask, &found, why, sizeof why);
  if (use == EGL_USE_SURFACELESS) {
    egl.display = surfaceless;
    snprintf(egl.where, sizeof egl.where, "surfaceless platform, %s", surfaceless_hw ? "hardware" : "software");
  } else if (use >= 0) {
    if (surfaceless != EGL_NO_DISPLAY) eglTerminate(surfaceless);
    egl.display = open_display(get_display, EGL_PLATFORM_DEVICE_EXT, devices[use]);
    if (egl.display == EGL_NO_DISPLAY) {
      snprintf(egl.failure, sizeof egl.failure, "EGL device %d did not initialise (%s)", use,
               egl_error_name(eglGetError()));
      return 0;
    }
    snprintf(egl.where, sizeof egl.where, "device platform, device %d of %d, %s", use, (int)ndevices,
             hardware[use] ? "hardware" : "software");
  } else {
    snprintf(egl.failure, sizeof egl.failure, "%s", why);
    return 0;
  }
  const char *ext = eglQueryString(egl.display, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
    snprintf(egl.failure, sizeof egl.failure, "the %s has no EGL_KHR_surfaceless_context", egl.where);
    return 0;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    snprintf(egl.failure, sizeof egl.failure, "the %s has no desktop OpenGL (eglBindAPI)", egl.where);
    return 0;
  }
  egl.ok = 1;
  return 1;
}

/* The config with exactly these bits, RGBA8, for a pbuffer; 0 if none. */
static int exact_config(int depth_bits, int stencil_bits, EGLConfig *out)
{
  const EGLint want[] = {
    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, depth_bits, EGL_STENCIL_SIZE, stencil_bits, EGL_SAMPLE_BUFFERS, 0,
    EGL_NONE
  };
  EGLConfig configs[64];
  EGLint n = 0;
  if (!eglChooseConfig(egl.display, want, configs, 64, &n)) return 0;
  /* eglChooseConfig takes sizes as minimums: keep only the exact one. */
  for (EGLint i = 0; i < n; i++) {
    EGLint r, g, b, a, d, st;
    eglGetConfigAttrib(egl.display, configs[i], EGL_RED_SIZE, &r);
    eglGetConfigAttrib(egl.display, configs[i], EGL_GREEN_SIZE, &g);
    eglGetConfigAttrib(egl.display, configs[i], EGL_BLUE_SIZE, &b);
    eglGetConfigAttrib(egl.display, configs[i], EGL_ALPHA_SIZE, &a);
    eglGetConfigAttrib(egl.display, configs[i], EGL_DEPTH_SIZE, &d);
    eglGetConfigAttrib(egl.display, configs[i], EGL_STENCIL_SIZE, &st);
    if (r == 8 && g == 8 && b == 8 && a == 8 && d == depth_bits && st == stencil_bits) {
      *out = configs[i];
      return 1;
    }
  }
  return 0;
}

static EGLContext create_context(EGLConfig config, char *err, size_t errlen)
{
  const char *ext = eglQueryString(egl.display, EGL_EXTENSIONS);
  if (config == (EGLConfig)0 && !has_extension(ext, "EGL_KHR_no_config_context") &&
      !has_extension(ext, "EGL_MESA_configless_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(egl.display, want, &config, 1, &n) || n < 1) {
      snprintf(err, errlen, "the egl backend's %s has no desktop OpenGL config", egl.where);
      return EGL_NO_CONTEXT;
    }
  }
  /* Fixed-function GL needs the compatibility profile. */
  const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(egl.display, config, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT)
    snprintf(err, errlen, "the egl backend could not create a compatibility-profile context on the %s (%s)",
             egl.where, egl_error_name(eglGetError()));
  return ctx;
}

static void destroy(Surface *s)
{
  if (s->pbuffer != EGL_NO_SURFACE) {
    eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(egl.display, s->pbuffer);
  } else if (s->fbo && eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s->ctx)) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &s->fbo);
    glDeleteRenderbuffers(1, &s->color);
    if (s->depth_stencil) glDeleteRenderbuffers(1, &s->depth_stencil);
  }
  /* Unbound first, as OSMesa needs too. */
  eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (s->ctx != EGL_NO_CONTEXT) eglDestroyContext(egl.display, s->ctx);
  free(s);
}

const char *surface_backend_name(void)
{
  return "egl";
}

const char *surface_backend_where(void)
{
  return egl.ok ? egl.where : "";
}

int surface_max_size(void)
{
  return EGL_BACKEND_MAX_SIZE;
}

static GLenum depth_stencil_format(int depth_bits, int stencil_bits)
{
  if (depth_bits && stencil_bits) return GL_DEPTH24_STENCIL8;
  if (depth_bits) return GL_DEPTH_COMPONENT24;
  if (stencil_bits) return GL_STENCIL_INDEX8;
  return GL_NONE;
}

/* A new pbuffer at width x height, made current; the old one is destroyed. */
static int make_pbuffer(Surface *s, int width, int height, char *err, size_t errlen)
{
  const EGLint attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  EGLSurface pbuffer = eglCreatePbufferSurface(egl.display, s->config, attribs);
  if (pbuffer == EGL_NO_SURFACE) {
    EGLint e = eglGetError();
    snprintf(err, errlen, "the egl backend can't make a %dx%d pbuffer on the %s (%s)", width, height, egl.where,
             e == EGL_BAD_ALLOC ? "out of memory" : egl_error_name(e));
    return -1;
  }
  if (!eglMakeCurrent(egl.display, pbuffer, pbuffer, s->ctx)) {
    snprintf(err, errlen, "eglMakeCurrent refused the egl backend's %dx%d pbuffer (%s)", width, height,
             egl_error_name(eglGetError()));
    eglDestroySurface(egl.display, pbuffer);
    return -1;
  }
  if (s->pbuffer != EGL_NO_SURFACE) eglDestroySurface(egl.display, s->pbuffer);
  s->pbuffer = pbuffer;
  s->width = width;
  s->height = height;
  return 0;
}

/* (Re)allocates the renderbuffers at width x height, keeping the FBO. */
static int attach_buffers(Surface *s, int width, int height, char *err, size_t errlen)
{
  GLint limit = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limit);
  if (width > limit || height > limit) {
    snprintf(err, errlen, "size %dx%d is larger than the egl backend's renderbuffer limit of %d on the %s",
             width, height, limit, egl.where);
    return -1;
  }
  while (glGetError() != GL_NO_ERROR) {}
  glBindFramebuffer(GL_FRAMEBUFFER, s->fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, s->color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->color);
  GLenum format = depth_stencil_format(s->depth_bits, s->stencil_bits);
  if (format != GL_NONE) {
    glBindRenderbuffer(GL_RENDERBUFFER, s->depth_stencil);
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    if (s->depth_bits)
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s->depth_stencil);
    if (s->stencil_bits)
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, s->depth_stencil);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  GLenum error = glGetError();
  if (error == GL_OUT_OF_MEMORY) {
    snprintf(err, errlen, "out of memory for a %dx%d framebuffer in the egl backend", width, height);
    return -1;
  }
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    snprintf(err, errlen,
             "the egl backend can't make a %dx%d framebuffer with %d depth and %d stencil bits on the %s "
             "(status 0x%04x, GL error 0x%04x)",
             width, height, s->depth_bits, s->stencil_bits, egl.where, status, error);
    return -1;
  }
  s->width = width;
  s->height = height;
  return 0;
}

Surface *surface_open(const SurfaceSpec *spec, char *err, size_t errlen)
{
  if (spec->width < 1 || spec->height < 1 || spec->width > surface_max_size() || spec->height > surface_max_size()) {
    snprintf(err, errlen, "size %dx%d is outside 1..%d", spec->width, spec->height, surface_max_size());
    return NULL;
  }
  if (!init_display()) {
    snprintf(err, errlen, "the egl backend did not start: %s", egl.failure);
    return NULL;
  }
  if (spec->allow_reuse && kept && kept->depth_bits == spec->depth_bits && kept->stencil_bits == spec->stencil_bits &&
      kept->alpha == spec->alpha) {
    Surface *s = kept;
    kept = NULL;
    if (surface_resize(s, spec->width, spec->height, err, errlen) == 0) return s;
    destroy(s);
    return NULL;
  }
  Surface *s = calloc(1, sizeof *s);
  if (!s) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  s->pbuffer = EGL_NO_SURFACE;
  s->depth_bits = spec->depth_bits;
  s->stencil_bits = spec->stencil_bits;
  s->alpha = spec->alpha;
  s->reusable = spec->allow_reuse;
  int pbuffer = exact_config(spec->depth_bits, spec->stencil_bits, &s->config);
  s->ctx = create_context(pbuffer ? s->config : (EGLConfig)0, err, errlen);
  if (s->ctx == EGL_NO_CONTEXT) {
    free(s);
    return NULL;
  }
  if (pbuffer) {
    if (make_pbuffer(s, spec->width, spec->height, err, errlen) == 0) return s;
    destroy(s);
    return NULL;
  }
  if (!eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s->ctx)) {
    snprintf(err, errlen, "eglMakeCurrent refused the egl backend's context (%s)", egl_error_name(eglGetError()));
    destroy(s);
    return NULL;
  }
  glGenFramebuffers(1, &s->fbo);
  glGenRenderbuffers(1, &s->color);
  if (depth_stencil_format(s->depth_bits, s->stencil_bits) != GL_NONE) glGenRenderbuffers(1, &s->depth_stencil);
  if (attach_buffers(s, spec->width, spec->height, err, errlen) != 0) {
    destroy(s);
    return NULL;
  }
  /* A fresh context's viewport and scissor box are the size of its first
   * drawable, as on OSMesa; a context with no surface has none, so set them. */
  glViewport(0, 0, spec->width, spec->height);
  glScissor(0, 0, spec->width, spec->height);
  return s;
}

int surface_resize(Surface *s, int width, int height, char *err, size_t errlen)
{
  if (s->pbuffer != EGL_NO_SURFACE) {
    if (width != s->width || height != s->height) return make_pbuffer(s, width, height, err, errlen);
    if (eglMakeCurrent(egl.display, s->pbuffer, s->pbuffer, s->ctx)) return 0;
    snprintf(err, errlen, "eglMakeCurrent refused the egl backend's pbuffer (%s)", egl_error_name(eglGetError()));
    return -1;
  }
  if (!eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s->ctx)) {
    snprintf(err, errlen, "eglMakeCurrent refused the egl backend's context (%s)", egl_error_name(eglGetError()));
    return -1;
  }
  if (width == s->width && height == s->height) {
    glBindFramebuffer(GL_FRAMEBUFFER, s->fbo);
    return 0;
  }
  return attach_buffers(s, width, height, err, errlen);
}

void surface_close(Surface *s)
{
  if (!s) return;
  if (s->reusable) {
    if (kept) destroy(kept);
    kept = s;
    return;
  }
  destroy(s);
}

void surface_present(Surface *s)
{
  (void)s;
  glFinish();
}
