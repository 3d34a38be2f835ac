/* Mesa 22.3.6 (OSMesa, llvmpipe) faults in glEndList on a list that reaches,
 * through its glCallList calls at any depth, a name that is not a list (never
 * compiled, or deleted), and holds a glBegin/glEnd in which a colour,
 * normal or texture coordinate first comes after a vertex. It also sets a
 * false GL_INVALID_OPERATION on such a glBegin/glEnd compiled with
 * GL_COMPILE_AND_EXECUTE, once anything asks glGetError before the
 * glEndList (as a program checking every call does). Plain C, no
 * glsandbox: the bugs are Mesa's.
 *
 *   cc -o /tmp/mesa_list_crash tests/repro/mesa_list_crash.c -lOSMesa
 *   LP_NUM_THREADS=0 /tmp/mesa_list_crash CASE
 *
 * CASE: missing, self, nested, deep, deleted-while-compiling (each faults in
 * glEndList); cae (GL_INVALID_OPERATION at glEndList); cae-called (the same
 * calls compiled, then called: no error); late-attribute (valid GL: built
 * with -fsanitize=address, ASan reports Mesa's heap-buffer-overflow read).
 *
 * Exit status: 0 the case ran, 1 a GL error was set (printed), a signal for
 * the crash. glsandbox refuses the crashing cases in its bindings (see
 * bindings/gl_lists.c) and compiles COMPILE_AND_EXECUTE lists as GL_COMPILE
 * followed by glCallList. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void attribute_after_vertex(void)
{
  glBegin(GL_TRIANGLES);
  glVertex3f(-1, -1, 0);
  glColor3f(1, 0, 0);
  glVertex3f(1, -1, 0);
  glVertex3f(0, 1, 0);
  glEnd();
}

int main(int argc, char **argv)
{
  const char *which = argc > 1 ? argv[1] : "missing";
  static unsigned char buf[64 * 64 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64)) {
    fprintf(stderr, "no OSMesa context\n");
    return 2;
  }
  if (strcmp(which, "missing") == 0) {
    glNewList(1, GL_COMPILE);
    glCallList(99);            /* never compiled */
    attribute_after_vertex();
    glEndList();
  } else if (strcmp(which, "self") == 0) {
    glNewList(1, GL_COMPILE);
    glCallList(1);             /* itself: not a list until glEndList */
    attribute_after_vertex();
    glEndList();
  } else if (strcmp(which, "nested") == 0) {
    glNewList(2, GL_COMPILE);  /* 3 calls 2, which is then deleted */
    glEndList();
    glNewList(3, GL_COMPILE);
    glCallList(2);
    glEndList();
    glDeleteLists(2, 1);
    glNewList(1, GL_COMPILE);
    glCallList(3);
    attribute_after_vertex();
    glEndList();
  } else if (strcmp(which, "deep") == 0) {
    glNewList(2, GL_COMPILE);  /* 12 calls 11 ... calls 2, which is then deleted */
    glEndList();
    for (GLuint i = 3; i <= 12; i++) {
      glNewList(i, GL_COMPILE);
      glCallList(i - 1);
      glEndList();
    }
    glDeleteLists(2, 1);
    glNewList(1, GL_COMPILE);
    glCallList(12);
    attribute_after_vertex();
    glEndList();
  } else if (strcmp(which, "deleted-while-compiling") == 0) {
    glNewList(2, GL_COMPILE);
    glEndList();
    glNewList(1, GL_COMPILE);
    glCallList(2);
    glDeleteLists(2, 1);       /* executed at once, not compiled */
    attribute_after_vertex();
    glEndList();
  } else if (strcmp(which, "late-attribute") == 0) {
    glNewList(1, GL_COMPILE);
    glBegin(GL_QUAD_STRIP);
    glVertex3f(0, -1, 0);
    glTexCoord2f(1, -1);       /* first texture coordinate, after a vertex */
    glEnd();
    glEndList();
    glCallList(1);
  } else if (strcmp(which, "cae") == 0) {
    glNewList(1, GL_COMPILE_AND_EXECUTE);
    attribute_after_vertex();
    printf("inside the list: glGetError 0x%04x\n", glGetError());
    glEndList();
  } else if (strcmp(which, "cae-called") == 0) {
    glNewList(1, GL_COMPILE);
    attribute_after_vertex();
    printf("inside the list: glGetError 0x%04x\n", glGetError());
    glEndList();
    glCallList(1);
  } else {
    fprintf(stderr, "unknown case %s\n", which);
    return 2;
  }
  GLenum e = glGetError();
  glFinish();
  printf("%s: glGetError 0x%04x\n", which, e);
  OSMesaDestroyContext(ctx);
  return e == GL_NO_ERROR ? 0 : 1;
}
