/* F5 in the window: a PNG of what is on screen, saved beside the script as
 * SCRIPT-shot-NNN.png, never over another file (core/image.c writes it
 * through core/output_file.c, atomically). The PNG notes its view: the
 * buffer view and the camera, as --eye/--target ready to paste into
 * render, in its text chunks. What happened shows for a few seconds in a
 * box at the bottom of the window and is printed in the terminal. */
#include "window.h"
#include "image.h"
#include "../bindings/pixel_data.h"

#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NOTE_MS 4000

static int note_generation;

static void clear_note(int generation)
{
  if (generation != note_generation) return;
  live.note[0] = '\0';
  live_redisplay();
}

static void set_note(int failed, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void set_note(int failed, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(live.note, sizeof live.note, fmt, ap);
  va_end(ap);
  live.note_failed = failed;
  fprintf(stderr, "glsandbox: %s\n", live.note);
  glutTimerFunc(NOTE_MS, clear_note, ++note_generation);
}

/* "--eye 0,2.5,5 --target 0,0,0", or why there is none. */
static void describe_camera(char *out, size_t n)
{
  const Scene *s = live.scene;
  if (!s || !s->camera_on) {
    snprintf(out, n, "the script's own matrices (no host camera)");
    return;
  }
  const Camera *c = &s->camera;
  snprintf(out, n, "--eye %.6g,%.6g,%.6g --target %.6g,%.6g,%.6g", c->eye[0], c->eye[1], c->eye[2], c->target[0],
           c->target[1], c->target[2]);
}

/* The script's path without ".lua", then "-shot": the PNGs sort beside it. */
static void shot_stem(char *out, size_t n)
{
  const char *path = live.args.path;
  size_t len = strlen(path);
  if (len > 4 && strcmp(path + len - 4, ".lua") == 0) len -= 4;
  snprintf(out, n, "%.*s-shot", (int)len, path);
}

static const char *base_name(const char *path)
{
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

void shot_save(int width, int height)
{
  live.shot_wanted = 0;
  if (width < 1 || height < 1) return;
  unsigned char *rgba = malloc((size_t)width * (size_t)height * 4);
  if (!rgba) {
    set_note(1, "cannot save a screenshot: out of memory");
    return;
  }
  /* The buffer just drawn, which the swap puts on screen. */
  GLboolean doubled = GL_FALSE;
  glGetBooleanv(GL_DOUBLEBUFFER, &doubled);
  glReadBuffer(doubled ? GL_BACK : GL_FRONT);
  /* Tightly packed and untransformed, whatever pack and pixel-transfer
   * state the script left. */
  if (pixel_host_read(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba) != 0) {
    free(rgba);
    set_note(1, "cannot save a screenshot: GL refused to read the window back");
    return;
  }
  /* A window is opaque on screen whatever its alpha channel holds. */
  for (size_t i = 3; i < (size_t)width * (size_t)height * 4; i += 4) rgba[i] = 255;
  char stem[1024], path[1100], err[1400], camera[160], description[240];
  shot_stem(stem, sizeof stem);
  describe_camera(camera, sizeof camera);
  const char *view = view_name(live.view.view);
  snprintf(description, sizeof description, "%s view, %s", view, camera);
  const char *text[] = {
    "Title", base_name(live.args.path),
    "Description", description,
    "glsandbox view", view,
    "glsandbox camera", camera,
    "Software", "glsandbox",
  };
  int r = image_write_png_new(stem, width, height, rgba, text, (int)(sizeof text / sizeof text[0]) / 2, path,
                              sizeof path, err, sizeof err);
  free(rgba);
  if (r != 0)
    set_note(1, "cannot save a screenshot: %s; copy the script into a folder you can write to, or render it "
             "headless with -o", err);
  else
    set_note(0, "saved %s (%s)", path, description);
}

/* Drawn after any screenshot is taken, so it is never in one. */
void shot_draw_note(int width, int height)
{
  if (!live.note[0]) return;
  const char *lines[1] = {live.note};
  draw_text_box(live.note_failed ? "failed" : "note", lines, 1, 0, width, height);
}
