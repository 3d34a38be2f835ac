/* A colour buffer without alpha on an RGBA surface: see alpha_mask.h. */
#include "alpha_mask.h"

/* The carrier's two values: GL's initial index mask means "alpha on". */
#define ALPHA_ON_INDEX_MASK 0xFFFFFFFFu
#define ALPHA_OFF_INDEX_MASK 0u

void alpha_hidden_start(void)
{
  GLboolean rgba[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  GLfloat clear[4] = {0, 0, 0, 0};
  glGetBooleanv(GL_COLOR_WRITEMASK, rgba);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
  if (scissor) glEnable(GL_SCISSOR_TEST);
  glColorMask(rgba[0], rgba[1], rgba[2], GL_FALSE);
  glIndexMask(ALPHA_ON_INDEX_MASK);
}

void alpha_color_mask(int alpha_bits, GLboolean r, GLboolean g, GLboolean b, GLboolean a)
{
  if (alpha_bits > 0) {
    glColorMask(r, g, b, a);
    return;
  }
  glColorMask(r, g, b, GL_FALSE);
  glIndexMask(a ? ALPHA_ON_INDEX_MASK : ALPHA_OFF_INDEX_MASK);
}

void alpha_color_writemask(int alpha_bits, GLboolean mask[4])
{
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  if (alpha_bits > 0) return;
  GLint carrier = (GLint)ALPHA_ON_INDEX_MASK;
  glGetIntegerv(GL_INDEX_WRITEMASK, &carrier);
  mask[3] = carrier != 0 ? GL_TRUE : GL_FALSE;
}
