/* gs.backends, gs.use_backend and gs.backend_info: which headless backend
 * renders (see backend_choice.c). */
#ifndef GLSANDBOX_BACKEND_CHOICE_H
#define GLSANDBOX_BACKEND_CHOICE_H

#include <lua.h>

/* Adds the functions to the module table on top of the stack. */
void backend_choice_open(lua_State *L);

#endif
