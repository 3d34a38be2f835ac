/* Twin of bench/scenes/points_arrays.lua: the 10^5 points of points.c
 * from a vertex and a colour array, one glDrawArrays a frame. */
#include "twin.h"

#include <GL/gl.h>
#include <stdlib.h>

enum { COLS = 400, ROWS = 250 };

static GLfloat *vertices, *colours;

static void init(int variant)
{
  (void)variant;
  glClearColor(0, 0, 0, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, COLS, 0, ROWS, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  vertices = malloc(sizeof *vertices * 2 * COLS * ROWS);
  colours = malloc(sizeof *colours * 3 * COLS * ROWS);
  if (!vertices || !colours) exit(1);
  GLfloat *v = vertices, *c = colours;
  for (int j = 0; j <= ROWS - 1; j++) {
    double y = j + 0.5;
    for (int i = 0; i <= COLS - 1; i++) {
      *v++ = (GLfloat)(i + 0.5);
      *v++ = (GLfloat)y;
      *c++ = (GLfloat)((double)j / ROWS);
      *c++ = 0.5f;
      *c++ = (GLfloat)(1 - (double)j / ROWS);
    }
  }
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  glColorPointer(3, GL_FLOAT, 0, colours);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

static void display(void)
{
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_POINTS, 0, COLS * ROWS);
}

const TwinScene twin_scene = {
  .name = "points_arrays",
  .depth_bits = 0,
  .stencil_bits = 0,
  .host_camera = 0,
  .init = init,
  .display = display,
};
