#include "glu.h"
#include "camera.h"

#include <GL/gl.h>
#include <math.h>
#include <string.h>

const char *glu_perspective(double fovy, double aspect, double znear, double zfar)
{
  Mat4 check;
  const char *err = mat_perspective(check, fovy, aspect, znear, zfar);
  if (err) return err;
  /* GLU's own formula (cos/sin rather than 1/tan), for identical bits. */
  double radians = fovy / 2 * 3.14159265358979323846 / 180;
  double sine = sin(radians);
  double cotangent = cos(radians) / sine;
  double delta_z = zfar - znear;
  GLdouble m[16];
  memset(m, 0, sizeof m);
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(zfar + znear) / delta_z;
  m[11] = -1;
  m[14] = -2 * znear * zfar / delta_z;
  glMultMatrixd(m);
  return NULL;
}

static void normalizef(float v[3])
{
  float r = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (r == 0.0f) return;
  v[0] /= r; v[1] /= r; v[2] /= r;
}

static void crossf(const float a[3], const float b[3], float out[3])
{
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Only the direction of forward and up matters. One outside float's range
 * (mat_look_at takes any finite double) would become inf or 0 and the
 * basis NaN, so it is scaled by a power of two first, which is exact:
 * inside the range the bits are GLU's. */
static void direction_to_float(const double v[3], float out[3])
{
  double big = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
  double scale = 1;
  if (big > 0x1p60 || (big > 0 && big < 0x1p-60)) {
    int e;
    frexp(big, &e);
    scale = ldexp(1, -e);
  }
  for (int i = 0; i < 3; i++) out[i] = (float)(v[i] * scale);
}

const char *glu_look_at(const double eye[3], const double target[3], const double up_in[3])
{
  Mat4 check;
  const char *err = mat_look_at(check, eye, target, up_in);
  if (err) return err;
  /* GLU computes the basis in float: so do we. */
  const double d[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  float forward[3], up[3];
  direction_to_float(d, forward);
  direction_to_float(up_in, up);
  float side[3];
  normalizef(forward);
  crossf(forward, up, side);
  normalizef(side);
  crossf(side, forward, up);
  GLfloat m[16] = {side[0], up[0], -forward[0], 0,
                   side[1], up[1], -forward[1], 0,
                   side[2], up[2], -forward[2], 0,
                   0, 0, 0, 1};
  glMultMatrixf(m);
  glTranslated(-eye[0], -eye[1], -eye[2]);
  return NULL;
}

void glu_ortho2d(double left, double right, double bottom, double top)
{
  glOrtho(left, right, bottom, top, -1, 1);
}
