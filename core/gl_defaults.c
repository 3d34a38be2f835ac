#include "gl_defaults.h"
#include "../bindings/enums.h"

#include <GL/gl.h>
#include <string.h>

static unsigned list_high_water;

void gl_defaults_note_lists(unsigned first, unsigned range)
{
  if (first + range - 1 > list_high_water) list_high_water = first + range - 1;
}

static void reset_lights(void)
{
  static const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
  static const GLfloat position[4] = {0, 0, 1, 0}, direction[3] = {0, 0, -1};
  for (int i = 0; i < 8; i++) {
    GLenum light = GL_LIGHT0 + (GLenum)i;
    glLightfv(light, GL_AMBIENT, black);
    glLightfv(light, GL_DIFFUSE, i == 0 ? white : black);
    glLightfv(light, GL_SPECULAR, i == 0 ? white : black);
    /* Positions are stored in eye space: set them under an identity
     * modelview, as a fresh context holds them. */
    glLightfv(light, GL_POSITION, position);
    glLightfv(light, GL_SPOT_DIRECTION, direction);
    glLightf(light, GL_SPOT_EXPONENT, 0);
    glLightf(light, GL_SPOT_CUTOFF, 180);
    glLightf(light, GL_CONSTANT_ATTENUATION, 1);
    glLightf(light, GL_LINEAR_ATTENUATION, 0);
    glLightf(light, GL_QUADRATIC_ATTENUATION, 0);
  }
  static const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1}, dif[4] = {0.8f, 0.8f, 0.8f, 1};
  static const GLfloat indexes[3] = {0, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, indexes);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

/* Evaluators: every map of order 1 over [0, 1] holding GL's default point
 * for its kind, and both grids of one segment over [0, 1]. */
static void reset_evaluators(void)
{
  static const struct { GLenum map1, map2; GLint size; GLfloat point[4]; } maps[] = {
    {GL_MAP1_COLOR_4, GL_MAP2_COLOR_4, 4, {1, 1, 1, 1}},
    {GL_MAP1_INDEX, GL_MAP2_INDEX, 1, {1, 0, 0, 0}},
    {GL_MAP1_NORMAL, GL_MAP2_NORMAL, 3, {0, 0, 1, 0}},
    {GL_MAP1_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_1, 1, {0, 0, 0, 0}},
    {GL_MAP1_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_2, 2, {0, 0, 0, 0}},
    {GL_MAP1_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_3, 3, {0, 0, 0, 0}},
    {GL_MAP1_TEXTURE_COORD_4, GL_MAP2_TEXTURE_COORD_4, 4, {0, 0, 0, 1}},
    {GL_MAP1_VERTEX_3, GL_MAP2_VERTEX_3, 3, {0, 0, 0, 0}},
    {GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_4, 4, {0, 0, 0, 1}},
  };
  for (size_t i = 0; i < sizeof maps / sizeof maps[0]; i++) {
    glMap1f(maps[i].map1, 0, 1, maps[i].size, 1, maps[i].point);
    glMap2f(maps[i].map2, 0, 1, maps[i].size, 1, 0, 1, maps[i].size, 1, maps[i].point);
  }
  glMapGrid1f(1, 0, 1);
  glMapGrid2f(1, 0, 1, 1, 0, 1);
}

/* Fog, points, line stipple, coverage, clip planes and the current values
 * no draw resets. The fog coordinate goes before the raster position is
 * set again (image_defaults.c): GL copies it into the raster distance. */
static void reset_fog_points_clips(void)
{
  static const GLfloat zero[4] = {0, 0, 0, 0}, attenuation[3] = {1, 0, 0};
  static const GLdouble no_plane[4] = {0, 0, 0, 0};
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 1);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 1);
  glFogf(GL_FOG_INDEX, 0);
  glFogfv(GL_FOG_COLOR, zero);
  glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  glFogCoordf(0);
  /* A fresh context's largest point is the larger of the aliased and the
   * smooth ranges' tops (Mesa's rule; other drivers agree where they differ). */
  GLfloat aliased[2] = {1, 1}, smooth[2] = {1, 1};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, aliased);
  glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, smooth);
  glPointParameterf(GL_POINT_SIZE_MIN, 0);
  glPointParameterf(GL_POINT_SIZE_MAX, aliased[1] > smooth[1] ? aliased[1] : smooth[1]);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  glLineStipple(1, 0xFFFF);
  glSampleCoverage(1, GL_FALSE);
  glClearAccum(0, 0, 0, 0);
  glEdgeFlag(GL_TRUE);
  glListBase(0);
  /* A zero plane is zero under any modelview. */
  GLint planes = 6;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
  for (GLint i = 0; i < planes; i++) glClipPlane(GL_CLIP_PLANE0 + (GLenum)i, no_plane);
}

static void reset_matrices(void)
{
  static const GLenum modes[3] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
  static const GLenum depths[3] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH};
  for (int i = 0; i < 3; i++) {
    glMatrixMode(modes[i]);
    GLint depth = 1;
    glGetIntegerv(depths[i], &depth);
    while (depth-- > 1) glPopMatrix();
    glLoadIdentity();
  }
  glMatrixMode(GL_MODELVIEW);
}

void gl_defaults_reset(int width, int height)
{
  /* A scene that failed may have left the context inside glBegin or
   * compiling a list (scene.c closes both; this is the last guard): glEnd
   * outside glBegin is only an error, and glGet works once it is closed. */
  glEnd();
  GLint open_list = 0;
  glGetIntegerv(GL_LIST_INDEX, &open_list);
  if (open_list) glEndList();
  while (glGetError() != GL_NO_ERROR) {}
  GLint depth = 0;
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  while (depth-- > 0) glPopAttrib();
  if (list_high_water) glDeleteLists(1, (GLsizei)list_high_water);
  reset_matrices();
  /* Client arrays: the last scene's pointers name its Lua tables, which are
   * gone; none may stay enabled or pushed (bindings/gl_arrays.c). */
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
  while (depth-- > 0) glPopClientAttrib();
  static const GLenum client_arrays[] = {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY,
                                         GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY};
  for (size_t i = 0; i < sizeof client_arrays / sizeof client_arrays[0]; i++) glDisableClientState(client_arrays[i]);
  glVertexPointer(4, GL_FLOAT, 0, NULL);
  glColorPointer(4, GL_FLOAT, 0, NULL);
  glNormalPointer(GL_FLOAT, 0, NULL);
  glTexCoordPointer(4, GL_FLOAT, 0, NULL);
  glIndexPointer(GL_FLOAT, 0, NULL);
  glEdgeFlagPointer(0, NULL);

  for (size_t i = 0; i < enum_count(); i++) {
    const GlEnum *e = enum_at(i);
    if (e->kinds & K_CAP) glDisable((GLenum)e->value);
    if (e->kinds & K_HINT_TARGET) glHint((GLenum)e->value, GL_DONT_CARE);
  }
  glEnable(GL_DITHER);
#ifdef GL_MULTISAMPLE
  glEnable(GL_MULTISAMPLE);
#endif
  /* Mesa starts both masks at 0xff (its stencil buffers are 8 bits), not ~0. */
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilMask(0xff);
  glClearStencil(0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glIndexMask(0xFFFFFFFFu);  /* the hidden alpha's carrier (bindings/alpha_mask.h) */
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDepthRange(0, 1);
  glClearDepth(1);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glBlendFunc(GL_ONE, GL_ZERO);
  glBlendEquation(GL_FUNC_ADD);
  glBlendColor(0, 0, 0, 0);
  glClearColor(0, 0, 0, 0);
  glViewport(0, 0, width, height);
  glScissor(0, 0, width, height);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPolygonOffset(0, 0);
  glLineWidth(1);
  glPointSize(1);
  glShadeModel(GL_SMOOTH);
  glAlphaFunc(GL_ALWAYS, 0);
  glLogicOp(GL_COPY);
  reset_lights();
  glColor4f(1, 1, 1, 1);
  glNormal3f(0, 0, 1);
  glTexCoord4f(0, 0, 0, 1);
  reset_fog_points_clips();
  reset_evaluators();
  gl_defaults_reset_images();
  /* Read through the pixel store, which the line above put back. */
  GLubyte solid[128];
  memset(solid, 0xFF, sizeof solid);
  glPolygonStipple(solid);
  while (glGetError() != GL_NO_ERROR) {}
}
