/* The texture and pixel state a used context is put back to (part of
 * gl_defaults_reset): the scene's textures deleted, each unit's default
 * textures emptied and their parameters, environment, coordinate
 * generation, current coordinates and texture matrix as a fresh context
 * has them, and the pixel store, transfer, maps, zoom and raster position
 * GL starts with. */
#include "gl_defaults.h"
#include "../bindings/textures.h"

#include <GL/gl.h>

static void reset_default_texture(GLenum target)
{
  static const GLfloat zero[4] = {0, 0, 0, 0};
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_REPEAT);
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, zero);
  glTexParameterf(target, GL_TEXTURE_PRIORITY, 1);
  glTexParameterf(target, GL_TEXTURE_MIN_LOD, -1000);
  glTexParameterf(target, GL_TEXTURE_MAX_LOD, 1000);
  glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 1000);
  glTexParameterf(target, GL_TEXTURE_LOD_BIAS, 0);
  glTexParameteri(target, GL_GENERATE_MIPMAP, GL_FALSE);
  glTexParameteri(target, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

static void reset_unit(void)
{
  static const GLfloat zero[4] = {0, 0, 0, 0};
  static const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
  static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
  static const GLenum targets[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
  for (int i = 0; i < 4; i++) {
    glDisable(targets[i]);
    glDisable(gens[i]);
    glBindTexture(targets[i], 0);
    reset_default_texture(targets[i]);
    glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(coords[i], GL_OBJECT_PLANE, planes[i]);
    glTexGenfv(coords[i], GL_EYE_PLANE, planes[i]);  /* under the identity modelview reset_matrices left */
  }
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  for (GLenum f = GL_TEXTURE_CUBE_MAP_POSITIVE_X; f <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; f++)
    glTexImage2D(f, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, zero);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
  static const GLenum srcs[6] = {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB,
                                 GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA};
  static const GLint src_vals[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  for (int i = 0; i < 6; i++) glTexEnvi(GL_TEXTURE_ENV, srcs[i], src_vals[i % 3]);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
}

static void reset_pixels(void)
{
  static const GLenum stores[] = {
    GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_IMAGES, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_IMAGES,
  };
  for (size_t i = 0; i < sizeof stores / sizeof stores[0]; i++) glPixelStorei(stores[i], 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  static const GLenum scales[] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE};
  static const GLenum biases[] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS};
  for (int i = 0; i < 5; i++) {
    glPixelTransferf(scales[i], 1);
    glPixelTransferf(biases[i], 0);
  }
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  static const GLfloat zero = 0;
  for (GLenum m = GL_PIXEL_MAP_I_TO_I; m <= GL_PIXEL_MAP_A_TO_A; m++) glPixelMapfv(m, 1, &zero);
  glPixelZoom(1, 1);
  glWindowPos3f(0, 0, 0);  /* (0, 0, 0, 1) in window coordinates, as a fresh context has it */
}

void gl_defaults_reset_images(void)
{
  GLuint n = textures_high_water();
  for (GLuint name = 1; name <= n; name++) glDeleteTextures(1, &name);
  GLint units = 1;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  for (GLint u = units - 1; u >= 0; u--) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    glClientActiveTexture(GL_TEXTURE0 + (GLenum)u);
    reset_unit();
    glMultiTexCoord4f(GL_TEXTURE0 + (GLenum)u, 0, 0, 0, 1);
  }
  reset_pixels();
}
