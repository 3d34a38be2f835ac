/* The per-draw GL state trace: for every draw of the traced frame, where it
 * was issued, the state in force and how many pixels it changed. Recorded in
 * C so it survives the scene's Lua state and costs nothing when off. */
#ifndef GLSANDBOX_TRACE_H
#define GLSANDBOX_TRACE_H

#include <GL/gl.h>
#include <stddef.h>

#define TRACE_MAX_LINES 8       /* call chain kept per draw, innermost first */
#define TRACE_MAX_DRAWS 20000   /* past this the trace is marked truncated */
/* A draw's source is its chunk name, which a load() can make of any
 * length: names are kept to TRACE_SOURCE_CHARS (cut ones end in "..."), and
 * all of them to TRACE_SOURCE_BYTES, past which a new one is source 0. */
#define TRACE_SOURCE_CHARS 1024
#define TRACE_SOURCE_BYTES (4u << 20)
#define TRACE_UNKNOWN_SOURCE "?"
/* GL 1.x guarantees 6 clip planes; Mesa has 8. More are not traced. */
#define TRACE_MAX_CLIP_PLANES 8
/* Fixed-function texture units traced (Mesa has 8). */
#define TRACE_MAX_TEXTURE_UNITS 8

/* One texture unit with a target enabled: the target GL samples (cube map
 * over 3D over 2D over 1D), its bound texture and how that samples, and
 * the unit's environment mode. target is 0 for a unit with none enabled. */
typedef struct {
  GLenum target;
  GLint binding, env_mode, min_filter, mag_filter, wrap_s, wrap_t;
  GLint width, height, mipmapped;
} TraceUnit;

typedef struct {
  GLboolean stencil_test, depth_test, cull_face, blend, lighting;
  GLint stencil_func, stencil_ref, stencil_value_mask, stencil_writemask;
  GLint stencil_fail, stencil_pass_depth_fail, stencil_pass_depth_pass;
  GLboolean color_writemask[4], depth_writemask;
  GLint depth_func, cull_face_mode, front_face, blend_src, blend_dst;
  GLint matrix_mode;
  GLfloat current_color[4];
  GLfloat modelview[16], projection[16];
  /* Lighting, shading and polygon offset, for the labs that teach them.
   * Light positions are in eye coordinates, as GL keeps them. */
  GLboolean normalize, rescale_normal, color_material, polygon_offset_fill, texture_2d;
  GLint shade_model;
  GLfloat polygon_offset_factor, polygon_offset_units;
  GLboolean light_enabled[8];
  GLfloat light_position[8][4];
  /* The 2D texture bound on unit 0, and how it samples: filters, wraps,
   * its level 0 size and whether it has a level 1 (mipmaps). */
  GLint texture_binding, min_filter, mag_filter, wrap_s, wrap_t;
  GLint texture_width, texture_height, mipmapped;
  /* Fog, clip planes (equations in eye coordinates, as GL keeps them; zero
   * for planes off), stipple, point and line rasterization, render mode. */
  GLboolean fog;
  GLint fog_mode;
  GLfloat fog_density, fog_start, fog_end, fog_color[4];
  GLboolean clip_plane_enabled[TRACE_MAX_CLIP_PLANES];
  GLdouble clip_plane[TRACE_MAX_CLIP_PLANES][4];
  GLint max_clip_planes;
  GLboolean line_stipple, polygon_stipple, point_smooth, line_smooth;
  GLint line_stipple_pattern, line_stipple_repeat;
  GLfloat point_size, line_width;
  GLint render_mode;
  GLint texture_units;      /* units traced: GL_MAX_TEXTURE_UNITS, at most TRACE_MAX_TEXTURE_UNITS */
  TraceUnit unit[TRACE_MAX_TEXTURE_UNITS];
} TraceState;

typedef struct {
  int source;               /* index into Trace.sources; 0 is TRACE_UNKNOWN_SOURCE */
  int lines[TRACE_MAX_LINES];
  int nlines;
  char call[24];            /* "glBegin(GL_QUADS)" is cut to the call name */
  GLenum primitive;         /* for glBegin draws, else 0 */
  TraceState state;
  long changed_color, changed_stencil;
  /* Object-space box of the glVertex calls of this draw (min xyz, max xyz),
   * valid when vertices > 0; display lists and shapes don't feed it. */
  float bounds[6];
  long vertices;
} TraceDraw;

/* A glClear of the traced frame: which buffers it asked for and the write
 * masks in force, which decide what it really clears (glClear honours
 * glColorMask, glDepthMask and glStencilMask). */
#define TRACE_MAX_CLEARS 16
typedef struct {
  int source;
  int lines[TRACE_MAX_LINES];
  int nlines;
  GLbitfield bits;
  GLboolean color_writemask[4], depth_writemask;
  GLint stencil_writemask;
  size_t draws_before;      /* how many draws of the frame came first */
} TraceClear;

typedef struct Trace {
  TraceDraw *draws;
  size_t count, cap;
  int truncated;
  TraceClear clears[TRACE_MAX_CLEARS];
  int nclears, clears_truncated;
  /* Every source named by a draw, as many as there are; sources[0] is
   * TRACE_UNKNOWN_SOURCE, for a draw with no script line or a name past
   * TRACE_SOURCE_BYTES. Found through a hash of the names. */
  char **sources;
  int nsources, cap_sources;
  int *source_slots;        /* index + 1 into sources, 0 empty; nslots a power of two */
  size_t nslots, source_bytes;
  /* Pixels before the current draw, for the change counts, and room for
   * them after it. A buffer the draw cannot write (trace_before_draw) is
   * not read at all: its count is 0. */
  unsigned char *before_color, *before_stencil, *after;
  int width, height, has_stencil;
  int read_color, read_stencil;
  /* The box of the draw in progress, fed by trace_vertex. */
  double lo[3], hi[3];
  long vertices;
} Trace;

Trace *trace_new(int width, int height, int has_stencil);
void trace_free(Trace *t);
void trace_reset(Trace *t);           /* start of a traced frame */
/* The index of source in t->sources, added if new (0 when it can't be). */
int trace_source(Trace *t, const char *source);
/* Reads the buffers the draw about to run can change, judged from the GL
 * state in force (write masks, stencil test and ops); state_fixed is 0 for
 * a draw that can change that state itself (a display list). */
void trace_before_draw(Trace *t, int state_fixed);
/* Appends a draw with the state in force now; returns NULL when full. */
TraceDraw *trace_after_draw(Trace *t);
/* Appends a glClear of bits with the write masks in force now; returns
 * NULL when TRACE_MAX_CLEARS are recorded. */
TraceClear *trace_clear(Trace *t, GLbitfield bits);
void trace_snapshot(TraceState *s);
double trace_det3(const GLfloat m[16]);

/* A vertex of the draw in progress (the glVertex bindings call it only
 * while a trace is recorded). A w of 0 is a point at infinity: no box. */
static inline void trace_vertex(Trace *t, double x, double y, double z, double w)
{
  if (w != 1.0) {
    if (w == 0.0) return;
    x /= w;
    y /= w;
    z /= w;
  }
  const double v[3] = {x, y, z};
  for (int i = 0; i < 3; i++) {
    if (t->vertices == 0 || v[i] < t->lo[i]) t->lo[i] = v[i];
    if (t->vertices == 0 || v[i] > t->hi[i]) t->hi[i] = v[i];
  }
  t->vertices++;
}

#endif
