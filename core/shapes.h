/*
 * shapes.h - GLUT's solid and wire shapes, drawn with nothing but OpenGL 1.x
 * immediate mode, so they work under OSMesa where freeglut cannot be
 * initialised.
 *
 * Geometry, triangle order, normals and default tessellation follow
 * freeglut 3.x, so a course program written against glutSolidCube() and
 * friends renders about the same here.  Like freeglut (and GLUT before
 * it), the solid teapot alone winds clockwise seen from outside: courses
 * wrap it in glFrontFace(GL_CW), and that must keep working.
 * Differences from freeglut:
 *   - counts below the minimums below draw nothing, counts above
 *     SHAPE_MAX_DIVISIONS are clamped to it (the Lua bindings are expected
 *     to reject both before calling).
 *
 * Every function issues only glBegin/glEnd, glNormal3d, glVertex3d and (solid
 * teapot only, as in freeglut) glTexCoord2d.  None touches the matrix stacks
 * or any other state, none allocates, and each call is self-contained: call
 * them only outside glBegin/glEnd, as with GLUT.  The current normal (and,
 * after the solid teapot, the current texture coordinate) is left at the
 * last value emitted.
 *
 * Sizes are expected to be finite and non-negative.  A negative size or
 * radius mirrors the shape through the origin exactly as freeglut does,
 * which turns the faces inside out relative to their normals.
 */
#ifndef GLSANDBOX_SHAPES_H
#define GLSANDBOX_SHAPES_H

#include <GL/gl.h>

/* Cube centred on the origin, edges parallel to the axes, side length size
 * (so it spans -size/2 .. +size/2 on every axis).  One flat normal per
 * face. */
void shape_solid_cube(GLdouble size);
void shape_wire_cube(GLdouble size);

/* Sphere centred on the origin, poles on the z axis.  slices divide it
 * around z (longitude), stacks along z (latitude).
 * Minimums: slices >= 3 (2 slices collapse it to a flat lens), stacks >= 2
 * (freeglut draws nothing below 2 either). */
void shape_solid_sphere(GLdouble radius, GLint slices, GLint stacks);
void shape_wire_sphere(GLdouble radius, GLint slices, GLint stacks);

/* Torus around the z axis, lying in the xy plane.  As in GLUT,
 * inner_radius is the radius of the tube and outer_radius the distance
 * from the centre to the middle of the tube, so the torus spans
 * +-(outer_radius + inner_radius) in x and y and +-inner_radius in z.
 * sides divide the tube's cross-section, rings divide the way around z.
 * Minimums: sides >= 3 and rings >= 3 (2 flattens the tube into a ribbon
 * or the ring into a doubled-back segment). */
void shape_solid_torus(GLdouble inner_radius, GLdouble outer_radius,
                       GLint sides, GLint rings);
void shape_wire_torus(GLdouble inner_radius, GLdouble outer_radius,
                      GLint sides, GLint rings);

/* Cone with its base disc (radius base) in the z = 0 plane, centred on the
 * origin, and its apex at (0, 0, height).  The solid cone is closed by the
 * base disc; the apex keeps one normal per slice, as in freeglut.
 * Minimums: slices >= 3 (fewer give no volume), stacks >= 1. */
void shape_solid_cone(GLdouble base, GLdouble height, GLint slices,
                      GLint stacks);
void shape_wire_cone(GLdouble base, GLdouble height, GLint slices,
                     GLint stacks);

/* The Utah (Newell) teapot as freeglut 3 draws it: lid up +y, spout
 * pointing along +x, handle along -x, centred vertically on the origin.
 * It spans -1.5*size .. +1.717*size in x (handle to spout tip),
 * -0.7875*size .. +0.7875*size in y and -size .. +size in z.
 * Solid: 8 x 8 samples per Bezier patch (7 x 7 quads, freeglut's
 * GLUT_SOLID_N_SUBDIV), with texture coordinates; wire: 10 x 10 samples
 * per patch (GLUT_WIRE_N_SUBDIV).  Normals come from the patch
 * derivatives, with the lid's and bottom's poles set to the axis. */
void shape_solid_teapot(GLdouble size);
void shape_wire_teapot(GLdouble size);

/* Limits the callers (Lua bindings) enforce before calling, so a script
 * can't ask for 10^9 slices. */
#define SHAPE_MAX_DIVISIONS 1024

/* The minimums documented above, for the bindings' range checks. */
#define SHAPE_MIN_SPHERE_SLICES 3
#define SHAPE_MIN_SPHERE_STACKS 2
#define SHAPE_MIN_TORUS_SIDES 3
#define SHAPE_MIN_TORUS_RINGS 3
#define SHAPE_MIN_CONE_SLICES 3
#define SHAPE_MIN_CONE_STACKS 1

#endif /* GLSANDBOX_SHAPES_H */
