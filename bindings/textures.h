/* What the bindings keep about a scene's textures beside GL: the GL memory
 * each level takes, charged to the script's memory budget (GL holds the
 * texels outside Lua, where the allocator's cap can't see them), the
 * highest name used (a reused context deletes them), and what the
 * teaching warnings and the trace read. */
#ifndef GLSANDBOX_TEXTURES_H
#define GLSANDBOX_TEXTURES_H

#include <GL/gl.h>
#include <lua.h>

/* Texture names are kept to 1..TEXTURE_MAX_NAME, which also bounds what a
 * reused context must delete. */
#define TEXTURE_MAX_NAME 65536

/* Before a glTexImage or glCopyTexImage: charges the level's texels (the
 * bytes GL can take for each in internal_format, and the smaller levels
 * GL_GENERATE_MIPMAP will build from level 0) to the budget, in place of
 * what that level held, or raises the error naming fn. A proxy target
 * costs nothing. */
void textures_charge(lua_State *L, const char *fn, GLenum target, GLint level, const long size[3], GLint border,
                     GLint internal_format);
/* glDeleteTextures: the name's levels are refunded. */
void textures_forget(lua_State *L, GLuint name);
void textures_note_name(GLuint name);
/* The highest texture name any scene of this process used. */
GLuint textures_high_water(void);


#endif
