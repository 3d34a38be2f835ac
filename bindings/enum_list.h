/* enum_list.h - every GL_* constant the sandbox gives scripts.
 *
 * X(NAME, kinds): the value is NAME itself, the macro from <GL/gl.h>, so it
 * cannot be typed wrong.  Kinds are the K_* flags from enums.h.  Each NAME
 * appears once (enums.c fails to compile otherwise).
 *
 * K_GET is written by hand, on exactly the names in get_list.h; enums.c
 * checks both directions at compile time, so neither list can forget one.
 * Names that are only a glGet pname (GL_STENCIL_BITS) have just K_GET.
 *
 * GL_TRUE and GL_FALSE are deliberately absent: the host defines them as Lua
 * booleans, because in Lua 0 is truthy and `if glIsEnabled(x)` must work.
 *
 * Order matters in two ways:
 *  - Within a kind, earlier names are shown first in "expected one of ..."
 *    (up to 12), so each group starts with what a course uses most.
 *  - GL reuses values.  When a value has no name of the kind a message wants,
 *    the first-listed name is used, so the groups are ordered to put the most
 *    common meaning of each shared value first:
 *      0       GL_ZERO before GL_POINTS, GL_NO_ERROR: a stray 0 is most often
 *              the number itself, and "GL_ZERO" says so
 *      1       GL_ONE before GL_LINES, GL_CURRENT_BIT, for the same reason
 *      2, 4, 8 GL_LINE_LOOP, GL_TRIANGLES, GL_QUAD_STRIP before GL_POINT_BIT,
 *              GL_LINE_BIT, GL_POLYGON_BIT: primitives are used far more
 *      0x0200  GL_NEVER before GL_ACCUM_BUFFER_BIT (the accumulation buffer
 *              is rare)
 *      0x0800  GL_VIEWPORT_BIT before GL_EXP (kind 0, only a fog value)
 *      0x4000  GL_COLOR_BUFFER_BIT before GL_LIGHT0: every program clears
 *      0x8009  GL_BLEND_EQUATION before GL_BLEND_EQUATION_RGB, the GL 2.0
 *              alias; a 1.x course knows the first
 *    Hence the group order: blend factors, primitives, comparison functions,
 *    buffer bits, attribute bits, capabilities, then the rest.  Lookups with a
 *    kind are unaffected: enum_name(0, K_PRIMITIVE) is GL_POINTS.
 *  The shared values also mean GL itself cannot tell glEnable(GL_COLOR_BUFFER_BIT)
 *  from glEnable(GL_LIGHT0); neither can these checks.
 *
 * Names newer than GL 1.1 are wrapped in GL_IF_<version>(...), which drops
 * them when <GL/gl.h> (with glext.h) lacks that version, e.g. the Windows
 * 1.1 header.
 *
 * Expand this list only as a whole statement or initializer, never inside
 * another macro's argument: that would expand GL_BLEND to 0x0BE2 before X
 * sees it, and #NAME would give "0x0BE2".
 */
#ifndef GLSANDBOX_ENUM_LIST_H
#define GLSANDBOX_ENUM_LIST_H

#include <GL/gl.h>

#ifdef GL_VERSION_1_2
#define GL_IF_1_2(...) __VA_ARGS__
#else
#define GL_IF_1_2(...)
#endif
/* The imaging subset of 1.2 (blend color and equations); Mesa's gl.h has it
 * as GL_ARB_imaging, glext.h again as part of 1.4. */
#if defined(GL_ARB_imaging) || defined(GL_VERSION_1_4)
#define GL_IF_IMAGING(...) __VA_ARGS__
#else
#define GL_IF_IMAGING(...)
#endif
#ifdef GL_VERSION_1_3
#define GL_IF_1_3(...) __VA_ARGS__
#else
#define GL_IF_1_3(...)
#endif
#ifdef GL_VERSION_1_4
#define GL_IF_1_4(...) __VA_ARGS__
#else
#define GL_IF_1_4(...)
#endif
#ifdef GL_VERSION_2_0
#define GL_IF_2_0(...) __VA_ARGS__
#else
#define GL_IF_2_0(...)
#endif
#ifdef GL_VERSION_3_0
#define GL_IF_3_0(...) __VA_ARGS__
#else
#define GL_IF_3_0(...)
#endif

#define GL_ENUM_LIST(X) \
  /* Blend factors (glBlendFunc).  First so GL_ZERO and GL_ONE name 0 and 1. */ \
  X(GL_ZERO, K_BLEND_FACTOR | K_STENCIL_OP) \
  X(GL_ONE, K_BLEND_FACTOR) \
  X(GL_SRC_ALPHA, K_BLEND_FACTOR) \
  X(GL_ONE_MINUS_SRC_ALPHA, K_BLEND_FACTOR) \
  X(GL_SRC_COLOR, K_BLEND_FACTOR) \
  X(GL_ONE_MINUS_SRC_COLOR, K_BLEND_FACTOR) \
  X(GL_DST_COLOR, K_BLEND_FACTOR) \
  X(GL_ONE_MINUS_DST_COLOR, K_BLEND_FACTOR) \
  X(GL_DST_ALPHA, K_BLEND_FACTOR) \
  X(GL_ONE_MINUS_DST_ALPHA, K_BLEND_FACTOR) \
  X(GL_SRC_ALPHA_SATURATE, K_BLEND_FACTOR) \
  GL_IF_IMAGING(X(GL_CONSTANT_COLOR, K_BLEND_FACTOR)) \
  GL_IF_IMAGING(X(GL_ONE_MINUS_CONSTANT_COLOR, K_BLEND_FACTOR)) \
  GL_IF_IMAGING(X(GL_CONSTANT_ALPHA, K_BLEND_FACTOR)) \
  GL_IF_IMAGING(X(GL_ONE_MINUS_CONSTANT_ALPHA, K_BLEND_FACTOR)) \
  \
  /* Primitives (glBegin) */ \
  X(GL_POINTS, K_PRIMITIVE) \
  X(GL_LINES, K_PRIMITIVE) \
  X(GL_LINE_LOOP, K_PRIMITIVE) \
  X(GL_LINE_STRIP, K_PRIMITIVE) \
  X(GL_TRIANGLES, K_PRIMITIVE) \
  X(GL_TRIANGLE_STRIP, K_PRIMITIVE) \
  X(GL_TRIANGLE_FAN, K_PRIMITIVE) \
  X(GL_QUADS, K_PRIMITIVE) \
  X(GL_QUAD_STRIP, K_PRIMITIVE) \
  X(GL_POLYGON, K_PRIMITIVE) \
  \
  /* Comparison functions (glDepthFunc, glStencilFunc, glAlphaFunc) */ \
  X(GL_NEVER, K_FUNC) \
  X(GL_LESS, K_FUNC) \
  X(GL_EQUAL, K_FUNC) \
  X(GL_LEQUAL, K_FUNC) \
  X(GL_GREATER, K_FUNC) \
  X(GL_NOTEQUAL, K_FUNC) \
  X(GL_GEQUAL, K_FUNC) \
  X(GL_ALWAYS, K_FUNC) \
  \
  /* Buffer bits (glClear); all but the accumulation one also glPushAttrib */ \
  X(GL_COLOR_BUFFER_BIT, K_CLEAR_BIT | K_ATTRIB_BIT) \
  X(GL_DEPTH_BUFFER_BIT, K_CLEAR_BIT | K_ATTRIB_BIT) \
  X(GL_STENCIL_BUFFER_BIT, K_CLEAR_BIT | K_ATTRIB_BIT) \
  X(GL_ACCUM_BUFFER_BIT, K_CLEAR_BIT | K_ATTRIB_BIT) \
  \
  /* Attribute bits (glPushAttrib) */ \
  X(GL_CURRENT_BIT, K_ATTRIB_BIT) \
  X(GL_ENABLE_BIT, K_ATTRIB_BIT) \
  X(GL_LIGHTING_BIT, K_ATTRIB_BIT) \
  X(GL_POLYGON_BIT, K_ATTRIB_BIT) \
  X(GL_TRANSFORM_BIT, K_ATTRIB_BIT) \
  X(GL_VIEWPORT_BIT, K_ATTRIB_BIT) \
  X(GL_TEXTURE_BIT, K_ATTRIB_BIT) \
  X(GL_POINT_BIT, K_ATTRIB_BIT) \
  X(GL_LINE_BIT, K_ATTRIB_BIT) \
  X(GL_FOG_BIT, K_ATTRIB_BIT) \
  X(GL_SCISSOR_BIT, K_ATTRIB_BIT) \
  X(GL_HINT_BIT, K_ATTRIB_BIT) \
  X(GL_LIST_BIT, K_ATTRIB_BIT) \
  X(GL_ALL_ATTRIB_BITS, K_ATTRIB_BIT) \
  \
  /* Capabilities (glEnable/glDisable/glIsEnabled; all readable by glGet) */ \
  X(GL_DEPTH_TEST, K_CAP | K_GET) \
  X(GL_BLEND, K_CAP | K_TEX_VALUE | K_GET) /* also a glTexEnv mode */ \
  X(GL_CULL_FACE, K_CAP | K_GET) \
  X(GL_STENCIL_TEST, K_CAP | K_GET) \
  X(GL_LIGHTING, K_CAP | K_GET) \
  X(GL_LIGHT0, K_CAP | K_LIGHT | K_GET) \
  X(GL_COLOR_MATERIAL, K_CAP | K_GET) \
  X(GL_NORMALIZE, K_CAP | K_GET) \
  X(GL_TEXTURE_2D, K_CAP | K_TEX_TARGET | K_GET) \
  X(GL_ALPHA_TEST, K_CAP | K_GET) \
  X(GL_SCISSOR_TEST, K_CAP | K_GET) \
  X(GL_POLYGON_OFFSET_FILL, K_CAP | K_GET) \
  X(GL_LIGHT1, K_CAP | K_LIGHT | K_GET) \
  X(GL_LIGHT2, K_CAP | K_LIGHT | K_GET) \
  X(GL_LIGHT3, K_CAP | K_LIGHT | K_GET) \
  X(GL_LIGHT4, K_CAP | K_LIGHT | K_GET) \
  X(GL_LIGHT5, K_CAP | K_LIGHT | K_GET) \
  X(GL_LIGHT6, K_CAP | K_LIGHT | K_GET) \
  X(GL_LIGHT7, K_CAP | K_LIGHT | K_GET) \
  GL_IF_1_2(X(GL_RESCALE_NORMAL, K_CAP | K_GET)) \
  X(GL_FOG, K_CAP | K_GET) \
  X(GL_LINE_SMOOTH, K_CAP | K_GET) \
  X(GL_POINT_SMOOTH, K_CAP | K_GET) \
  X(GL_POLYGON_SMOOTH, K_CAP | K_GET) \
  X(GL_POLYGON_OFFSET_LINE, K_CAP | K_GET) \
  X(GL_POLYGON_OFFSET_POINT, K_CAP | K_GET) \
  X(GL_LINE_STIPPLE, K_CAP | K_GET) \
  X(GL_DITHER, K_CAP | K_GET) \
  X(GL_COLOR_LOGIC_OP, K_CAP | K_GET) \
  GL_IF_1_3(X(GL_MULTISAMPLE, K_CAP | K_GET)) \
  X(GL_CLIP_PLANE0, K_CAP | K_GET) \
  X(GL_CLIP_PLANE1, K_CAP | K_GET) \
  X(GL_CLIP_PLANE2, K_CAP | K_GET) \
  X(GL_CLIP_PLANE3, K_CAP | K_GET) \
  X(GL_CLIP_PLANE4, K_CAP | K_GET) \
  X(GL_CLIP_PLANE5, K_CAP | K_GET) \
  X(GL_AUTO_NORMAL, K_CAP | K_GET) \
  \
  /* Stencil operations (glStencilOp); GL_ZERO is with the blend factors */ \
  X(GL_KEEP, K_STENCIL_OP) \
  X(GL_REPLACE, K_STENCIL_OP | K_TEX_VALUE) /* also a glTexEnv mode */ \
  X(GL_INCR, K_STENCIL_OP) \
  X(GL_DECR, K_STENCIL_OP) \
  X(GL_INVERT, K_STENCIL_OP | K_LOGIC_OP) \
  GL_IF_1_4(X(GL_INCR_WRAP, K_STENCIL_OP)) \
  GL_IF_1_4(X(GL_DECR_WRAP, K_STENCIL_OP)) \
  \
  /* Blend equations (glBlendEquation) */ \
  GL_IF_IMAGING(X(GL_FUNC_ADD, K_BLEND_EQ)) \
  GL_IF_IMAGING(X(GL_FUNC_SUBTRACT, K_BLEND_EQ)) \
  GL_IF_IMAGING(X(GL_FUNC_REVERSE_SUBTRACT, K_BLEND_EQ)) \
  GL_IF_IMAGING(X(GL_MIN, K_BLEND_EQ)) \
  GL_IF_IMAGING(X(GL_MAX, K_BLEND_EQ)) \
  \
  /* Faces, windings, matrix modes, polygon modes, shade models, lists */ \
  X(GL_FRONT, K_FACE) \
  X(GL_BACK, K_FACE) \
  X(GL_FRONT_AND_BACK, K_FACE) \
  X(GL_CCW, K_WINDING) \
  X(GL_CW, K_WINDING) \
  X(GL_MODELVIEW, K_MATRIX_MODE) \
  X(GL_PROJECTION, K_MATRIX_MODE) \
  X(GL_TEXTURE, K_MATRIX_MODE) \
  X(GL_FILL, K_POLYGON_MODE) \
  X(GL_LINE, K_POLYGON_MODE) \
  X(GL_POINT, K_POLYGON_MODE) \
  X(GL_SMOOTH, K_SHADE_MODEL) \
  X(GL_FLAT, K_SHADE_MODEL) \
  X(GL_COMPILE, K_LIST_MODE) \
  X(GL_COMPILE_AND_EXECUTE, K_LIST_MODE) \
  \
  /* Lighting (glLight, glMaterial, glColorMaterial, glLightModel) */ \
  X(GL_AMBIENT, K_LIGHT_PARAM | K_MATERIAL_PARAM | K_COLOR_MATERIAL_MODE) \
  X(GL_DIFFUSE, K_LIGHT_PARAM | K_MATERIAL_PARAM | K_COLOR_MATERIAL_MODE) \
  X(GL_SPECULAR, K_LIGHT_PARAM | K_MATERIAL_PARAM | K_COLOR_MATERIAL_MODE) \
  X(GL_POSITION, K_LIGHT_PARAM) \
  X(GL_SPOT_DIRECTION, K_LIGHT_PARAM) \
  X(GL_SPOT_EXPONENT, K_LIGHT_PARAM) \
  X(GL_SPOT_CUTOFF, K_LIGHT_PARAM) \
  X(GL_CONSTANT_ATTENUATION, K_LIGHT_PARAM) \
  X(GL_LINEAR_ATTENUATION, K_LIGHT_PARAM) \
  X(GL_QUADRATIC_ATTENUATION, K_LIGHT_PARAM) \
  X(GL_AMBIENT_AND_DIFFUSE, K_MATERIAL_PARAM | K_COLOR_MATERIAL_MODE) \
  X(GL_SHININESS, K_MATERIAL_PARAM) \
  X(GL_EMISSION, K_MATERIAL_PARAM | K_COLOR_MATERIAL_MODE) \
  X(GL_COLOR_INDEXES, K_MATERIAL_PARAM) \
  X(GL_LIGHT_MODEL_AMBIENT, K_LIGHT_MODEL | K_GET) \
  X(GL_LIGHT_MODEL_TWO_SIDE, K_LIGHT_MODEL | K_GET) \
  X(GL_LIGHT_MODEL_LOCAL_VIEWER, K_LIGHT_MODEL | K_GET) \
  GL_IF_1_2(X(GL_LIGHT_MODEL_COLOR_CONTROL, K_LIGHT_MODEL | K_GET)) \
  /* the two values of GL_LIGHT_MODEL_COLOR_CONTROL: no kind bit left */ \
  GL_IF_1_2(X(GL_SINGLE_COLOR, 0)) \
  GL_IF_1_2(X(GL_SEPARATE_SPECULAR_COLOR, 0)) \
  \
  /* Hints (glHint); the targets are also glGet names */ \
  X(GL_PERSPECTIVE_CORRECTION_HINT, K_HINT_TARGET | K_GET) \
  X(GL_POINT_SMOOTH_HINT, K_HINT_TARGET | K_GET) \
  X(GL_LINE_SMOOTH_HINT, K_HINT_TARGET | K_GET) \
  X(GL_POLYGON_SMOOTH_HINT, K_HINT_TARGET | K_GET) \
  X(GL_FOG_HINT, K_HINT_TARGET | K_GET) \
  X(GL_DONT_CARE, K_HINT_MODE) \
  X(GL_FASTEST, K_HINT_MODE) \
  X(GL_NICEST, K_HINT_MODE) \
  \
  /* Logic operations (glLogicOp); GL_INVERT is with the stencil operations */ \
  X(GL_COPY, K_LOGIC_OP) \
  X(GL_XOR, K_LOGIC_OP) \
  X(GL_CLEAR, K_LOGIC_OP) \
  X(GL_SET, K_LOGIC_OP) \
  X(GL_AND, K_LOGIC_OP) \
  X(GL_OR, K_LOGIC_OP) \
  X(GL_NOOP, K_LOGIC_OP) \
  X(GL_COPY_INVERTED, K_LOGIC_OP) \
  X(GL_AND_REVERSE, K_LOGIC_OP) \
  X(GL_AND_INVERTED, K_LOGIC_OP) \
  X(GL_NOR, K_LOGIC_OP) \
  X(GL_EQUIV, K_LOGIC_OP) \
  X(GL_OR_REVERSE, K_LOGIC_OP) \
  X(GL_OR_INVERTED, K_LOGIC_OP) \
  X(GL_NAND, K_LOGIC_OP) \
  \
  /* Fog (glFog); GL_LINEAR is with the texture filters */ \
  X(GL_FOG_MODE, K_FOG_PARAM | K_GET) \
  X(GL_FOG_DENSITY, K_FOG_PARAM | K_GET) \
  X(GL_FOG_START, K_FOG_PARAM | K_GET) \
  X(GL_FOG_END, K_FOG_PARAM | K_GET) \
  X(GL_FOG_COLOR, K_FOG_PARAM | K_GET) \
  /* fog modes: no kind bit left; glFogi compares against them */ \
  X(GL_EXP, 0) \
  X(GL_EXP2, 0) \
  \
  /* Texturing (glTexParameter, glTexEnv, glTexImage2D); GL_TEXTURE_2D is a \
     capability, GL_BLEND and GL_REPLACE are listed above */ \
  X(GL_TEXTURE_MIN_FILTER, K_TEX_PARAM) \
  X(GL_TEXTURE_MAG_FILTER, K_TEX_PARAM) \
  X(GL_TEXTURE_WRAP_S, K_TEX_PARAM) \
  X(GL_TEXTURE_WRAP_T, K_TEX_PARAM) \
  X(GL_NEAREST, K_TEX_VALUE) \
  X(GL_LINEAR, K_TEX_VALUE) \
  X(GL_NEAREST_MIPMAP_NEAREST, K_TEX_VALUE) \
  X(GL_LINEAR_MIPMAP_NEAREST, K_TEX_VALUE) \
  X(GL_NEAREST_MIPMAP_LINEAR, K_TEX_VALUE) \
  X(GL_LINEAR_MIPMAP_LINEAR, K_TEX_VALUE) \
  X(GL_REPEAT, K_TEX_VALUE) \
  X(GL_CLAMP, K_TEX_VALUE) \
  GL_IF_1_2(X(GL_CLAMP_TO_EDGE, K_TEX_VALUE)) \
  X(GL_MODULATE, K_TEX_VALUE) \
  X(GL_DECAL, K_TEX_VALUE) \
  X(GL_ADD, K_TEX_VALUE) \
  X(GL_TEXTURE_ENV, K_TEX_ENV_PARAM) \
  X(GL_TEXTURE_ENV_MODE, K_TEX_ENV_PARAM) \
  X(GL_TEXTURE_ENV_COLOR, K_TEX_ENV_PARAM) \
  X(GL_RGBA, K_PIXEL) \
  X(GL_RGB, K_PIXEL) \
  X(GL_ALPHA, K_PIXEL) \
  X(GL_LUMINANCE, K_PIXEL) \
  X(GL_LUMINANCE_ALPHA, K_PIXEL) \
  X(GL_DEPTH_COMPONENT, K_PIXEL) \
  X(GL_STENCIL_INDEX, K_PIXEL) \
  X(GL_UNSIGNED_BYTE, K_PIXEL) \
  X(GL_FLOAT, K_PIXEL) \
  \
  /* glGetString names */ \
  X(GL_VENDOR, K_STRING) \
  X(GL_RENDERER, K_STRING) \
  X(GL_VERSION, K_STRING) \
  X(GL_EXTENSIONS, K_STRING) \
  GL_IF_2_0(X(GL_SHADING_LANGUAGE_VERSION, K_STRING)) \
  \
  /* glGetError results; last, so 0 is GL_ZERO unless an error is meant */ \
  X(GL_NO_ERROR, K_ERROR) \
  X(GL_INVALID_ENUM, K_ERROR) \
  X(GL_INVALID_VALUE, K_ERROR) \
  X(GL_INVALID_OPERATION, K_ERROR) \
  X(GL_STACK_OVERFLOW, K_ERROR) \
  X(GL_STACK_UNDERFLOW, K_ERROR) \
  X(GL_OUT_OF_MEMORY, K_ERROR) \
  GL_IF_3_0(X(GL_INVALID_FRAMEBUFFER_OPERATION, K_ERROR)) \
  \
  /* Names that are only glGet pnames (get_list.h has count and type) */ \
  X(GL_RED_BITS, K_GET) \
  X(GL_GREEN_BITS, K_GET) \
  X(GL_BLUE_BITS, K_GET) \
  X(GL_ALPHA_BITS, K_GET) \
  X(GL_DEPTH_BITS, K_GET) \
  X(GL_STENCIL_BITS, K_GET) \
  GL_IF_1_3(X(GL_SAMPLE_BUFFERS, K_GET)) \
  GL_IF_1_3(X(GL_SAMPLES, K_GET)) \
  X(GL_DOUBLEBUFFER, K_GET) \
  X(GL_STENCIL_FUNC, K_GET) \
  X(GL_STENCIL_REF, K_GET) \
  X(GL_STENCIL_VALUE_MASK, K_GET) \
  X(GL_STENCIL_WRITEMASK, K_GET) \
  X(GL_STENCIL_FAIL, K_GET) \
  X(GL_STENCIL_PASS_DEPTH_FAIL, K_GET) \
  X(GL_STENCIL_PASS_DEPTH_PASS, K_GET) \
  X(GL_STENCIL_CLEAR_VALUE, K_GET) \
  X(GL_COLOR_WRITEMASK, K_GET) \
  X(GL_DEPTH_WRITEMASK, K_GET) \
  X(GL_DEPTH_FUNC, K_GET) \
  X(GL_DEPTH_RANGE, K_GET) \
  X(GL_DEPTH_CLEAR_VALUE, K_GET) \
  X(GL_CULL_FACE_MODE, K_GET) \
  X(GL_FRONT_FACE, K_GET) \
  X(GL_BLEND_SRC, K_GET) \
  X(GL_BLEND_DST, K_GET) \
  GL_IF_1_4(X(GL_BLEND_SRC_RGB, K_GET)) \
  GL_IF_1_4(X(GL_BLEND_DST_RGB, K_GET)) \
  GL_IF_1_4(X(GL_BLEND_SRC_ALPHA, K_GET)) \
  GL_IF_1_4(X(GL_BLEND_DST_ALPHA, K_GET)) \
  GL_IF_IMAGING(X(GL_BLEND_EQUATION, K_GET)) \
  /* GL 2.0 name for the same value; kind 0 so K_GET stays on one entry */ \
  GL_IF_2_0(X(GL_BLEND_EQUATION_RGB, 0)) \
  GL_IF_2_0(X(GL_BLEND_EQUATION_ALPHA, K_GET)) \
  GL_IF_IMAGING(X(GL_BLEND_COLOR, K_GET)) \
  X(GL_COLOR_CLEAR_VALUE, K_GET) \
  X(GL_LOGIC_OP_MODE, K_GET) \
  X(GL_CURRENT_COLOR, K_GET) \
  X(GL_CURRENT_NORMAL, K_GET) \
  X(GL_CURRENT_TEXTURE_COORDS, K_GET) \
  X(GL_MATRIX_MODE, K_GET) \
  X(GL_MODELVIEW_MATRIX, K_GET) \
  X(GL_PROJECTION_MATRIX, K_GET) \
  X(GL_TEXTURE_MATRIX, K_GET) \
  X(GL_MODELVIEW_STACK_DEPTH, K_GET) \
  X(GL_PROJECTION_STACK_DEPTH, K_GET) \
  X(GL_TEXTURE_STACK_DEPTH, K_GET) \
  X(GL_MAX_MODELVIEW_STACK_DEPTH, K_GET) \
  X(GL_MAX_PROJECTION_STACK_DEPTH, K_GET) \
  X(GL_MAX_TEXTURE_STACK_DEPTH, K_GET) \
  X(GL_ATTRIB_STACK_DEPTH, K_GET) \
  X(GL_MAX_ATTRIB_STACK_DEPTH, K_GET) \
  X(GL_VIEWPORT, K_GET) \
  X(GL_MAX_VIEWPORT_DIMS, K_GET) \
  X(GL_SCISSOR_BOX, K_GET) \
  X(GL_MAX_CLIP_PLANES, K_GET) \
  X(GL_POLYGON_MODE, K_GET) \
  X(GL_POLYGON_OFFSET_FACTOR, K_GET) \
  X(GL_POLYGON_OFFSET_UNITS, K_GET) \
  X(GL_LINE_WIDTH, K_GET) \
  X(GL_LINE_WIDTH_RANGE, K_GET) \
  X(GL_LINE_STIPPLE_PATTERN, K_GET) \
  X(GL_LINE_STIPPLE_REPEAT, K_GET) \
  X(GL_POINT_SIZE, K_GET) \
  X(GL_POINT_SIZE_RANGE, K_GET) \
  X(GL_SHADE_MODEL, K_GET) \
  X(GL_MAX_LIGHTS, K_GET) \
  X(GL_COLOR_MATERIAL_FACE, K_GET) \
  X(GL_COLOR_MATERIAL_PARAMETER, K_GET) \
  X(GL_ALPHA_TEST_FUNC, K_GET) \
  X(GL_ALPHA_TEST_REF, K_GET) \
  X(GL_LIST_INDEX, K_GET) \
  X(GL_LIST_MODE, K_GET) \
  X(GL_MAX_LIST_NESTING, K_GET) \
  X(GL_MAX_TEXTURE_SIZE, K_GET) \
  X(GL_TEXTURE_BINDING_2D, K_GET) \
  X(GL_UNPACK_ALIGNMENT, K_GET) \
  X(GL_PACK_ALIGNMENT, K_GET)

#endif
