#include "trace.h"
#include "pixel_data.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int add_source(Trace *t, const char *name, size_t len);

Trace *trace_new(int width, int height, int has_stencil)
{
  Trace *t = calloc(1, sizeof *t);
  if (!t) return NULL;
  size_t px = (size_t)width * (size_t)height;
  t->width = width;
  t->height = height;
  t->has_stencil = has_stencil;
  t->before_color = malloc(px * 4);
  t->before_stencil = has_stencil ? malloc(px) : NULL;
  t->after = malloc(px * 4);
  if (!t->before_color || (has_stencil && !t->before_stencil) || !t->after ||
      add_source(t, TRACE_UNKNOWN_SOURCE, strlen(TRACE_UNKNOWN_SOURCE)) != 0) {
    trace_free(t);
    return NULL;
  }
  return t;
}

void trace_free(Trace *t)
{
  if (!t) return;
  free(t->draws);
  for (int i = 0; i < t->nsources; i++) free(t->sources[i]);
  free(t->sources);
  free(t->source_slots);
  free(t->before_color);
  free(t->before_stencil);
  free(t->after);
  free(t);
}

void trace_reset(Trace *t)
{
  t->count = 0;
  t->truncated = 0;
  t->nclears = 0;
  t->clears_truncated = 0;
}

TraceClear *trace_clear(Trace *t, GLbitfield bits)
{
  if (t->nclears == TRACE_MAX_CLEARS) {
    t->clears_truncated = 1;
    return NULL;
  }
  TraceClear *c = &t->clears[t->nclears++];
  memset(c, 0, sizeof *c);
  c->bits = bits;
  c->draws_before = t->count;
  glGetBooleanv(GL_COLOR_WRITEMASK, c->color_writemask);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &c->depth_writemask);
  GLdouble mask;  /* unsigned: see trace_snapshot */
  glGetDoublev(GL_STENCIL_WRITEMASK, &mask);
  c->stencil_writemask = (GLint)(GLuint)mask;
  return c;
}

static size_t name_hash(const char *name)
{
  uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char *p = (const unsigned char *)name; *p; p++) {
    h ^= *p;
    h *= 0x100000001b3ull;
  }
  return (size_t)h;
}

/* Twice the names, so probes stay short. */
static int grow_slots(Trace *t)
{
  size_t n = t->nslots ? t->nslots * 2 : 64;
  int *slots = calloc(n, sizeof *slots);
  if (!slots) return -1;
  for (int i = 0; i < t->nsources; i++) {
    size_t k = name_hash(t->sources[i]) & (n - 1);
    while (slots[k]) k = (k + 1) & (n - 1);
    slots[k] = i + 1;
  }
  free(t->source_slots);
  t->source_slots = slots;
  t->nslots = n;
  return 0;
}

/* The slot that holds name, or the empty one where it would go. */
static size_t find_slot(const Trace *t, const char *name)
{
  size_t k = name_hash(name) & (t->nslots - 1);
  while (t->source_slots[k] && strcmp(t->sources[t->source_slots[k] - 1], name) != 0)
    k = (k + 1) & (t->nslots - 1);
  return k;
}

/* Adds the first len bytes of name (the caller has cut it); -1 when out of memory. */
static int add_source(Trace *t, const char *name, size_t len)
{
  if ((size_t)(t->nsources + 1) * 2 > t->nslots && grow_slots(t) != 0) return -1;
  if (t->nsources == t->cap_sources) {
    int cap = t->cap_sources ? t->cap_sources * 2 : 16;
    char **grown = realloc(t->sources, (size_t)cap * sizeof *grown);
    if (!grown) return -1;
    t->sources = grown;
    t->cap_sources = cap;
  }
  char *copy = malloc(len + 1);
  if (!copy) return -1;
  memcpy(copy, name, len);
  copy[len] = '\0';
  size_t k = find_slot(t, copy);
  t->sources[t->nsources] = copy;
  t->source_slots[k] = ++t->nsources;
  t->source_bytes += len + 1;
  return 0;
}

int trace_source(Trace *t, const char *source)
{
  char cut[TRACE_SOURCE_CHARS + 1];
  size_t len = strlen(source);
  if (len > TRACE_SOURCE_CHARS) {
    snprintf(cut, sizeof cut, "%.*s...", TRACE_SOURCE_CHARS - 3, source);
    source = cut;
    len = strlen(cut);
  }
  size_t k = find_slot(t, source);
  if (t->source_slots[k]) return t->source_slots[k] - 1;
  if (t->source_bytes + len + 1 > TRACE_SOURCE_BYTES || add_source(t, source, len) != 0) return 0;
  return t->nsources - 1;
}

/* Whether a draw in the current state can write the colour buffer: not
 * with every channel masked off. */
static int color_writable(void)
{
  GLboolean m[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  glGetBooleanv(GL_COLOR_WRITEMASK, m);
  return m[0] || m[1] || m[2] || m[3];
}

/* Whether it can write the stencil buffer: only with the test on, a write
 * mask, and an operation other than GL_KEEP, on either face. */
static int stencil_writable(void)
{
  if (!glIsEnabled(GL_STENCIL_TEST)) return 0;
  static const GLenum faces[2][4] = {
    {GL_STENCIL_WRITEMASK, GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS},
    {GL_STENCIL_BACK_WRITEMASK, GL_STENCIL_BACK_FAIL, GL_STENCIL_BACK_PASS_DEPTH_FAIL, GL_STENCIL_BACK_PASS_DEPTH_PASS},
  };
  for (int f = 0; f < 2; f++) {
    GLint v[4] = {~0, GL_INVERT, GL_INVERT, GL_INVERT};  /* unread: assume it writes */
    for (int i = 0; i < 4; i++) glGetIntegerv(faces[f][i], &v[i]);
    if (v[0] != 0 && (v[1] != GL_KEEP || v[2] != GL_KEEP || v[3] != GL_KEEP)) return 1;
  }
  return 0;
}

/* Reading a buffer back stalls llvmpipe and copies it: four reads a draw
 * were most of a traced frame. A buffer the draw cannot change is not read;
 * its count is exactly 0. */
void trace_before_draw(Trace *t, int state_fixed)
{
  t->vertices = 0;
  t->read_color = !state_fixed || color_writable();
  t->read_stencil = t->has_stencil && (!state_fixed || stencil_writable());
  if (t->read_color) pixel_host_read(0, 0, t->width, t->height, GL_RGBA, GL_UNSIGNED_BYTE, t->before_color);
  if (t->read_stencil)
    pixel_host_read(0, 0, t->width, t->height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, t->before_stencil);
}

static long count_changed(Trace *t, GLenum format, int channels, const unsigned char *before)
{
  size_t n = (size_t)t->width * (size_t)t->height * (size_t)channels;
  unsigned char *now = t->after;
  pixel_host_read(0, 0, t->width, t->height, format, GL_UNSIGNED_BYTE, now);
  long changed = 0;
  for (size_t i = 0; i < n; i += (size_t)channels)
    if (memcmp(now + i, before + i, (size_t)channels) != 0) changed++;
  return changed;
}

/* The unit made active by the caller: which target it samples, and that
 * texture's state. Level sizes of a cube map are read from one face. */
static void snapshot_unit(TraceUnit *u)
{
  static const struct { GLenum target, binding, level; } targets[] = {
    {GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BINDING_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X},
    {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D, GL_TEXTURE_3D},
    {GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D, GL_TEXTURE_2D},
    {GL_TEXTURE_1D, GL_TEXTURE_BINDING_1D, GL_TEXTURE_1D},
  };
  for (size_t i = 0; i < sizeof targets / sizeof targets[0]; i++) {
    if (!glIsEnabled(targets[i].target)) continue;
    GLenum target = targets[i].target, level = targets[i].level;
    u->target = target;
    glGetIntegerv(targets[i].binding, &u->binding);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &u->env_mode);
    glGetTexParameteriv(target, GL_TEXTURE_MIN_FILTER, &u->min_filter);
    glGetTexParameteriv(target, GL_TEXTURE_MAG_FILTER, &u->mag_filter);
    glGetTexParameteriv(target, GL_TEXTURE_WRAP_S, &u->wrap_s);
    glGetTexParameteriv(target, GL_TEXTURE_WRAP_T, &u->wrap_t);
    glGetTexLevelParameteriv(level, 0, GL_TEXTURE_WIDTH, &u->width);
    glGetTexLevelParameteriv(level, 0, GL_TEXTURE_HEIGHT, &u->height);
    GLint level1 = 0;
    glGetTexLevelParameteriv(level, 1, GL_TEXTURE_WIDTH, &level1);
    u->mipmapped = level1 > 0;
    return;
  }
}

void trace_snapshot(TraceState *s)
{
  s->stencil_test = glIsEnabled(GL_STENCIL_TEST);
  s->depth_test = glIsEnabled(GL_DEPTH_TEST);
  s->cull_face = glIsEnabled(GL_CULL_FACE);
  s->blend = glIsEnabled(GL_BLEND);
  s->lighting = glIsEnabled(GL_LIGHTING);
  glGetIntegerv(GL_STENCIL_FUNC, &s->stencil_func);
  glGetIntegerv(GL_STENCIL_REF, &s->stencil_ref);
  /* Masks are unsigned: glGetIntegerv would clamp 0xFFFFFFFF (GL's
   * default) to INT_MAX, a double holds it exactly. */
  GLdouble mask;
  glGetDoublev(GL_STENCIL_VALUE_MASK, &mask);
  s->stencil_value_mask = (GLint)(GLuint)mask;
  glGetDoublev(GL_STENCIL_WRITEMASK, &mask);
  s->stencil_writemask = (GLint)(GLuint)mask;
  glGetIntegerv(GL_STENCIL_FAIL, &s->stencil_fail);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &s->stencil_pass_depth_fail);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &s->stencil_pass_depth_pass);
  glGetBooleanv(GL_COLOR_WRITEMASK, s->color_writemask);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &s->depth_writemask);
  glGetIntegerv(GL_DEPTH_FUNC, &s->depth_func);
  glGetIntegerv(GL_CULL_FACE_MODE, &s->cull_face_mode);
  glGetIntegerv(GL_FRONT_FACE, &s->front_face);
  glGetIntegerv(GL_BLEND_SRC, &s->blend_src);
  glGetIntegerv(GL_BLEND_DST, &s->blend_dst);
  glGetIntegerv(GL_MATRIX_MODE, &s->matrix_mode);
  glGetFloatv(GL_CURRENT_COLOR, s->current_color);
  glGetFloatv(GL_MODELVIEW_MATRIX, s->modelview);
  glGetFloatv(GL_PROJECTION_MATRIX, s->projection);
  s->normalize = glIsEnabled(GL_NORMALIZE);
  s->rescale_normal = glIsEnabled(GL_RESCALE_NORMAL);
  s->color_material = glIsEnabled(GL_COLOR_MATERIAL);
  s->polygon_offset_fill = glIsEnabled(GL_POLYGON_OFFSET_FILL);
  s->texture_2d = glIsEnabled(GL_TEXTURE_2D);
  glGetIntegerv(GL_SHADE_MODEL, &s->shade_model);
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &s->polygon_offset_factor);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &s->polygon_offset_units);
  for (int i = 0; i < 8; i++) {
    s->light_enabled[i] = glIsEnabled((GLenum)(GL_LIGHT0 + i));
    glGetLightfv((GLenum)(GL_LIGHT0 + i), GL_POSITION, s->light_position[i]);
  }
  /* Texture unit 0 is the one a fixed-function lab samples; the unit the
   * script left active is put back. */
  GLint active = GL_TEXTURE0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  if (active != GL_TEXTURE0) glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &s->texture_binding);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &s->min_filter);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &s->mag_filter);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &s->wrap_s);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &s->wrap_t);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &s->texture_width);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &s->texture_height);
  GLint level1 = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &level1);
  s->mipmapped = level1 > 0;
  GLint units = 1;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  if (units > TRACE_MAX_TEXTURE_UNITS) units = TRACE_MAX_TEXTURE_UNITS;
  if (units < 1) units = 1;
  s->texture_units = units;
  for (int i = 0; i < units; i++) {
    if (i > 0) glActiveTexture((GLenum)(GL_TEXTURE0 + i));
    snapshot_unit(&s->unit[i]);
  }
  if (active != GL_TEXTURE0 + units - 1) glActiveTexture((GLenum)active);
  s->fog = glIsEnabled(GL_FOG);
  glGetIntegerv(GL_FOG_MODE, &s->fog_mode);
  glGetFloatv(GL_FOG_DENSITY, &s->fog_density);
  glGetFloatv(GL_FOG_START, &s->fog_start);
  glGetFloatv(GL_FOG_END, &s->fog_end);
  glGetFloatv(GL_FOG_COLOR, s->fog_color);
  GLint planes = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
  if (planes > TRACE_MAX_CLIP_PLANES) planes = TRACE_MAX_CLIP_PLANES;
  if (planes < 0) planes = 0;
  s->max_clip_planes = planes;
  for (int i = 0; i < planes; i++) {
    s->clip_plane_enabled[i] = glIsEnabled((GLenum)(GL_CLIP_PLANE0 + i));
    /* Only enabled planes are read: an off plane's equation draws nothing. */
    if (s->clip_plane_enabled[i]) glGetClipPlane((GLenum)(GL_CLIP_PLANE0 + i), s->clip_plane[i]);
  }
  s->line_stipple = glIsEnabled(GL_LINE_STIPPLE);
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &s->line_stipple_pattern);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &s->line_stipple_repeat);
  s->polygon_stipple = glIsEnabled(GL_POLYGON_STIPPLE);
  s->point_smooth = glIsEnabled(GL_POINT_SMOOTH);
  s->line_smooth = glIsEnabled(GL_LINE_SMOOTH);
  glGetFloatv(GL_POINT_SIZE, &s->point_size);
  glGetFloatv(GL_LINE_WIDTH, &s->line_width);
  glGetIntegerv(GL_RENDER_MODE, &s->render_mode);
}

TraceDraw *trace_after_draw(Trace *t)
{
  if (t->count == TRACE_MAX_DRAWS) {
    t->truncated = 1;
    return NULL;
  }
  if (t->count == t->cap) {
    size_t cap = t->cap ? t->cap * 2 : 64;
    TraceDraw *d = realloc(t->draws, cap * sizeof *d);
    if (!d) {
      t->truncated = 1;
      return NULL;
    }
    t->draws = d;
    t->cap = cap;
  }
  TraceDraw *d = &t->draws[t->count++];
  memset(d, 0, sizeof *d);
  trace_snapshot(&d->state);
  d->changed_color = t->read_color ? count_changed(t, GL_RGBA, 4, t->before_color) : 0;
  d->changed_stencil = t->read_stencil ? count_changed(t, GL_STENCIL_INDEX, 1, t->before_stencil) : 0;
  d->vertices = t->vertices;
  for (int i = 0; i < 3 && t->vertices > 0; i++) {
    d->bounds[i] = (float)t->lo[i];
    d->bounds[i + 3] = (float)t->hi[i];
  }
  return d;
}

double trace_det3(const GLfloat m[16])
{
  return (double)m[0] * ((double)m[5] * m[10] - (double)m[9] * m[6])
       - (double)m[4] * ((double)m[1] * m[10] - (double)m[9] * m[2])
       + (double)m[8] * ((double)m[1] * m[6] - (double)m[5] * m[2]);
}
