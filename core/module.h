#ifndef GLSANDBOX_MODULE_H
#define GLSANDBOX_MODULE_H

#include <lua.h>

#include "sandbox.h"

int luaopen_glsandbox(lua_State *L);
void push_script_error(lua_State *L, const ScriptError *e);

#endif
