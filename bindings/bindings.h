/* What every Lua<->GL binding shares: the per-scene state the bindings keep
 * beside GL's own, and the argument and error checks they all use.
 *
 * A scene's lua_State carries a pointer to its BindState in the state's
 * extra space (LUA_EXTRASPACE), so a binding reaches it in one load and the
 * hot path (glVertex3f) pays no table lookup. */
#ifndef GLSANDBOX_BINDINGS_H
#define GLSANDBOX_BINDINGS_H

#include <GL/gl.h>
#include <stdint.h>
#include <lua.h>
#include <lauxlib.h>

#include "enums.h"
#include "silent.h"
#include "warn_log.h"

#define MAX_TRACKED_PUSHES 64

/* Display lists live in GL's memory, outside the script's memory cap, and
 * outlive the frame: a list name costs Mesa about 120 bytes even empty, a
 * compiled call or vertex about 20. Names are kept to 1..MAX_LIST_NAME
 * (which also bounds what a reused context must delete) and the calls and
 * vertices all lists of a scene hold to MAX_LIST_ITEMS, about 80 MiB. */
#define MAX_LIST_NAME 65536
#define MAX_LIST_ITEMS (1 << 22)

typedef struct Trace Trace;
typedef struct ListGraph ListGraph;

typedef enum { PHASE_LOAD, PHASE_INIT, PHASE_DISPLAY, PHASE_CALLBACK } Phase;

/* A script position kept after the call that made it. The name is copied:
 * the chunk it belongs to (a load()ed string) may be collected by then. */
typedef struct {
  char source[256];
  int line;                           /* 0: no position */
} ScriptPos;

typedef struct {
  int depth;                          /* as GL counts it: 1 when nothing is pushed */
  int max;                            /* GL_MAX_*_STACK_DEPTH, read once per context */
  ScriptPos pos[MAX_TRACKED_PUSHES];  /* where each glPushMatrix still open was made */
} PushStack;

/* GLUT menus as the script built them: real in the window (core/window_live.c
 * makes them), recorded headless. Each menu's function is in the registry. */
#define MAX_MENUS 16
#define MAX_MENU_ENTRIES 32
typedef struct {
  char label[MAX_MENU_ENTRIES][64];
  int value[MAX_MENU_ENTRIES];
  int nentries;
} GlutMenu;

typedef struct {
  GlutMenu menu[MAX_MENUS];
  int count;                /* menu ids are 1..count */
  int current;              /* glutCreateMenu/glutSetMenu: 0 = none */
  int attached[3];          /* left, middle, right button: a menu id or 0 */
  int changed;              /* the window rebuilds its menus */
} GlutMenus;

typedef struct BindState {
  Phase phase;
  int has_context;          /* 0 while the script's top level runs */
  int width, height;        /* of the surface */
  int depth_bits, stencil_bits;
  int alpha_bits;           /* 0 without GLUT_ALPHA: alpha hidden (alpha_mask.h) */

  /* glBegin bookkeeping: GL forbids glGetError between glBegin and glEnd, and
   * an unclosed glBegin is reported at its own line. */
  int in_begin;
  ScriptPos begin_pos;
  GLenum begin_mode;
  int in_list;              /* between glNewList and glEndList */
  GLenum list_mode;         /* as GL compiles it: always GL_COMPILE */
  int list_execute;         /* GL_COMPILE_AND_EXECUTE: called at its glEndList */
  GLuint list_name;
  GLuint list_max;          /* the highest list name this scene used */
  ScriptPos list_pos;
  /* What the lists hold, against MAX_LIST_ITEMS: the total, the open
   * list's share, and each name's share (NULL until the first list). */
  long list_items, compiling_items;
  int *items_of_list;       /* MAX_LIST_NAME + 1 entries */
  ListGraph *list_graph;    /* which lists call which (NULL until the first list) */

  GLenum matrix_mode;
  PushStack stacks[3];      /* modelview, projection, texture */
  /* A matrix stack the script has written at its base level is the
   * script's: the host stops loading the camera into it. */
  unsigned owned_stacks;
  /* The stacks display() writes at their base level: a camera loaded
   * before display() can't survive there (where, for the refusal). */
  unsigned display_owned;
  ScriptPos display_view_pos;

  /* Drawing: every glBegin/glEnd, glCallList and shape is one draw. */
  int draw_count;
  int draw_limit;           /* step mode: draws past this are skipped; <0 = all */
  int skipping;             /* inside a skipped glBegin/glEnd */
  Trace *trace;             /* NULL unless the caller asked for a trace */

  /* Teaching warnings: some once per scene (the `warned` bits), all
   * through the log, which drops repeats and caps them. */
  unsigned warned;
  WarnSink warn;
  void *warn_ud;
  WarnLog warn_log;
  double time_ms;           /* glutGet(GLUT_ELAPSED_TIME) */

  /* What the top level asked for with glutInitDisplayMode/WindowSize. */
  unsigned display_mode;
  int mode_set;
  int req_width, req_height;
  int init_x, init_y;       /* glutInitWindowPosition */
  ScriptPos window_size_pos;  /* the glutInitWindowSize call, for the surface budget's message */
  int redisplay;            /* glutPostRedisplay was called */

  /* GLUT's lifecycle called from the script's top level (C's main). */
  int window_made;          /* glutCreateWindow: the surface exists from here */
  ScriptPos window_pos;
  int main_loop;            /* glutMainLoop: the top level has handed over */
  long top_level_gl;        /* GL calls at the top level after glutCreateWindow */
  /* Made by the scene: opens the surface with the display mode so far.
   * Returns NULL, or why it could not. */
  const char *(*open_window)(struct BindState *B);
  int modifiers;            /* glutGetModifiers: set around input callbacks */
  int in_input;             /* inside keyboard, special, mouse, motion */
  GlutMenus menus;
  ScriptPos color_mask_off, depth_mask_off;  /* where a mask was last turned off */
  /* What this frame's glClear calls cleared, and where the last one is:
   * a stencil test reading a buffer nobody cleared sees the last frame. */
  unsigned cleared_bits;
  ScriptPos clear_pos;
  /* A display() that writes the stencil leaves its values to the next
   * frame; a mask made once in init() or reshape() is meant to stay. */
  int display_wrote_stencil;
  int stencil_kept;         /* cleared or written outside display() */
  SilentState silent;       /* what the silent-mistake warnings track */
} BindState;

enum { STACK_MODELVIEW, STACK_PROJECTION, STACK_TEXTURE };

static inline BindState *bind_state(lua_State *L)
{
  return *(BindState **)lua_getextraspace(L);
}

/* Registers every binding and constant as globals of L. */
void bindings_open(lua_State *L);
void bind_state_init(BindState *B);
void bind_state_free(BindState *B);

/* {====== checks (check.c) */
/* A GL call needs a context: at the script's top level there is none yet. */
void need_context(lua_State *L, const char *fn);
/* luaL_checknumber that also refuses NaN and infinities, naming the argument. */
lua_Number check_finite(lua_State *L, int arg);
lua_Number opt_finite(lua_State *L, int arg, lua_Number def);
/* GLboolean from a Lua boolean or a number (0 is false, as in C). */
GLboolean check_glbool(lua_State *L, int arg);
lua_Integer check_range(lua_State *L, int arg, lua_Integer lo, lua_Integer hi);
/* Exactly n arguments; C's compiler would have said so. */
void check_nargs(lua_State *L, int n, const char *fn);
/* fn is a call GL refuses between glBegin and glEnd, and a glBegin is
 * open: the mistake is the glBegin's (its glEnd is missing, or comes after
 * fn), so the error is placed at the glBegin's line and names fn. */
_Noreturn void begin_left_open(lua_State *L, const char *fn);
/* Raises the pending GL error, if any, as a Lua error naming fn. */
void gl_check(lua_State *L, const char *fn);
const char *gl_error_words(GLenum e);
/* Reads n numbers from a table of n (glLoadMatrixf, glLightfv). */
void check_number_table(lua_State *L, int arg, int n, GLdouble *out);
void check_float_table(lua_State *L, int arg, int min, int max, GLfloat *out, int *count);
/* Element i of the table at arg: a finite number, or with `integer` one in
 * [lo, hi]; the errors name the argument and the element. */
lua_Number table_element(lua_State *L, int arg, lua_Integer i, int integer, lua_Integer lo, lua_Integer hi);
/* Reads t[key] = {x, y, z} into out if present; returns whether it was.
 * Errors name `who` (the call) and the key; `finite` also refuses NaN and
 * infinities here rather than later. */
int opt_vec3_field(lua_State *L, int t, const char *key, double out[3], const char *who, int finite);
/* The caller's script line, for warnings and the trace; with pos, also
 * where, copied. */
int caller_line(lua_State *L, ScriptPos *pos);
void bind_warn(lua_State *L, unsigned once_bit, const char *fmt, ...);
/* A warning placed at a position of its own (where a mask was turned off). */
void bind_warn_at(BindState *B, const char *source, int line, const char *msg);
/* }====== */

/* {====== draws (gl_draw.c): counted for step mode and the trace */
int draw_begin(lua_State *L);  /* 0: skip this draw */
void draw_end(lua_State *L, const char *call);
/* A glClear, into the trace when one is recorded. */
void draw_trace_clear(lua_State *L, GLbitfield bits);
/* }====== */

/* {====== display lists (gl_lists.c) */
/* A call that GL records into the open display list, if one is open,
 * costing n items of MAX_LIST_ITEMS; raises the error when full. */
void list_charge(lua_State *L, BindState *B, long n);
/* glEndList, with the open list's items and calls booked to its name. */
void list_close(BindState *B);
void list_book_free(BindState *B);
/* }====== */

/* Reads back what glCallList or glPopAttrib may have changed behind the
 * bindings: the matrix mode and the stack depths (gl_matrix.c). */
void resync_matrix_state(lua_State *L, BindState *B);

enum {
  WARN_STENCIL_NO_BUFFER = 1u << 0,
  WARN_DEPTH_NO_BUFFER = 1u << 1,
  WARN_MIRROR_CULL = 1u << 2,
  WARN_COLOR_MASK_OFF = 1u << 3,
  WARN_DEPTH_MASK_OFF = 1u << 4,
  WARN_STENCIL_REF_MASKED = 1u << 5,
  WARN_STENCIL_NOT_CLEARED = 1u << 6,
  WARN_DST_ALPHA_NO_BUFFER = 1u << 7,
  WARN_DRAW_WRITES_NOTHING = 1u << 8,
  WARN_MATRIX_NOT_FINITE = 1u << 9,
  WARN_MODIFIERS_OUTSIDE_INPUT = 1u << 20,
  WARN_INIT_NOT_CALLED = 1u << 21,
};

void open_gl_state(lua_State *L);
void open_gl_plain(lua_State *L);  /* generated: gl_plain.c */
void open_gl_matrix(lua_State *L);
void open_gl_draw(lua_State *L);
void open_gl_lists(lua_State *L);
void open_gl_get(lua_State *L);
void open_gl_light(lua_State *L);
void open_gl_pixels(lua_State *L);
void open_gl_textures(lua_State *L);
void open_glut(lua_State *L);
void open_glut_shapes(lua_State *L);
void open_glut_callbacks(lua_State *L);
void open_glu_quadric(lua_State *L);
void open_gl_select(lua_State *L);

/* {====== GLUT's callbacks (glut_callbacks.c) */
/* Pushes the function registered for a GLUT callback ("display",
 * "reshape", "keyboard", "special", "mouse", "motion", "passivemotion",
 * "idle", "visibility", "entry") or nil; returns its Lua type. */
int glut_push_registered(lua_State *L, const char *name);
/* The earliest timer due at or before now_ms and set no later than
 * registration number max_seq: pushes its function and value, drops it
 * from the queue and returns 1; 0 when none is due. */
int glut_pop_due_timer(lua_State *L, double now_ms, lua_Integer max_seq);
/* The registration number of the last timer set. */
lua_Integer glut_timer_seq(lua_State *L);
/* When the next timer is due, or -1 with none waiting. */
double glut_next_timer_due(lua_State *L);
/* Pushes the function of menu id (1-based) or nil. */
int glut_push_menu_function(lua_State *L, int id);
/* }====== */

#endif
