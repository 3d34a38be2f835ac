/* Silent mistakes: calls GL accepts without an error that draw a wrong
 * picture (a colour of 255 in a float call, lighting with no light, lit
 * faces with no normals, a material GL_COLOR_MATERIAL overrides). Each is
 * a teaching warning, once per script line. */
#ifndef GLSANDBOX_SILENT_H
#define GLSANDBOX_SILENT_H

#include <GL/gl.h>
#include <lua.h>

typedef struct {
  int normals_given;        /* a glNormal call has run in this scene */
  int texcoords_given;      /* a glTexCoord or glMultiTexCoord call has run in this scene */
  int lit_begin;            /* the open glBegin draws with lighting and a light on */
} SilentState;

/* The float and double glColor calls: components outside [0, 1], which GL
 * clamps. Cheap when they are in range, which is every call but a mistake. */
void silent_color_warn(lua_State *L, const char *fn, int n, const double *c);
static inline void silent_color(lua_State *L, const char *fn, int n, double r, double g, double b, double a)
{
  if (r < 0 || r > 1 || g < 0 || g > 1 || b < 0 || b > 1 || (n == 4 && (a < 0 || a > 1))) {
    const double c[4] = {r, g, b, a};
    silent_color_warn(L, fn, n, c);
  }
}

/* Before a draw GL will carry out now (not one compiled into a list): a
 * glBegin, a glRect or a shape. Shapes give their own normals. */
void silent_draw(lua_State *L, const char *fn, int gives_normals);
/* After the glEnd of a glBegin that silent_draw saw. */
void silent_end(lua_State *L);
/* glMaterial of face's pname, outside glBegin/glEnd. */
void silent_material(lua_State *L, const char *fn, GLenum face, GLenum pname);

#endif
