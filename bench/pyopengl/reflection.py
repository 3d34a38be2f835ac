"""PyOpenGL twin of examples/reflection/solution.lua: the same calls, the
same values, through the same OSMesa."""

from harness import GL, run
from OpenGL.GL import (GL_BACK, GL_BLEND, GL_COLOR_BUFFER_BIT, GL_CULL_FACE, GL_DEPTH_BUFFER_BIT,
                       GL_DEPTH_TEST, GL_EQUAL, GL_FALSE, GL_GREATER, GL_KEEP, GL_ONE_MINUS_SRC_ALPHA,
                       GL_QUADS, GL_REPLACE, GL_SRC_ALPHA, GL_STENCIL_BUFFER_BIT, GL_STENCIL_TEST,
                       GL_TRUE)


def draw_floor():
    n, half = 8, 1.5
    step = 2 * half / n
    GL.glColor4f(1.0, 0.0, 0.0, 0.6)
    GL.glNormal3f(0, 1, 0)
    GL.glBegin(GL_QUADS)
    for i in range(n):
        for j in range(n):
            x0, z0 = -half + i * step, -half + j * step
            x1, z1 = x0 + step, z0 + step
            GL.glVertex3f(x0, 0, z0)
            GL.glVertex3f(x0, 0, z1)
            GL.glVertex3f(x1, 0, z1)
            GL.glVertex3f(x1, 0, z0)
    GL.glEnd()


FACES = [
    (1.00, (0, 0, 1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),
    (0.55, (0, 0, -1), (1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)),
    (0.80, (1, 0, 0), (1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)),
    (0.65, (-1, 0, 0), (-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)),
    (0.90, (0, 1, 0), (-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)),
    (0.45, (0, -1, 0), (-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)),
]


def draw_cube():
    GL.glPushMatrix()
    GL.glTranslatef(0, 1, 0)
    GL.glScalef(0.5, 0.5, 0.5)
    GL.glBegin(GL_QUADS)
    for f in FACES:
        GL.glColor3f(0.1 * f[0], 0.2 * f[0], f[0])
        GL.glNormal3f(*f[1])
        for k in range(2, 6):
            GL.glVertex3f(*f[k])
    GL.glEnd()
    GL.glPopMatrix()


def init(_variant):
    GL.glClearColor(1.0, 1.0, 1.0, 1.0)
    GL.glEnable(GL_DEPTH_TEST)
    GL.glClearStencil(0)


def display():
    GL.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    GL.glDisable(GL_DEPTH_TEST)
    GL.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    GL.glEnable(GL_STENCIL_TEST)
    GL.glStencilFunc(GL_GREATER, 1, 3)
    GL.glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    GL.glEnable(GL_CULL_FACE)
    GL.glCullFace(GL_BACK)
    draw_floor()
    GL.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    GL.glEnable(GL_DEPTH_TEST)
    GL.glDisable(GL_STENCIL_TEST)
    GL.glDisable(GL_CULL_FACE)

    GL.glEnable(GL_STENCIL_TEST)
    GL.glStencilFunc(GL_EQUAL, 1, 3)
    GL.glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    GL.glPushMatrix()
    GL.glScalef(1, -1, 1)
    draw_cube()
    GL.glPopMatrix()
    GL.glDisable(GL_STENCIL_TEST)
    GL.glEnable(GL_BLEND)
    GL.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    draw_floor()
    GL.glDisable(GL_BLEND)
    draw_cube()


CAMERA = {"eye": (0, 2.5, 5), "target": (0, 0, 0), "up": (0, 1, 0), "fovy": 45.0, "near": 0.1, "far": 100.0}

if __name__ == "__main__":
    run("reflection", 24, 8, init, display, CAMERA)
