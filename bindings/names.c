/* "Did you mean": a misspelled GL or GLUT name fails at the line that used
 * it, naming the closest real one. Other unknown globals stay nil, as Lua
 * has them, so `count = count or 0` still works; their "attempt to call a
 * nil value" errors get the same suggestion from the host's message
 * handler (names_suggest). */
#include "check.h"
#include "names.h"

#include <ctype.h>
#include <string.h>

/* Optimal string alignment distance, case-insensitive: a swapped pair of
 * letters is one edit, as it is one slip of the fingers. */
static int edit_distance(const char *a, const char *b)
{
  enum { MAXLEN = 48 };
  size_t n = strlen(a), m = strlen(b);
  if (n >= MAXLEN || m >= MAXLEN) return 99;
  int d[MAXLEN][MAXLEN];
  for (size_t i = 0; i <= n; i++) d[i][0] = (int)i;
  for (size_t j = 0; j <= m; j++) d[0][j] = (int)j;
  for (size_t i = 1; i <= n; i++)
    for (size_t j = 1; j <= m; j++) {
      int cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
      int best = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
      if (d[i - 1][j - 1] + cost < best) best = d[i - 1][j - 1] + cost;
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < best)
        best = d[i - 2][j - 2] + 1;
      d[i][j] = best;
    }
  return d[n][m];
}

/* The closest key; of equally close ones the first in byte order, so the
 * answer does not depend on the order lua_next visits a table in, which
 * changes from run to run (Lua seeds its string hashes randomly). */
const char *names_suggest(lua_State *L, int table, const char *name)
{
  table = lua_absindex(L, table);
  size_t len = strlen(name);
  int limit = len < 6 ? 1 : len < 12 ? 2 : 3;
  int best = limit + 1;
  const char *found = NULL;
  lua_pushnil(L);
  while (lua_next(L, table)) {
    if (lua_type(L, -2) == LUA_TSTRING) {
      const char *key = lua_tostring(L, -2);
      int d = edit_distance(name, key);
      if (d < best || (d == best && found && strcmp(key, found) < 0)) {
        best = d;
        found = key;  /* a key of the table: lives as long as the table */
      }
    }
    lua_pop(L, 1);
  }
  return found;
}

static int looks_like_gl(const char *s)
{
  return (s[0] == 'g' || s[0] == 'G') && (s[1] == 'l' || s[1] == 'L');
}

static int global_index(lua_State *L)
{
  const char *name = lua_tostring(L, 2);
  if (lua_type(L, 2) != LUA_TSTRING || !looks_like_gl(name)) return 0;
  const char *hint = names_suggest(L, 1, name);
  /* luaL_error's position (level 1) is the script line that read the name:
   * this metamethod is level 0. */
  if (hint) return luaL_error(L, "%s is not defined; did you mean %s?", name, hint);
  return luaL_error(L, "%s is not an OpenGL or GLUT call glsandbox provides (docs/api.md lists them)", name);
}

void names_install(lua_State *L)
{
  lua_pushglobaltable(L);
  lua_createtable(L, 0, 1);
  lua_pushcfunction(L, global_index);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  lua_pop(L, 1);
}
