/* Display lists: glGenLists, glNewList/glEndList, glCallList, glDeleteLists,
 * glIsList, what the lists hold against MAX_LIST_ITEMS, and the calls a list
 * being compiled may make (list_graph.h says why some are refused).
 *
 * GL_COMPILE_AND_EXECUTE is compiled as GL_COMPILE and the list called at
 * glEndList: the same pixels, without the GL_INVALID_OPERATION Mesa 22.3.6
 * sets on such a list when a colour, normal or texture coordinate first
 * comes after a vertex. Inside the list every call is only recorded, as in
 * GL_COMPILE: its draws happen, and are counted, at the glEndList. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "list_graph.h"
#include "../core/gl_defaults.h"
#include "../core/sandbox.h"

#include <stdio.h>
#include <stdlib.h>

/* The first of range free names in 1..MAX_LIST_NAME, or 0: the search
 * Mesa makes when its quick answer doesn't fit. */
static GLuint lowest_free_names(GLsizei range)
{
  GLsizei run = 0;
  for (GLuint name = 1; name <= MAX_LIST_NAME; name++) {
    run = glIsList(name) ? 0 : run + 1;
    if (run == range) return name - (GLuint)range + 1;
  }
  return 0;
}

/* Mesa answers one past the highest name the context ever used, and a
 * context kept from an earlier scene remembers that scene's names too. The
 * answer is made here from this scene's names alone, so a kept context
 * gives what a fresh one would; the names are taken as Mesa takes them,
 * with empty lists. */
static int l_glGenLists(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glGenLists");
  check_nargs(L, 1, "glGenLists");
  GLsizei range = (GLsizei)check_range(L, 1, 1, MAX_LIST_NAME);
  GLuint first;
  if (B->in_list) {
    /* No glNewList while compiling: GL's own answer, which must still fit. */
    first = glGenLists(range);
    if (first != 0 && first + (GLuint)range - 1 > MAX_LIST_NAME) {
      glDeleteLists(first, range);
      first = 0;
    }
  } else {
    first = B->list_max + (GLuint)range <= MAX_LIST_NAME ? B->list_max + 1 : lowest_free_names(range);
    for (GLsizei i = 0; first != 0 && i < range; i++) {
      glNewList(first + (GLuint)i, GL_COMPILE);
      glEndList();
    }
  }
  gl_check(L, "glGenLists");
  if (first == 0)
    return luaL_error(L, "glGenLists: no %d consecutive list names are free in 1..%d, the names glsandbox "
                      "allows; delete lists no longer needed with glDeleteLists", (int)range, MAX_LIST_NAME);
  gl_defaults_note_lists(first, (unsigned)range);
  if (first + (GLuint)range - 1 > B->list_max) B->list_max = first + (GLuint)range - 1;
  lua_pushinteger(L, first);
  return 1;
}

static int l_glNewList(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glNewList");
  check_nargs(L, 2, "glNewList");
  GLuint list = (GLuint)check_range(L, 1, 1, MAX_LIST_NAME);
  GLenum mode = enum_check(L, 2, K_LIST_MODE);
  if (B->in_list) return luaL_error(L, "glNewList: a list is already being compiled; call glEndList first");
  if (B->in_begin) return luaL_error(L, "glNewList: not allowed between glBegin and glEnd");
  if (!B->items_of_list) B->items_of_list = calloc(MAX_LIST_NAME + 1, sizeof *B->items_of_list);
  if (!B->list_graph) B->list_graph = list_graph_new(MAX_LIST_NAME);
  if (!B->items_of_list || !B->list_graph) return luaL_error(L, "glNewList: out of memory");
  list_graph_open(B->list_graph, list);  /* before glNewList: it asks whether the name is a list yet */
  glNewList(list, GL_COMPILE);
  gl_check(L, "glNewList");
  gl_defaults_note_lists(list, 1);
  if (list > B->list_max) B->list_max = list;
  B->in_list = 1;
  B->list_mode = GL_COMPILE;
  B->list_execute = mode == GL_COMPILE_AND_EXECUTE;
  B->list_name = list;
  B->compiling_items = 0;
  caller_line(L, &B->list_pos);
  return 0;
}

/* The list just compiled, run where a GL_COMPILE_AND_EXECUTE list ends:
 * one draw, as a glCallList there would be. */
static void execute_closed_list(lua_State *L, BindState *B)
{
  if (!draw_begin_list(L)) return;
  sandbox_note_position(L);
  glCallList(B->list_name);
  gl_check(L, "glEndList");
  resync_matrix_state(L, B);
  draw_end(L, "glEndList");
}

static int l_glEndList(lua_State *L)
{
  BindState *B = bind_state(L);
  /* Not need_context: that charges the open list, and a full list must
   * still be closable. Without a context no list can be open. */
  if (!B->has_context) need_context(L, "glEndList");
  check_nargs(L, 0, "glEndList");
  if (!B->in_list) return luaL_error(L, "glEndList: no glNewList is open");
  if (B->in_begin) return luaL_error(L, "glEndList: the list's glBegin (line %d) has no glEnd", B->begin_pos.line);
  list_close(B);
  gl_check(L, "glEndList");
  if (B->list_execute) execute_closed_list(L, B);
  return 0;
}

/* "list 3 calls list 4, which calls list 2": the path a refused call takes. */
static void push_path(lua_State *L, const ListCallCheck *c)
{
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  lua_pushfstring(L, "list %d calls list %d", (int)c->path[0], (int)c->path[1]);
  luaL_addvalue(&b);
  for (int i = 2; i < c->npath; i++) {
    if (i == c->npath - 1 && c->elided) {
      lua_pushfstring(L, ", which reaches (through %d more) list %d", c->elided, (int)c->path[i]);
    } else {
      lua_pushfstring(L, ", which calls list %d", (int)c->path[i]);
    }
    luaL_addvalue(&b);
  }
  luaL_pushresult(&b);
}

static int refuse_call(lua_State *L, BindState *B, GLuint list, const ListCallCheck *c)
{
  GLuint open = B->list_name, last = c->path[c->npath - 1];
  switch (c->verdict) {
  case LIST_CALL_SELF:
    return luaL_error(L, "glCallList(%d) inside glNewList(%d): a list can't call itself (it would call itself "
                      "without end, and it isn't a list until its glEndList). Repeat the drawing with a Lua loop "
                      "inside the list instead", (int)list, (int)open);
  case LIST_CALL_MISSING:
    if (c->npath == 1)
      return luaL_error(L, "glCallList(%d) inside glNewList(%d): list %d doesn't exist (it was never compiled "
                        "with glNewList/glEndList, or it was deleted). A list may only call lists that exist "
                        "when it is compiled: compile list %d first", (int)list, (int)open, (int)list, (int)list);
    push_path(L, c);
    return luaL_error(L, "glCallList(%d) inside glNewList(%d): %s, which doesn't exist (never compiled, or "
                      "deleted). A list may only call lists whose own calls exist: compile list %d again "
                      "before this list, or compile list %d without it", (int)list, (int)open,
                      lua_tostring(L, -1), (int)last, (int)c->caller);
  case LIST_CALL_REACHES_OPEN:
    push_path(L, c);
    return luaL_error(L, "glCallList(%d) inside glNewList(%d): %s, the list being compiled, so the lists would "
                      "call each other without end. Put what both draw in a list of its own, and call that "
                      "from each", (int)list, (int)open, lua_tostring(L, -1));
  case LIST_CALL_OK:
    break;
  }
  return 0;
}

static int l_glCallList(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glCallList");
  check_nargs(L, 1, "glCallList");
  GLuint list = (GLuint)check_range(L, 1, 1, UINT32_MAX);
  if (B->in_begin) return luaL_error(L, "glCallList: call it outside glBegin/glEnd here, so its draws are counted");
  if (B->in_list) {
    ListCallCheck c;
    list_graph_check_call(B->list_graph, list, &c);
    if (c.verdict != LIST_CALL_OK) return refuse_call(L, B, list, &c);
    if (list_graph_add_call(B->list_graph, list) != 0) return luaL_error(L, "glCallList: out of memory");
  } else if (!glIsList(list)) {
    bind_warn(L, 0, "glCallList(%u): list %u was never compiled with glNewList/glEndList, so nothing is drawn",
              list, list);
  }
  if (!draw_begin_list(L)) return 0;
  sandbox_note_position(L);  /* nested lists can run for minutes in this one call */
  glCallList(list);
  gl_check(L, "glCallList");
  if (!B->in_list) resync_matrix_state(L, B);
  draw_end(L, "glCallList");
  return 0;
}

static int l_glDeleteLists(lua_State *L)
{
  BindState *B = bind_state(L);
  need_context(L, "glDeleteLists");
  check_nargs(L, 2, "glDeleteLists");
  GLuint list = (GLuint)check_range(L, 1, 0, UINT32_MAX);
  GLsizei range = (GLsizei)check_range(L, 2, 0, MAX_LIST_NAME);
  if (B->in_list) {
    GLuint reached = list_graph_open_reaches(B->list_graph, list, (GLuint)range);
    if (reached)
      return luaL_error(L, "glDeleteLists(%d, %d) inside glNewList(%d): it deletes list %d, which the list being "
                        "compiled calls (directly or through the lists it calls). Delete it after glEndList",
                        (int)list, (int)range, (int)B->list_name, (int)reached);
  }
  glDeleteLists(list, range);
  gl_check(L, "glDeleteLists");
  /* GL deletes at once, even the list being compiled (its new contents
   * still arrive at glEndList). */
  for (lua_Integer name = list; B->items_of_list && name < (lua_Integer)list + range && name <= MAX_LIST_NAME; name++) {
    B->list_items -= B->items_of_list[name];
    B->items_of_list[name] = 0;
  }
  if (B->list_graph && range > 0) list_graph_forget(B->list_graph, list, (GLuint)range);
  return 0;
}

static int l_glIsList(lua_State *L)
{
  need_context(L, "glIsList");
  check_nargs(L, 1, "glIsList");
  lua_pushboolean(L, glIsList((GLuint)check_range(L, 1, 0, UINT32_MAX)));
  return 1;
}

static const luaL_Reg list_funcs[] = {
  {"glGenLists", l_glGenLists}, {"glNewList", l_glNewList}, {"glEndList", l_glEndList},
  {"glCallList", l_glCallList}, {"glDeleteLists", l_glDeleteLists}, {"glIsList", l_glIsList},
  {NULL, NULL}
};

void open_gl_lists(lua_State *L)
{
  bind_register(L, list_funcs);
}
