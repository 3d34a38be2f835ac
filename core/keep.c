#include "keep.h"
#include "sandbox.h"

#include <lauxlib.h>
#include <stdio.h>
#include <string.h>

typedef struct {
  lua_State *from;
  int copied;
  int skipped;
  char *note;
  size_t notelen;
  char path[256];     /* "keep.a.b" of the value being copied */
} KeepCopy;

static void note_skip(KeepCopy *k, const char *why)
{
  if (k->skipped++ == 0) snprintf(k->note, k->notelen, "%s %s", k->path, why);
}

/* Appends ".name" or "[1]" for the key on top of from's stack; returns the
 * old length so the caller can cut it off again. */
static size_t path_push(KeepCopy *k, lua_State *from, int key)
{
  size_t n = strlen(k->path);
  size_t room = sizeof k->path - n;
  switch (lua_type(from, key)) {
  case LUA_TSTRING: snprintf(k->path + n, room, ".%s", lua_tostring(from, key)); break;
  case LUA_TNUMBER:
    if (lua_isinteger(from, key)) snprintf(k->path + n, room, "[%lld]", (long long)lua_tointeger(from, key));
    else snprintf(k->path + n, room, "[%g]", lua_tonumber(from, key));
    break;
  case LUA_TBOOLEAN: snprintf(k->path + n, room, "[%s]", lua_toboolean(from, key) ? "true" : "false"); break;
  default: snprintf(k->path + n, room, "[%s key]", lua_typename(from, lua_type(from, key))); break;
  }
  return n;
}

/* Pushes onto L (the new state) a copy of the plain value at index i of
 * from; returns 0 and pushes nothing for a value that can't cross. */
static int copy_value(KeepCopy *k, lua_State *L, int i, int depth);

static void copy_table(KeepCopy *k, lua_State *L, int t, int depth)
{
  lua_State *from = k->from;
  lua_newtable(L);
  if (!lua_checkstack(from, 4)) {
    note_skip(k, "is nested too deeply for the old state's stack");
    return;
  }
  lua_pushnil(from);
  while (lua_next(from, t)) {
    int key = lua_gettop(from) - 1, value = key + 1;
    size_t cut = path_push(k, from, key);
    if (k->copied >= KEEP_MAX_VALUES) {
      char why[96];
      snprintf(why, sizeof why, "and the rest are past the limit of %d kept values", KEEP_MAX_VALUES);
      note_skip(k, why);
      k->path[cut] = '\0';
      lua_pop(from, 2);
      return;
    }
    int kt = lua_type(from, key);
    if (kt != LUA_TSTRING && kt != LUA_TNUMBER && kt != LUA_TBOOLEAN) {
      note_skip(k, "has a key that is not a string, number or boolean; such keys are not kept");
    } else if (copy_value(k, L, key, depth)) {
      if (copy_value(k, L, value, depth)) lua_rawset(L, -3);
      else lua_pop(L, 1);
    }
    k->path[cut] = '\0';
    lua_pop(from, 1);
  }
}

static int copy_value(KeepCopy *k, lua_State *L, int i, int depth)
{
  lua_State *from = k->from;
  luaL_checkstack(L, 4, "keep");
  switch (lua_type(from, i)) {
  case LUA_TBOOLEAN: lua_pushboolean(L, lua_toboolean(from, i)); break;
  case LUA_TNUMBER:
    if (lua_isinteger(from, i)) lua_pushinteger(L, lua_tointeger(from, i));
    else lua_pushnumber(L, lua_tonumber(from, i));
    break;
  case LUA_TSTRING: {
    size_t len;
    const char *s = lua_tolstring(from, i, &len);  /* a string already: nothing is converted */
    lua_pushlstring(L, s, len);
    break;
  }
  case LUA_TTABLE:
    if (depth >= KEEP_MAX_DEPTH) {
      char why[128];
      snprintf(why, sizeof why, "is nested more than %d tables deep (a table that contains itself?); it is not kept",
               KEEP_MAX_DEPTH);
      note_skip(k, why);
      return 0;
    }
    copy_table(k, L, lua_absindex(from, i), depth + 1);
    break;
  default: {
    char why[160];
    snprintf(why, sizeof why, "is a %s: only numbers, strings, booleans and tables of them survive a reload",
             lua_typename(from, lua_type(from, i)));
    note_skip(k, why);
    return 0;
  }
  }
  k->copied++;
  return 1;
}

/* Runs in the new state under lua_pcall, so its memory errors are caught. */
static int copy_keep(lua_State *L)
{
  KeepCopy *k = lua_touserdata(L, 1);
  lua_State *from = k->from;
  if (!lua_checkstack(from, 4)) return luaL_error(L, "the old state has no stack left");
  lua_pushglobaltable(from);
  lua_pushliteral(from, "keep");
  int t = lua_rawget(from, -2);
  if (t == LUA_TTABLE) {
    snprintf(k->path, sizeof k->path, "keep");
    copy_table(k, L, lua_gettop(from), 1);
    lua_setglobal(L, "keep");
  } else if (t != LUA_TNIL) {
    snprintf(k->path, sizeof k->path, "keep");
    char why[128];
    snprintf(why, sizeof why, "is a %s, not a table; it starts empty again", lua_typename(from, t));
    note_skip(k, why);
  }
  lua_pop(from, 2);
  return 0;
}

int keep_copy(lua_State *from, lua_State *to, char *note, size_t notelen)
{
  KeepCopy k;
  memset(&k, 0, sizeof k);
  k.from = from;
  k.note = note;
  k.notelen = notelen;
  if (notelen) note[0] = '\0';
  int top = lua_gettop(from);
  /* The old state is read outside any protected call of its own: its
   * small pushes may pass its memory cap rather than raise there. */
  sandbox_host_allocs(from, 1);
  lua_pushcfunction(to, copy_keep);
  lua_pushlightuserdata(to, &k);
  if (lua_pcall(to, 1, 0, 0) != LUA_OK) {
    snprintf(note, notelen, "keep could not be carried over (%s); it starts empty again",
             lua_isstring(to, -1) ? lua_tostring(to, -1) : "an error");
    lua_pop(to, 1);
    k.skipped++;  /* keep was not replaced: it stays the empty table scene_new made */
  }
  lua_settop(from, top);
  sandbox_host_allocs(from, 0);
  return k.skipped;
}
