/* What glRenderMode returned each time a scene left GL_SELECT: the hit
 * count and the hit records, as a C program reads them from its array.
 * gs.render hands them on (extras.selections), so a grading spec can judge
 * a pick by its records and not only by the picture it leads to. */
#ifndef GLSANDBOX_SELECTION_LOG_H
#define GLSANDBOX_SELECTION_LOG_H

#include <GL/gl.h>

/* A pick per click is the use; a script selecting every frame keeps its
 * first ones and the count of the rest. */
#define MAX_SELECTIONS 16
#define SELECTION_WORDS 256

typedef struct {
  int hits;                        /* glRenderMode's answer: -1 on overflow */
  int nwords;                      /* words kept of the records */
  int cut;                         /* records past SELECTION_WORDS were left out */
  GLuint words[SELECTION_WORDS];   /* {names, zmin, zmax, name..., names, ...} */
  char source[256];
  int line;                        /* the glRenderMode call */
  /* The projection and viewport of the first draw in GL_SELECT (a pick
   * matrix times the scene's projection, when it is right), so a spec can
   * tell a pick matrix thrown away from one around the wrong point. */
  int drew;
  GLdouble projection[16];
  GLint viewport[4];
} Selection;

typedef struct {
  Selection item[MAX_SELECTIONS];
  int count;                       /* kept */
  int dropped;                     /* left GL_SELECT again past MAX_SELECTIONS */
  /* Since entering GL_SELECT: waiting for its first draw, then what it drew with. */
  int awaiting_draw;
  int drew;
  GLdouble projection[16];
  GLint viewport[4];
} SelectionLog;

/* The first draw since entering GL_SELECT: its projection and viewport. */
static inline void selection_note_draw(SelectionLog *log)
{
  if (!log->awaiting_draw) return;
  log->awaiting_draw = 0;
  log->drew = 1;
  glGetDoublev(GL_PROJECTION_MATRIX, log->projection);
  glGetIntegerv(GL_VIEWPORT, log->viewport);
}

#endif
