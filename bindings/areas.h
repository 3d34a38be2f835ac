/* The area files: one per part of GL or GLUT, each with one luaL_Reg table
 * of its calls and an opener, void open_NAME(lua_State *L), that registers
 * them (bind_register). The registry (bindings.c) opens them in this order;
 * a new area file adds its line here and nothing else includes it.
 *
 * AREA(name) is defined by the includer. */
AREA(gl_state)
AREA(gl_plain)      /* generated: gl_plain.c */
AREA(gl_matrix)
AREA(gl_draw)
AREA(gl_vertex)     /* generated: gl_vertex.c */
AREA(gl_lists)
AREA(gl_call_lists)
AREA(gl_get)
AREA(gl_light)
AREA(gl_fog)
AREA(gl_clip)
AREA(gl_stipple)
AREA(gl_points)
AREA(gl_accum)
AREA(gl_pixels)
AREA(gl_textures)
AREA(glut)
AREA(glut_shapes)
AREA(glut_callbacks)
AREA(glu_quadric)
AREA(gl_select)
AREA(glu_mipmap)
AREA(glut_fonts)
AREA(glu_tess)
AREA(glu_nurbs)
AREA(gl_eval)
AREA(gl_arrays)
