/* The live window's reload loop. One scene is on screen at a time; a save
 * loads the script into a fresh scene, and only when that scene has loaded
 * does it replace the old one. The new scene gets a fresh Lua state and GL
 * at OpenGL's defaults: the old subwindow's context, reset by
 * core/gl_defaults.c, when the script asks for the same buffers (that keeps
 * llvmpipe's compiled shaders: a reload shows some 5 ms after the change is
 * seen, against 40-100 ms for a new context's first frame), else a new
 * subwindow with a new context. Whatever fails, at load, init, display or
 * in a callback, the window keeps the last good frame and lays the error
 * over it; the next save tries again. */
#include "window.h"
#include "backend_glut.h"
#include "keep.h"

#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

Live live;

/* Above this many draws, entering step mode skips recording each draw's
 * source line: the trace reads the buffers around every draw. */
#define STEP_TRACE_MAX_DRAWS 2000

double live_elapsed_ms(void)
{
  return (monotonic_seconds() - live.scene_t0) * 1000.0;
}

static const char *base_name(const char *path)
{
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

static void warn_to_stderr(void *ud, const char *source, int line, const char *msg)
{
  (void)ud;
  if (line > 0) fprintf(stderr, "%s:%d: warning: %s\n", source, line, msg);
  else fprintf(stderr, "%s: warning: %s\n", source, msg);
}

static void print_to_stdout(void *ud, const char *text, size_t len)
{
  (void)ud;
  fwrite(text, 1, len, stdout);
  fflush(stdout);
}

static Surface *scene_surface(void)
{
  return live.scene ? live.scene->surface : NULL;
}

void live_redisplay(void)
{
  Surface *s = scene_surface();
  int win = s ? glut_surface_window(s) : live.top;
  if (win <= 0) return;
  int cur = glutGetWindow();
  glutSetWindow(win);
  glutPostRedisplay();
  live.redisplay_posted = 1;
  if (cur > 0 && cur != win) glutSetWindow(cur);
}

static void update_idle(void);
static void prepare_surface(Scene *n, void *ud);

/* A script that fails mid-glBegin or mid-glNewList leaves GL in a state
 * where the host's own drawing would be refused. */
static void close_open_gl(Scene *s)
{
  if (!s || !s->surface) return;
  glut_surface_make_current(s->surface);
  BindState *B = &s->bind;
  if (B->in_begin) {
    if (!B->skipping) glEnd();
    B->in_begin = B->skipping = 0;
  }
  if (B->in_list) {
    glEndList();
    B->in_list = 0;
  }
  while (glGetError() != GL_NO_ERROR) {}
}

void live_set_broken(const ScriptError *e)
{
  live.broken = 1;
  live.err = *e;
  close_open_gl(live.scene);
  /* The terminal gets the message whole (it wraps lines itself), then the
   * traceback lines the overlay shows. */
  fprintf(stderr, "%s\n", e->message);
  ScriptError rest = *e;
  rest.message[0] = '\0';
  char lines[16][160];
  int n = error_lines(&rest, lines, 16, 159);
  for (int i = 0; i < n; i++) fprintf(stderr, "%s\n", lines[i]);
  fprintf(stderr, "glsandbox: the window keeps the last good frame; save a fix to reload\n");
  update_idle();
  live_redisplay();
}

static void idle_callback(void)
{
  if (live_callback("idle", 0, NULL) == 0 && live.scene && live.scene->bind.redisplay) {
    live.scene->bind.redisplay = 0;
    live_redisplay();
  }
}

static void build_menus(void);

/* idle() runs continuously, as GLUT runs it, while the scene is healthy and
 * not frozen in step mode; without one the window sleeps between events. */
static void update_idle(void)
{
  int run = live.scene && !live.broken && !live.stepping && scene_has_callback(live.scene, "idle");
  glutIdleFunc(run ? idle_callback : NULL);
  live.idle_running = run;
}

int live_has_callback(const char *name)
{
  return live.scene && live.scene->surface && !live.broken && scene_has_callback(live.scene, name);
}

/* GLUT answers glutGetModifiers only in these. */
static int is_input_callback(const char *name)
{
  return strcmp(name, "keyboard") == 0 || strcmp(name, "special") == 0 || strcmp(name, "mouse") == 0;
}

/* After any callback: it may have registered or removed idle, set timers
 * or built menus. */
static void after_callback(void)
{
  update_idle();
  build_menus();
}

int live_callback(const char *name, int nargs, const lua_Integer *args)
{
  Scene *s = live.scene;
  if (!s || !s->surface || live.broken || !scene_has_callback(s, name)) return -1;
  glut_surface_make_current(s->surface);
  s->bind.draw_limit = -1;
  s->bind.time_ms = live_elapsed_ms();
  int input = is_input_callback(name);
  s->bind.in_input = input;
  s->bind.modifiers = input ? glutGetModifiers() : 0;
  int failed = scene_callback(s, name, nargs, args) != 0;
  s->bind.in_input = 0;
  if (failed) {
    live_set_broken(&s->err);
    return 0;
  }
  after_callback();
  /* After input, redraw whether or not the script asked: forgetting
   * glutPostRedisplay should not look like a broken keyboard(). */
  if (strcmp(name, "idle") != 0) live_redisplay();
  return 0;
}

/* GLUT's reshape for the scene's subwindow: only for a new size, since
 * scene_start already called it once for the first. */
void live_reshape(int w, int h)
{
  Scene *s = live.scene;
  if (!s || !s->surface || live.broken) return;
  glut_surface_make_current(s->surface);
  s->bind.time_ms = live_elapsed_ms();
  if (scene_reshape(s, w, h, 0) != 0) {
    live_set_broken(&s->err);
    return;
  }
  after_callback();
}

/* The script's timers in real time, from the window's 10 ms poll. */
void live_run_timers(void)
{
  Scene *s = live.scene;
  if (!s || !s->surface || live.broken || live.stepping || glut_next_timer_due(s->L) < 0) return;
  glut_surface_make_current(s->surface);
  s->bind.draw_limit = -1;
  if (scene_run_timers(s, live_elapsed_ms()) != 0) {
    live_set_broken(&s->err);
    return;
  }
  after_callback();
  if (s->bind.redisplay) {
    s->bind.redisplay = 0;
    live_redisplay();
  }
}

/* {====== menus: the script's, made real on the scene's subwindow */

static int glut_menu_ids[MAX_MENUS];
static int glut_menu_count;

static void on_menu(int value)
{
  Scene *s = live.scene;
  int id = glutGetMenu(), menu = 0;
  for (int i = 0; i < glut_menu_count; i++)
    if (glut_menu_ids[i] == id) menu = i + 1;
  if (!s || !s->surface || live.broken || !menu) return;
  glut_surface_make_current(s->surface);
  s->bind.time_ms = live_elapsed_ms();
  if (scene_menu_choice(s, menu, value) != 0) {
    live_set_broken(&s->err);
    return;
  }
  after_callback();
  live_redisplay();
}

static void drop_menus(void)
{
  for (int i = 0; i < glut_menu_count; i++) glutDestroyMenu(glut_menu_ids[i]);
  glut_menu_count = 0;
}

static void build_menus(void)
{
  Scene *s = live.scene;
  if (!s || !s->surface || !s->bind.menus.changed) return;
  s->bind.menus.changed = 0;
  int cur = glutGetWindow();
  glutSetWindow(glut_surface_window(s->surface));
  for (int b = 0; b < 3; b++) glutDetachMenu(b);
  drop_menus();
  const GlutMenus *m = &s->bind.menus;
  for (int i = 0; i < m->count; i++) {
    glut_menu_ids[i] = glutCreateMenu(on_menu);
    for (int e = 0; e < m->menu[i].nentries; e++) glutAddMenuEntry(m->menu[i].label[e], m->menu[i].value[e]);
  }
  glut_menu_count = m->count;
  for (int b = 0; b < 3; b++) {
    if (!m->attached[b]) continue;
    glutSetMenu(glut_menu_ids[m->attached[b] - 1]);
    glutAttachMenu(b);
  }
  if (cur > 0) glutSetWindow(cur);
}

/* }====== */

/* {====== the watched files: the script and everything it required */

static void watch_add(char list[][512], int *n, const char *path)
{
  for (int i = 0; i < *n; i++)
    if (strcmp(list[i], path) == 0) return;
  if (*n < WATCH_MAX_FILES) snprintf(list[(*n)++], 512, "%s", path);
}

/* A failed load may not have reached every require of the last good one:
 * watch both, so saving a fix in any of them reloads. */
static void watch_files(const Scene *attempt)
{
  char list[WATCH_MAX_FILES][512];
  int n = 0;
  watch_add(list, &n, live.args.path);
  for (int i = 0; i < attempt->nfiles; i++) watch_add(list, &n, attempt->files[i]);
  if (live.scene)
    for (int i = 0; i < live.scene->nfiles; i++) watch_add(list, &n, live.scene->files[i]);
  int same = n == live.nwatched;
  for (int i = 0; same && i < n; i++) same = strcmp(list[i], live.watched[i]) == 0;
  /* An unchanged set stays as it is: the watcher already holds the content
   * it last reported, and re-reading it now could hide a newer save. */
  if (same) return;
  const char *paths[WATCH_MAX_FILES];
  for (int i = 0; i < n; i++) {
    memcpy(live.watched[i], list[i], sizeof live.watched[i]);
    paths[i] = live.watched[i];
  }
  live.nwatched = n;
  watcher_set(live.watcher, paths, n);
}

/* }====== */

static void create_top(int w, int h)
{
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(w, h);
  glutInitWindowPosition(0, 0);
  char title[600];
  snprintf(title, sizeof title, "glsandbox: %s", base_name(live.args.path));
  live.top = glutCreateWindow(title);
  live.win_w = w;
  live.win_h = h;
  window_register_callbacks(live.top);
  glut_backend_set_parent(live.top);
}

static int same_camera(const Camera *a, const Camera *b)
{
  for (int i = 0; i < 3; i++)
    if (a->eye[i] != b->eye[i] || a->target[i] != b->target[i] || a->up[i] != b->up[i]) return 0;
  return a->fovy == b->fovy && a->znear == b->znear && a->zfar == b->zfar;
}

static void fail_before_surface(Scene *n)
{
  if (!live.top) create_top(live.args.width ? live.args.width : DEFAULT_SIZE,
                            live.args.height ? live.args.height : DEFAULT_SIZE);
  live_set_broken(&n->err);
  scene_free(n);
}

/* A save whose check crashed never reaches this process's GL context: the
 * scene on screen stays, broken, with the error over its last good frame. */
static int reject_crashing_save(void)
{
  int w = live.top ? live.win_w : live.args.width, h = live.top ? live.win_h : live.args.height;
  /* The check renders the same calls at most CHECK_MAX_SIDE a side, with
   * the window's aspect: Mesa's crashes (in glEndList) and stuck calls (a
   * glCallList of nested lists) come from the calls, not the pixel count,
   * and the lab checked at 512x512 took 34 ms a save against 5.7 at 128. */
  if (w <= 0 || h <= 0) w = h = CHECK_MAX_SIDE;
  if (w > CHECK_MAX_SIDE || h > CHECK_MAX_SIDE) {
    double k = (double)CHECK_MAX_SIDE / (w > h ? w : h);
    w = w * k < 1 ? 1 : (int)(w * k);
    h = h * k < 1 ? 1 : (int)(h * k);
  }
  ScriptError crash;
  int crashed = live_check_save(w, h, &crash) == 1;
  live.checked_at = monotonic_seconds();
  if (!crashed) return 0;
  live.loaded_at = live.started_at = live.checked_at;
  if (!live.top) create_top(live.args.width ? live.args.width : DEFAULT_SIZE,
                            live.args.height ? live.args.height : DEFAULT_SIZE);
  live_set_broken(&crash);
  return 1;
}

void live_reload(void)
{
  if (reject_crashing_save()) return;
  SceneOptions o;
  scene_options_default(&o);
  o.has_eye = live.args.has_eye;
  o.has_target = live.args.has_target;
  memcpy(o.eye, live.args.eye, sizeof o.eye);
  memcpy(o.target, live.args.target, sizeof o.target);
  o.trusted = live.args.trusted;
  o.budget = live.args.budget;
  o.warn = warn_to_stderr;
  o.print = print_to_stdout;
  o.prepare_surface = prepare_surface;
  Scene *n = scene_new(&o);
  if (!n) {
    ScriptError e;
    script_error_set(&e, "gl", live.args.path, 0, "out of memory creating the Lua state");
    if (!live.top) create_top(DEFAULT_SIZE, DEFAULT_SIZE);
    live_set_broken(&e);
    return;
  }
  if (live.scene) {
    char note[600];
    if (keep_copy(live.scene->L, n->L, note, sizeof note)) fprintf(stderr, "%s: %s\n", live.args.path, note);
  }
  int loaded = scene_load(n, live.args.path, NULL, 0) == 0;
  live.loaded_at = live.started_at = monotonic_seconds();
  watch_files(n);
  if (!loaded && !n->surface) {
    fail_before_surface(n);
    return;
  }
  /* The student's view survives unless the script moved its own camera. */
  if (loaded && live.scene && same_camera(&live.scene->script_camera, &n->script_camera)) {
    n->camera = live.scene->camera;
    n->camera_on |= live.scene->camera_on;
  }

  int started = loaded && scene_start(n) == 0;
  live.started_at = monotonic_seconds();
  if (!n->surface) {
    /* The old surface was handed on and not taken: without it the error
     * shows in the top-level window, over the last good frame. */
    glut_backend_drop_kept();
    fail_before_surface(n);
    return;
  }
  window_register_callbacks(glut_surface_window(n->surface));
  /* The new subwindow lies over the old one, so the swap shows no gap. */
  Scene *old = live.scene;
  live.scene = n;
  scene_free(old);
  int was_broken = live.broken;
  live.broken = 0;
  live.warned_owned_camera = 0;
  live.scene_t0 = monotonic_seconds();
  if (!started) {
    live_set_broken(&n->err);
  } else {
    live.recovering = was_broken;
    if (live.stepping) live_enter_step(1);
  }
  /* A kept subwindow still has the old scene's menus attached: rebuilt
   * (detached, when the new script has none) before anything can open one. */
  n->bind.menus.changed = 1;
  after_callback();
  live_redisplay();
}

/* Sizes the window for the scene and hands it the old surface, just before
 * the scene makes its own: at glutCreateWindow, or when the top level
 * ends. */
static void prepare_surface(Scene *n, void *ud)
{
  (void)ud;
  int rw = live.args.width ? live.args.width : n->bind.req_width ? n->bind.req_width : DEFAULT_SIZE;
  int rh = live.args.height ? live.args.height : n->bind.req_height ? n->bind.req_height : DEFAULT_SIZE;
  int asked_again = rw == live.req_w && rh == live.req_h;
  live.req_w = rw;
  live.req_h = rh;
  /* A window larger than the screen can't be seen, and its buffers could
   * take gigabytes: a typo in glutInitWindowSize must not cost that. */
  int sw = glutGet(GLUT_SCREEN_WIDTH), shh = glutGet(GLUT_SCREEN_HEIGHT);
  if (sw > 0 && shh > 0 && (rw > sw || rh > shh)) {
    int cw = rw < sw ? rw : sw, ch = rh < shh ? rh : shh;
    if (!asked_again)
      fprintf(stderr, "glsandbox: %dx%d is larger than the screen (%dx%d); the window is %dx%d "
              "(render headless for the full size)\n", rw, rh, sw, shh, cw, ch);
    rw = cw;
    rh = ch;
  }
  if (!live.top) {
    create_top(rw, rh);
  } else if (!asked_again) {
    /* The script asks for another size: follow it. A size the student
     * dragged the window to stays otherwise. */
    glutSetWindow(live.top);
    glutReshapeWindow(rw, rh);
    live.win_w = rw;
    live.win_h = rh;
  }
  n->opt.width = live.win_w;
  n->opt.height = live.win_h;
  /* The old scene's surface is handed on: scene_start takes it back when
   * the new script asks for the same buffers, resets it to OpenGL's
   * defaults (core/gl_defaults.c) and so keeps its compiled shaders. */
  n->opt.reuse_context = 1;
  if (live.scene && live.scene->surface) {
    surface_close(live.scene->surface);
    live.scene->surface = NULL;
  }
}

/* {====== step mode */

static void free_step_trace(void)
{
  trace_free(live.step_trace);
  live.step_trace = NULL;
}

/* Renders the frozen frame once in full with the trace on, for the number
 * of draws and the line of each. The trace is the scene's only while this
 * frame runs; every later step runs untraced with a draw limit. */
static void trace_frozen_frame(Scene *s)
{
  free_step_trace();
  glut_surface_make_current(s->surface);
  s->bind.draw_limit = -1;
  Trace *t = NULL;
  if (s->bind.draw_count <= STEP_TRACE_MAX_DRAWS)
    t = trace_new(s->spec.width, s->spec.height, s->bind.stencil_bits > 0);
  s->trace = s->bind.trace = t;
  int r = scene_frame(s, live.step_time);
  s->trace = s->bind.trace = NULL;
  if (r != 0) {
    trace_free(t);
    live_set_broken(&s->err);
    return;
  }
  live.step_trace = t;
  live.step_total = s->bind.draw_count;
}

void live_enter_step(int on)
{
  Scene *s = live.scene;
  if (!on) {
    live.stepping = 0;
    free_step_trace();
    if (s) s->bind.draw_limit = -1;
  } else if (!s || !s->surface || live.broken) {
    fprintf(stderr, "glsandbox: step mode needs a running scene; fix the error first\n");
    return;
  } else {
    int first = !live.stepping;
    if (first) live.step_time = live_elapsed_ms();
    live.stepping = 1;
    trace_frozen_frame(s);
    if (live.broken) {
      live.stepping = 0;
    } else if (first || live.step > live.step_total) {
      live.step = first ? (live.step_total > 0 ? 1 : 0) : live.step_total;
    }
  }
  update_idle();
  live_redisplay();
}

/* "glBegin(GL_QUADS)..glEnd()", "glCallList", "glutSolidCube"; a glBegin
 * draw is named by its glBegin's line. GL_POINTS is 0, so the call name,
 * not the primitive, tells a glBegin draw. */
static void draw_call_name(const TraceDraw *d, char *out, size_t n)
{
  const char *prim = strcmp(d->call, "glBegin") == 0 ? enum_name((lua_Integer)d->primitive, K_PRIMITIVE) : NULL;
  if (prim) snprintf(out, n, "%s(%s)..glEnd()", d->call, prim);
  else snprintf(out, n, "%s", d->call);
}

static const char *gl_name(GLint v, unsigned kind, char *buf, size_t n)
{
  const char *name = enum_name((lua_Integer)v, kind);
  if (name) return name;
  snprintf(buf, n, "0x%x", (unsigned)v);
  return buf;
}

static const char *on_off(GLboolean b)
{
  return b ? "on" : "off";
}

/* Joins items into lines of at most columns characters, "; " between the
 * items of a line; an item longer than a line has one of its own (the box
 * wraps it). Returns the lines written. */
static int pack_items(char items[][128], int nitems, int columns, char out[][200], int max)
{
  int n = 0;
  for (int i = 0; i < nitems && n < max; i++) {
    size_t len = strlen(items[i]);
    if (i > 0 && n > 0 && strlen(out[n - 1]) + 2 + len <= (size_t)columns) {
      size_t used = strlen(out[n - 1]);
      snprintf(out[n - 1] + used, 200 - used, "; %s", items[i]);
    } else {
      snprintf(out[n++], 200, "%s", items[i]);
    }
  }
  return n;
}

/* The state of the draw that decides which pixels it writes, as the trace
 * recorded it just after the draw: what a student compares against the
 * lab's steps. Short items, packed to the box's width. */
static int state_lines(const TraceState *st, int has_stencil, int columns, char out[][200], int max)
{
  char items[12][128], a[32], b[32], c[32];
  int k = 0;
  if (!has_stencil) {
    snprintf(items[k++], 128, "no stencil buffer");
  } else {
    if (st->stencil_test)
      snprintf(items[k++], 128, "stencil %s ref %d mask 0x%x", gl_name(st->stencil_func, K_FUNC, a, sizeof a),
               st->stencil_ref, (unsigned)st->stencil_value_mask);
    else
      snprintf(items[k++], 128, "stencil test off");
    snprintf(items[k++], 128, "op %s %s %s", gl_name(st->stencil_fail, K_STENCIL_OP, a, sizeof a),
             gl_name(st->stencil_pass_depth_fail, K_STENCIL_OP, b, sizeof b),
             gl_name(st->stencil_pass_depth_pass, K_STENCIL_OP, c, sizeof c));
    snprintf(items[k++], 128, "stencil mask 0x%x", (unsigned)st->stencil_writemask);
  }
  const GLboolean *m = st->color_writemask;
  snprintf(items[k++], 128, "colour mask %c%c%c%c", m[0] ? 'R' : '-', m[1] ? 'G' : '-', m[2] ? 'B' : '-',
           m[3] ? 'A' : '-');
  snprintf(items[k++], 128, "depth mask %s", on_off(st->depth_writemask));
  if (st->depth_test) snprintf(items[k++], 128, "depth %s", gl_name(st->depth_func, K_FUNC, a, sizeof a));
  else snprintf(items[k++], 128, "depth test off");
  if (st->blend)
    snprintf(items[k++], 128, "blend %s %s", gl_name(st->blend_src, K_BLEND_FACTOR, a, sizeof a),
             gl_name(st->blend_dst, K_BLEND_FACTOR, b, sizeof b));
  else snprintf(items[k++], 128, "blend off");
  if (st->cull_face)
    snprintf(items[k++], 128, "cull %s front %s", gl_name(st->cull_face_mode, K_FACE, a, sizeof a),
             gl_name(st->front_face, K_WINDING, b, sizeof b));
  else snprintf(items[k++], 128, "cull off");
  snprintf(items[k++], 128, "matrix %s", gl_name(st->matrix_mode, K_MATRIX_MODE, a, sizeof a));
  return pack_items(items, k, columns, out, max);
}

#define STEP_MAX_LINES 16

/* The step-mode lines: which draw, where it was issued, what it changed,
 * and (unless hidden with 's') the state it drew with. */
static int step_lines(char out[][200], int columns)
{
  int n = 0;
  const Trace *t = live.step_trace;
  if (live.step == 0) {
    snprintf(out[n++], 200, "step 0 of %d: before the first draw (clears and state calls only)", live.step_total);
  } else if (t && (size_t)live.step <= t->count) {
    const TraceDraw *d = &t->draws[live.step - 1];
    const char *src = d->source < t->nsources ? base_name(t->sources[d->source]) : "?";
    char chain[64] = "";
    size_t used = 0;
    for (int i = 1; i < d->nlines && used < sizeof chain - 12; i++)
      used += (size_t)snprintf(chain + used, sizeof chain - used, "%s%d", i == 1 ? " (called from line " : ", ", d->lines[i]);
    if (d->nlines > 1) snprintf(chain + used, sizeof chain - used, ")");
    char call[64];
    draw_call_name(d, call, sizeof call);
    snprintf(out[n++], 200, "step %d of %d: %s at %s:%d%s", live.step, live.step_total, call, src,
             d->nlines ? d->lines[0] : 0, chain);
    if (t->has_stencil)
      snprintf(out[n++], 200, "this draw changed %ld colour and %ld stencil pixels", d->changed_color, d->changed_stencil);
    else
      snprintf(out[n++], 200, "this draw changed %ld colour pixels", d->changed_color);
    if (!live.hide_state) n += state_lines(&d->state, t->has_stencil, columns, out + n, STEP_MAX_LINES - 2 - n);
  } else {
    snprintf(out[n++], 200, "step %d of %d (lines not recorded: the frame has more than %d draws)", live.step,
             live.step_total, STEP_TRACE_MAX_DRAWS);
  }
  snprintf(out[n++], 200, "n/p next/back, Home/End, Tab view, s state, F2/Esc leave");
  return n;
}

/* }====== */

static const char *const HELP_LINES[] = {
  "glsandbox keys (F1 hides this)",
  "left-drag orbit, right-drag or wheel zoom, middle- or shift-drag pan",
  "Tab  cycle the view: colour, stencil, depth",
  "F2   step mode: freeze the frame and step through its draws; s shows or hides each draw's state",
  "F3   the script's own view  F4  print --eye/--target",
  "F5   save a PNG of the window beside the script",
  "r, c, Esc: reset, print, quit (when the script has no keyboard())",
};

void live_update_title(void)
{
  char t[512];
  int n = snprintf(t, sizeof t, "glsandbox: %s | %s view", base_name(live.args.path), view_name(live.view.view));
  if (live.broken) {
    n += snprintf(t + n, sizeof t - (size_t)n, " | error at %s:%d", base_name(live.err.source[0] ? live.err.source : live.args.path),
                  live.err.line);
  } else if (live.stepping) {
    n += snprintf(t + n, sizeof t - (size_t)n, " | step %d of %d", live.step, live.step_total);
    const Trace *tr = live.step_trace;
    if (tr && live.step > 0 && (size_t)live.step <= tr->count) {
      const TraceDraw *d = &tr->draws[live.step - 1];
      n += snprintf(t + n, sizeof t - (size_t)n, " at %s:%d",
                    d->source < tr->nsources ? base_name(tr->sources[d->source]) : "?", d->nlines ? d->lines[0] : 0);
    }
  }
  if (live.mouse_inside && !live.broken && live.scene && live.scene->surface && n < (int)sizeof t - 8) {
    char value[128];
    view_describe(&live.view, &live.last_good, live.mouse_x, live.mouse_y, value, sizeof value);
    if (value[0]) snprintf(t + n, sizeof t - (size_t)n, " | %s", value);
  }
  if (strcmp(t, live.title) == 0 || !live.top) return;
  snprintf(live.title, sizeof live.title, "%s", t);
  int cur = glutGetWindow();
  glutSetWindow(live.top);
  glutSetWindowTitle(t);
  if (cur > 0 && cur != live.top) glutSetWindow(cur);
}

static void report_timing(void)
{
  if (!live.args.timing || live.change_seen <= 0) return;
  glFinish();
  double now = monotonic_seconds();
  fprintf(stderr, "glsandbox: reload shown %.1f ms after the change was seen (check %.1f, load %.1f, surface and "
          "init %.1f, frame %.1f ms; shown at monotonic %.6f s)\n", (now - live.change_seen) * 1000.0,
          (live.checked_at - live.change_seen) * 1000.0, (live.loaded_at - live.checked_at) * 1000.0,
          (live.started_at - live.loaded_at) * 1000.0,
          (now - live.started_at) * 1000.0, now);
  live.change_seen = 0;
}

/* A drag or the wheel asks for the host camera: it comes on unless
 * display() loads its own modelview, which the terminal is told. Returns
 * whether the camera may move. */
int live_camera_wanted(void)
{
  Scene *s = live.scene;
  if (!s) return 0;
  const char *why = scene_use_camera(s, 1);
  if (!why) return 1;
  if (!live.warned_owned_camera) {
    live.warned_owned_camera = 1;
    const ScriptPos *own = scene_own_view(s);
    fprintf(stderr, "glsandbox: the mouse camera can't move %s: %s (line %d); set the view with camera{...} "
            "to orbit it\n", live.args.path, why, own ? own->line : 0);
  }
  return 0;
}

static void draw_broken(int w, int h)
{
  glClearColor(0.15f, 0.15f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  draw_image(&live.last_good, w, h);
  draw_error(&live.err, live.last_good.rgba != NULL, w, h);
}

void live_display(void)
{
  Scene *s = live.scene;
  /* An old subwindow waiting for freeglut to destroy it draws nothing. */
  if (!s || !s->surface || glutGetWindow() != glut_surface_window(s->surface)) return;
  live.redisplay_posted = 0;
  int w = s->spec.width, h = s->spec.height;
  if (!live.broken) {
    s->bind.draw_limit = live.stepping ? live.step : -1;
    if (scene_frame(s, live.stepping ? live.step_time : live_elapsed_ms()) != 0) live_set_broken(&s->err);
  }
  if (!live.broken) {
    int have_view = view_buffer_read(&live.view, s) == 0;
    /* A partial frame in step mode is not a frame to fall back on. */
    if (have_view && !live.stepping && image_store(&live.last_good, w, h) == 0)
      memcpy(live.last_good.rgba, live.view.rgba, (size_t)w * (size_t)h * 4);
    overlay_frame_begin(w, h);
    if (host_draw_begin(w, h)) {
      if (have_view) draw_view(&live.view, w, h);
      if (live.stepping) {
        char lines[STEP_MAX_LINES][200];
        const char *ptr[STEP_MAX_LINES];
        int n = step_lines(lines, box_columns(w));
        for (int i = 0; i < n; i++) ptr[i] = lines[i];
        draw_text_box("step", ptr, n, 1, w, h);
      } else if (live.show_help) {
        draw_text_box("help", HELP_LINES, (int)(sizeof HELP_LINES / sizeof HELP_LINES[0]), 1, w, h);
      }
      if (live.shot_wanted) shot_save(w, h);
      shot_draw_note(w, h);
      host_draw_end();
    }
    overlay_frame_end();
    if (live.recovering) {
      fprintf(stderr, "glsandbox: %s runs again\n", live.args.path);
      live.recovering = 0;
    }
    if (s->bind.redisplay && !live.stepping) {
      s->bind.redisplay = 0;
      glutPostRedisplay();
      live.redisplay_posted = 1;
    }
  } else {
    host_draw_takeover(w, h);
    overlay_frame_begin(w, h);
    draw_broken(w, h);
    if (live.shot_wanted) shot_save(w, h);
    shot_draw_note(w, h);
    overlay_frame_end();
  }
  surface_present(s->surface);
  report_timing();
  live_update_title();
  /* Mesa's window-system buffers take a new window size at the swap, so the
   * first frame after a resize is drawn at the old size: draw one more. */
  if (live.frames_after_resize > 0 && --live.frames_after_resize > 0) {
    glutPostRedisplay();
    live.redisplay_posted = 1;
  }
}

void live_display_top(void)
{
  if (live.top <= 0 || glutGetWindow() != live.top) return;
  if (!scene_surface()) live.redisplay_posted = 0;
  host_draw_takeover(live.win_w, live.win_h);
  if (live.broken && !scene_surface()) {
    overlay_frame_begin(live.win_w, live.win_h);
    draw_broken(live.win_w, live.win_h);
    if (live.shot_wanted) shot_save(live.win_w, live.win_h);
    shot_draw_note(live.win_w, live.win_h);
    overlay_frame_end();
  } else {
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glutSwapBuffers();
  if (!scene_surface()) report_timing();
  live_update_title();
}
