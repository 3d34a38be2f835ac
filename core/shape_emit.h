/*
 * shape_emit.h - how core/shapes.c and core/shapes_teaset.c hand their
 * vertices to GL.
 *
 * freeglut 3.x draws its shapes from client-side vertex arrays: one
 * glDrawArrays or glDrawElements per primitive run (fghDrawGeometrySolid11
 * and fghDrawGeometryWire11 in fg_geometry.c).  These two calls issue the
 * same primitives with the same vertices in the same order through
 * glBegin/glEnd instead, one glBegin per freeglut draw call.  Rasterisation
 * depends only on the vertex values and the primitive sequence, so the
 * pixels are freeglut's; immediate mode also compiles into display lists
 * the way every other glsandbox draw does.
 *
 * Per vertex: glTexCoord2fv (when t is given), glNormal3fv, glVertex3fv,
 * all in float, as freeglut's GL_FLOAT arrays feed them.
 */
#ifndef GLSANDBOX_SHAPE_EMIT_H
#define GLSANDBOX_SHAPE_EMIT_H

#include <GL/gl.h>

/* glDrawArrays(mode, first, count) */
void shape_emit_arrays(GLenum mode, const GLfloat *v, const GLfloat *n,
                       const GLfloat *t, int first, int count);

/* glDrawElements(mode, count, GL_UNSIGNED_SHORT, idx) */
void shape_emit_elements(GLenum mode, const GLfloat *v, const GLfloat *n,
                         const GLfloat *t, const GLushort *idx, int count);

#endif /* GLSANDBOX_SHAPE_EMIT_H */
