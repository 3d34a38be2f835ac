/* A scene: one script, its sandboxed Lua state and its GL surface, run
 * through GLUT's lifecycle. The top level runs first, as C's main(): it
 * asks for buffers, and glutCreateWindow makes the surface there (else it
 * is made when the top level ends), then init() once (unless the top level
 * made the window itself: then main() calls its own init), then
 * reshape(w, h), then display() every frame, with timers and idle between
 * frames as GLUT runs them.
 *
 * GL's initial state is GL's: the host's orbit camera goes into the matrix
 * stacks only when asked for (camera{...}, --eye/--target, a drag in the
 * window).
 *
 * Headless render, watch, test and grade, and the window, all run scenes
 * through this one file, so a script behaves the same everywhere. */
#ifndef GLSANDBOX_SCENE_H
#define GLSANDBOX_SCENE_H

#include "../bindings/bindings.h"
#include "../bindings/trace.h"
#include "backend.h"
#include "camera.h"
#include "sandbox.h"

#define DEFAULT_SIZE 512
#define MAX_SCENE_FILES 16

typedef void (*WarnFn)(void *ud, const char *source, int line, const char *msg);
typedef void (*PrintFn)(void *ud, const char *text, size_t len);

struct Scene;

typedef struct {
  int width, height;           /* 0: the script's glutInitWindowSize, else DEFAULT_SIZE */
  int supersample;             /* render at N x the size (1 = off) */
  int has_eye, has_target;
  double eye[3], target[3];
  int trusted;
  Budget budget;               /* limits; zeros take the defaults */
  int trace;                   /* record the per-draw trace of each frame */
  int draw_limit;              /* step mode: draws past this are skipped; <0 = all */
  /* The grader's isolated renders (BindState.draw_only, draw_force): the
   * caller owns draw_only. */
  const unsigned char *draw_only;
  int ndraw_only;
  unsigned char draw_force[DRAW_FORCE_N];
  int reuse_context;           /* may render in a kept context, reset to defaults */
  int skip_depth;              /* frames read back without their depth buffer */
  WarnFn warn; void *warn_ud;
  PrintFn print; void *print_ud;
  /* Called just before the surface is made (at glutCreateWindow, or when
   * the top level ends): the window sizes itself there. */
  void (*prepare_surface)(struct Scene *s, void *ud); void *prepare_ud;
} SceneOptions;

typedef struct Scene {
  BindState bind;              /* first: the bindings reach it through extraspace */
  lua_State *L;
  SceneOptions opt;
  Surface *surface;
  SurfaceSpec spec;
  Camera camera;               /* the one in force */
  Camera script_camera;        /* the script's default, for the window's reset */
  int camera_on;               /* the host camera is loaded before display() */
  int script_asked_camera;     /* the top level called camera{...} */
  unsigned host_loaded;        /* the stacks load_camera wrote last frame */
  int reshape_w, reshape_h;    /* the size reshape() was last called with */
  char warned_both[128];       /* callbacks told that registration wins, ";"-separated */
  Trace *trace;
  char path[512];
  char dir[512];
  char files[MAX_SCENE_FILES][512];  /* the script and what it required: for hot reload */
  int nfiles;
  int frame_index;
  ScriptError err;
} Scene;

void scene_options_default(SceneOptions *o);
Scene *scene_new(const SceneOptions *o);
void scene_free(Scene *s);
/* Each returns 0, or -1 with s->err filled. */
int scene_load(Scene *s, const char *path, const char *text, size_t len);
int scene_start(Scene *s);
int scene_frame(Scene *s, double time_ms);
/* Calls an optional callback (keyboard, mouse, reshape, idle ...) if the
 * script has one, registered (glutKeyboardFunc) or as a global. */
int scene_callback(Scene *s, const char *name, int nargs, const lua_Integer *args);
int scene_has_callback(Scene *s, const char *name);
/* GLUT's reshape: the script's reshape(w, h), or glViewport(0, 0, w, h)
 * without one. Only when the size changed, or with force. */
int scene_reshape(Scene *s, int w, int h, int force);
/* Runs every timer due at or before now_ms, earliest first. */
int scene_run_timers(Scene *s, double now_ms);
/* The menu function of menu (1-based) called with value, as GLUT does on
 * a choice. */
int scene_menu_choice(Scene *s, int menu, int value);
/* One idle() call, if the script has one. */
int scene_idle(Scene *s, double now_ms);
/* The host camera on (a drag in the window), or off: off gives the script
 * its own view back (the stacks the camera held return to identity and
 * reshape() runs again). Returns NULL, or why the camera can't apply. */
const char *scene_use_camera(Scene *s, int on);
/* Where the script takes the view for itself in display(), else NULL. */
const ScriptPos *scene_own_view(const Scene *s);

/* Read-backs of the surface, bottom row first as glReadPixels gives them. */
int scene_read_rgba(Scene *s, unsigned char *out);      /* w*h*4 */
int scene_read_depth(Scene *s, float *out);             /* w*h, window depth in [0,1] */
int scene_read_stencil(Scene *s, unsigned char *out);   /* w*h */

#endif
