/* The one entry point that gives a scene's Lua state its OpenGL. */
#include "bindings.h"
#include "names.h"

#include <stdlib.h>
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

void bindings_open(lua_State *L)
{
  lua_pushglobaltable(L);
  enums_push_globals(L, lua_gettop(L));
  /* GL_TRUE and GL_FALSE are Lua booleans, not 1 and 0: in Lua 0 is true,
   * so `if glIsEnabled(GL_BLEND) then` and `== GL_TRUE` must both keep their
   * C meaning. Every boolean parameter also takes 0 and 1. */
  lua_pushboolean(L, 1);
  lua_setfield(L, -2, "GL_TRUE");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "GL_FALSE");
  lua_pop(L, 1);
  open_gl_state(L);
  open_gl_plain(L);
  open_gl_matrix(L);
  open_gl_draw(L);
  open_gl_lists(L);
  open_gl_get(L);
  open_gl_light(L);
  open_gl_pixels(L);
  open_gl_textures(L);
  open_glut(L);
  open_glut_shapes(L);
  open_glut_callbacks(L);
  open_glu_quadric(L);
  open_gl_select(L);
  names_install(L);
}
