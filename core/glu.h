/* gluPerspective, gluLookAt and gluOrtho2D, issuing the very GL calls SGI's
 * GLU (Mesa's libGLU) issues, with the same float and double arithmetic, so
 * a script renders bit for bit what a C program linking libGLU renders.
 * libGLU itself can't be linked: it pulls in libOpenGL, and that silently
 * breaks OSMesa in the same process.
 *
 * Unlike GLU, degenerate arguments are refused: each returns NULL after
 * issuing its calls, or a sentence saying why it issued none. */
#ifndef GLSANDBOX_GLU_H
#define GLSANDBOX_GLU_H

const char *glu_perspective(double fovy, double aspect, double znear, double zfar);
const char *glu_look_at(const double eye[3], const double target[3], const double up[3]);
void glu_ortho2d(double left, double right, double bottom, double top);

#endif
