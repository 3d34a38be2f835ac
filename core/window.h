/* The live window (`glsandbox run SCRIPT`): what its files share.
 *
 *   window.c        main and the GLUT callbacks: keys, mouse, camera
 *   window_args.c   the command line
 *   window_live.c   the reload loop: scenes, errors, the last good frame
 *   window_views.c  host drawing over the scene: buffer views, legends,
 *                   the error overlay, the step-mode line
 *   window_shot.c   F5: the screenshot beside the script
 *   backend_glut.c  scene surfaces as GLUT subwindows
 */
#ifndef GLSANDBOX_WINDOW_H
#define GLSANDBOX_WINDOW_H

#include "scene.h"
#include "watch.h"

typedef enum { VIEW_COLOR, VIEW_STENCIL, VIEW_DEPTH, VIEW_COUNT } BufferView;

/* {====== window_args.c */

typedef struct {
  const char *path;
  int width, height;              /* --size, or 0: the script's glutInitWindowSize */
  int has_eye, has_target;
  double eye[3], target[3];
  int trusted;
  Budget budget;                  /* --max-instructions, --max-memory, --max-seconds */
  int polling;                    /* --polling: stat the files instead of inotify */
  int timing;                     /* --timing: print when each reload's frame is shown */
  int print_overlay;              /* --print-overlay: print the text drawn over the scene */
} WindowArgs;

/* Returns -1 when the window should open, else the exit status (0 after
 * --help, 2 after a usage error, both already printed). */
int window_args_parse(int argc, char **argv, WindowArgs *a);

/* }====== */

/* {====== window_views.c */

/* A colour image, bottom row first as glReadPixels gives it. */
typedef struct {
  int width, height;
  unsigned char *rgba;
} Image;

int image_store(Image *im, int width, int height);   /* (re)allocates; 0 or -1 */
void image_clear(Image *im);

/* The viewed buffer as last read back, for drawing and for the value under
 * the mouse. */
typedef struct {
  BufferView view;
  int width, height;
  int present;                    /* the scene has this buffer */
  unsigned char *rgba;            /* colour, read with every view */
  unsigned char *stencil;
  float *depth;
  float depth_clear, depth_near, depth_far;
  int depth_drawn;                /* pixels whose depth is not the clear value */
  long stencil_count[256];
  size_t cap;
} ViewBuffer;

void view_buffer_free(ViewBuffer *v);
/* Reads the viewed buffer of the scene's surface (current context). */
int view_buffer_read(ViewBuffer *v, Scene *s);
/* "stencil 1", "depth 0.9532", "rgb 255 102 102": x, y in window pixels,
 * y = 0 the top row as GLUT reports the mouse. */
void view_describe(const ViewBuffer *v, const Image *color, int x, int y, char *out, size_t n);
const char *view_name(BufferView v);

/* Host drawing: every bit of GL state the script may have set is saved by
 * host_draw_begin and put back by host_draw_end, so the script's next
 * frame starts where its last one ended. Returns 0 when the state can't be
 * saved (the script filled the attribute stack); then draw nothing. */
int host_draw_begin(int width, int height);
void host_draw_end(void);
/* The same state without saving the old: for a scene that has failed and
 * whose state no longer matters, and for the host's own window. */
void host_draw_takeover(int width, int height);
void draw_image(const Image *im, int width, int height);
void draw_view(const ViewBuffer *v, int width, int height);
void draw_error(const ScriptError *e, int have_frame, int width, int height);
/* Lines of text in a dark, framed box, from the top-left (top != 0) or the
 * bottom-left corner, wrapped to the window's width; kind names the box
 * for the overlay log. */
/* The characters of the font that fit across a box in a window this wide. */
int box_columns(int width);
void draw_text_box(const char *kind, const char *const *lines, int n, int top, int width, int height);
/* The overlay log (run --print-overlay): each frame's boxes, their place
 * in window pixels (x0 y0 x1 y1, y up from the bottom row) and each line
 * with its baseline, printed to stdout when it differs from the last:
 *   overlay WxH / box KIND x0 y0 x1 y1 / line BASELINE TEXT / end */
void overlay_log_enable(int on);
void overlay_frame_begin(int width, int height);
void overlay_frame_end(void);
/* The error as the overlay shows it: message, then the first traceback
 * lines. Returns the number of lines written into out. */
int error_lines(const ScriptError *e, char out[][160], int max, int columns);

/* }====== */

/* {====== window_live.c */

/* The watcher is asked between GLUT's rounds of events and work; while
 * there is nothing else to do, the poll sleeps on the inotify descriptor
 * and the X connection together, up to WINDOW_NAP_MS, so a save is seen
 * the moment it is done and input wakes the window as before. (freeglut
 * offers no way to wait on a descriptor of its caller's.) */
#define WINDOW_POLL_MS 1
#define WINDOW_NAP_MS 16

typedef struct {
  WindowArgs args;
  int top;                        /* the top-level window */
  int win_w, win_h;               /* its size */
  int req_w, req_h;               /* the size the last loaded script asked for */
  Scene *scene;                   /* on screen; NULL until a script has started */
  int broken;                     /* the scene failed: show last_good and err */
  ScriptError err;
  Image last_good;
  ViewBuffer view;
  Watcher *watcher;
  char watched[WATCH_MAX_FILES][512];
  int nwatched;
  double scene_t0;                /* GLUT_ELAPSED_TIME counts from here */
  double change_seen;             /* monotonic time the watcher reported, or 0 */
  double checked_at;              /* --timing: when the save's check ended */
  double loaded_at, started_at;   /* --timing: when the reload's load and start ended */
  int recovering;                 /* say so when the next frame succeeds */
  int frames_after_resize;        /* frames still to draw at a new size */
  int warned_owned_camera;
  /* Step mode: the frame frozen at step_time, drawn up to `step` draws. */
  int stepping, step, step_total;
  double step_time;
  Trace *step_trace;              /* the frozen frame's draws, for their lines */
  int show_help;
  int redisplay_posted;           /* a frame is asked for and not drawn yet */
  int idle_running;               /* the script's idle() runs between events */
  int shot_wanted;                /* F5: save the next frame drawn (window_shot.c) */
  char note[1600];                /* what the last F5 did, shown for a few seconds */
  int note_failed;
  int hide_state;                 /* step mode without the draw's GL state ('s') */
  int mouse_x, mouse_y, mouse_inside;
  char title[512];
} Live;

extern Live live;

/* Loads (or reloads) the script: a fresh Lua state and, once it loads, a
 * fresh surface; keep and the camera carry over. */
void live_reload(void);
/* Renders and shows one frame of the scene window (its display callback). */
void live_display(void);
/* The top-level window's own frame: only seen while no scene surface exists. */
void live_display_top(void);
void live_set_broken(const ScriptError *e);
/* Runs a script callback; an error breaks the scene. Returns 0 if it ran. */
int live_callback(const char *name, int nargs, const lua_Integer *args);
/* The scene on screen is healthy and defines this callback. */
int live_has_callback(const char *name);
void live_redisplay(void);
void live_update_title(void);
void live_enter_step(int on);
/* The mouse asks for the host camera: whether it may move (else why is
 * said once per scene). */
int live_camera_wanted(void);
/* GLUT's reshape of the scene's subwindow, for a new size. */
void live_reshape(int w, int h);
/* Runs the script's timers that are due. */
void live_run_timers(void);
double live_elapsed_ms(void);
/* Defined in window.c: registers the input callbacks on a new window. */
void window_register_callbacks(int window);

/* }====== */

/* {====== window_shot.c */

/* Saves the frame just drawn (current context, width x height) beside the
 * script and sets the note that says where, or why it could not. */
void shot_save(int width, int height);
/* The note, in a box at the bottom-left, while it lasts. */
void shot_draw_note(int width, int height);

/* }====== */

/* {====== window_check.c */

#define CHECK_MAX_SIDE 128        /* pixels: the save check's largest side */

/* Renders the script once in the check process (a headless process with a
 * renderer of its own) at width x height (0 x 0: the script's size).
 * Returns 1 when that crashed, with e filled ("path:line: the renderer
 * crashed ..."): the save must not reach the window's context. Returns 0
 * otherwise, including when the check process can't run (said once). */
int live_check_save(int width, int height, ScriptError *e);
void live_check_stop(void);

/* }====== */

#endif
