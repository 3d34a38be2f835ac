/* freeglut's fonts, headless too: glutBitmapCharacter/String/Width/
 * Length/Height and glutStrokeCharacter/String/Width/Length/Height, every
 * GLUT_BITMAP_* and GLUT_STROKE_* font. The glyphs are freeglut's own,
 * written into build/gen/glut_fonts.h from the installed libglut by
 * tools/glut_fonts_from_freeglut.c, and each call makes the GL calls
 * freeglut 3.4's src/fg_font.c makes, in its order, so the pixels are
 * freeglut's. A string is Lua's bytes (C's unsigned char *). A stroke call
 * is one draw for step mode and the trace; a skipped one still moves the
 * modelview on, as the state after it depends on that. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "silent.h"
#include "trace.h"
#include "../core/sandbox.h"

#include <stddef.h>

typedef struct { GLfloat x, y; } StrokeVertex;
typedef struct { int number; const StrokeVertex *vertices; } StrokeStrip;
typedef struct { GLfloat right; int number; const StrokeStrip *strips; } StrokeChar;
typedef struct { const char *name; int quantity; GLfloat height; const StrokeChar *const *chars; } StrokeFont;
typedef struct {
  const char *name;
  int quantity, height;
  GLfloat xorig, yorig;
  const unsigned char *const *chars;  /* width, then the rows, bottom first */
} BitmapFont;

#include "glut_fonts.h"

#define CALL(fn, n) \
  need_context(L, fn); \
  check_nargs(L, n, fn); \
  if (bind_state(L)->in_begin) begin_left_open(L, fn)

static const BitmapFont *bitmap_arg(lua_State *L, int arg, const char *fn)
{
  int i = glut_font_index(lua_touserdata(L, arg));
  if (i >= 2) return &BITMAP_FONTS[i - 2];
  if (i >= 0) luaL_argerror(L, arg, lua_pushfstring(L, "%s takes a bitmap font (GLUT_BITMAP_*), not a stroke font", fn));
  luaL_argerror(L, arg, "a GLUT font expected: GLUT_BITMAP_8_BY_13, GLUT_BITMAP_HELVETICA_18, ...");
  return NULL;
}

static const StrokeFont *stroke_arg(lua_State *L, int arg, const char *fn)
{
  int i = glut_font_index(lua_touserdata(L, arg));
  if (i == 0 || i == 1) return &STROKE_FONTS[i];
  if (i >= 0) luaL_argerror(L, arg, lua_pushfstring(L, "%s takes a stroke font (GLUT_STROKE_ROMAN or "
                                                       "GLUT_STROKE_MONO_ROMAN), not a bitmap font", fn));
  luaL_argerror(L, arg, "a GLUT font expected: GLUT_STROKE_ROMAN or GLUT_STROKE_MONO_ROMAN");
  return NULL;
}

/* A character: C's int, or a one-character string ('A' in C). */
static lua_Integer char_arg(lua_State *L, int arg)
{
  if (lua_type(L, arg) == LUA_TSTRING) {
    size_t len;
    const char *s = lua_tolstring(L, arg, &len);
    if (len != 1) luaL_argerror(L, arg, "one character expected (use glutBitmapString for a string)");
    return (unsigned char)s[0];
  }
  return luaL_checkinteger(L, arg);
}

/* {====== bitmap fonts */

static void unpack_for_glyphs(void)
{
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

static void glyph(const BitmapFont *f, unsigned char c)
{
  const unsigned char *face = f->chars[c];
  if (!face) return;
  glBitmap(face[0], f->height, f->xorig, f->yorig, (float)face[0], 0.0f, face + 1);
}

static int l_glutBitmapCharacter(lua_State *L)
{
  CALL("glutBitmapCharacter", 2);
  const BitmapFont *f = bitmap_arg(L, 1, "glutBitmapCharacter");
  lua_Integer c = char_arg(L, 2);
  if (c < 1 || c >= 256) return 0;  /* freeglut ignores it */
  if (bind_state(L)->in_list) list_charge(L, bind_state(L), 8);
  unpack_for_glyphs();
  glyph(f, (unsigned char)c);
  glPopClientAttrib();
  gl_check(L, "glutBitmapCharacter");
  return 0;
}

static int l_glutBitmapString(lua_State *L)
{
  CALL("glutBitmapString", 2);
  const BitmapFont *f = bitmap_arg(L, 1, "glutBitmapString");
  size_t len;
  const unsigned char *s = (const unsigned char *)luaL_checklstring(L, 2, &len);
  if (len == 0 || s[0] == 0) return 0;
  if (bind_state(L)->in_list) list_charge(L, bind_state(L), (long)len * 8);
  sandbox_note_position(L);
  unpack_for_glyphs();
  float x = 0.0f;
  unsigned char c;
  while ((c = *s++)) {  /* C's string ends at its first NUL */
    if (c == '\n') {
      glBitmap(0, 0, 0, 0, -x, (float)-f->height, NULL);
      x = 0.0f;
    } else {
      glyph(f, c);
      if (f->chars[c]) x += (float)f->chars[c][0];
    }
  }
  glPopClientAttrib();
  gl_check(L, "glutBitmapString");
  return 0;
}

static int l_glutBitmapWidth(lua_State *L)
{
  check_nargs(L, 2, "glutBitmapWidth");
  const BitmapFont *f = bitmap_arg(L, 1, "glutBitmapWidth");
  lua_Integer c = char_arg(L, 2);
  lua_pushinteger(L, c > 0 && c < 256 && f->chars[c] ? f->chars[c][0] : 0);
  return 1;
}

static int l_glutBitmapLength(lua_State *L)
{
  check_nargs(L, 2, "glutBitmapLength");
  const BitmapFont *f = bitmap_arg(L, 1, "glutBitmapLength");
  const unsigned char *s = (const unsigned char *)luaL_checkstring(L, 2);
  int length = 0, line = 0;
  unsigned char c;
  while ((c = *s++)) {
    if (c != '\n') line += f->chars[c] ? f->chars[c][0] : 0;
    else {
      if (length < line) length = line;
      line = 0;
    }
  }
  if (length < line) length = line;
  lua_pushinteger(L, length);
  return 1;
}

static int l_glutBitmapHeight(lua_State *L)
{
  check_nargs(L, 1, "glutBitmapHeight");
  lua_pushinteger(L, bitmap_arg(L, 1, "glutBitmapHeight")->height);
  return 1;
}

/* }====== */

/* {====== stroke fonts */

static long strokes_vertices(const StrokeChar *ch)
{
  long n = 0;
  for (int i = 0; i < ch->number; i++) n += ch->strips[i].number + 1;
  return n;
}

static void stroke_glyph(BindState *B, const StrokeChar *ch, int drawn)
{
  if (drawn) {
    const StrokeStrip *strip = ch->strips;
    for (int i = 0; i < ch->number; i++, strip++) {
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j < strip->number; j++) {
        glVertex2f(strip->vertices[j].x, strip->vertices[j].y);
        if (B->trace) trace_vertex(B->trace, strip->vertices[j].x, strip->vertices[j].y, 0, 1);
      }
      glEnd();
    }
  }
  glTranslatef(ch->right, 0.0f, 0.0f);
}

static int l_glutStrokeCharacter(lua_State *L)
{
  CALL("glutStrokeCharacter", 2);
  BindState *B = bind_state(L);
  const StrokeFont *f = stroke_arg(L, 1, "glutStrokeCharacter");
  lua_Integer c = char_arg(L, 2);
  if (c < 0 || c >= f->quantity || !f->chars[c]) return 0;
  if (B->in_list) list_charge(L, B, strokes_vertices(f->chars[c]) + 1);
  silent_draw(L, "glutStrokeCharacter", 0);
  int drawn = draw_begin(L);
  stroke_glyph(B, f->chars[c], drawn);
  gl_check(L, "glutStrokeCharacter");
  if (drawn) draw_record(L, "glutStrokeCharacter", GL_LINE_STRIP);
  return 0;
}

static int l_glutStrokeString(lua_State *L)
{
  CALL("glutStrokeString", 2);
  BindState *B = bind_state(L);
  const StrokeFont *f = stroke_arg(L, 1, "glutStrokeString");
  const unsigned char *s = (const unsigned char *)luaL_checkstring(L, 2);
  if (!*s) return 0;
  long vertices = 0;
  for (const unsigned char *p = s; *p; p++)
    if (*p < f->quantity && *p != '\n' && f->chars[*p]) vertices += strokes_vertices(f->chars[*p]) + 1;
  if (B->in_list) list_charge(L, B, vertices + 1);
  sandbox_note_position(L);
  silent_draw(L, "glutStrokeString", 0);
  int drawn = draw_begin(L);
  float length = 0.0f;
  unsigned char c;
  while ((c = *s++)) {
    if (c >= f->quantity) continue;
    if (c == '\n') {
      glTranslatef(-length, -(float)f->height, 0.0f);
      length = 0.0f;
    } else if (f->chars[c]) {
      stroke_glyph(B, f->chars[c], drawn);
      length += f->chars[c]->right;
    }
  }
  gl_check(L, "glutStrokeString");
  if (drawn) draw_record(L, "glutStrokeString", GL_LINE_STRIP);
  return 0;
}

static GLfloat stroke_width(const StrokeFont *f, lua_Integer c)
{
  return c >= 0 && c < f->quantity && f->chars[c] ? f->chars[c]->right : 0.0f;
}

static GLfloat stroke_length(const StrokeFont *f, const unsigned char *s)
{
  GLfloat length = 0.0f, line = 0.0f;
  unsigned char c;
  while ((c = *s++)) {
    if (c >= f->quantity) continue;
    if (c == '\n') {
      if (length < line) length = line;
      line = 0.0f;
    } else if (f->chars[c]) {
      line += f->chars[c]->right;
    }
  }
  if (length < line) length = line;
  return length;
}

static int l_glutStrokeWidth(lua_State *L)
{
  check_nargs(L, 2, "glutStrokeWidth");
  const StrokeFont *f = stroke_arg(L, 1, "glutStrokeWidth");
  lua_pushinteger(L, (int)(stroke_width(f, char_arg(L, 2)) + 0.5f));
  return 1;
}

static int l_glutStrokeWidthf(lua_State *L)
{
  check_nargs(L, 2, "glutStrokeWidthf");
  const StrokeFont *f = stroke_arg(L, 1, "glutStrokeWidthf");
  lua_pushnumber(L, stroke_width(f, char_arg(L, 2)));
  return 1;
}

static int l_glutStrokeLength(lua_State *L)
{
  check_nargs(L, 2, "glutStrokeLength");
  const StrokeFont *f = stroke_arg(L, 1, "glutStrokeLength");
  lua_pushinteger(L, (int)(stroke_length(f, (const unsigned char *)luaL_checkstring(L, 2)) + 0.5f));
  return 1;
}

static int l_glutStrokeLengthf(lua_State *L)
{
  check_nargs(L, 2, "glutStrokeLengthf");
  const StrokeFont *f = stroke_arg(L, 1, "glutStrokeLengthf");
  lua_pushnumber(L, stroke_length(f, (const unsigned char *)luaL_checkstring(L, 2)));
  return 1;
}

static int l_glutStrokeHeight(lua_State *L)
{
  check_nargs(L, 1, "glutStrokeHeight");
  lua_pushnumber(L, stroke_arg(L, 1, "glutStrokeHeight")->height);
  return 1;
}

/* }====== */

static const luaL_Reg font_funcs[] = {
  {"glutBitmapCharacter", l_glutBitmapCharacter}, {"glutBitmapString", l_glutBitmapString},
  {"glutBitmapWidth", l_glutBitmapWidth}, {"glutBitmapLength", l_glutBitmapLength},
  {"glutBitmapHeight", l_glutBitmapHeight},
  {"glutStrokeCharacter", l_glutStrokeCharacter}, {"glutStrokeString", l_glutStrokeString},
  {"glutStrokeWidth", l_glutStrokeWidth}, {"glutStrokeWidthf", l_glutStrokeWidthf},
  {"glutStrokeLength", l_glutStrokeLength}, {"glutStrokeLengthf", l_glutStrokeLengthf},
  {"glutStrokeHeight", l_glutStrokeHeight},
  {NULL, NULL}
};

void open_glut_fonts(lua_State *L)
{
  bind_register(L, font_funcs);
}
