/* gluPerspective, gluLookAt and gluOrtho2D from Mesa's own libGLU, behind
 * the checks GLU lacks: unlike GLU, degenerate arguments are refused. Each
 * returns NULL after issuing GLU's calls, or a sentence saying why it
 * issued none. */
#ifndef GLSANDBOX_GLU_H
#define GLSANDBOX_GLU_H

const char *glu_perspective(double fovy, double aspect, double znear, double zfar);
const char *glu_look_at(const double eye[3], const double target[3], const double up[3]);
void glu_ortho2d(double left, double right, double bottom, double top);

#endif
