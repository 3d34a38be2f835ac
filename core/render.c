#include "render.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void list_add(StringList *l, const char *s)
{
  if (l->count == l->cap) {
    int cap = l->cap ? l->cap * 2 : 8;
    char **items = realloc(l->items, (size_t)cap * sizeof *items);
    if (!items) return;
    l->items = items;
    l->cap = cap;
  }
  char *copy = strdup(s);
  if (copy) l->items[l->count++] = copy;
}

/* The bindings' warning log has dropped repeats and capped the count. */
static void collect_warning(void *ud, const char *source, int line, const char *msg)
{
  RenderResult *r = ud;
  char text[1024];
  if (line > 0) snprintf(text, sizeof text, "%s:%d: warning: %s", source, line, msg);
  else snprintf(text, sizeof text, "%s: warning: %s", source, msg);
  list_add(&r->warnings, text);
}

typedef struct {
  RenderResult *result;
  FILE *echo;
} PrintSink;

static void capture_print(void *ud, const char *text, size_t len)
{
  PrintSink *sink = ud;
  RenderResult *r = sink->result;
  if (sink->echo) fwrite(text, 1, len, sink->echo);
  if (r->output_len >= MAX_CAPTURED_OUTPUT) return;
  size_t room = MAX_CAPTURED_OUTPUT - r->output_len;
  if (len > room) len = room;
  char *grown = realloc(r->output, r->output_len + len + 1);
  if (!grown) return;
  memcpy(grown + r->output_len, text, len);
  r->output = grown;
  r->output_len += len;
  r->output[r->output_len] = '\0';
}

static lua_State *volatile active_script;

lua_State *render_active_script(void)
{
  return active_script;
}

void render_request_default(RenderRequest *r)
{
  memset(r, 0, sizeof *r);
  scene_options_default(&r->scene);
  r->frames = 1;
  r->hand_last = -1;
  r->trace_handed = -1;
}

static Frame *capture(Scene *s, ScriptError *err)
{
  /* Depth is left out where the caller reads none (the grader without a
   * depth test): a 4-byte-a-pixel read back and a buffer saved a frame. */
  Frame *f = frame_alloc(s->spec.width, s->spec.height, s->bind.depth_bits > 0 && !s->opt.skip_depth,
                         s->bind.stencil_bits > 0);
  if (!f) {
    script_error_set(err, "gl", s->path, 0, "out of memory reading back a %dx%d frame", s->spec.width, s->spec.height);
    return NULL;
  }
  f->depth_bits = s->bind.depth_bits;
  f->stencil_bits = s->bind.stencil_bits;
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &f->depth_clear);
  if (scene_read_rgba(s, f->rgba) || (f->depth && scene_read_depth(s, f->depth)) ||
      (f->stencil && scene_read_stencil(s, f->stencil))) {
    frame_free(f);
    script_error_set(err, "gl", s->path, 0, "glReadPixels failed");
    return NULL;
  }
  return f;
}

/* The frame at the scene's own size: supersampled renders box-filtered. */
static Frame *capture_sized(Scene *s, ScriptError *err)
{
  Frame *f = capture(s, err);
  if (f && s->opt.supersample > 1) {
    Frame *small = frame_downsample(f, s->opt.supersample);
    frame_free(f);
    f = small;
    if (!f) script_error_set(err, "gl", s->path, 0, "out of memory downsampling");
  }
  return f;
}

static Frame *capture_final(Scene *s, ScriptError *err)
{
  Frame *f = capture_sized(s, err);
  if (f && s->trace) {
    f->trace = s->trace;
    s->trace = NULL;
    s->bind.trace = NULL;
  }
  return f;
}

static int hand_over(const RenderRequest *req, Scene *s, int index)
{
  Frame *f = capture_sized(s, &s->err);
  if (!f) return -1;
  if (s->trace && index == req->trace_handed) {  /* the traced frame: its trace goes with it */
    f->trace = s->trace;
    s->trace = NULL;
    s->bind.trace = NULL;
  }
  char why[1024] = "";
  if (req->on_frame(req->on_frame_ud, index, f, why, sizeof why) == 0) return 0;
  script_error_set(&s->err, "output", s->path, 0, "%s", why[0] ? why : "writing a frame of the sequence failed");
  return -1;
}

static int move_camera(Scene *s, const RenderRequest *req, int i)
{
  Camera c = s->camera;
  memcpy(c.eye, req->camera_path[i][0], sizeof c.eye);
  memcpy(c.target, req->camera_path[i][1], sizeof c.target);
  const char *err = camera_check(&c);
  if (err) {
    script_error_set(&s->err, "usage", s->path, 0, "the camera path's frame %d is degenerate: %s (eye %g,%g,%g, "
                     "target %g,%g,%g)", i + 1, err, c.eye[0], c.eye[1], c.eye[2], c.target[0], c.target[1],
                     c.target[2]);
    return -1;
  }
  s->camera = c;
  s->camera_on = 1;
  return 0;
}

/* The clicks of the request, each a press and a release at its place, as
 * GLUT reports a click in the window. Nothing is traced, left out or
 * forced meanwhile: the trace and the grader's `only` and `force` are the
 * last display()'s, and a pick drawn in the callback draws as the script
 * set it up. */
enum { CLICK_DOWN = 0, CLICK_UP = 1 };  /* GLUT_DOWN, GLUT_UP */

static int deliver_clicks(Scene *s, const RenderRequest *req, double now_ms)
{
  BindState *B = &s->bind;
  /* A supersampled render draws at ss times the size: a click lands on
   * the middle of its pixel's ss x ss block. */
  int ss = s->opt.supersample > 1 ? s->opt.supersample : 1;
  int w = B->width / ss, h = B->height / ss;
  for (int i = 0; i < req->nclicks; i++) {
    const RenderClick *c = &req->clicks[i];
    if (c->x < 0 || c->y < 0 || c->x >= w || c->y >= h) {
      script_error_set(&s->err, "usage", s->path, 0, "click %d at (%d, %d) is outside the %dx%d window: a click is "
                       "in window coordinates, x in 0..%d and y in 0..%d from the top, as GLUT gives them", i + 1,
                       c->x, c->y, w, h, w - 1, h - 1);
      return -1;
    }
  }
  if (!scene_has_callback(s, "mouse")) return 0;  /* GLUT calls nothing that was not registered */
  Trace *trace = B->trace;
  const unsigned char *only = B->draw_only;
  int limit = B->draw_limit;
  unsigned char force[DRAW_FORCE_N];
  memcpy(force, B->draw_force, sizeof force);
  B->trace = NULL;
  B->draw_only = NULL;
  B->draw_limit = -1;
  memset(B->draw_force, DRAW_AS_SCRIPT, sizeof B->draw_force);
  B->time_ms = now_ms;
  int rc = 0;
  for (int i = 0; rc == 0 && i < req->nclicks; i++) {
    for (int up = 0; rc == 0 && up < 2; up++) {
      lua_Integer a[4] = {req->clicks[i].button, up ? CLICK_UP : CLICK_DOWN, req->clicks[i].x * ss + ss / 2,
                          req->clicks[i].y * ss + ss / 2};
      B->in_input = 1;
      B->modifiers = 0;
      rc = scene_callback(s, "mouse", 4, a);
      B->in_input = 0;
    }
  }
  B->trace = trace;
  B->draw_only = only;
  B->draw_limit = limit;
  memcpy(B->draw_force, force, sizeof force);
  return rc;
}

int render_run(const RenderRequest *req, RenderResult *result)
{
  memset(result, 0, sizeof *result);
  double t0 = monotonic_seconds();
  PrintSink sink = {result, req->echo ? (req->echo_to_stderr ? stderr : stdout) : NULL};
  SceneOptions o = req->scene;
  o.warn = collect_warning;
  o.warn_ud = result;
  o.print = capture_print;
  o.print_ud = &sink;
  Scene *s = scene_new(&o);
  if (!s) {
    script_error_set(&result->err, "gl", req->path, 0, "out of memory creating the Lua state");
    return -1;
  }
  active_script = s->L;
  int frames = req->frames < 1 ? 1 : req->frames;
  if (frames < req->npath + 1) frames = req->npath + 1;
  int ok = scene_load(s, req->path, req->text, req->text_len) == 0 && scene_start(s) == 0;
  if (ok && req->timing) {
    result->frame_ms = calloc((size_t)frames, sizeof *result->frame_ms);
    if (!result->frame_ms) {
      script_error_set(&s->err, "gl", s->path, 0, "out of memory for %d frame times", frames);
      ok = 0;
    }
  }
  int every = req->every < 1 ? 1 : req->every;
  int traced = req->trace_handed >= 0 ? req->trace_handed * every : frames - 1;
  Camera final_camera = s->camera;
  int final_on = s->camera_on;
  for (int i = 0; ok && i < frames; i++) {
    if (i < req->npath) ok = move_camera(s, req, i) == 0;
    else if (i == req->npath && i > 0) {
      s->camera = final_camera;
      s->camera_on = final_on;
    }
    /* One frame is traced: the last (the one written), or the handed one asked for. */
    if (s->trace) s->bind.trace = i == traced ? s->trace : NULL;
    /* One pass of GLUT's main loop per frame, at 60 Hz in simulated time:
     * the timers due, the display, then idle. */
    double now = (req->time + i / 60.0) * 1000.0;
    if (i == frames - 1 && req->nclicks) ok = deliver_clicks(s, req, now) == 0;
    ok = ok && scene_run_timers(s, now) == 0;
    double frame_start = req->timing ? monotonic_seconds() : 0;
    ok = ok && scene_frame(s, now) == 0;
    if (ok && req->timing) {
      /* llvmpipe draws when flushed: a frame's time ends when it is done. */
      surface_present(s->surface);
      result->frame_ms[result->nframe_ms++] = (monotonic_seconds() - frame_start) * 1000.0;
    }
    int handed = i / every;
    if (ok && req->on_frame && i % every == 0 && handed >= req->hand_first &&
        (req->hand_last < 0 || handed <= req->hand_last))
      ok = hand_over(req, s, handed) == 0;
    if (ok && i < frames - 1) ok = scene_idle(s, now) == 0;
  }
  result->camera = s->script_asked_camera ? RENDER_CAMERA_SCRIPT : s->camera_on ? RENDER_CAMERA_OPTIONS : RENDER_CAMERA_NONE;
  Frame *f = ok ? capture_final(s, &s->err) : NULL;
  result->err = s->err;
  result->mouse_callback = s->L && scene_has_callback(s, "mouse");
  if (s->bind.selections.count || s->bind.selections.dropped) {
    result->selections = malloc(sizeof *result->selections);
    if (result->selections) *result->selections = s->bind.selections;
  }
  result->nfiles = s->nfiles;
  memcpy(result->files, s->files, sizeof result->files);
  active_script = NULL;
  scene_free(s);
  result->frame = f;
  result->seconds = monotonic_seconds() - t0;
  return f ? 0 : -1;
}

void render_result_free(RenderResult *r)
{
  frame_free(r->frame);
  r->frame = NULL;
  for (int i = 0; i < r->warnings.count; i++) free(r->warnings.items[i]);
  free(r->warnings.items);
  r->warnings.items = NULL;
  r->warnings.count = r->warnings.cap = 0;
  free(r->output);
  r->output = NULL;
  free(r->frame_ms);
  r->frame_ms = NULL;
  free(r->selections);
  r->selections = NULL;
  r->nframe_ms = 0;
}
