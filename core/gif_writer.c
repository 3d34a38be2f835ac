#include "gif_writer.h"

#include "frame.h"
#include "output_file.h"

#include <gif_lib.h>
#include <lauxlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct GifWriter {
  OutputFile out;
  GifFileType *gif;
  int width, height, delay_cs, frames;
  GifByteType *r, *g, *b, *index;
};

static int write_fn(GifFileType *gif, const GifByteType *data, int len)
{
  GifWriter *w = gif->UserData;
  return output_file_write(&w->out, data, (size_t)len) == 0 ? len : 0;
}

static void free_writer(GifWriter *w)
{
  free(w->r);
  free(w->g);
  free(w->b);
  free(w->index);
  free(w);
}

/* giflib's message, or the system's when a write failed. */
static void gif_message(GifWriter *w, int code, const char *doing, char *err, size_t errlen)
{
  if (w->out.failed_errno) snprintf(err, errlen, "cannot write %s: %s", w->out.shown, strerror(w->out.failed_errno));
  else snprintf(err, errlen, "cannot write %s: giflib %s: %s", w->out.shown, doing, GifErrorString(code));
}

GifWriter *gif_writer_open(const char *path, int width, int height, int delay_cs, char *err, size_t errlen)
{
  if (width < 1 || height < 1 || width > 65535 || height > 65535) {
    snprintf(err, errlen, "cannot write %s: a GIF is at most 65535 pixels a side, not %dx%d", path, width, height);
    return NULL;
  }
  GifWriter *w = calloc(1, sizeof *w);
  size_t px = (size_t)width * (size_t)height;
  if (!w || !(w->r = malloc(px)) || !(w->g = malloc(px)) || !(w->b = malloc(px)) || !(w->index = malloc(px))) {
    if (w) free_writer(w);
    snprintf(err, errlen, "out of memory for a %dx%d GIF", width, height);
    return NULL;
  }
  w->width = width;
  w->height = height;
  w->delay_cs = delay_cs;
  if (output_file_open(&w->out, path, err, errlen) != 0) {
    free_writer(w);
    return NULL;
  }
  int code = 0;
  w->gif = EGifOpen(w, write_fn, &code);
  if (!w->gif) {
    gif_message(w, code, "opening", err, errlen);
    output_file_discard(&w->out);
    free_writer(w);
    return NULL;
  }
  EGifSetGifVersion(w->gif, true);  /* GIF89a: delays and looping */
  if (EGifPutScreenDesc(w->gif, width, height, 8, 0, NULL) == GIF_ERROR) {
    gif_message(w, w->gif->Error, "writing the screen", err, errlen);
    gif_writer_discard(w);
    return NULL;
  }
  /* The NETSCAPE2.0 application block: loop forever. */
  static const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(w->gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(w->gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(w->gif, 3, loop) == GIF_ERROR || EGifPutExtensionTrailer(w->gif) == GIF_ERROR) {
    gif_message(w, w->gif->Error, "writing the loop block", err, errlen);
    gif_writer_discard(w);
    return NULL;
  }
  return w;
}

/* The frame's own colours when it has at most 256 (GifQuantizeBuffer keeps
 * 5 bits a channel, so 255 would come out as 248); -1 when it has more. */
static int exact_palette(GifWriter *w, GifColorType colors[256])
{
  enum { SLOTS = 1024 };
  unsigned key[SLOTS];
  unsigned char slot_index[SLOTS];
  memset(key, 0xff, sizeof key);  /* 0xffffffff: empty, never a 24-bit colour */
  int n = 0;
  size_t px = (size_t)w->width * (size_t)w->height;
  for (size_t i = 0; i < px; i++) {
    unsigned c = (unsigned)w->r[i] << 16 | (unsigned)w->g[i] << 8 | w->b[i];
    unsigned h = (c * 2654435761u) >> 22;  /* 10 bits: SLOTS */
    while (key[h] != 0xffffffffu && key[h] != c) h = (h + 1) & (SLOTS - 1);
    if (key[h] == 0xffffffffu) {
      if (n == 256) return -1;
      key[h] = c;
      slot_index[h] = (unsigned char)n;
      colors[n].Red = w->r[i];
      colors[n].Green = w->g[i];
      colors[n].Blue = w->b[i];
      n++;
    }
    w->index[i] = slot_index[h];
  }
  for (int k = n; k < 256; k++) colors[k] = colors[0];
  return 0;
}

int gif_writer_add(GifWriter *w, const unsigned char *rgba, char *err, size_t errlen)
{
  /* GIF rows run top to bottom. */
  for (int y = 0; y < w->height; y++) {
    const unsigned char *row = rgba + (size_t)(w->height - 1 - y) * (size_t)w->width * 4;
    size_t o = (size_t)y * (size_t)w->width;
    for (int x = 0; x < w->width; x++) {
      w->r[o + (size_t)x] = row[x * 4];
      w->g[o + (size_t)x] = row[x * 4 + 1];
      w->b[o + (size_t)x] = row[x * 4 + 2];
    }
  }
  GifColorType colors[256];
  int ncolors = 256;
  if (exact_palette(w, colors) == 0) {
    /* Every colour kept as it is: a flat-shaded frame has few. */
  } else if (GifQuantizeBuffer((unsigned)w->width, (unsigned)w->height, &ncolors, w->r, w->g, w->b, w->index, colors) ==
      GIF_ERROR) {
    snprintf(err, errlen, "cannot write %s: giflib could not reduce frame %d to 256 colours", w->out.shown, w->frames + 1);
    return -1;
  }
  ColorMapObject *map = GifMakeMapObject(256, colors);
  if (!map) {
    snprintf(err, errlen, "out of memory for a GIF colour map");
    return -1;
  }
  GraphicsControlBlock gcb = {DISPOSE_DO_NOT, false, w->delay_cs, NO_TRANSPARENT_COLOR};
  GifByteType ext[4];
  size_t n = EGifGCBToExtension(&gcb, ext);
  int ok = EGifPutExtension(w->gif, GRAPHICS_EXT_FUNC_CODE, (int)n, ext) != GIF_ERROR &&
           EGifPutImageDesc(w->gif, 0, 0, w->width, w->height, false, map) != GIF_ERROR;
  for (int y = 0; ok && y < w->height; y++)
    ok = EGifPutLine(w->gif, w->index + (size_t)y * (size_t)w->width, w->width) != GIF_ERROR;
  GifFreeMapObject(map);
  if (!ok) {
    gif_message(w, w->gif->Error, "writing a frame", err, errlen);
    return -1;
  }
  w->frames++;
  return 0;
}

int gif_writer_close(GifWriter *w, char *err, size_t errlen)
{
  int code = 0;
  int ok = EGifCloseFile(w->gif, &code) != GIF_ERROR;
  w->gif = NULL;
  int r;
  if (!ok && !w->out.failed_errno) {
    gif_message(w, code, "closing", err, errlen);
    output_file_discard(&w->out);
    r = -1;
  } else {
    r = output_file_commit(&w->out, err, errlen);
  }
  free_writer(w);
  return r;
}

void gif_writer_discard(GifWriter *w)
{
  if (!w) return;
  if (w->gif) EGifCloseFile(w->gif, NULL);
  output_file_discard(&w->out);
  free_writer(w);
}

/* {====== Lua */

#define GIF_MT "glsandbox.GifWriter"

typedef struct {
  GifWriter *w;
  char path[1024];
  int delay_cs;
} LuaGif;

static int l_gif_writer(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  lua_Integer delay = luaL_checkinteger(L, 2);
  luaL_argcheck(L, delay >= 0 && delay <= 65535, 2, "the delay is hundredths of a second, 0..65535");
  LuaGif *g = lua_newuserdatauv(L, sizeof *g, 0);
  memset(g, 0, sizeof *g);
  snprintf(g->path, sizeof g->path, "%s", path);
  g->delay_cs = (int)delay;
  luaL_setmetatable(L, GIF_MT);
  return 1;
}

static int l_gif_add(lua_State *L)
{
  LuaGif *g = luaL_checkudata(L, 1, GIF_MT);
  Frame *f = frame_check(L, 2);
  char err[1200];
  if (!g->w) {
    if (g->path[0] == '\0') return luaL_error(L, "gif_writer: add after close");
    g->w = gif_writer_open(g->path, f->width, f->height, g->delay_cs, err, sizeof err);
    if (!g->w) return luaL_error(L, "%s", err);
  } else if (f->width != g->w->width || f->height != g->w->height) {
    return luaL_error(L, "gif_writer: frame is %dx%d, the GIF %dx%d", f->width, f->height, g->w->width, g->w->height);
  }
  if (gif_writer_add(g->w, f->rgba, err, sizeof err) != 0) return luaL_error(L, "%s", err);
  return 0;
}

static int l_gif_close(lua_State *L)
{
  LuaGif *g = luaL_checkudata(L, 1, GIF_MT);
  if (!g->w) return luaL_error(L, "gif_writer: no frame was added to %s", g->path);
  char err[1200];
  int r = gif_writer_close(g->w, err, sizeof err);
  g->w = NULL;
  g->path[0] = '\0';
  if (r != 0) return luaL_error(L, "%s", err);
  lua_pushboolean(L, 1);
  return 1;
}

static int l_gif_gc(lua_State *L)
{
  LuaGif *g = luaL_checkudata(L, 1, GIF_MT);
  gif_writer_discard(g->w);
  g->w = NULL;
  return 0;
}

void gif_writer_lua_open(lua_State *L)
{
  static const luaL_Reg methods[] = {{"add", l_gif_add}, {"close", l_gif_close}, {NULL, NULL}};
  if (luaL_newmetatable(L, GIF_MT)) {
    luaL_newlib(L, methods);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, l_gif_gc);
    lua_setfield(L, -2, "__gc");
  }
  lua_pop(L, 1);
  lua_pushcfunction(L, l_gif_writer);
  lua_setfield(L, -2, "gif_writer");
}

/* }====== */
