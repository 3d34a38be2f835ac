"""PyOpenGL twin of bench/scenes/points_immediate.lua (and, with --list, of
points_list.lua): 10^5 GL_POINTS a frame."""

from harness import GL, run
from OpenGL.GL import GL_COLOR_BUFFER_BIT, GL_COMPILE, GL_MODELVIEW, GL_POINTS, GL_PROJECTION

COLS, ROWS = 400, 250
state = {"list": None}


def draw_grid():
    GL.glBegin(GL_POINTS)
    for j in range(ROWS):
        GL.glColor3f(j / ROWS, 0.5, 1 - j / ROWS)
        y = j + 0.5
        for i in range(COLS):
            GL.glVertex2f(i + 0.5, y)
    GL.glEnd()


def init(use_list):
    GL.glClearColor(0, 0, 0, 1)
    GL.glMatrixMode(GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, COLS, 0, ROWS, -1, 1)
    GL.glMatrixMode(GL_MODELVIEW)
    GL.glLoadIdentity()
    if use_list:
        state["list"] = GL.glGenLists(1)
        GL.glNewList(state["list"], GL_COMPILE)
        draw_grid()
        GL.glEndList()


def display():
    GL.glClear(GL_COLOR_BUFFER_BIT)
    if state["list"]:
        GL.glCallList(state["list"])
    else:
        draw_grid()


if __name__ == "__main__":
    run("points", 0, 0, init, display)
