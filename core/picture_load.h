/* load_image(name): a PNG from the script's own folder as pixels that
 * glTexImage2D and glDrawPixels take (see picture_load.c). */
#ifndef GLSANDBOX_PICTURE_LOAD_H
#define GLSANDBOX_PICTURE_LOAD_H

#include <lua.h>

/* The largest picture side load_image decodes. */
#define PICTURE_MAX_SIDE 16384
/* The largest PNG file it reads. */
#define PICTURE_MAX_FILE ((long)64 << 20)

/* Registers load_image in the scene's state L. */
void picture_open(lua_State *L);

#endif
