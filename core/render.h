/* One headless render: a script in, a frame out. Shared by gs.render, the
 * render and watch commands and the grader. */
#ifndef GLSANDBOX_RENDER_H
#define GLSANDBOX_RENDER_H

#include "frame.h"
#include "scene.h"

#define MAX_FRAMES 100000
/* A camera path: where the host's camera is for the frames before the last. */
#define RENDER_MAX_PATH 16
#define MAX_CAPTURED_OUTPUT 65536
/* Mouse clicks delivered to the script before the last frame. */
#define RENDER_MAX_CLICKS 16

/* A click at window coordinates as GLUT gives them (y = 0 the top row):
 * the script's mouse callback gets GLUT_DOWN, then GLUT_UP, there. */
typedef struct {
  int x, y;
  int button;                /* GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON or GLUT_RIGHT_BUTTON */
} RenderClick;

typedef struct {
  const char *path;          /* the chunk name, and the file unless text is set */
  const char *text;          /* inline source, or NULL */
  size_t text_len;
  SceneOptions scene;
  int frames;                /* >= 1, at a fixed step of 1/60 s */
  double time;               /* seconds at the first frame */
  int echo;                  /* print() goes to stdout as well */
  int echo_to_stderr;        /* ... to stderr instead: stdout carries the PNG (-o -) */
  int timing;                /* time each frame, glFinish included, into frame_ms */
  /* Frames 1..npath are drawn with the host's camera at camera_path[i] (eye,
   * target), the later ones from the scene's own camera (or eye/target),
   * in the same context: what a frame leaves in the buffers shows in the
   * next, as when a student orbits in the window. */
  int npath;                 /* cameras in camera_path */
  double camera_path[RENDER_MAX_PATH][2][3];
  /* A sequence: frames 0, every, 2 * every, ... (counted from 0) are read
   * back and handed to on_frame, which owns the frame it gets. It returns 0,
   * or -1 with a sentence in err, which stops the render (error kind "output"). */
  int every;
  /* Of those, only the ones numbered hand_first..hand_last (the index
   * on_frame gets) are read back and handed over; hand_last < 0: no end. */
  int hand_first, hand_last;
  /* With a trace: the frame traced, numbered as on_frame numbers them; that
   * handed frame carries the trace. < 0: the last frame, which the result's
   * frame carries. */
  int trace_handed;
  /* Clicks, in order, after the frame before the last (its idle included)
   * and before the last frame's timers and display(): the last frame shows
   * what they did, as the window's next frame does after a click. */
  int nclicks;
  RenderClick clicks[RENDER_MAX_CLICKS];
  int (*on_frame)(void *ud, int index, Frame *f, char *err, size_t errlen);
  void *on_frame_ud;
} RenderRequest;

typedef struct {
  char **items;
  int count, cap;
} StringList;

typedef struct {
  Frame *frame;              /* NULL on error */
  ScriptError err;
  StringList warnings;       /* "path:line: warning: ..." */
  char *output;              /* what the script printed, capped */
  size_t output_len;
  double seconds;            /* wall time of the whole render */
  char files[MAX_SCENE_FILES][512];  /* the script and what it required */
  int nfiles;
  double *frame_ms;          /* with timing: each frame's display() to glFinish, in ms */
  int nframe_ms;
  int camera;                /* whose camera the host loaded: RENDER_CAMERA_* */
  SelectionLog *selections;  /* what leaving GL_SELECT returned, or NULL when it never did */
  int mouse_callback;        /* the script has a mouse callback, so clicks reach it */
} RenderResult;

enum { RENDER_CAMERA_NONE, RENDER_CAMERA_SCRIPT, RENDER_CAMERA_OPTIONS };

void render_request_default(RenderRequest *r);
/* Returns 0 with result->frame set, or -1 with result->err set. */
int render_run(const RenderRequest *req, RenderResult *result);
void render_result_free(RenderResult *r);
/* The Lua state of the script render_run is running, or NULL: for a crash
 * report, which names the line the script was at. */
lua_State *render_active_script(void);

#endif
