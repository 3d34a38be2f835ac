/* Which display lists call which, so a list being compiled never holds a
 * call that makes Mesa 22.3.6 fault in glEndList.
 *
 * Mesa faults there when the open list reaches (through its glCallList
 * calls, at any depth) a name that is not a list, and also holds a
 * glBegin/glEnd in which a colour, normal or texture coordinate first
 * comes after a vertex (tests/repro/mesa_list_crash.c shows it in plain C).
 * The bindings refuse the first ingredient, which is a mistake on its own:
 * a glCallList, while compiling, of a list that doesn't exist, is the list
 * being compiled, reaches it, or reaches a list that was deleted; and a
 * glDeleteLists, while compiling, of a list the open list reaches.
 *
 * Names are 1..MAX_LIST_NAME. The graph is the lists' own calls as
 * compiled; whether a name is a list is asked of GL when needed. It costs
 * about 3 MiB per scene from the first glNewList (a node per name, so no
 * walk allocates), plus 4 bytes per distinct call a list holds, which
 * MAX_LIST_ITEMS bounds. A walk visits each name at most once. */
#ifndef GLSANDBOX_LIST_GRAPH_H
#define GLSANDBOX_LIST_GRAPH_H

#include <GL/gl.h>
#include <stddef.h>

typedef struct ListGraph ListGraph;

typedef enum {
  LIST_CALL_OK,
  LIST_CALL_SELF,         /* the list being compiled */
  LIST_CALL_MISSING,      /* the callee, or a list it reaches, is not a list */
  LIST_CALL_REACHES_OPEN  /* the callee reaches the list being compiled */
} ListCallVerdict;

/* Why a call was refused: the path from the callee to the offending name
 * (path[0] is the callee, path[npath - 1] the missing or open list; only
 * the first LIST_PATH_SHOWN names and the last are kept). */
#define LIST_PATH_SHOWN 4
typedef struct {
  ListCallVerdict verdict;
  GLuint path[LIST_PATH_SHOWN + 1];
  int npath;
  int elided;             /* names left out between path[npath - 2] and the last */
  GLuint caller;          /* the list that calls the last one (0 when it is the callee) */
} ListCallCheck;

/* max_name: the highest name (MAX_LIST_NAME). NULL when out of memory. */
ListGraph *list_graph_new(GLuint max_name);
void list_graph_free(ListGraph *g);

/* glNewList(name): the calls compiled from now on are name's. */
void list_graph_open(ListGraph *g, GLuint name);
/* Whether the open list may call callee (names above max_name are never lists). */
void list_graph_check_call(ListGraph *g, GLuint callee, ListCallCheck *out);
/* Records a call the open list holds; -1 when out of memory. */
int list_graph_add_call(ListGraph *g, GLuint callee);
/* glEndList: the open list's calls replace what the name called before. */
void list_graph_close(ListGraph *g);
/* A name the open list reaches through its calls so far, in first..first+range-1,
 * or 0 if there is none (or no list is open). */
GLuint list_graph_open_reaches(ListGraph *g, GLuint first, GLuint range);
/* glDeleteLists: the names hold no calls any more. */
void list_graph_forget(ListGraph *g, GLuint first, GLuint range);

#endif
