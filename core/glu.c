#include "glu.h"
#include "camera.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stddef.h>

const char *glu_perspective(double fovy, double aspect, double znear, double zfar)
{
  Mat4 check;
  const char *err = mat_perspective(check, fovy, aspect, znear, zfar);
  if (err) return err;
  gluPerspective(fovy, aspect, znear, zfar);
  return NULL;
}

/* GLU computes the view basis in float, so a direction outside float's
 * range (mat_look_at takes any finite double) becomes inf or 0 there and
 * the matrix NaN: measured, gluLookAt(0,0,1e-300, 0,0,0, 0,1e300,0) gives
 * a NaN modelview. Only the directions matter to the basis, so one that
 * far out is scaled by a power of two, which is exact, and GLU looks from
 * the origin along it, then the eye's translation follows as GLU's own
 * glTranslated. Inside the range GLU gets the arguments as they are. */
static int scale_direction(const double v[3], double out[3])
{
  double big = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
  double scale = 1;
  if (big > 0x1p60 || (big > 0 && big < 0x1p-60)) {
    int e;
    frexp(big, &e);
    scale = ldexp(1, -e);
  }
  for (int i = 0; i < 3; i++) out[i] = v[i] * scale;
  return scale != 1;
}

const char *glu_look_at(const double eye[3], const double target[3], const double up[3])
{
  Mat4 check;
  const char *err = mat_look_at(check, eye, target, up);
  if (err) return err;
  const double d[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  double fd[3], fu[3];
  int scaled = scale_direction(d, fd);
  scaled |= scale_direction(up, fu);
  if (!scaled) {
    gluLookAt(eye[0], eye[1], eye[2], target[0], target[1], target[2], up[0], up[1], up[2]);
    return NULL;
  }
  gluLookAt(0, 0, 0, fd[0], fd[1], fd[2], fu[0], fu[1], fu[2]);
  glTranslated(-eye[0], -eye[1], -eye[2]);
  return NULL;
}

void glu_ortho2d(double left, double right, double bottom, double top)
{
  gluOrtho2D(left, right, bottom, top);
}
