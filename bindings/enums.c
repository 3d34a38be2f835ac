/* enums.c - tables, lookups and argument checks built from the generated
 * X-macro lists kind_list.h, enum_list.h, get_list.h and glu_glut_list.h. */
#include "enums.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lauxlib.h"

#include "enum_list.h"
#include "get_list.h"
#include "glu_glut_list.h"

/* ---- Tables ------------------------------------------------------------ */

#define ENUM_ENTRY_(name, value, kinds) { #name, (lua_Integer)(value), (unsigned)(kinds) },
static const GlEnum enums[] = { GL_ENUM_LIST(ENUM_ENTRY_) };
#undef ENUM_ENTRY_
#define ENUM_N (sizeof enums / sizeof enums[0])

#define GET_ENTRY_(name, value, count, type, counted_by) \
  { #name, (GLenum)(value), (count), (type), (GLenum)(counted_by) },
static const GlGet gets[] = { GL_GET_LIST(GET_ENTRY_) };
#undef GET_ENTRY_
#define GET_N (sizeof gets / sizeof gets[0])

#define KIND_PHRASE_(kind, phrase) phrase,
static const char *const kind_phrases[K_KIND_COUNT] = { GL_KIND_LIST(KIND_PHRASE_) };
#undef KIND_PHRASE_

/* Lookups run on every binding call, so enum_find() is a binary search in
 * by_value: entry indices sorted by value, ties in list order, so the first
 * of a run of equal values is the first-listed name.  The generator sorts
 * it; kind_bits[b] is the OR of the values of kind bit b, for bits_check(). */
static const uint16_t by_value[] = { GL_ENUM_BY_VALUE };
static const lua_Integer kind_bits[] = { GL_KIND_VALUE_BITS };

typedef struct { const char *name; lua_Integer value; } NamedInt;
typedef struct { const char *name; lua_Number value; } NamedNumber;
#define NAMED_(name, value) { #name, (value) },
static const NamedInt glu_glut_ints[] = { GLU_GLUT_INT_LIST(NAMED_) };
static const NamedNumber glu_glut_numbers[] = { GLU_GLUT_NUMBER_LIST(NAMED_) };
#undef NAMED_

/* A font is the address of its entry here: opaque to scripts, as C's
 * GLUT_BITMAP_* pointers are, and told apart by glut_font_index(). */
#define FONT_NAME_(name) #name,
static const char *const glut_fonts[] = { GLUT_FONT_LIST(FONT_NAME_) };
#undef FONT_NAME_
#define FONT_N (sizeof glut_fonts / sizeof glut_fonts[0])

/* ---- Compile-time agreement between the lists --------------------------- */

/* One enumerator per enum_list.h name, holding its kinds.  A name listed
 * twice is a redeclaration error; a get_list.h name missing from
 * enum_list.h is an undeclared EK_ identifier below. */
#define ENUM_KINDS_(name, value, kinds) EK_##name = (kinds),
enum { GL_ENUM_LIST(ENUM_KINDS_) };
#undef ENUM_KINDS_

/* Every get entry is marked K_GET and fits a GET_MAX_VALUES buffer, or
 * has its count from another pname. */
#define GET_CHECK_(name, value, count, type, counted_by) \
  _Static_assert(EK_##name & K_GET, \
                 #name " is in get_list.h but lacks K_GET in enum_list.h"); \
  _Static_assert(((count) >= 1 && (count) <= GET_MAX_VALUES) || ((count) == 0 && (counted_by) != 0), \
                 #name " has a count outside 1..GET_MAX_VALUES");
GL_GET_LIST(GET_CHECK_)
#undef GET_CHECK_

/* ...and equal counts mean no K_GET name is missing from get_list.h. */
#define COUNT_K_GET_(name, value, kinds) + (((kinds) & K_GET) != 0)
#define COUNT_ONE_(name, value, count, type, counted_by) + 1
_Static_assert((0 GL_ENUM_LIST(COUNT_K_GET_)) == (0 GL_GET_LIST(COUNT_ONE_)),
               "a name has K_GET in enum_list.h but is not in get_list.h");
#undef COUNT_K_GET_
#undef COUNT_ONE_

/* GET_MAX_VALUES is the real maximum, not just a bound. */
#define COUNT_MAX_(name, value, count, type, counted_by) + ((count) == GET_MAX_VALUES)
_Static_assert((0 GL_GET_LIST(COUNT_MAX_)) > 0, "no entry has GET_MAX_VALUES values");
#undef COUNT_MAX_

_Static_assert(sizeof by_value / sizeof by_value[0] == ENUM_N, "by_value indexes every entry");
_Static_assert(sizeof kind_bits / sizeof kind_bits[0] == K_KIND_COUNT, "kind_bits has every kind");
_Static_assert(ENUM_N <= UINT16_MAX, "by_value holds uint16_t");

/* ---- Lookups ----------------------------------------------------------- */

const char *kind_phrase(unsigned kind) {
  for (int b = 0; b < K_KIND_COUNT; b++)
    if (kind & (1u << b))
      return kind_phrases[b];
  return "a GL constant";
}

const GlEnum *enum_find(lua_Integer value, unsigned kind) {
  size_t lo = 0, hi = ENUM_N;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    if (enums[by_value[mid]].value < value)
      lo = mid + 1;
    else
      hi = mid;
  }
  for (; lo < ENUM_N && enums[by_value[lo]].value == value; lo++) {
    const GlEnum *e = &enums[by_value[lo]];
    if (kind == 0 || (e->kinds & kind))
      return e;
  }
  return NULL;
}

const char *enum_name(lua_Integer value, unsigned kind) {
  const GlEnum *e = enum_find(value, kind);
  if (!e && kind != 0)
    e = enum_find(value, 0);
  return e ? e->name : NULL;
}

/* A switch, so O(1), and duplicate pnames in get_list.h fail to compile.
 * The cases count up from 0 as gets[] does. */
#define GET_INDEX_(name, value, count, type, counted_by) GI_##name,
enum { GL_GET_LIST(GET_INDEX_) GET_INDEX_COUNT };
#undef GET_INDEX_
_Static_assert(GET_INDEX_COUNT == GET_N, "get index");

#define GET_CASE_(name, value, count, type, counted_by) case (value): return &gets[GI_##name];
const GlGet *get_find(GLenum pname) {
  switch (pname) {
    GL_GET_LIST(GET_CASE_)
    default: return NULL;
  }
}
#undef GET_CASE_

size_t enum_count(void) { return ENUM_N; }
const GlEnum *enum_at(size_t i) { return i < ENUM_N ? &enums[i] : NULL; }
size_t get_count(void) { return GET_N; }
const GlGet *get_at(size_t i) { return i < GET_N ? &gets[i] : NULL; }

void enums_push_globals(lua_State *L, int table_index) {
  table_index = lua_absindex(L, table_index);
  for (size_t i = 0; i < ENUM_N; i++) {
    lua_pushinteger(L, enums[i].value);
    lua_setfield(L, table_index, enums[i].name);
  }
  for (size_t i = 0; i < sizeof glu_glut_ints / sizeof glu_glut_ints[0]; i++) {
    lua_pushinteger(L, glu_glut_ints[i].value);
    lua_setfield(L, table_index, glu_glut_ints[i].name);
  }
  for (size_t i = 0; i < sizeof glu_glut_numbers / sizeof glu_glut_numbers[0]; i++) {
    lua_pushnumber(L, glu_glut_numbers[i].value);
    lua_setfield(L, table_index, glu_glut_numbers[i].name);
  }
  for (size_t i = 0; i < FONT_N; i++) {
    lua_pushlightuserdata(L, (void *)&glut_fonts[i]);
    lua_setfield(L, table_index, glut_fonts[i]);
  }
}

int glut_font_index(const void *p) {
  for (size_t i = 0; i < FONT_N; i++)
    if (p == (const void *)&glut_fonts[i])
      return (int)i;
  return -1;
}

/* ---- Error messages -----------------------------------------------------
 * Built in a luaL_Buffer, so no length limit; the only arrays are sized by
 * constants they cannot exceed. */

/* How many names "expected one of" shows before "and N more". */
#define EXPECTED_SHOWN 12

/* The kinds used to name a bad bit of a bitfield: GL_POLYGON_BIT rather than
 * GL_QUAD_STRIP for 0x0008. */
#define BITFIELD_KINDS (K_CLEAR_BIT | K_ATTRIB_BIT)

/* Non-negative values in hex with at least four digits, as <GL/gl.h> writes
 * them; negative ones in decimal, since no GL value is negative. */
static void add_value(lua_State *L, luaL_Buffer *b, lua_Integer v) {
  if (v < 0) {
    lua_pushfstring(L, "%I", v);
    luaL_addvalue(b);
    return;
  }
  char digits[sizeof(lua_Integer) * 2]; /* every hex digit of a lua_Integer */
  lua_Unsigned u = (lua_Unsigned)v;
  size_t n = 0;
  do {
    digits[n++] = "0123456789ABCDEF"[u & 0xF];
    u >>= 4;
  } while (u != 0);
  while (n < 4)
    digits[n++] = '0';
  luaL_addstring(b, "0x");
  while (n > 0)
    luaL_addchar(b, digits[--n]);
}

/* "a comparison function or a blend factor" for every bit of kind. */
static void add_kinds(luaL_Buffer *b, unsigned kind) {
  if (kind == 0) {
    luaL_addstring(b, kind_phrase(0));
    return;
  }
  const char *sep = "";
  for (int bit = 0; bit < K_KIND_COUNT; bit++) {
    if (kind & (1u << bit)) {
      luaL_addstring(b, sep);
      luaL_addstring(b, kind_phrases[bit]);
      sep = " or ";
    }
  }
}

/* "GL_GREATER is a comparison function, not a capability ...",
 * "GL_EXP is not ..." (a name with no kind) or "0x1234 is not ...".  The
 * name is one of the kinds in prefer if the value has one, else the first
 * listed. */
static void add_what_it_is(lua_State *L, luaL_Buffer *b, lua_Integer v,
                           unsigned kind, unsigned prefer) {
  const GlEnum *e = prefer ? enum_find(v, prefer) : NULL;
  if (!e)
    e = enum_find(v, 0);
  if (e) {
    luaL_addstring(b, e->name);
    if (e->kinds) {
      luaL_addstring(b, " is ");
      luaL_addstring(b, kind_phrase(e->kinds));
      luaL_addstring(b, ", not ");
    } else {
      luaL_addstring(b, " is not ");
    }
  } else {
    add_value(L, b, v);
    luaL_addstring(b, " is not ");
  }
  add_kinds(b, kind);
}

static int cmp_names(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* The first EXPECTED_SHOWN names of kind in list order, which puts what a
 * course uses most first, shown sorted so they are easy to scan. */
static void add_expected(lua_State *L, luaL_Buffer *b, unsigned kind) {
  const char *shown[EXPECTED_SHOWN];
  size_t n_shown = 0, n_total = 0;
  for (size_t i = 0; i < ENUM_N; i++) {
    if (kind == 0 ? enums[i].kinds != 0 : (enums[i].kinds & kind) != 0) {
      if (n_shown < EXPECTED_SHOWN)
        shown[n_shown++] = enums[i].name;
      n_total++;
    }
  }
  if (n_shown == 0) {
    luaL_addstring(b, "(none)");
    return;
  }
  qsort(shown, n_shown, sizeof shown[0], cmp_names);
  for (size_t i = 0; i < n_shown; i++) {
    if (i > 0)
      luaL_addstring(b, ", ");
    luaL_addstring(b, shown[i]);
  }
  if (n_total > n_shown) {
    lua_pushfstring(L, " and %d more", (int)(n_total - n_shown));
    luaL_addvalue(b);
  }
}

static int enum_arg_error(lua_State *L, int arg, lua_Integer v, unsigned kind) {
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  add_what_it_is(L, &b, v, kind, 0);
  luaL_addstring(&b, "; expected one of ");
  add_expected(L, &b, kind);
  luaL_pushresult(&b);
  return luaL_argerror(L, arg, lua_tostring(L, -1));
}

static int bits_arg_error(lua_State *L, int arg, lua_Integer v, unsigned kind,
                          lua_Integer allowed) {
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  if (v < 0 || v > (lua_Integer)0xFFFFFFFF) {
    add_value(L, &b, v);
    luaL_addstring(&b, " is not a 32-bit mask");
  } else if (enum_find(v, 0)) {
    /* a single name: say what it is, like enum_check */
    add_what_it_is(L, &b, v, kind, BITFIELD_KINDS);
  } else {
    /* a combination: name the bits that do not belong */
    add_value(L, &b, v);
    luaL_addstring(&b, " has bits that are not ");
    add_kinds(&b, kind);
    luaL_addstring(&b, ":");
    lua_Integer bad = v & ~allowed;
    const char *sep = " ";
    for (int bit = 0; bit < 32; bit++) {
      lua_Integer m = (lua_Integer)1 << bit;
      if (bad & m) {
        const char *name = enum_name(m, BITFIELD_KINDS);
        luaL_addstring(&b, sep);
        sep = ", ";
        add_value(L, &b, m);
        if (name) {
          luaL_addstring(&b, " (");
          luaL_addstring(&b, name);
          luaL_addchar(&b, ')');
        }
      }
    }
  }
  luaL_addstring(&b, "; expected a combination of ");
  add_expected(L, &b, kind);
  luaL_pushresult(&b);
  return luaL_argerror(L, arg, lua_tostring(L, -1));
}

/* ---- Argument checks --------------------------------------------------- */

GLenum enum_check(lua_State *L, int arg, unsigned kind) {
  lua_Integer v = luaL_checkinteger(L, arg);
  if (enum_find(v, kind))
    return (GLenum)v;
  return (GLenum)enum_arg_error(L, arg, v, kind);
}

lua_Integer bits_check(lua_State *L, int arg, unsigned kind) {
  lua_Integer v = luaL_checkinteger(L, arg);
  lua_Integer allowed = 0;
  for (int bit = 0; bit < K_KIND_COUNT; bit++)
    if (kind & (1u << bit))
      allowed |= kind_bits[bit];
  if (v >= 0 && v <= (lua_Integer)0xFFFFFFFF && (v & ~allowed) == 0)
    return v;
  return bits_arg_error(L, arg, v, kind, allowed);
}
