/* The orbit camera the host owns, and the matrix maths behind gluPerspective,
 * gluLookAt, glFrustum and glOrtho. libGLU links libOpenGL, which breaks
 * OSMesa in the same process, so these live here instead. */
#ifndef GLSANDBOX_CAMERA_H
#define GLSANDBOX_CAMERA_H

typedef struct {
  double eye[3], target[3], up[3];
  double fovy;            /* degrees, in (0, 180) */
  double znear, zfar;     /* 0 < znear < zfar */
} Camera;

/* Column-major 4x4, as glLoadMatrixd takes it. */
typedef double Mat4[16];

void camera_default(Camera *c);

/* Each returns NULL on success, or a sentence saying why the arguments
 * describe no matrix (a degenerate frustum, a zero-length view direction,
 * an up vector parallel to it). Nothing is written on failure. */
const char *mat_perspective(Mat4 m, double fovy, double aspect, double znear, double zfar);
const char *mat_look_at(Mat4 m, const double eye[3], const double target[3], const double up[3]);
const char *mat_frustum(Mat4 m, double l, double r, double b, double t, double n, double f);
const char *mat_ortho(Mat4 m, double l, double r, double b, double t, double n, double f);
const char *camera_check(const Camera *c);

/* Projection and view of the camera for a viewport of the given aspect. */
const char *camera_matrices(const Camera *c, double aspect, Mat4 proj, Mat4 view);

/* Orbit controls for the window: angles in radians, factor > 0. */
void camera_orbit(Camera *c, double d_azimuth, double d_elevation);
void camera_zoom(Camera *c, double factor);
void camera_pan(Camera *c, double dx, double dy);

double mat_determinant3(const Mat4 m);  /* of the upper-left 3x3: < 0 means mirrored */

#endif
