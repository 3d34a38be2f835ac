/* How many values Mesa's glGetDoublev writes for each pname, on an OSMesa
 * context like the sandbox's (RGBA, depth, stencil, accumulation).
 *
 * stdin:  one "NAME VALUE" a line (VALUE as C reads it: 0x0B21 or 2849)
 * stdout: "NAME COUNT ERROR" a line: COUNT is how many of the doubles the
 *         call overwrote (found with two different fill patterns, so a
 *         value equal to one pattern cannot hide), ERROR is glGetError's
 *         value after the call (0 for none).
 * tests/glget_spec.lua compiles it and compares with the bindings' table. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#define SLOTS 512
#define SIZE 16

static int written(GLenum pname, double fill)
{
  static double v[SLOTS];
  for (int i = 0; i < SLOTS; i++) v[i] = fill;
  glGetDoublev(pname, v);
  int n = SLOTS;
  while (n > 0 && v[n - 1] == fill) n--;
  return n;
}

int main(void)
{
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
  static unsigned char pixels[SIZE * SIZE * 4];
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
    fprintf(stderr, "glget_count: no OSMesa context\n");
    return 1;
  }
  char name[128];
  char value[64];
  while (scanf("%127s %63s", name, value) == 2) {
    GLenum pname = (GLenum)strtoul(value, NULL, 0);
    while (glGetError() != GL_NO_ERROR) {}
    int a = written(pname, -12345.25);
    int b = written(pname, 98765.5);
    GLenum err = glGetError();
    printf("%s %d %u\n", name, a > b ? a : b, (unsigned)err);
  }
  OSMesaDestroyContext(ctx);
  return 0;
}
