/* An origin and a size that GL adds into one GLint. Mesa adds them in 32
 * bits before it clips or range-checks (x + width past the framebuffer, an
 * offset + size past the texture), so a sum past the largest GLint wraps
 * negative, passes the check, and GL reads or writes far outside its own
 * memory. Such a rectangle lies wholly outside every framebuffer and
 * texture anyway: refusing it loses nothing C could do. */
#ifndef GLSANDBOX_GL_SPAN_H
#define GLSANDBOX_GL_SPAN_H

#include <lua.h>

/* The integers at pos_arg and size_arg (already range-checked by the
 * caller; size_arg 0 is a size of 1, a copy's one row or slice) must give
 * pos > -2^31 (Mesa negates it when it clips) and pos + size <= 2^31 - 1,
 * else an error naming fn, the argument and what to do. */
void check_gl_span(lua_State *L, const char *fn, int pos_arg, const char *pos_name, int size_arg,
                   const char *size_name);

#endif
