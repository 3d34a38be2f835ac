#include "gl_span.h"

#include <lauxlib.h>
#include <stdint.h>

void check_gl_span(lua_State *L, const char *fn, int pos_arg, const char *pos_name, int size_arg,
                   const char *size_name)
{
  lua_Integer pos = luaL_checkinteger(L, pos_arg), size = size_arg ? luaL_checkinteger(L, size_arg) : 1;
  if (pos > INT32_MIN && pos + size <= INT32_MAX) return;
  const char *sum = pos == INT32_MIN
                  ? lua_pushfstring(L, "-%s overflows a GLint", pos_name)
                  : lua_pushfstring(L, "%s + %s is %I, past the largest GLint (%d)", pos_name, size_arg ? size_name : "1",
                                    pos + size, INT32_MAX);
  luaL_error(L, "%s: %s (argument %d) is %I: %s, and GL computes it in 32 bits, where it wraps; that "
             "rectangle lies outside every framebuffer and texture, so keep %s within the image",
             fn, pos_name, pos_arg, pos, sum, pos_name);
}
