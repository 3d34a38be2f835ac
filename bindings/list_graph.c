#include "list_graph.h"

#include <stdlib.h>
#include <string.h>

typedef struct {
  GLuint *callees;          /* each name once */
  unsigned ncallees, cap;
  /* Stamps, so a walk or a verdict is reset by one increment rather than
   * a pass over every name. */
  unsigned safe_at;         /* == safe_stamp: every list it reaches exists */
  unsigned clear_at;        /* == open_stamp: it doesn't reach the open list */
  unsigned seen_at;         /* == query_stamp: visited by this walk */
  unsigned pending_at;      /* == open_stamp: the open list already calls it */
  GLuint parent;            /* the name this walk reached it from */
} ListNode;

struct ListGraph {
  ListNode *nodes;          /* max_name + 1 */
  GLuint max_name;
  GLuint open;              /* 0: no list is being compiled */
  int open_existed;         /* it was a list at glNewList, so others may reach it */
  GLuint *pending;          /* the open list's calls so far */
  unsigned npending, cap_pending;
  /* Deleting a list may make the lists that reach it unsafe: safe_stamp
   * moves on. A new glNewList changes what "the open list" is: open_stamp. */
  unsigned safe_stamp, open_stamp, query_stamp;
  GLuint *stack, *visited;  /* max_name + 1 each, for the walks */
  size_t nvisited;
};

ListGraph *list_graph_new(GLuint max_name)
{
  ListGraph *g = calloc(1, sizeof *g);
  if (!g) return NULL;
  g->max_name = max_name;
  g->nodes = calloc((size_t)max_name + 1, sizeof *g->nodes);
  g->stack = malloc(((size_t)max_name + 1) * sizeof *g->stack);
  g->visited = malloc(((size_t)max_name + 1) * sizeof *g->visited);
  if (!g->nodes || !g->stack || !g->visited) {
    list_graph_free(g);
    return NULL;
  }
  g->safe_stamp = g->open_stamp = g->query_stamp = 1;
  return g;
}

void list_graph_free(ListGraph *g)
{
  if (!g) return;
  for (size_t i = 0; g->nodes && i <= g->max_name; i++) free(g->nodes[i].callees);
  free(g->nodes);
  free(g->pending);
  free(g->stack);
  free(g->visited);
  free(g);
}

/* A stamp that wraps to 0 would match every node's initial 0: start the
 * field over instead. */
static unsigned next_stamp(ListGraph *g, unsigned *stamp, size_t field)
{
  if (++*stamp == 0) {
    for (size_t i = 0; i <= g->max_name; i++) *(unsigned *)((char *)&g->nodes[i] + field) = 0;
    *stamp = 1;
  }
  return *stamp;
}

void list_graph_open(ListGraph *g, GLuint name)
{
  g->open = name;
  g->open_existed = glIsList(name);
  g->npending = 0;
  next_stamp(g, &g->open_stamp, offsetof(ListNode, clear_at));
  /* pending_at shares open_stamp; both fields restart together on a wrap. */
  if (g->open_stamp == 1)
    for (size_t i = 0; i <= g->max_name; i++) g->nodes[i].pending_at = 0;
}

static void refuse(ListGraph *g, ListCallVerdict verdict, GLuint callee, GLuint at, ListCallCheck *out)
{
  out->verdict = verdict;
  out->caller = at == callee ? 0 : g->nodes[at].parent;
  int length = 1;
  for (GLuint n = at; n != callee; n = g->nodes[n].parent) length++;
  int shown = length <= LIST_PATH_SHOWN + 1 ? length : LIST_PATH_SHOWN + 1;
  out->npath = shown;
  out->elided = length - shown;
  GLuint n = at;
  for (int i = length - 1; i >= 0; i--, n = g->nodes[n].parent) {
    if (i == length - 1) out->path[shown - 1] = n;
    else if (i < shown - 1) out->path[i] = n;
    if (n == callee) break;
  }
}

/* Walks from the callee; a name already known safe (and, when the open list
 * existed before, known not to reach it) is not walked again. */
void list_graph_check_call(ListGraph *g, GLuint callee, ListCallCheck *out)
{
  memset(out, 0, sizeof *out);
  out->verdict = LIST_CALL_OK;
  if (!g->open) return;
  if (callee == g->open) {
    refuse(g, LIST_CALL_SELF, callee, callee, out);
    return;
  }
  if (callee == 0 || callee > g->max_name) {
    refuse(g, LIST_CALL_MISSING, callee, callee, out);
    return;
  }
  unsigned query = next_stamp(g, &g->query_stamp, offsetof(ListNode, seen_at));
  size_t sp = 0;
  g->nvisited = 0;
  g->stack[sp++] = callee;
  g->nodes[callee].seen_at = query;
  g->nodes[callee].parent = callee;
  while (sp > 0) {
    GLuint m = g->stack[--sp];
    ListNode *node = &g->nodes[m];
    if (m == g->open) {
      refuse(g, LIST_CALL_REACHES_OPEN, callee, m, out);
      return;
    }
    if (!glIsList(m)) {
      refuse(g, LIST_CALL_MISSING, callee, m, out);
      return;
    }
    g->visited[g->nvisited++] = m;
    int known_safe = node->safe_at == g->safe_stamp;
    int known_clear = !g->open_existed || node->clear_at == g->open_stamp;
    if (known_safe && known_clear) continue;
    for (unsigned i = 0; i < node->ncallees; i++) {
      GLuint c = node->callees[i];
      if (g->nodes[c].seen_at == query) continue;
      g->nodes[c].seen_at = query;
      g->nodes[c].parent = m;
      g->stack[sp++] = c;
    }
  }
  for (size_t i = 0; i < g->nvisited; i++) {
    ListNode *node = &g->nodes[g->visited[i]];
    node->safe_at = g->safe_stamp;
    if (g->open_existed) node->clear_at = g->open_stamp;
  }
}

int list_graph_add_call(ListGraph *g, GLuint callee)
{
  if (!g->open || callee == 0 || callee > g->max_name) return 0;
  ListNode *node = &g->nodes[callee];
  if (node->pending_at == g->open_stamp) return 0;
  if (g->npending == g->cap_pending) {
    unsigned cap = g->cap_pending ? g->cap_pending * 2 : 8;
    GLuint *grown = realloc(g->pending, cap * sizeof *grown);
    if (!grown) return -1;
    g->pending = grown;
    g->cap_pending = cap;
  }
  g->pending[g->npending++] = callee;
  node->pending_at = g->open_stamp;
  return 0;
}

void list_graph_close(ListGraph *g)
{
  if (!g->open) return;
  ListNode *node = &g->nodes[g->open];
  free(node->callees);
  node->callees = g->pending;
  node->ncallees = g->npending;
  node->cap = g->cap_pending;
  g->pending = NULL;
  g->npending = g->cap_pending = 0;
  g->open = 0;
  /* Every call it now holds was checked safe, and nothing it reaches was
   * deleted since (that is refused), so no verdict changes. */
}

GLuint list_graph_open_reaches(ListGraph *g, GLuint first, GLuint range)
{
  if (!g->open || g->npending == 0 || range == 0) return 0;
  unsigned query = next_stamp(g, &g->query_stamp, offsetof(ListNode, seen_at));
  size_t sp = 0;
  for (unsigned i = 0; i < g->npending; i++) {
    g->stack[sp++] = g->pending[i];
    g->nodes[g->pending[i]].seen_at = query;
  }
  while (sp > 0) {
    GLuint m = g->stack[--sp];
    if (m >= first && m - first < range) return m;
    ListNode *node = &g->nodes[m];
    for (unsigned i = 0; i < node->ncallees; i++) {
      GLuint c = node->callees[i];
      if (g->nodes[c].seen_at == query) continue;
      g->nodes[c].seen_at = query;
      g->stack[sp++] = c;
    }
  }
  return 0;
}

void list_graph_forget(ListGraph *g, GLuint first, GLuint range)
{
  for (GLuint n = first == 0 ? 1 : first; n <= g->max_name && n - first < range; n++) {
    free(g->nodes[n].callees);
    g->nodes[n].callees = NULL;
    g->nodes[n].ncallees = g->nodes[n].cap = 0;
  }
  next_stamp(g, &g->safe_stamp, offsetof(ListNode, safe_at));
}
