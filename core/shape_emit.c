/* shape_emit.c - freeglut's client-array setup for its shapes; see
 * shape_emit.h. */
#include "shape_emit.h"

/* The script's own arrays are saved and turned off around a shape: their
 * pointers between draws name Lua tables, not vertices (bindings/gl_arrays.c),
 * so GL must not read them here. */
void shape_arrays_begin(const GLfloat *v, const GLfloat *n, const GLfloat *t)
{
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_INDEX_ARRAY);
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  /* Every unit's texture coordinate array, not only the active one's: a
   * script's array on another unit would have GL read its table too. The
   * shape's own coordinates then go to the script's client unit, as
   * freeglut's do. */
  GLint units = 1, client_unit = GL_TEXTURE0;
  glGetIntegerv(GL_MAX_TEXTURE_COORDS, &units);
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &client_unit);
  for (GLint i = 0; i < units; i++) {
    glClientActiveTexture(GL_TEXTURE0 + (GLenum)i);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glClientActiveTexture((GLenum)client_unit);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v);
  glNormalPointer(GL_FLOAT, 0, n);
  if (t) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, t);
  }
}

void shape_arrays_end(const GLfloat *t)
{
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  if (t)
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glPopClientAttrib();
}
