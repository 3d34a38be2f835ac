/* GLUT's solid and wire shapes, under their C names and C argument lists,
 * drawn by core/shapes.c as freeglut computes them (so they need no window
 * system). Each shape is one draw for step mode and the trace. */
#include "check.h"
#include "draws.h"
#include "list_book.h"
#include "../core/sandbox.h"
#include "../core/shapes.h"

#include <float.h>
#include <math.h>

/* freeglut turns every size to a float before it computes anything. */
static GLdouble size_arg(lua_State *L, int arg)
{
  lua_Number v = check_finite(L, arg);
  if (fabs(v) > FLT_MAX)
    luaL_argerror(L, arg, lua_pushfstring(L, "%f overflows the float GLUT computes its shapes in", v));
  return v;
}

static GLint div_arg(lua_State *L, int arg, int min)
{
  return (GLint)check_range(L, arg, min, SHAPE_MAX_DIVISIONS);
}

static void shape_call(lua_State *L, const char *fn, int nargs)
{
  need_context(L, fn);
  check_nargs(L, nargs, fn);
  if (bind_state(L)->in_begin) begin_left_open(L, fn);
  silent_draw(L, fn, 1);
}

/* Compiled into a display list a shape is all its vertices: a 1024 x 1024
 * sphere is two million of them, from one call. */
static void charge_vertices(lua_State *L, long vertices)
{
  BindState *B = bind_state(L);
  if (B->in_list) list_charge(L, B, vertices);
  sandbox_note_position(L);  /* a shape is one C call the budget hook can't see into */
}

static int shape_done(lua_State *L, const char *fn, int ok, long vertices)
{
  if (!ok)
    return luaL_error(L, "%s: out of memory for its %d vertices; ask for fewer slices or stacks",
                      fn, (int)vertices);
  gl_check(L, fn);
  draw_end(L, fn);
  return 0;
}

/* A shape with a size and no counts. */
#define SIZED_SHAPE(NAME, CALL, VERTICES) \
  static int l_##NAME(lua_State *L) \
  { \
    shape_call(L, #NAME, 1); \
    GLdouble s = size_arg(L, 1); \
    charge_vertices(L, VERTICES); \
    if (!draw_begin(L)) return 0; \
    return shape_done(L, #NAME, CALL(s), VERTICES); \
  }

/* A polyhedron: no arguments at all. */
#define POLY_SHAPE(NAME, CALL, VERTICES) \
  static int l_##NAME(lua_State *L) \
  { \
    shape_call(L, #NAME, 0); \
    charge_vertices(L, VERTICES); \
    if (!draw_begin(L)) return 0; \
    CALL(); \
    return shape_done(L, #NAME, 1, VERTICES); \
  }

/* Two sizes and two counts, with the count formula of what freeglut emits. */
#define ROUND_SHAPE(NAME, CALL, MIN_A, MIN_B, VERTICES) \
  static int l_##NAME(lua_State *L) \
  { \
    shape_call(L, #NAME, 4); \
    GLdouble x = size_arg(L, 1), y = size_arg(L, 2); \
    long a = div_arg(L, 3, MIN_A), b = div_arg(L, 4, MIN_B); \
    long vertices = VERTICES; \
    charge_vertices(L, vertices); \
    if (!draw_begin(L)) return 0; \
    return shape_done(L, #NAME, CALL(x, y, (GLint)a, (GLint)b), vertices); \
  }

static int solid_teapot(GLdouble s) { shape_solid_teapot(s); return 1; }
static int wire_teapot(GLdouble s) { shape_wire_teapot(s); return 1; }
static int solid_teacup(GLdouble s) { shape_solid_teacup(s); return 1; }
static int wire_teacup(GLdouble s) { shape_wire_teacup(s); return 1; }
static int solid_teaspoon(GLdouble s) { shape_solid_teaspoon(s); return 1; }
static int wire_teaspoon(GLdouble s) { shape_wire_teaspoon(s); return 1; }

SIZED_SHAPE(glutSolidCube, shape_solid_cube, 36)
SIZED_SHAPE(glutWireCube, shape_wire_cube, 24)
SIZED_SHAPE(glutSolidTeapot, solid_teapot, SHAPE_TEAPOT_SOLID_VERTICES)
SIZED_SHAPE(glutWireTeapot, wire_teapot, SHAPE_TEAPOT_WIRE_VERTICES)
SIZED_SHAPE(glutSolidTeacup, solid_teacup, SHAPE_TEACUP_SOLID_VERTICES)
SIZED_SHAPE(glutWireTeacup, wire_teacup, SHAPE_TEACUP_WIRE_VERTICES)
SIZED_SHAPE(glutSolidTeaspoon, solid_teaspoon, SHAPE_TEASPOON_SOLID_VERTICES)
SIZED_SHAPE(glutWireTeaspoon, wire_teaspoon, SHAPE_TEASPOON_WIRE_VERTICES)

POLY_SHAPE(glutSolidTetrahedron, shape_solid_tetrahedron, 12)
POLY_SHAPE(glutWireTetrahedron, shape_wire_tetrahedron, 12)
POLY_SHAPE(glutSolidOctahedron, shape_solid_octahedron, 24)
POLY_SHAPE(glutWireOctahedron, shape_wire_octahedron, 24)
POLY_SHAPE(glutSolidDodecahedron, shape_solid_dodecahedron, 108)
POLY_SHAPE(glutWireDodecahedron, shape_wire_dodecahedron, 60)
POLY_SHAPE(glutSolidIcosahedron, shape_solid_icosahedron, 60)
POLY_SHAPE(glutWireIcosahedron, shape_wire_icosahedron, 60)
POLY_SHAPE(glutSolidRhombicDodecahedron, shape_solid_rhombic_dodecahedron, 72)
POLY_SHAPE(glutWireRhombicDodecahedron, shape_wire_rhombic_dodecahedron, 48)

/* glutSolidSphere(radius, slices, stacks) has three arguments. */
static int sphere(lua_State *L, const char *fn, int (*draw)(GLdouble, GLint, GLint), int wire)
{
  shape_call(L, fn, 3);
  GLdouble r = size_arg(L, 1);
  long sl = div_arg(L, 2, SHAPE_MIN_SPHERE_SLICES), st = div_arg(L, 3, SHAPE_MIN_SPHERE_STACKS);
  long vertices = wire ? sl * (st + 1) + sl * (st - 1) : 2 * (sl + 1) * st;
  charge_vertices(L, vertices);
  if (!draw_begin(L)) return 0;
  return shape_done(L, fn, draw(r, (GLint)sl, (GLint)st), vertices);
}

static int l_glutSolidSphere(lua_State *L) { return sphere(L, "glutSolidSphere", shape_solid_sphere, 0); }
static int l_glutWireSphere(lua_State *L) { return sphere(L, "glutWireSphere", shape_wire_sphere, 1); }

ROUND_SHAPE(glutSolidCone, shape_solid_cone, SHAPE_MIN_CONE_SLICES, SHAPE_MIN_CONE_STACKS,
            2 * (a + 1) * (b + 1))
ROUND_SHAPE(glutWireCone, shape_wire_cone, SHAPE_MIN_CONE_SLICES, SHAPE_MIN_CONE_STACKS,
            2 * a + a * b)
ROUND_SHAPE(glutSolidCylinder, shape_solid_cylinder, SHAPE_MIN_CYLINDER_SLICES, SHAPE_MIN_CYLINDER_STACKS,
            2 * (a + 1) * (b + 2))
ROUND_SHAPE(glutWireCylinder, shape_wire_cylinder, SHAPE_MIN_CYLINDER_SLICES, SHAPE_MIN_CYLINDER_STACKS,
            2 * a + a * (b + 1))
ROUND_SHAPE(glutSolidTorus, shape_solid_torus, SHAPE_MIN_TORUS_SIDES, SHAPE_MIN_TORUS_RINGS,
            2 * (b + 1) * a)
ROUND_SHAPE(glutWireTorus, shape_wire_torus, SHAPE_MIN_TORUS_SIDES, SHAPE_MIN_TORUS_RINGS,
            2 * a * b)

/* glutSolidSierpinskiSponge(num_levels, offset, scale): C's double
 * offset[3] is a table of three numbers. Each level multiplies the
 * tetrahedra by four, so the levels are bounded. */
static int sponge(lua_State *L, const char *fn, int (*draw)(int, const GLdouble *, GLdouble))
{
  shape_call(L, fn, 3);
  int levels = (int)check_range(L, 1, 0, SHAPE_MAX_SPONGE_LEVELS);
  GLdouble offset[3];
  check_number_table(L, 2, 3, offset);
  GLdouble scale = size_arg(L, 3);
  long vertices = 12L << (2 * levels);
  charge_vertices(L, vertices);
  if (!draw_begin(L)) return 0;
  return shape_done(L, fn, draw(levels, offset, scale), vertices);
}

static int l_glutSolidSierpinskiSponge(lua_State *L)
{
  return sponge(L, "glutSolidSierpinskiSponge", shape_solid_sierpinski_sponge);
}

static int l_glutWireSierpinskiSponge(lua_State *L)
{
  return sponge(L, "glutWireSierpinskiSponge", shape_wire_sierpinski_sponge);
}

#define REG(NAME) {#NAME, l_##NAME}
static const luaL_Reg shape_funcs[] = {
  REG(glutSolidCube), REG(glutWireCube),
  REG(glutSolidSphere), REG(glutWireSphere),
  REG(glutSolidCone), REG(glutWireCone),
  REG(glutSolidCylinder), REG(glutWireCylinder),
  REG(glutSolidTorus), REG(glutWireTorus),
  REG(glutSolidTeapot), REG(glutWireTeapot),
  REG(glutSolidTeacup), REG(glutWireTeacup),
  REG(glutSolidTeaspoon), REG(glutWireTeaspoon),
  REG(glutSolidTetrahedron), REG(glutWireTetrahedron),
  REG(glutSolidOctahedron), REG(glutWireOctahedron),
  REG(glutSolidDodecahedron), REG(glutWireDodecahedron),
  REG(glutSolidIcosahedron), REG(glutWireIcosahedron),
  REG(glutSolidRhombicDodecahedron), REG(glutWireRhombicDodecahedron),
  REG(glutSolidSierpinskiSponge), REG(glutWireSierpinskiSponge),
  {NULL, NULL}
};

void open_glut_shapes(lua_State *L)
{
  /* A scene is one run of a C program: freeglut's teaset caches start empty. */
  shape_teaset_forget();
  bind_register(L, shape_funcs);
}
