/* Twin of bench/scenes/points_immediate.lua and, with --list, of
 * bench/scenes/points_list.lua: 10^5 GL_POINTS a frame, immediate or
 * replayed from a display list. */
#include "twin.h"

#include <GL/gl.h>

enum { COLS = 400, ROWS = 250 };

static GLuint grid;
static int use_list;

static void draw_grid(void)
{
  glBegin(GL_POINTS);
  for (int j = 0; j <= ROWS - 1; j++) {
    glColor3f((GLfloat)((double)j / ROWS), 0.5f, (GLfloat)(1 - (double)j / ROWS));
    double y = j + 0.5;
    for (int i = 0; i <= COLS - 1; i++) glVertex2f((GLfloat)(i + 0.5), (GLfloat)y);
  }
  glEnd();
}

static void init(int variant)
{
  use_list = variant;
  glClearColor(0, 0, 0, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, COLS, 0, ROWS, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (use_list) {
    grid = glGenLists(1);
    glNewList(grid, GL_COMPILE);
    draw_grid();
    glEndList();
  }
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  if (use_list) glCallList(grid);
  else draw_grid();
}

const TwinScene twin_scene = {
  .name = "points",
  .depth_bits = 0,
  .stencil_bits = 0,
  .host_camera = 0,
  .init = init,
  .display = display,
  .variant_flag = "--list",
};
