/* Display-list accounting (list_book.h). */
#include "list_book.h"
#include "list_graph.h"

#include <stdlib.h>

void list_charge(lua_State *L, BindState *B, long n)
{
  if (B->list_items + B->compiling_items + n > MAX_LIST_ITEMS)
    luaL_error(L, "display list %d is full: the scene's lists hold %d calls and vertices, the most glsandbox "
               "keeps (GL stores them outside the script's memory budget). Compile geometry once, in init(), "
               "and free lists no longer called with glDeleteLists", (int)B->list_name, MAX_LIST_ITEMS);
  B->compiling_items += n;
}

/* What a list holds is known when it ends: its items replace the name's old
 * ones, and so do the lists it calls. */
void list_close(BindState *B)
{
  glEndList();
  B->in_list = 0;
  int *held = &B->items_of_list[B->list_name];
  B->list_items += B->compiling_items - *held;
  *held = (int)B->compiling_items;
  B->compiling_items = 0;
  list_graph_close(B->list_graph);
}

void list_book_free(BindState *B)
{
  free(B->items_of_list);
  B->items_of_list = NULL;
  list_graph_free(B->list_graph);
  B->list_graph = NULL;
}
