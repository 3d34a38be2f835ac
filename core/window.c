/* glsandbox's window executable (`glsandbox run SCRIPT`, exec'd by the
 * headless one): a freeglut window showing a scene that reloads on save.
 *
 * This file is the GLUT side: main, the input callbacks and the camera
 * controls. The reload loop is window_live.c; the drawing over the scene,
 * window_views.c. Keys (also in scripts/glsandbox/run_help.lua):
 *   Tab  cycle the buffer view       F1  key help
 *   F2   step mode on/off            F3  the script's own view   F4  print the camera
 *   F5   save a PNG of the window beside the script (window_shot.c)
 *   r, c, Esc: reset, print, quit: only when the script has no keyboard(),
 *        since a script's own keys come first.
 *   In step mode: n/Right, p/Left, Home, End, Esc, s (the draw's state);
 *   the script is frozen. */
#include "window.h"
#include "sandbox.h"
#include "backend_glut.h"
#include "../bindings/alpha_mask.h"

#include <GL/freeglut.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ORBIT_RADIANS_PER_PIXEL 0.01
#define ZOOM_PER_PIXEL 0.01       /* right-drag: exp(dy * this) */
#define ZOOM_PER_WHEEL_STEP 0.9

/* {====== camera controls */

static int drag_button = -1, drag_x, drag_y, drag_pan;

static Camera *camera(void)
{
  return live.scene ? &live.scene->camera : NULL;
}

/* F3 and 'r': the script's own view back, its camera{} or, without one,
 * GL's matrices as the script leaves them. */
static void reset_camera(void)
{
  Scene *s = live.scene;
  if (!s) return;
  if (s->surface && !live.broken) {
    glut_surface_make_current(s->surface);
    if (scene_use_camera(s, 0)) live_set_broken(&s->err);
  }
  if (live.args.has_eye) memcpy(s->camera.eye, live.args.eye, sizeof s->camera.eye);
  if (live.args.has_target) memcpy(s->camera.target, live.args.target, sizeof s->camera.target);
  if (camera_check(&s->camera)) s->camera = s->script_camera;
  live_redisplay();
}

/* Ready to paste into render, watch or a grading spec. */
static void print_camera(void)
{
  Camera *c = camera();
  if (!c) return;
  printf("--eye %.6g,%.6g,%.6g --target %.6g,%.6g,%.6g\n", c->eye[0], c->eye[1], c->eye[2], c->target[0],
         c->target[1], c->target[2]);
  fflush(stdout);
}

static void on_mouse(int button, int state, int x, int y)
{
  if (!live.stepping && live_has_callback("mouse")) {
    lua_Integer a[4] = {button, state, x, y};
    live_callback("mouse", 4, a);
  }
  if (state == GLUT_DOWN && button <= GLUT_RIGHT_BUTTON) {
    drag_button = button;
    drag_x = x;
    drag_y = y;
    drag_pan = button == GLUT_MIDDLE_BUTTON || (button == GLUT_LEFT_BUTTON && (glutGetModifiers() & GLUT_ACTIVE_SHIFT));
  } else if (state == GLUT_UP && button == drag_button) {
    drag_button = -1;
  }
}

static void track_mouse(int x, int y)
{
  live.mouse_x = x;
  live.mouse_y = y;
  live.mouse_inside = 1;
}

static void on_motion(int x, int y)
{
  track_mouse(x, y);
  Camera *c = camera();
  if (c && drag_button >= 0 && live_camera_wanted()) {
    int dx = x - drag_x, dy = y - drag_y;
    drag_x = x;
    drag_y = y;
    int h = live.win_h > 0 ? live.win_h : 1;
    if (drag_pan) {
      /* Scaled so the point under the cursor at the target's distance
       * follows the cursor. */
      double per_pixel = 2.0 * tan(c->fovy * 3.14159265358979323846 / 360.0) / h;
      camera_pan(c, -dx * per_pixel, dy * per_pixel);
    } else if (drag_button == GLUT_LEFT_BUTTON) {
      camera_orbit(c, -dx * ORBIT_RADIANS_PER_PIXEL, dy * ORBIT_RADIANS_PER_PIXEL);
    } else if (drag_button == GLUT_RIGHT_BUTTON) {
      camera_zoom(c, exp(dy * ZOOM_PER_PIXEL));
    }
    live_redisplay();
  }
  if (!live.stepping && live_has_callback("motion")) {
    lua_Integer a[2] = {x, y};
    live_callback("motion", 2, a);
  }
  live_update_title();
}

static void on_passive_motion(int x, int y)
{
  track_mouse(x, y);
  if (!live.stepping && live_has_callback("passivemotion")) {
    lua_Integer a[2] = {x, y};
    live_callback("passivemotion", 2, a);
  }
  live_update_title();
}

static void on_entry(int state)
{
  live.mouse_inside = state == GLUT_ENTERED;
  if (!live.stepping && live_has_callback("entry")) {
    lua_Integer a[1] = {state};
    live_callback("entry", 1, a);
  }
  live_update_title();
}

static void on_wheel(int wheel, int direction, int x, int y)
{
  (void)wheel;
  (void)x;
  (void)y;
  Camera *c = camera();
  if (!c || !live_camera_wanted()) return;
  camera_zoom(c, direction > 0 ? ZOOM_PER_WHEEL_STEP : 1.0 / ZOOM_PER_WHEEL_STEP);
  live_redisplay();
}

/* }====== */

/* {====== keys */

static void cycle_view(void)
{
  live.view.view = (BufferView)((live.view.view + 1) % VIEW_COUNT);
  live_redisplay();
  live_update_title();
}

static void step_by(int delta)
{
  int k = live.step + delta;
  if (k < 0) k = 0;
  if (k > live.step_total) k = live.step_total;
  live.step = k;
  live_redisplay();
}

static void on_keyboard(unsigned char key, int x, int y)
{
  if (key == '\t') {
    cycle_view();
    return;
  }
  if (live.stepping) {
    switch (key) {
    case 'n': step_by(1); break;
    case 'p': step_by(-1); break;
    case 27: live_enter_step(0); break;
    case 'r': reset_camera(); break;
    case 'c': print_camera(); break;
    case 's':
      live.hide_state = !live.hide_state;
      live_redisplay();
      break;
    default: break;
    }
    return;
  }
  if (live_has_callback("keyboard")) {
    lua_Integer a[3] = {key, x, y};
    live_callback("keyboard", 3, a);
    return;
  }
  switch (key) {
  case 'r': reset_camera(); break;
  case 'c': print_camera(); break;
  case 27: glutLeaveMainLoop(); break;
  default: break;
  }
}

static void on_special(int key, int x, int y)
{
  switch (key) {
  case GLUT_KEY_F1:
    live.show_help = !live.show_help;
    live_redisplay();
    return;
  case GLUT_KEY_F2: live_enter_step(!live.stepping); return;
  case GLUT_KEY_F3: reset_camera(); return;
  case GLUT_KEY_F4: print_camera(); return;
  case GLUT_KEY_F5:
    live.shot_wanted = 1;
    live_redisplay();
    return;
  default: break;
  }
  if (live.stepping) {
    switch (key) {
    case GLUT_KEY_RIGHT: step_by(1); break;
    case GLUT_KEY_LEFT: step_by(-1); break;
    case GLUT_KEY_HOME: step_by(-live.step_total); break;
    case GLUT_KEY_END: step_by(live.step_total); break;
    default: break;
    }
    return;
  }
  if (live_has_callback("special")) {
    lua_Integer a[3] = {key, x, y};
    live_callback("special", 3, a);
  }
}

/* }====== */

/* {====== windows */

static void on_display(void)
{
  if (glutGetWindow() == live.top) live_display_top();
  else live_display();
}

static void on_reshape(int w, int h)
{
  if (w < 1 || h < 1) return;
  if (glutGetWindow() == live.top) {
    live.win_w = w;
    live.win_h = h;
    glViewport(0, 0, w, h);
    Scene *s = live.scene;
    char why[128];
    if (s && s->surface && surface_resize(s->surface, w, h, why, sizeof why) != 0)
      fprintf(stderr, "glsandbox: cannot resize the scene: %s\n", why);
    return;
  }
  Scene *s = live.scene;
  if (!s || !s->surface || glutGetWindow() != glut_surface_window(s->surface)) return;
  s->spec.width = s->bind.width = w;
  s->spec.height = s->bind.height = h;
  if (!s->spec.alpha) alpha_hidden_start();  /* a resized buffer's alpha is undefined */
  live.frames_after_resize = 2;
  live_reshape(w, h);
  if (live.stepping && !live.broken) live_enter_step(1);  /* the trace was made at the old size */
  live_redisplay();
}

void window_register_callbacks(int window)
{
  int cur = glutGetWindow();
  glutSetWindow(window);
  glutDisplayFunc(on_display);
  glutReshapeFunc(on_reshape);
  glutKeyboardFunc(on_keyboard);
  glutSpecialFunc(on_special);
  glutMouseFunc(on_mouse);
  glutMotionFunc(on_motion);
  glutPassiveMotionFunc(on_passive_motion);
  glutEntryFunc(on_entry);
  glutMouseWheelFunc(on_wheel);
  if (cur > 0 && cur != window) glutSetWindow(cur);
}

/* How long the poll may sleep: not at all while GLUT has work of ours to
 * do (a frame asked for, idle() running, X events already read), else
 * until the script's next timer, at most WINDOW_NAP_MS. */
static int nap_ms(Display *dpy)
{
  if (live.redisplay_posted || live.idle_running || live.frames_after_resize > 0) return 0;
  /* Flushes what GLUT has sent, and counts what Xlib has already read. */
  if (!dpy || XEventsQueued(dpy, QueuedAfterFlush) > 0) return 0;
  int ms = WINDOW_NAP_MS;
  if (live.scene && !live.broken && !live.stepping && live.scene->L) {
    double due = glut_next_timer_due(live.scene->L);
    if (due >= 0) {
      double left = due - live_elapsed_ms();
      if (left < ms) ms = left <= 0 ? 0 : (int)left;
    }
  }
  return ms;
}

/* Sleeps up to ms on the X connection and the watcher's descriptor: back
 * as soon as either has something. Polling the files instead, it looks
 * again every WATCH_POLL_MS. */
static void nap(Display *dpy, int ms)
{
  int wfd = watcher_fd(live.watcher);
  if (wfd < 0 && ms > WATCH_POLL_MS) ms = WATCH_POLL_MS;
  struct pollfd fds[2] = {{ConnectionNumber(dpy), POLLIN, 0}, {wfd, POLLIN, 0}};
  if (poll(fds, wfd >= 0 ? 2 : 1, ms) < 0) {
    /* A signal, or no descriptor to sleep on: GLUT's timer paces the polls. */
  }
}

static void on_poll(int value)
{
  (void)value;
  /* One look, no sleep: a save under way waits only its settle time. */
  int changed = watcher_wait(live.watcher, 0);
  if (changed >= 0) {
    live.change_seen = monotonic_seconds();
    live_reload();
  }
  live_run_timers();
  Display *dpy = glXGetCurrentDisplay();
  /* Right after a reload the next look comes without a nap: a save made
   * while it rendered is seen now, not a poll later. */
  int ms = changed >= 0 ? 0 : nap_ms(dpy);
  if (ms > 0) nap(dpy, ms);
  glutTimerFunc(WINDOW_POLL_MS, on_poll, 0);
}

/* freeglut's fatal errors (no display, no visual) end the process; they
 * are said in glsandbox's words first. */
static void on_glut_error(const char *fmt, va_list ap)
{
  fprintf(stderr, "glsandbox run: the window system failed: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n  render headless instead: glsandbox render %s -o out.png\n", live.args.path ? live.args.path : "SCRIPT");
  exit(2);
}

static void on_glut_warning(const char *fmt, va_list ap)
{
  fprintf(stderr, "glsandbox run: freeglut: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
}

/* }====== */

int main(int argc, char **argv)
{
  /* As in core/main.c: Mesa's immediate mode frees and regrows its vertex
   * storage every frame, and glibc's default trim makes each regrowth fault
   * the pages in again. */
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  /* A callback stuck inside a C function past its time budget (the hook
   * can't stop it there) ends the window with the message, not a freeze. */
  sandbox_watchdog(1);
  setvbuf(stdout, NULL, _IOLBF, 0);
  int status = window_args_parse(argc, argv, &live.args);
  if (status >= 0) return status;
  const char *display = getenv("DISPLAY");
  if (!display || !*display) {
    fprintf(stderr, "glsandbox run: no display to open a window on (DISPLAY is not set)\n"
            "  render headless instead: glsandbox render %s -o out.png, or re-render on every save with "
            "glsandbox watch %s -o out.png\n", live.args.path, live.args.path);
    return 2;
  }
  overlay_log_enable(live.args.print_overlay);
  glutInitErrorFunc(on_glut_error);
  glutInitWarningFunc(on_glut_warning);
  /* GLUT's own options (-display, -geometry) are not glsandbox's. */
  int glut_argc = 1;
  char *glut_argv[] = {argv[0], NULL};
  glutInit(&glut_argc, glut_argv);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  live.watcher = watcher_new(live.args.polling);
  if (!live.watcher) {
    fprintf(stderr, "glsandbox run: out of memory\n");
    return 3;
  }
  live_reload();
  fprintf(stderr, "glsandbox: showing %s; saving it reloads (%s). Tab: buffer view, F2: step mode, F1: keys\n",
          live.args.path, watcher_mode(live.watcher));
  glutTimerFunc(WINDOW_POLL_MS, on_poll, 0);
  glutMainLoop();
  return 0;
}
