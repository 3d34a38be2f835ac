/* The classic texture mistakes (texture_warnings.h). Each reads GL's own
 * state, outside glBegin, so it sees what the draw will use: the bound 2D
 * texture of the active unit. */
#include "texture_warnings.h"
#include "check.h"

#include <stdio.h>

static int is_mipmap_filter(GLint f)
{
  return f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ||
         f == GL_LINEAR_MIPMAP_LINEAR;
}

static const char *filter_name(GLint f)
{
  switch (f) {
  case GL_NEAREST_MIPMAP_NEAREST: return "GL_NEAREST_MIPMAP_NEAREST";
  case GL_LINEAR_MIPMAP_NEAREST: return "GL_LINEAR_MIPMAP_NEAREST";
  case GL_NEAREST_MIPMAP_LINEAR: return "GL_NEAREST_MIPMAP_LINEAR";
  default: return "GL_LINEAR_MIPMAP_LINEAR";
  }
}

/* GL_TEXTURE_2D on, and the bound texture incomplete: GL then draws as if
 * texturing were off, with no error. The usual cause is the default
 * minification filter, which wants mipmaps, on a texture of one level. */
void texture_warn_draw(lua_State *L, const char *fn)
{
  if (!glIsEnabled(GL_TEXTURE_2D) || glIsEnabled(GL_TEXTURE_CUBE_MAP) || glIsEnabled(GL_TEXTURE_3D)) return;
  GLint name = 0, w = 0, h = 0, min = 0, base = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &name);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &base);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, base, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, base, GL_TEXTURE_HEIGHT, &h);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min);
  if (w == 0 || h == 0) {
    bind_warn(L, 0, "%s draws with GL_TEXTURE_2D on, but the bound texture (%d) has no image: GL draws as if "
              "texturing were off. Give it one with glTexImage2D (or gluBuild2DMipmaps) after glBindTexture",
              fn, (int)name);
    return;
  }
  if (!is_mipmap_filter(min)) return;
  /* Complete with mipmaps: every level down to 1x1 (GL 1.5 spec, 3.8.10);
   * the last one is enough to tell a texture given only level 0. */
  int levels = 0;
  for (GLint s = w > h ? w : h; s > 1; s /= 2) levels++;
  GLint last = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, base + levels, GL_TEXTURE_WIDTH, &last);
  if (levels > 0 && last == 0)
    bind_warn(L, 0, "%s draws with GL_TEXTURE_2D on, but texture %d is incomplete: its GL_TEXTURE_MIN_FILTER is "
              "%s (%s), which needs every mipmap level down to 1x1, and it has not all of them, so GL draws as "
              "if texturing were off. Set glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR), or "
              "build the levels with gluBuild2DMipmaps", fn, (int)name, filter_name(min),
              min == GL_NEAREST_MIPMAP_LINEAR ? "GL's default" : "set by the script");
}

/* After a glBegin/glEnd drawn with GL_TEXTURE_2D on, in a scene that has
 * given no texture coordinate yet and generates none: every vertex samples
 * the one texel at (0, 0), and the face is one flat colour. */
void texture_warn_end(lua_State *L)
{
  BindState *B = bind_state(L);
  if (B->silent.texcoords_given || !glIsEnabled(GL_TEXTURE_2D) || glIsEnabled(GL_TEXTURE_GEN_S) ||
      glIsEnabled(GL_TEXTURE_GEN_T))
    return;
  char msg[400];
  snprintf(msg, sizeof msg, "this glBegin draws with GL_TEXTURE_2D on, but the script has given no texture coordinates: every "
           "vertex samples the texel at (0, 0), so the shape comes out one flat colour. Call glTexCoord2f(s, t) "
           "before each glVertex, or turn on glTexGen");
  bind_warn_at(B, B->begin_pos.source, B->begin_pos.line, msg);
}

static int power_of_two(long n)
{
  return n > 0 && (n & (n - 1)) == 0;
}

void texture_warn_size(lua_State *L, const char *fn, GLenum target, const long size[3], int dims, GLint border)
{
  if (target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
      target == GL_PROXY_TEXTURE_CUBE_MAP)
    return;
  for (int i = 0; i < dims; i++) {
    long inner = size[i] - 2L * border;
    if (size[i] > 0 && !power_of_two(inner)) {
      char dims_text[64];
      if (dims == 1) snprintf(dims_text, sizeof dims_text, "%ld", size[0]);
      else if (dims == 2) snprintf(dims_text, sizeof dims_text, "%ldx%ld", size[0], size[1]);
      else snprintf(dims_text, sizeof dims_text, "%ldx%ldx%ld", size[0], size[1], size[2]);
      bind_warn(L, 0, "%s of a %s image: a side that is not a power of two (%s2 * border) is refused by "
                "OpenGL before 2.0 (GL_INVALID_VALUE), which many course machines run; glsandbox's Mesa takes "
                "it. Use 64, 128, 256, ... or scale the image with gluScaleImage or gluBuild2DMipmaps",
                fn, dims_text, border ? "plus " : "without ");
      return;
    }
  }
}
