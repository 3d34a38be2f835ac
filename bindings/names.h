#ifndef GLSANDBOX_NAMES_H
#define GLSANDBOX_NAMES_H

#include <lua.h>

/* Makes reading an undefined gl... or GL... global an error with a suggestion. */
void names_install(lua_State *L);
/* The closest key of the table at index, or NULL if none is close; ties go
 * to the first in byte order, so every run suggests the same word. */
const char *names_suggest(lua_State *L, int table, const char *name);

#endif
