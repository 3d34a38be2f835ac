"""What the PyOpenGL twins share: the OSMesa context (as glsandbox's
backend makes it), the frame loop (camera load, display(), glFinish, timed
as gs.render's timing=true times it), the PNG, and GLU's gluPerspective and
gluLookAt written out: libGLU calls libGL, not OSMesa, so under
PYOPENGL_PLATFORM=osmesa PyOpenGL's GLU would change nothing. The matrix code
repeats core/glu.c operation for operation (double for the projection,
float32 for the look-at basis) so the frames match glsandbox's bit for bit.

Usage of a twin:  python3 TWIN.py --size N [--frames F] [--out OUT.png] [--list]
prints "frame_ms t1 ... tF" like the C twins."""

import argparse
import math
import os
import sys
import time

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import numpy as np  # noqa: E402
from OpenGL import GL, arrays  # noqa: E402
from OpenGL import osmesa  # noqa: E402
from PIL import Image  # noqa: E402


def glu_perspective(fovy, aspect, znear, zfar):
    radians = fovy / 2 * 3.14159265358979323846 / 180
    sine = math.sin(radians)
    cotangent = math.cos(radians) / sine
    delta_z = zfar - znear
    m = [0.0] * 16
    m[0] = cotangent / aspect
    m[5] = cotangent
    m[10] = -(zfar + znear) / delta_z
    m[11] = -1.0
    m[14] = -2 * znear * zfar / delta_z
    GL.glMultMatrixd(m)


def _normalize(v):
    r = np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if r == np.float32(0):
        return v
    return [v[0] / r, v[1] / r, v[2] / r]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def glu_look_at(eye, target, up_in):
    f32 = np.float32
    forward = [f32(target[i] - eye[i]) for i in range(3)]
    up = [f32(u) for u in up_in]
    forward = _normalize(forward)
    side = _normalize(_cross(forward, up))
    up = _cross(side, forward)
    m = np.array([side[0], up[0], -forward[0], 0,
                  side[1], up[1], -forward[1], 0,
                  side[2], up[2], -forward[2], 0,
                  0, 0, 0, 1], dtype=np.float32)
    GL.glMultMatrixf(m)
    GL.glTranslated(-eye[0], -eye[1], -eye[2])


def load_camera(camera, width, height):
    """core/scene.c load_camera, for a script that owns neither stack."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    glu_perspective(camera["fovy"], width / height, camera["near"], camera["far"])
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    glu_look_at(camera["eye"], camera["target"], camera["up"])
    GL.glMatrixMode(GL.GL_MODELVIEW)


def run(name, depth_bits, stencil_bits, init, display, camera=None):
    parser = argparse.ArgumentParser(prog=name)
    parser.add_argument("--size", type=int, required=True)
    parser.add_argument("--frames", type=int, default=1)
    parser.add_argument("--out")
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args()
    size = args.size
    attribs = arrays.GLintArray.asArray([
        osmesa.OSMESA_FORMAT, osmesa.OSMESA_RGBA,
        osmesa.OSMESA_DEPTH_BITS, depth_bits,
        osmesa.OSMESA_STENCIL_BITS, stencil_bits,
        osmesa.OSMESA_ACCUM_BITS, 0,
        osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE,
        0])
    ctx = osmesa.OSMesaCreateContextAttribs(attribs, None)
    buffer = arrays.GLubyteArray.zeros((size, size, 4))
    if not ctx or not osmesa.OSMesaMakeCurrent(ctx, buffer, GL.GL_UNSIGNED_BYTE, size, size):
        sys.exit("%s: cannot make a %dx%d OSMesa context" % (name, size, size))
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    init(args.list)
    times = []
    for _ in range(args.frames):
        t0 = time.perf_counter()
        if camera:
            load_camera(camera, size, size)
        display()
        GL.glFinish()
        times.append((time.perf_counter() - t0) * 1000.0)
    print("frame_ms " + " ".join("%.4f" % t for t in times))
    if args.out:
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, size, size, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = Image.frombytes("RGBA", (size, size), data).transpose(Image.FLIP_TOP_BOTTOM)
        image.save(args.out, compress_level=1)
    osmesa.OSMesaDestroyContext(ctx)
