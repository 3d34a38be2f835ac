/*
 * shapes.h - GLUT's solid and wire shapes, computed as freeglut 3.x
 * (Debian 12's freeglut 3.4.0) computes them, drawn with OpenGL 1.x alone,
 * so they work under OSMesa where freeglut cannot be initialised.
 *
 * "As freeglut computes them" means to the bit: the same float arithmetic
 * in the same order, the same vertex order, normals, winding and primitive
 * sequence.  A lab translated from C then lights the same pixels as its C
 * original; a shape built in double precision instead differs by one
 * colour level on a few lit pixels, which is enough to fail a bit-exact
 * comparison with the C program.
 *
 * Axes, sizes and facing are GLUT's: the sphere, torus, cone and cylinder
 * are built around the z axis; the cone and cylinder stand on z = 0 and
 * rise to z = height; the teapot, teacup and teaspoon are y-up and, as GLUT
 * has always drawn the teapot, wind clockwise seen from outside (courses
 * wrap them in glFrontFace(GL_CW)).
 *
 * Every function draws as freeglut draws in a compatibility context: from
 * client-side float arrays, with glDrawArrays/glDrawElements (see
 * shape_emit.h), turning GL_VERTEX_ARRAY, GL_NORMAL_ARRAY and (the solid
 * teapot, teacup and teaspoon) GL_TEXTURE_COORD_ARRAY on and off again.
 * None touches the matrix stacks or any other state; the current normal
 * and texture coordinate are left as they were.  Call them outside
 * glBegin/glEnd.
 *
 * Functions that return int return 0 when memory for the vertices could
 * not be had (nothing is drawn then) and 1 otherwise.
 *
 * Counts: the bindings check them against the SHAPE_MIN_* and
 * SHAPE_MAX_DIVISIONS limits before calling.  Like freeglut, the round
 * shapes index their vertices with 16 bits: past 65535 vertices (a sphere
 * of 256 x 257, say) the indices wrap and the shape draws as freeglut draws
 * it, scrambled.
 */
#ifndef GLSANDBOX_SHAPES_H
#define GLSANDBOX_SHAPES_H

#include <GL/gl.h>

/* Cube centred on the origin, side size. */
int shape_solid_cube(GLdouble size);
int shape_wire_cube(GLdouble size);

/* Sphere centred on the origin, poles on z: slices around z, stacks along it. */
int shape_solid_sphere(GLdouble radius, GLint slices, GLint stacks);
int shape_wire_sphere(GLdouble radius, GLint slices, GLint stacks);

/* Cone: base disc of radius base on z = 0, apex at (0, 0, height). */
int shape_solid_cone(GLdouble base, GLdouble height, GLint slices, GLint stacks);
int shape_wire_cone(GLdouble base, GLdouble height, GLint slices, GLint stacks);

/* Cylinder of radius from z = 0 to z = height, closed at both ends. */
int shape_solid_cylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);
int shape_wire_cylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks);

/* Torus around z: inner_radius is the tube's radius, outer_radius the
 * distance from the centre to the middle of the tube. */
int shape_solid_torus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings);
int shape_wire_torus(GLdouble inner_radius, GLdouble outer_radius, GLint sides, GLint rings);

/* The unit polyhedra of freeglut: vertices on the unit sphere, except the
 * dodecahedron (radius sqrt(3)) and the rhombic dodecahedron. */
void shape_solid_tetrahedron(void);
void shape_wire_tetrahedron(void);
void shape_solid_octahedron(void);
void shape_wire_octahedron(void);
void shape_solid_dodecahedron(void);
void shape_wire_dodecahedron(void);
void shape_solid_icosahedron(void);
void shape_wire_icosahedron(void);
void shape_solid_rhombic_dodecahedron(void);
void shape_wire_rhombic_dodecahedron(void);

/* The Sierpinski sponge: 4^levels tetrahedra of the unit tetrahedron
 * scaled by scale and moved by offset.  levels < 0 draws nothing. */
int shape_solid_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale);
int shape_wire_sierpinski_sponge(int levels, const GLdouble offset[3], GLdouble scale);

/* The Utah teaset (core/shapes_teaset.c). */
void shape_solid_teapot(GLdouble size);
void shape_wire_teapot(GLdouble size);
void shape_solid_teacup(GLdouble size);
void shape_wire_teacup(GLdouble size);
void shape_solid_teaspoon(GLdouble size);
void shape_wire_teaspoon(GLdouble size);

/* freeglut computes a teaset piece's normals once, at the size of its first
 * call, and keeps them for the process's life.  A scene is one C program's
 * run, so the host forgets them when a scene starts. */
void shape_teaset_forget(void);

/* What the bindings enforce before calling, so a script can't ask for 10^9
 * slices. */
#define SHAPE_MAX_DIVISIONS 1024
#define SHAPE_MAX_SPONGE_LEVELS 8

#define SHAPE_MIN_SPHERE_SLICES 3
#define SHAPE_MIN_SPHERE_STACKS 2
#define SHAPE_MIN_TORUS_SIDES 3
#define SHAPE_MIN_TORUS_RINGS 3
#define SHAPE_MIN_CONE_SLICES 3
#define SHAPE_MIN_CONE_STACKS 1
#define SHAPE_MIN_CYLINDER_SLICES 3
#define SHAPE_MIN_CYLINDER_STACKS 1

/* Vertices each shape emits, for the display-list charge. */
#define SHAPE_TEAPOT_SOLID_VERTICES (7 * 7 * 2 * 3 * 32)
#define SHAPE_TEAPOT_WIRE_VERTICES (10 * 10 * 2 * 32)
#define SHAPE_TEACUP_SOLID_VERTICES (7 * 7 * 2 * 3 * 26)
#define SHAPE_TEACUP_WIRE_VERTICES (10 * 10 * 2 * 26)
#define SHAPE_TEASPOON_SOLID_VERTICES (7 * 7 * 2 * 3 * 16)
#define SHAPE_TEASPOON_WIRE_VERTICES (10 * 10 * 2 * 16)

#endif /* GLSANDBOX_SHAPES_H */
