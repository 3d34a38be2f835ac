/* The registry: the one entry point that gives a scene's Lua state its
 * OpenGL, and what the host (core/) needs of the bindings. The state the
 * bindings share is bind_state.h; the area files are listed in areas.h. */
#ifndef GLSANDBOX_BINDINGS_H
#define GLSANDBOX_BINDINGS_H

#include "bind_state.h"
#include "check.h"
#include "glut_callbacks.h"
#include "list_book.h"
#include "draws.h"

/* Registers every binding and constant as globals of L. */
void bindings_open(lua_State *L);

#endif
