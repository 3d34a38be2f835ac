/* A scene's textures beside GL (textures.h). The bytes each level holds
 * are kept in a registry table keyed by the level's place: the texture
 * name, or for the default texture of a unit (name 0) the unit, then the
 * target (a cube map's face is its own target) and the level. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "textures.h"
#include "../core/sandbox.h"

#include <stdio.h>

static const char levels_key = 0;  /* registry: place -> bytes */
static GLuint high_water;

void textures_note_name(GLuint name)
{
  if (name > high_water) high_water = name;
}

GLuint textures_high_water(void)
{
  return high_water;
}

static int target_slot(GLenum target)
{
  switch (target) {
  case GL_TEXTURE_1D: return 1;
  case GL_TEXTURE_2D: return 2;
  case GL_TEXTURE_3D: return 3;
  default:
    if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
      return 4 + (int)(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
    return 0;  /* a proxy or a target GL refuses: holds nothing */
  }
}

static GLenum binding_of(int slot)
{
  return slot == 1 ? GL_TEXTURE_BINDING_1D : slot == 2 ? GL_TEXTURE_BINDING_2D
       : slot == 3 ? GL_TEXTURE_BINDING_3D : GL_TEXTURE_BINDING_CUBE_MAP;
}

/* The place's key: name * 1024 + slot * 64 + level for a named texture,
 * its negative (by unit) for a unit's default texture. */
static lua_Integer place_key(GLuint name, GLint unit, int slot, GLint level)
{
  if (name) return (lua_Integer)name * 1024 + slot * 64 + level;
  return -((lua_Integer)unit * 1024 + slot * 64 + level) - 1;
}

static void push_levels(lua_State *L)
{
  if (lua_rawgetp(L, LUA_REGISTRYINDEX, &levels_key) == LUA_TTABLE) return;
  lua_pop(L, 1);
  lua_newtable(L);
  lua_pushvalue(L, -1);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &levels_key);
}

/* The bytes a texel of this internal format can take in GL's memory. Mesa
 * keeps the formats of 8 bits or fewer per channel in 4 bytes at most, the
 * 12- and 16-bit ones in 8; anything else (float, 32-bit, a format this list
 * doesn't know) is charged as four 32-bit channels, the most any takes, so
 * no format escapes the budget. */
static int texel_bytes(GLint internal_format)
{
  switch (internal_format) {
  case 1: case 2: case 3: case 4:
  case GL_ALPHA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA: case GL_INTENSITY: case GL_RGB: case GL_RGBA:
  case GL_ALPHA4: case GL_ALPHA8: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE4_ALPHA4:
  case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8: case GL_INTENSITY4: case GL_INTENSITY8:
  case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGBA2: case GL_RGBA4:
  case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
  case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32:
  case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGBA: case GL_COMPRESSED_ALPHA: case GL_COMPRESSED_LUMINANCE:
  case GL_COMPRESSED_LUMINANCE_ALPHA: case GL_COMPRESSED_INTENSITY:
    return 4;
  case GL_ALPHA12: case GL_ALPHA16: case GL_LUMINANCE12: case GL_LUMINANCE16: case GL_LUMINANCE12_ALPHA4:
  case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16: case GL_INTENSITY12: case GL_INTENSITY16:
  case GL_RGB12: case GL_RGB16: case GL_RGBA12: case GL_RGBA16:
    return 8;
  default:
    return 16;
  }
}

/* A cube map's faces share the cube map's parameters. */
static GLenum parameter_target(GLenum target)
{
  if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) return GL_TEXTURE_CUBE_MAP;
  return target;
}

void textures_charge(lua_State *L, const char *fn, GLenum target, GLint level, const long size[3], GLint border,
                     GLint internal_format)
{
  int slot = target_slot(target);
  if (slot == 0 || level < 0 || level >= 64 || border < 0 || border > 1) return;  /* GL refuses or stores nothing */
  for (int i = 0; i < 3; i++)
    if (size[i] < 0) return;
  GLint name = 0, unit = GL_TEXTURE0;
  glGetIntegerv(binding_of(slot), &name);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
  double texels = 1;
  int dims = slot == 1 ? 1 : slot == 3 ? 3 : 2;
  for (int i = 0; i < dims; i++) texels *= (double)size[i] + 2.0 * border;
  double cost = texels * texel_bytes(internal_format);
  /* With GL_GENERATE_MIPMAP on, storing level 0 makes GL build every
   * smaller level too: a third more again. */
  GLint generate = GL_FALSE;
  if (level == 0) glGetTexParameteriv(parameter_target(target), GL_GENERATE_MIPMAP, &generate);
  if (generate) cost = cost * 4 / 3;
  long long bytes = cost > 1e15 ? (long long)1e15 : (long long)cost;
  push_levels(L);
  lua_Integer key = place_key((GLuint)name, unit - GL_TEXTURE0, slot, level);
  lua_rawgeti(L, -1, key);
  long long before = (long long)lua_tointeger(L, -1);
  lua_pop(L, 1);
  size_t left;
  if (sandbox_charge(L, bytes - before, &left) != 0)
    luaL_error(L, "%s: this texture level takes %d MiB of GL memory, more than the script's memory budget has "
               "left (%d MiB); use a smaller texture, delete unused ones with glDeleteTextures, or raise "
               "--max-memory", fn, (int)(bytes >> 20), (int)(left >> 20));
  lua_pushinteger(L, bytes);
  lua_rawseti(L, -2, key);
  lua_pop(L, 1);
}

void textures_forget(lua_State *L, GLuint name)
{
  if (name == 0) return;
  push_levels(L);
  lua_Integer lo = (lua_Integer)name * 1024, hi = lo + 1023;
  for (lua_Integer k = lo; k <= hi; k++) {
    if (lua_rawgeti(L, -1, k) == LUA_TNUMBER) {
      sandbox_charge(L, -(long long)lua_tointeger(L, -1), NULL);
      lua_pushnil(L);
      lua_rawseti(L, -3, k);
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}
