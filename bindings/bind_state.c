/* The state the bindings share (bind_state.h). */
#include "bind_state.h"
#include "check.h"
#include "list_book.h"

#include <string.h>

void bind_state_init(BindState *B)
{
  memset(B, 0, sizeof *B);
  B->matrix_mode = GL_MODELVIEW;
  for (int s = 0; s < 3; s++) B->stacks[s].depth = 1;
  B->draw_limit = -1;
}

/* The sink is the scene's caller's, still there while the scene is freed:
 * the closing count of held-back warnings goes out last. */
void bind_state_free(BindState *B)
{
  warn_log_close(&B->warn_log, B->warn, B->warn_ud);
  list_book_free(B);
}

/* A list may push or pop matrices, and glPopAttrib restores the matrix
 * mode: read them back afterwards. */
void resync_matrix_state(lua_State *L, BindState *B)
{
  static const GLenum q[3] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH};
  ScriptPos here;
  caller_line(L, &here);
  for (int s = 0; s < 3; s++) {
    GLint d = 1;
    glGetIntegerv(q[s], &d);
    /* A push made inside a list is reported at the glCallList. */
    for (int i = B->stacks[s].depth; i < d && i < MAX_TRACKED_PUSHES; i++) B->stacks[s].pos[i] = here;
    B->stacks[s].depth = d;
  }
  GLint mode = GL_MODELVIEW;
  glGetIntegerv(GL_MATRIX_MODE, &mode);
  B->matrix_mode = (GLenum)mode;
}

void bind_register(lua_State *L, const luaL_Reg *funcs)
{
  lua_pushglobaltable(L);
  luaL_setfuncs(L, funcs, 0);
  lua_pop(L, 1);
}
