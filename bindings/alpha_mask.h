/* A colour buffer without alpha, as GL defines it, on a surface that has
 * alpha: what a scene gets without GLUT_ALPHA in glutInitDisplayMode.
 *
 * The scene still renders into the backend's own RGBA buffer (OSMesa's,
 * an EGL pbuffer, the window's), because that is what a C program under
 * GLUT renders into: an RGB-only buffer of another kind (a framebuffer
 * object, OSMesa's RGB format) rasterises the same triangles with other
 * rounding. GL says a colour buffer without alpha reads destination alpha
 * as 1 (blending, glReadPixels) and reports GL_ALPHA_BITS 0. So the alpha
 * channel is filled with 1 when the surface is made and never written:
 * GL's alpha write mask stays off for the life of the context, whatever
 * glColorMask the script calls.
 *
 * The script's own alpha mask must still read back as it set it, through
 * glPushAttrib/glPopAttrib and display lists too. It is kept in GL's
 * colour-index write mask (glIndexMask), which GL saves and restores with
 * GL_COLOR_BUFFER_BIT and compiles into lists exactly like glColorMask,
 * and which has no effect on an RGBA buffer: all ones for "alpha on", 0
 * for "off". Scripts can't call glIndexMask, so GL_INDEX_WRITEMASK is
 * reported as GL's initial all ones. */
#ifndef GLSANDBOX_ALPHA_MASK_H
#define GLSANDBOX_ALPHA_MASK_H

#include <GL/gl.h>

/* On a surface without alpha, just made (or reset) and current: alpha
 * cleared to 1, GL's alpha writes off, the script's alpha mask on. The
 * colour clear value and the RGB write mask are left as they were. */
void alpha_hidden_start(void);
/* glColorMask as the script means it; alpha_bits 0 hides the alpha. */
void alpha_color_mask(int alpha_bits, GLboolean r, GLboolean g, GLboolean b, GLboolean a);
/* GL_COLOR_WRITEMASK as the script set it. */
void alpha_color_writemask(int alpha_bits, GLboolean mask[4]);

#endif
