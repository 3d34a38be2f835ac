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
} Selection;

typedef struct {
  Selection item[MAX_SELECTIONS];
  int count;                       /* kept */
  int dropped;                     /* left GL_SELECT again past MAX_SELECTIONS */
} SelectionLog;

#endif
