/* enums.h - the GL constants scripts see, and the checks bindings run on them.
 *
 * The tables come from X-macro lists that bindings/generate/generate.lua
 * generates from the OpenGL registry (gl.xml) and the GLU/GLUT headers:
 *   GL_KIND_LIST    (kind_list.h)      kinds of enum and the phrase messages use
 *   GL_ENUM_LIST    (enum_list.h)      every GL_* name with its value and kinds
 *   GL_GET_LIST     (get_list.h)       every glGet pname with its count and type
 *   GLU_GLUT_*_LIST (glu_glut_list.h)  every GLU_* and GLUT_* constant
 * enums.c turns them into the lookup tables, the Lua globals and the error
 * messages, and checks at compile time that the lists agree (see there).
 */
#ifndef GLSANDBOX_ENUMS_H
#define GLSANDBOX_ENUMS_H

#include <stddef.h>

#include <GL/gl.h>
#include "lua.h"

/* Kinds: what role a value plays in the API.  A name can have several (GL_ZERO
 * is a blend factor and a stencil operation), so kinds are bit flags.
 * GL_KIND_LIST (kind_list.h, generated from gl.xml's groups by
 * bindings/generate/generate.lua) gives each kind's phrase, which completes
 * "GL_GREATER is ..." and "... not ..." in error messages.  When a value has
 * to be described by one phrase the lowest bit wins, so K_GET, which almost
 * everything also is, comes last.  Values that belong to no kind (GL_EXP,
 * GL_SINGLE_COLOR, a second name of a value) have kind 0: they are still
 * globals and still named in messages. */
#include "kind_list.h"

/* Bit numbers first (K_CAP_BIT = 0, ...), then the flags built from them. */
#define GL_KIND_BIT_(kind, phrase) kind##_BIT,
enum { GL_KIND_LIST(GL_KIND_BIT_) K_KIND_COUNT };
#undef GL_KIND_BIT_

#define GL_KIND_FLAG_(kind, phrase) kind = 1 << kind##_BIT,
typedef enum { GL_KIND_LIST(GL_KIND_FLAG_) } GlKind;
#undef GL_KIND_FLAG_

_Static_assert(K_KIND_COUNT <= 31, "kinds are int enumerators: at most 31 bits");

/* glGet result types.  The binding picks the glGet*v call from the type:
 *   GET_BOOL   glGetBooleanv, pushed as Lua booleans (0 is truthy in Lua)
 *   GET_INT    glGetIntegerv, pushed as integers
 *   GET_ENUM   glGetIntegerv, pushed as the enum's integer; enum_name() gives
 *              its name if the caller wants one
 *   GET_FLOAT  glGetDoublev, pushed as numbers (a float state reads exactly)
 *   GET_MASK   glGetDoublev, pushed as an integer: glGetIntegerv would clamp
 *              an all-ones stencil mask to INT_MAX, a double holds 0xFFFFFFFF */
typedef enum { GET_BOOL, GET_INT, GET_ENUM, GET_FLOAT, GET_MASK } GetType;

/* The most values any fixed-count entry of get_list.h returns (the 4x4
 * matrices).  A binding's result buffer of this size is large enough for
 * every pname that get_find() accepts with count > 0; enums.c static-asserts
 * every count against it.  An entry with count 0 returns as many values as
 * its counted_by pname's value says (GL_COMPRESSED_TEXTURE_FORMATS). */
#define GET_MAX_VALUES 16

typedef struct { const char *name; lua_Integer value; unsigned kinds; } GlEnum;
typedef struct { const char *name; GLenum pname; int count; GetType type; GLenum counted_by; } GlGet;

/* Phrase for a kind flag, e.g. "a comparison function".  With several bits set
 * it describes the lowest one; with none, "a GL constant". */
const char *kind_phrase(unsigned kind);

/* The entry with this value having any of the bits in kind (the first listed
 * if several); kind 0 means any entry for the value.  NULL if none.
 * O(log n): a binary search in the index by value the generator sorted. */
const GlEnum *enum_find(lua_Integer value, unsigned kind);

/* Name for messages: one having kind, else the first listed for the value
 * (bindings/generate/course_order.lua puts the common meaning first), else
 * NULL. */
const char *enum_name(lua_Integer value, unsigned kind);

/* The bindings' argument check.  luaL_checkinteger first (1.0 passes, 1.5
 * errors in Lua's own words), then the value must be an enum of kind (any of
 * its bits), else luaL_argerror, e.g.
 *   bad argument #1 to 'glEnable' (GL_GREATER is a comparison function, not a
 *   capability for glEnable/glDisable/glIsEnabled; expected one of ...) */
GLenum enum_check(lua_State *L, int arg, unsigned kind);

/* A GLbitfield argument (glClear, glPushAttrib): an integer in 0..0xFFFFFFFF
 * whose set bits all belong to entries of kind.  0 passes (GL allows it). */
lua_Integer bits_check(lua_State *L, int arg, unsigned kind);

/* The glGet entry for pname, NULL if the sandbox does not know it.  O(1). */
const GlGet *get_find(GLenum pname);

/* Sets t[NAME] = value for every GL, GLU and GLUT constant into the table
 * at table_index; GLUT's fonts are light userdata (see glut_font_index). */
void enums_push_globals(lua_State *L, int table_index);

/* Which GLUT font p is (0 GLUT_STROKE_ROMAN ... 8 GLUT_BITMAP_HELVETICA_18,
 * freeglut's order), from the value a script passed; -1 if p is none. */
int glut_font_index(const void *p);

/* The tables in list order, for tools (docs, editor definitions). */
size_t enum_count(void);
const GlEnum *enum_at(size_t i);
size_t get_count(void);
const GlGet *get_at(size_t i);

#endif
