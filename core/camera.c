/* Matrix maths for the host's camera and the glu* / glFrustum / glOrtho
 * bindings. The formulas are the ones the GLU and OpenGL specifications
 * give, so a script gets the matrices a C program linking libGLU would. */
#include "camera.h"

#include <math.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

void camera_default(Camera *c)
{
  static const Camera d = {{0, 2.5, 5}, {0, 0, 0}, {0, 1, 0}, 45.0, 0.1, 100.0};
  *c = d;
}

static double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(double out[3], const double a[3], const double b[3])
{
  double r[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  memcpy(out, r, sizeof r);
}

static int all_finite(const double *v, int n)
{
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

const char *mat_frustum(Mat4 m, double l, double r, double b, double t, double n, double f)
{
  double v[6] = {l, r, b, t, n, f};
  if (!all_finite(v, 6)) return "the frustum's bounds must be finite numbers";
  if (l == r) return "left == right gives a frustum of zero width";
  if (b == t) return "bottom == top gives a frustum of zero height";
  if (n <= 0 || f <= 0) return "near and far must both be > 0 for a perspective frustum";
  if (n == f) return "near == far gives a frustum of zero depth";
  memset(m, 0, sizeof(Mat4));
  m[0] = 2 * n / (r - l);
  m[5] = 2 * n / (t - b);
  m[8] = (r + l) / (r - l);
  m[9] = (t + b) / (t - b);
  m[10] = -(f + n) / (f - n);
  m[11] = -1;
  m[14] = -2 * f * n / (f - n);
  if (!all_finite(m, 16)) return "the frustum is too thin to represent in floating point";
  return NULL;
}

const char *mat_ortho(Mat4 m, double l, double r, double b, double t, double n, double f)
{
  double v[6] = {l, r, b, t, n, f};
  if (!all_finite(v, 6)) return "the box's bounds must be finite numbers";
  if (l == r) return "left == right gives a box of zero width";
  if (b == t) return "bottom == top gives a box of zero height";
  if (n == f) return "near == far gives a box of zero depth";
  memset(m, 0, sizeof(Mat4));
  m[0] = 2 / (r - l);
  m[5] = 2 / (t - b);
  m[10] = -2 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  m[15] = 1;
  if (!all_finite(m, 16)) return "the box is too thin to represent in floating point";
  return NULL;
}

const char *mat_perspective(Mat4 m, double fovy, double aspect, double znear, double zfar)
{
  double v[4] = {fovy, aspect, znear, zfar};
  if (!all_finite(v, 4)) return "fovy, aspect, near and far must be finite numbers";
  if (!(fovy > 0 && fovy < 180)) return "fovy must be between 0 and 180 degrees, exclusive";
  if (!(aspect > 0)) return "aspect must be > 0";
  if (!(znear > 0)) return "near must be > 0 (a perspective projection divides by it)";
  if (!(zfar > znear)) return "far must be greater than near";
  double f = 1.0 / tan(fovy * PI / 360.0);
  memset(m, 0, sizeof(Mat4));
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (zfar + znear) / (znear - zfar);
  m[11] = -1;
  m[14] = 2 * zfar * znear / (znear - zfar);
  if (!all_finite(m, 16)) return "the projection overflows floating point";
  return NULL;
}

/* Only a direction's direction matters, and its squares overflow past
 * 1e154 and underflow below 1e-154: bring it near 1 by a power of two,
 * which is exact. */
static void scale_direction(double v[3])
{
  double big = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
  if (!(big > 0x1p60 || (big > 0 && big < 0x1p-60))) return;
  int e;
  frexp(big, &e);
  for (int i = 0; i < 3; i++) v[i] = ldexp(v[i], -e);
}

const char *mat_look_at(Mat4 m, const double eye[3], const double target[3], const double up[3])
{
  if (!all_finite(eye, 3) || !all_finite(target, 3) || !all_finite(up, 3))
    return "eye, target and up must be finite numbers";
  double fwd[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  if (!all_finite(fwd, 3)) return "eye and target are too far apart to subtract in floating point";
  scale_direction(fwd);
  double len = sqrt(dot3(fwd, fwd));
  if (!(len > 0)) return "eye and target are the same point, so there is no view direction";
  for (int i = 0; i < 3; i++) fwd[i] /= len;
  double upn[3] = {up[0], up[1], up[2]};
  scale_direction(upn);
  double ulen = sqrt(dot3(upn, upn));
  if (!(ulen > 0)) return "the up vector has zero length";
  double side[3];
  cross3(side, fwd, upn);
  double slen = sqrt(dot3(side, side));
  /* |fwd x up| = |up| sin(angle): below 1e-9 of |up| the side vector is
   * rounding noise and the camera's roll is undefined. */
  if (!(slen > 1e-9 * ulen)) return "the up vector is parallel to the view direction, so the camera's roll is undefined; pick another up";
  for (int i = 0; i < 3; i++) side[i] /= slen;
  double u[3];
  cross3(u, side, fwd);
  memset(m, 0, sizeof(Mat4));
  m[0] = side[0]; m[4] = side[1]; m[8] = side[2];
  m[1] = u[0];    m[5] = u[1];    m[9] = u[2];
  m[2] = -fwd[0]; m[6] = -fwd[1]; m[10] = -fwd[2];
  m[12] = -dot3(side, eye);
  m[13] = -dot3(u, eye);
  m[14] = dot3(fwd, eye);
  m[15] = 1;
  if (!all_finite(m, 16)) return "the eye is too far from the origin to represent the view in floating point";
  return NULL;
}

const char *camera_check(const Camera *c)
{
  Mat4 p, v;
  return camera_matrices(c, 1.0, p, v);
}

const char *camera_matrices(const Camera *c, double aspect, Mat4 proj, Mat4 view)
{
  Mat4 p, v;
  const char *err = mat_perspective(p, c->fovy, aspect, c->znear, c->zfar);
  if (!err) err = mat_look_at(v, c->eye, c->target, c->up);
  if (err) return err;
  memcpy(proj, p, sizeof p);
  memcpy(view, v, sizeof v);
  return NULL;
}

/* Spherical coordinates of the eye around the target, y up. */
void camera_orbit(Camera *c, double d_azimuth, double d_elevation)
{
  double d[3] = {c->eye[0] - c->target[0], c->eye[1] - c->target[1], c->eye[2] - c->target[2]};
  double r = sqrt(dot3(d, d));
  if (!(r > 0)) return;
  double az = atan2(d[0], d[2]) + d_azimuth;
  double el = asin(fmax(-1.0, fmin(1.0, d[1] / r))) + d_elevation;
  /* Stop just short of the poles, where gluLookAt's up vector would be
   * parallel to the view direction. */
  double lim = PI / 2 - 1e-3;
  el = fmax(-lim, fmin(lim, el));
  c->eye[0] = c->target[0] + r * cos(el) * sin(az);
  c->eye[1] = c->target[1] + r * sin(el);
  c->eye[2] = c->target[2] + r * cos(el) * cos(az);
}

void camera_zoom(Camera *c, double factor)
{
  if (!(factor > 0) || !isfinite(factor)) return;
  double d[3];
  for (int i = 0; i < 3; i++) d[i] = (c->eye[i] - c->target[i]) * factor;
  double r = sqrt(dot3(d, d));
  if (!(r > c->znear * 1.01) || !(r < c->zfar * 0.99)) return;
  for (int i = 0; i < 3; i++) c->eye[i] = c->target[i] + d[i];
}

void camera_pan(Camera *c, double dx, double dy)
{
  Mat4 v;
  if (mat_look_at(v, c->eye, c->target, c->up)) return;
  double d[3] = {c->eye[0] - c->target[0], c->eye[1] - c->target[1], c->eye[2] - c->target[2]};
  double r = sqrt(dot3(d, d));
  /* Rows of the view matrix are the camera's side and up axes. */
  for (int i = 0; i < 3; i++) {
    double move = (v[i * 4 + 0] * dx + v[i * 4 + 1] * dy) * r;
    c->eye[i] += move;
    c->target[i] += move;
  }
}

double mat_determinant3(const Mat4 m)
{
  return m[0] * (m[5] * m[10] - m[9] * m[6])
       - m[4] * (m[1] * m[10] - m[9] * m[2])
       + m[8] * (m[1] * m[6] - m[5] * m[2]);
}
