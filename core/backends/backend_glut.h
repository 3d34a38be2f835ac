/* What the window needs from the freeglut backend beyond core/backend.h:
 * each scene surface is a GLUT subwindow of one top-level window, so the
 * top-level window never moves or flickers while every reload still gets a
 * fresh GL context (a subwindow has its own). */
#ifndef GLSANDBOX_BACKEND_GLUT_H
#define GLSANDBOX_BACKEND_GLUT_H

#include "backend.h"

/* The top-level window the next surfaces are made in. */
void glut_backend_set_parent(int window);
/* The surface's GLUT window id, for glutSetWindow. */
int glut_surface_window(const Surface *s);
/* Makes the surface's window, and so its context, current. */
void glut_surface_make_current(const Surface *s);
/* Destroys the surface kept for reuse, if any: when no scene took it, it
 * would hide what the top-level window shows. */
void glut_backend_drop_kept(void);

#endif
