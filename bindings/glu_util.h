/* What the GLU bindings share: GLU's enums checked against the few a call
 * takes (GLU's constants are in no gl.xml group), named in the error. */
#ifndef GLSANDBOX_GLU_UTIL_H
#define GLSANDBOX_GLU_UTIL_H

#include <GL/gl.h>
#include <lua.h>

typedef struct {
  const char *name;         /* NULL ends a table */
  GLenum value;
} GluName;

/* The argument as one of names' values, or an error listing them. */
GLenum glu_check_name(lua_State *L, int arg, const GluName *names, const char *fn);
/* The name of value in names, or NULL. */
const char *glu_name_of(const GluName *names, GLenum value);

#endif
