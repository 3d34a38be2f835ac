/* Putting a used GL context back to OpenGL's initial state, so a context
 * can serve several renders in one process (the grader renders every view
 * of a submission in one context instead of compiling llvmpipe's shaders
 * afresh each time). It resets everything the bindings can change; the
 * test tests/reuse_spec.lua holds it to a fresh context, pixel for pixel
 * and glGet for glGet. Fresh contexts stay the default everywhere else. */
#ifndef GLSANDBOX_GL_DEFAULTS_H
#define GLSANDBOX_GL_DEFAULTS_H

void gl_defaults_reset(int width, int height);
/* The highest display-list name any script in this process was given, so
 * a reset deletes exactly the lists that can exist. */
void gl_defaults_note_lists(unsigned first, unsigned range);

/* The texture and pixel part (core/image_defaults.c). */
void gl_defaults_reset_images(void);

#endif
