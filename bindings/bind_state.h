/* The state every Lua<->GL binding shares: what the bindings keep per
 * scene beside GL's own. Area files (one per part of GL) include this and
 * the shared services (check.h, draws.h, list_book.h); nothing includes an
 * area file but the registry (bindings.c, through areas.h).
 *
 * A scene's lua_State carries a pointer to its BindState in the state's
 * extra space (LUA_EXTRASPACE), so a binding reaches it in one load and the
 * hot path (glVertex3f) pays no table lookup. */
#ifndef GLSANDBOX_BIND_STATE_H
#define GLSANDBOX_BIND_STATE_H

#include <GL/gl.h>
#include <stdint.h>
#include <lua.h>
#include <lauxlib.h>

#include "enums.h"
#include "selection_log.h"
#include "silent.h"
#include "warn_log.h"

#define MAX_TRACKED_PUSHES 64

typedef struct Trace Trace;
/* State the grader can force for the draws it keeps (BindState.draw_force). */
enum { FORCE_STENCIL_TEST, FORCE_DEPTH_TEST, FORCE_BLEND, FORCE_CULL_FACE, FORCE_COLOR_WRITEMASK,
       FORCE_DEPTH_WRITEMASK, DRAW_FORCE_N };
enum { DRAW_AS_SCRIPT, DRAW_FORCE_OFF, DRAW_FORCE_ON };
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
  /* What the lists hold, against MAX_LIST_ITEMS (list_book.h): the total, the open
   * list's share, and each name's share (NULL until the first list). */
  long list_items, compiling_items;
  int *items_of_list;       /* MAX_LIST_NAME + 1 entries (list_book.h) */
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
  /* The grader's isolated renders: only the draws marked in draw_only
   * (0-based frame indices, ndraw_only of them) are drawn, each with the
   * state in draw_force set for it and put back after it. */
  const unsigned char *draw_only;
  int ndraw_only;
  unsigned char draw_force[DRAW_FORCE_N];  /* DRAW_AS_SCRIPT (0), DRAW_FORCE_OFF or DRAW_FORCE_ON */
  GLboolean forced_saved[DRAW_FORCE_N][4];
  int forced;               /* a draw in progress has its state forced */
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
  SelectionLog selections;  /* each glRenderMode that left GL_SELECT */
} BindState;

enum { STACK_MODELVIEW, STACK_PROJECTION, STACK_TEXTURE };

static inline BindState *bind_state(lua_State *L)
{
  return *(BindState **)lua_getextraspace(L);
}

void bind_state_init(BindState *B);
void bind_state_free(BindState *B);

/* Reads back what glCallList or glPopAttrib may have changed behind the
 * bindings: the matrix mode and the stack depths. */
void resync_matrix_state(lua_State *L, BindState *B);

/* What an area file's opener, void open_NAME(lua_State *L), calls with
 * its one luaL_Reg table: the calls become globals of L (areas.h). */
void bind_register(lua_State *L, const luaL_Reg *funcs);
#define AREA(name) void open_##name(lua_State *L);
#include "areas.h"
#undef AREA

/* Teaching warnings given once per scene: BindState.warned's bits. */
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

#endif
