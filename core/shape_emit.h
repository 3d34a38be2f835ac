/*
 * shape_emit.h - how core/shapes.c and core/shapes_teaset.c hand their
 * vertices to GL: as freeglut 3.x does in a compatibility context
 * (fghDrawGeometrySolid11 and fghDrawGeometryWire11 in fg_geometry.c),
 * from client-side arrays of GL_FLOAT, drawn with glDrawArrays and
 * glDrawElements (GL_UNSIGNED_SHORT indices), one call per freeglut call.
 *
 * The same calls, not just the same vertices: GL leaves the current normal
 * and texture coordinate untouched by array draws (Mesa does, even through
 * display lists), so a C program that draws after a GLUT shape without
 * setting its own normal lights it with the normal it had before the
 * shape; glBegin/glEnd would leave the shape's last normal instead.  And
 * freeglut turns the arrays off again afterwards, as these do.
 */
#ifndef GLSANDBOX_SHAPE_EMIT_H
#define GLSANDBOX_SHAPE_EMIT_H

#include <GL/gl.h>

/* Enables GL_VERTEX_ARRAY and GL_NORMAL_ARRAY (and, with t,
 * GL_TEXTURE_COORD_ARRAY) on the arrays v, n (and t): 3, 3 and 2 floats a
 * vertex.  Draw with glDrawArrays/glDrawElements, then shape_arrays_end
 * with the same t. */
void shape_arrays_begin(const GLfloat *v, const GLfloat *n, const GLfloat *t);
void shape_arrays_end(const GLfloat *t);

#endif /* GLSANDBOX_SHAPE_EMIT_H */
