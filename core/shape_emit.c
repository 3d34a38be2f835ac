/* shape_emit.c - freeglut's vertex-array draws as glBegin/glEnd; see
 * shape_emit.h. */
#include "shape_emit.h"

static void emit_vertex(const GLfloat *v, const GLfloat *n, const GLfloat *t, int i)
{
  if (t)
    glTexCoord2fv(t + 2 * i);
  glNormal3fv(n + 3 * i);
  glVertex3fv(v + 3 * i);
}

void shape_emit_arrays(GLenum mode, const GLfloat *v, const GLfloat *n,
                       const GLfloat *t, int first, int count)
{
  int i;

  glBegin(mode);
  for (i = first; i < first + count; i++)
    emit_vertex(v, n, t, i);
  glEnd();
}

void shape_emit_elements(GLenum mode, const GLfloat *v, const GLfloat *n,
                         const GLfloat *t, const GLushort *idx, int count)
{
  int i;

  glBegin(mode);
  for (i = 0; i < count; i++)
    emit_vertex(v, n, t, idx[i]);
  glEnd();
}
