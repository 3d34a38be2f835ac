/* Host drawing in the live window, over whatever the script drew: the
 * stencil and depth views with their legends, the last good frame under an
 * error, text boxes. All of it goes through host_draw_begin/end, which save
 * and restore the script's GL state, so drawing a view never changes what
 * the script's next frame sees. */
#include "window.h"

#include "buffer_views.h"

#include <GL/freeglut.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FONT GLUT_BITMAP_8_BY_13
#define CHAR_W 8
#define LINE_H 15
#define TIGHT_LINE_H 13  /* the font's own height, as xterm sets it: for boxes that need the room */
#define PAD 6

/* {====== images and read-backs */

int image_store(Image *im, int width, int height)
{
  size_t bytes = (size_t)width * (size_t)height * 4;
  if (im->rgba && im->width == width && im->height == height) return 0;
  unsigned char *p = realloc(im->rgba, bytes);
  if (!p) return -1;
  im->rgba = p;
  im->width = width;
  im->height = height;
  return 0;
}

void image_clear(Image *im)
{
  free(im->rgba);
  memset(im, 0, sizeof *im);
}

void view_buffer_free(ViewBuffer *v)
{
  free(v->rgba);
  free(v->stencil);
  free(v->depth);
  BufferView keep = v->view;
  memset(v, 0, sizeof *v);
  v->view = keep;
}

const char *view_name(BufferView v)
{
  static const char *const names[VIEW_COUNT] = {"colour", "stencil", "depth"};
  return v >= 0 && v < VIEW_COUNT ? names[v] : "?";
}

static int ensure_capacity(ViewBuffer *v, size_t px)
{
  if (px <= v->cap) return 0;
  unsigned char *rgba = realloc(v->rgba, px * 4);
  if (!rgba) return -1;
  v->rgba = rgba;
  unsigned char *st = realloc(v->stencil, px);
  if (!st) return -1;
  v->stencil = st;
  float *d = realloc(v->depth, px * sizeof *d);
  if (!d) return -1;
  v->depth = d;
  v->cap = px;
  return 0;
}

int view_buffer_read(ViewBuffer *v, Scene *s)
{
  int w = s->spec.width, h = s->spec.height;
  size_t px = (size_t)w * (size_t)h;
  v->width = w;
  v->height = h;
  v->present = 0;
  if (ensure_capacity(v, px) != 0) return -1;
  if (scene_read_rgba(s, v->rgba) != 0) return -1;
  if (v->view == VIEW_COLOR) {
    v->present = 1;
  } else if (v->view == VIEW_STENCIL) {
    if (s->bind.stencil_bits == 0) return 0;
    if (scene_read_stencil(s, v->stencil) != 0) return -1;
    stencil_histogram(v->stencil, px, v->stencil_count);
    v->present = 1;
  } else {
    if (s->bind.depth_bits == 0) return 0;
    if (scene_read_depth(s, v->depth) != 0) return -1;
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, &v->depth_clear);
    DepthRange r = depth_range(v->depth, px, v->depth_clear);
    v->depth_drawn = r.drawn;
    v->depth_near = r.nearest;
    v->depth_far = r.farthest;
    v->present = 1;
  }
  return 0;
}

/* }====== */

/* {====== the value under the mouse */

void view_describe(const ViewBuffer *v, const Image *color, int x, int y, char *out, size_t n)
{
  out[0] = '\0';
  int w = v->width, h = v->height;
  if (x < 0 || y < 0 || x >= w || y >= h) return;
  size_t i = (size_t)(h - 1 - y) * (size_t)w + (size_t)x;
  int yb = h - 1 - y;  /* the script's window coordinates: y = 0 at the bottom */
  if (v->view == VIEW_COLOR || !v->present) {
    const unsigned char *rgba = v->rgba;
    if (!rgba && color && color->rgba && color->width == w && color->height == h) rgba = color->rgba;
    if (!rgba) return;
    const unsigned char *p = rgba + i * 4;
    snprintf(out, n, "x %d y %d: rgba %d %d %d %d", x, yb, p[0], p[1], p[2], p[3]);
  } else if (v->view == VIEW_STENCIL) {
    snprintf(out, n, "x %d y %d: stencil %d", x, yb, v->stencil[i]);
  } else {
    float d = v->depth[i];
    if (fabsf(d - v->depth_clear) <= DEPTH_CLEARED_EPS) snprintf(out, n, "x %d y %d: depth %.6f (cleared)", x, yb, d);
    else snprintf(out, n, "x %d y %d: depth %.6f", x, yb, d);
  }
}

/* }====== */

/* {====== drawing with the script's state saved */

static int stack_has_room(GLenum depth_query, GLenum max_query)
{
  GLint depth = 0, max = 0;
  glGetIntegerv(depth_query, &depth);
  glGetIntegerv(max_query, &max);
  return depth < max;
}

static void set_host_state(int width, int height);

int host_draw_begin(int width, int height)
{
  if (!stack_has_room(GL_ATTRIB_STACK_DEPTH, GL_MAX_ATTRIB_STACK_DEPTH) ||
      !stack_has_room(GL_CLIENT_ATTRIB_STACK_DEPTH, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH) ||
      !stack_has_room(GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH) ||
      !stack_has_room(GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH))
    return 0;
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  set_host_state(width, height);
  return 1;
}

void host_draw_takeover(int width, int height)
{
  set_host_state(width, height);
}

static void set_host_state(int width, int height)
{
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* Everything that would alter a pixel on its way to the colour buffer. */
  static const GLenum off[] = {
    GL_DEPTH_TEST, GL_STENCIL_TEST, GL_ALPHA_TEST, GL_BLEND, GL_CULL_FACE, GL_LIGHTING, GL_FOG,
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_SCISSOR_TEST,
    GL_COLOR_LOGIC_OP, GL_POLYGON_STIPPLE, GL_LINE_STIPPLE, GL_COLOR_MATERIAL, GL_POLYGON_OFFSET_FILL,
    GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
  };
  for (size_t i = 0; i < sizeof off / sizeof off[0]; i++) glDisable(off[i]);
  /* Alpha as GL has it: a scene without GLUT_ALPHA keeps its alpha at 1
   * with writes off (bindings/alpha_mask.h), and the host must not undo it. */
  GLboolean mask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, mask[3]);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glShadeModel(GL_FLAT);
  glDrawBuffer(GL_BACK);
  glViewport(0, 0, width, height);
  glPixelZoom(1, 1);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
}

void host_draw_end(void)
{
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glPopClientAttrib();
  glPopAttrib();
  /* Our calls are correct by construction; an error here is the driver's,
   * and must not be blamed on the script's next call. */
  while (glGetError() != GL_NO_ERROR) {}
}

void draw_image(const Image *im, int width, int height)
{
  if (!im->rgba || im->width < 1 || im->height < 1) return;
  glWindowPos2i(0, 0);
  glPixelZoom((GLfloat)width / im->width, (GLfloat)height / im->height);
  glDrawPixels(im->width, im->height, GL_RGBA, GL_UNSIGNED_BYTE, im->rgba);
  glPixelZoom(1, 1);
}

static void text_at(int x, int y, const char *s)
{
  glWindowPos2i(x, y);
  glutBitmapString(FONT, (const unsigned char *)s);
}

static void box(int x0, int y0, int x1, int y1, const GLfloat rgba[4])
{
  if (rgba[3] < 1) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  glColor4fv(rgba);
  glRecti(x0, y0, x1, y1);
  glDisable(GL_BLEND);
}

static const GLfloat BOX_BG[4] = {0, 0, 0, 0.72f};
static const GLfloat BOX_EDGE[4] = {0.6f, 0.6f, 0.6f, 1};
static const GLfloat TEXT_FG[4] = {1, 1, 1, 1};

/* {====== the overlay's text, for reading back (run --print-overlay) */

static int overlay_logging;
static char overlay_now[16384], overlay_last[16384];
static size_t overlay_len;

void overlay_log_enable(int on)
{
  overlay_logging = on;
}

static void overlay_add(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static void overlay_add(const char *fmt, ...)
{
  if (!overlay_logging || overlay_len >= sizeof overlay_now - 1) return;
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(overlay_now + overlay_len, sizeof overlay_now - overlay_len, fmt, ap);
  va_end(ap);
  if (k > 0) overlay_len += (size_t)k;
  if (overlay_len > sizeof overlay_now - 1) overlay_len = sizeof overlay_now - 1;
}

void overlay_frame_begin(int width, int height)
{
  overlay_len = 0;
  overlay_now[0] = '\0';
  overlay_add("overlay %dx%d\n", width, height);
}

/* Printed only when it changed, so a steady frame prints it once. */
void overlay_frame_end(void)
{
  if (!overlay_logging || strcmp(overlay_now, overlay_last) == 0) return;
  memcpy(overlay_last, overlay_now, overlay_len + 1);
  printf("%send\n", overlay_now);
  fflush(stdout);
}

/* }====== */

static int add_wrapped(char out[][160], int n, int max, const char *text, size_t len, int columns, const char *indent);

int box_columns(int width)
{
  int columns = (width - 2 * PAD) / CHAR_W;
  return columns < 8 ? 8 : columns;
}

/* A 1-pixel frame inside the box's edge, so that a box cut by the window's
 * edge shows as one with a side missing. */
static void box_edge(int x0, int y0, int x1, int y1)
{
  glColor4fv(BOX_EDGE);
  glRecti(x0, y0, x1, y0 + 1);
  glRecti(x0, y1 - 1, x1, y1);
  glRecti(x0, y0, x0 + 1, y1);
  glRecti(x1 - 1, y0, x1, y1);
}

#define MAX_BOX_LINES 64

void draw_text_box(const char *kind, const char *const *lines, int n, int top, int width, int height)
{
  if (n <= 0) return;
  /* Wrapped to the window's width, so no line runs past its right edge. */
  char wrapped[MAX_BOX_LINES][160];
  int columns = box_columns(width), m = 0;
  for (int i = 0; i < n && m < MAX_BOX_LINES; i++)
    m = add_wrapped(wrapped, m, MAX_BOX_LINES, lines[i], strlen(lines[i]), columns, "  ");
  /* A window too short for them all keeps the first lines, and says so in
   * its last one, rather than cutting the box at its top edge. */
  int pitch = m * LINE_H + PAD <= height ? LINE_H : TIGHT_LINE_H;
  int fit = (height - PAD) / pitch;
  if (fit < 1) fit = 1;
  if (m > fit) {
    int hidden = m - fit + 1;
    m = fit;
    snprintf(wrapped[m - 1], 160, "(%d more lines: enlarge)", hidden);
    wrapped[m - 1][columns < 159 ? columns : 159] = '\0';
  }
  int longest = 0;
  for (int i = 0; i < m; i++) {
    int len = (int)strlen(wrapped[i]);
    if (len > longest) longest = len;
  }
  int bw = longest * CHAR_W + 2 * PAD, bh = m * pitch + PAD;
  if (bw > width) bw = width;
  if (bh > height) bh = height;
  int y0 = top ? height - bh : 0;
  box(0, y0, bw, y0 + bh, BOX_BG);
  box_edge(0, y0, bw, y0 + bh);
  glColor4fv(TEXT_FG);
  overlay_add("box %s %d %d %d %d\n", kind, 0, y0, bw, y0 + bh);
  for (int i = 0; i < m; i++) {
    int baseline = y0 + bh - (i + 1) * pitch + 2;
    text_at(PAD, baseline, wrapped[i]);
    overlay_add("line %d %s\n", baseline, wrapped[i]);
  }
}

void draw_view(const ViewBuffer *v, int width, int height)
{
  if (v->view == VIEW_COLOR) return;
  if (!v->present) {
    const char *lines[2];
    if (v->view == VIEW_STENCIL) {
      lines[0] = "stencil view: the scene has no stencil buffer";
      lines[1] = "ask for one: glutInitDisplayMode(... | GLUT_STENCIL)";
    } else {
      lines[0] = "depth view: the scene has no depth buffer";
      lines[1] = "ask for one: glutInitDisplayMode(... | GLUT_DEPTH)";
    }
    draw_text_box("view", lines, 2, 0, width, height);
    return;
  }
  static Image im;
  if (image_store(&im, v->width, v->height) != 0) return;
  /* Painted as headless pictures are (core/buffer_views.c), legend and all. */
  if (v->view == VIEW_STENCIL) {
    paint_stencil_view(im.rgba, im.width, im.height, v->stencil, v->stencil_count);
  } else {
    DepthRange r = {v->depth_clear, v->depth_drawn, v->depth_near, v->depth_far};
    paint_depth_view(im.rgba, im.width, im.height, v->depth, &r);
  }
  draw_image(&im, width, height);
}

/* }====== */

/* {====== the error overlay */

static int add_wrapped(char out[][160], int n, int max, const char *text, size_t len, int columns, const char *indent)
{
  if (columns > 159) columns = 159;
  int first = 1;
  while (len > 0 && n < max) {
    const char *lead = first ? "" : indent;
    int room = columns - (int)strlen(lead);
    if (room < 8) room = 8;
    size_t take = len;
    if ((int)take > room) {
      take = (size_t)room;
      /* Break at the last space that leaves a reasonable line. */
      for (size_t k = take; k > (size_t)room / 2; k--)
        if (text[k] == ' ') {
          take = k;
          break;
        }
    }
    snprintf(out[n], 160, "%s%.*s", lead, (int)take, text);
    n++;
    first = 0;
    text += take;
    len -= take;
    while (len > 0 && *text == ' ') {
      text++;
      len--;
    }
  }
  return n;
}

#define TRACEBACK_LINES 5

int error_lines(const ScriptError *e, char out[][160], int max, int columns)
{
  int n = 0;
  const char *p = e->message;
  while (*p && n < max) {
    const char *nl = strchr(p, '\n');
    size_t len = nl ? (size_t)(nl - p) : strlen(p);
    n = add_wrapped(out, n, max, p, len, columns, "  ");
    p += len;
    if (*p == '\n') p++;
  }
  int shown = 0;
  for (p = e->traceback; *p && n < max && shown <= TRACEBACK_LINES;) {
    const char *nl = strchr(p, '\n');
    size_t len = nl ? (size_t)(nl - p) : strlen(p);
    const char *line = p;
    p += len;
    if (*p == '\n') p++;
    while (len > 0 && (*line == '\t' || *line == ' ')) {
      line++;
      len--;
    }
    /* The host's own frames say nothing to the student. */
    if (len == 0 || strncmp(line, "[C]: in ?", 9) == 0) continue;
    char buf[200];
    snprintf(buf, sizeof buf, "%s%.*s", shown ? "  " : "", (int)len, line);
    n = add_wrapped(out, n, max, buf, strlen(buf), columns, "    ");
    shown++;
  }
  return n;
}

/* Opaque, so the message reads the same over any frame. */
static const GLfloat ERROR_BG[4] = {0.45f, 0, 0, 1};

#define MAX_ERROR_LINES 16

void draw_error(const ScriptError *e, int have_frame, int width, int height)
{
  char lines[MAX_ERROR_LINES + 1][160];
  /* As many as fit over the window with the reload line under them. */
  int max = (height - PAD) / LINE_H - 1;
  if (max > MAX_ERROR_LINES) max = MAX_ERROR_LINES;
  if (max < 1) max = 1;
  int n = error_lines(e, lines, max, box_columns(width));
  snprintf(lines[n++], 160, "%s", have_frame ? "save the file to reload; the last good frame is below"
                                             : "save the file to reload");
  int bh = n * LINE_H + PAD;
  box(0, height - bh, width, height, ERROR_BG);
  glColor4fv(TEXT_FG);
  overlay_add("box error %d %d %d %d\n", 0, height - bh, width, height);
  for (int i = 0; i < n; i++) {
    if (i == n - 1) glColor4f(1, 0.8f, 0.8f, 1);
    text_at(PAD, height - (i + 1) * LINE_H + 2, lines[i]);
    overlay_add("line %d %s\n", height - (i + 1) * LINE_H + 2, lines[i]);
  }
}

/* }====== */
