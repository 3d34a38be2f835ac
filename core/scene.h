/* A scene: one script, its sandboxed Lua state and its GL surface, run
 * through GLUT's lifecycle. The top level runs first (it may ask for
 * buffers and a camera), then the surface is made with exactly those
 * buffers, then init() once and display() every frame.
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

typedef struct {
  int width, height;           /* 0: the script's glutInitWindowSize, else DEFAULT_SIZE */
  int supersample;             /* render at N x the size (1 = off) */
  int has_eye, has_target;
  double eye[3], target[3];
  int trusted;
  Budget budget;               /* limits; zeros take the defaults */
  int trace;                   /* record the per-draw trace of each frame */
  int draw_limit;              /* step mode: draws past this are skipped; <0 = all */
  int reuse_context;           /* may render in a kept context, reset to defaults */
  WarnFn warn; void *warn_ud;
  PrintFn print; void *print_ud;
} SceneOptions;

typedef struct Scene {
  BindState bind;              /* first: the bindings reach it through extraspace */
  lua_State *L;
  SceneOptions opt;
  Surface *surface;
  SurfaceSpec spec;
  Camera camera;               /* the one in force */
  Camera script_camera;        /* the script's default, for the window's reset */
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
/* Calls an optional callback (keyboard, mouse, reshape, idle) if defined. */
int scene_callback(Scene *s, const char *name, int nargs, const lua_Integer *args);
int scene_has_callback(Scene *s, const char *name);

/* Read-backs of the surface, bottom row first as glReadPixels gives them. */
int scene_read_rgba(Scene *s, unsigned char *out);      /* w*h*4 */
int scene_read_depth(Scene *s, float *out);             /* w*h, window depth in [0,1] */
int scene_read_stencil(Scene *s, unsigned char *out);   /* w*h */

#endif
