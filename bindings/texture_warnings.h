/* The classic texture mistakes, as teaching warnings (once per line):
 * GL_TEXTURE_2D on with no complete texture bound, a glBegin that gives
 * no texture coordinates, and a size a course's GL 1.x would refuse. */
#ifndef GLSANDBOX_TEXTURE_WARNINGS_H
#define GLSANDBOX_TEXTURE_WARNINGS_H

#include <GL/gl.h>
#include <lua.h>

/* Before a draw GL carries out now (silent_draw's). */
void texture_warn_draw(lua_State *L, const char *fn);
/* After the glEnd of such a glBegin. */
void texture_warn_end(lua_State *L);
/* After a glTexImage of a w x h (x d) image with its border. */
void texture_warn_size(lua_State *L, const char *fn, GLenum target, const long size[3], int dims, GLint border);

#endif
