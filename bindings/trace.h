/* The per-draw GL state trace: for every draw of the traced frame, where it
 * was issued, the state in force and how many pixels it changed. Recorded in
 * C so it survives the scene's Lua state and costs nothing when off. */
#ifndef GLSANDBOX_TRACE_H
#define GLSANDBOX_TRACE_H

#include <GL/gl.h>
#include <stddef.h>

#define TRACE_MAX_LINES 8       /* call chain kept per draw, innermost first */
#define TRACE_MAX_DRAWS 20000   /* past this the trace is marked truncated */
#define TRACE_MAX_SOURCES 32

typedef struct {
  GLboolean stencil_test, depth_test, cull_face, blend, lighting;
  GLint stencil_func, stencil_ref, stencil_value_mask, stencil_writemask;
  GLint stencil_fail, stencil_pass_depth_fail, stencil_pass_depth_pass;
  GLboolean color_writemask[4], depth_writemask;
  GLint depth_func, cull_face_mode, front_face, blend_src, blend_dst;
  GLfloat current_color[4];
  GLfloat modelview[16], projection[16];
} TraceState;

typedef struct {
  int source;               /* index into Trace.sources */
  int lines[TRACE_MAX_LINES];
  int nlines;
  char call[24];            /* "glBegin(GL_QUADS)" is cut to the call name */
  GLenum primitive;         /* for glBegin draws, else 0 */
  TraceState state;
  long changed_color, changed_stencil;
} TraceDraw;

typedef struct Trace {
  TraceDraw *draws;
  size_t count, cap;
  int truncated;
  char *sources[TRACE_MAX_SOURCES];
  int nsources;
  /* Pixels before the current draw, for the change counts. */
  unsigned char *before_color, *before_stencil;
  int width, height, has_stencil;
} Trace;

Trace *trace_new(int width, int height, int has_stencil);
void trace_free(Trace *t);
void trace_reset(Trace *t);           /* start of a traced frame */
int trace_source(Trace *t, const char *source);
void trace_before_draw(Trace *t);     /* reads the buffers */
/* Appends a draw with the state in force now; returns NULL when full. */
TraceDraw *trace_after_draw(Trace *t);
void trace_snapshot(TraceState *s);
double trace_det3(const GLfloat m[16]);

#endif
