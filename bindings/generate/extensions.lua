-- The extensions whose constants scripts get beside GL 1.0-1.5's, by their
-- gl.xml names. The constants are the extension's own names (GL_TEXTURE0_ARB,
-- GL_BGRA_EXT, ...), which C programs of the GL 1.x era use from <GL/glext.h>.
return {
  -- Declared by Debian's <GL/gl.h> itself, so a C program may use them
  -- without glext.h.
  gl_h = {"GL_ARB_imaging", "GL_ARB_multitexture"},
  -- ...and the constants of the two it declares that gl.xml keeps as enums
  -- but no longer as extensions (GL_MESA_packed_depth_stencil,
  -- GL_ATI_blend_equation_separate).
  gl_h_enums = {"GL_DEPTH_STENCIL_MESA", "GL_UNSIGNED_INT_24_8_MESA", "GL_UNSIGNED_INT_8_24_REV_MESA",
                "GL_UNSIGNED_SHORT_15_1_MESA", "GL_UNSIGNED_SHORT_1_15_REV_MESA"},
  -- ...and the two of Mesa's <GL/gl.h> that gl.xml lacks altogether, with
  -- their values there: GL_ATI_blend_equation_separate's (the value of GL
  -- 2.0's GL_BLEND_EQUATION_ALPHA) and gl.h's spelling of
  -- GL_CLIENT_ALL_ATTRIB_BITS.
  gl_h_only = {{"GL_ALPHA_BLEND_EQUATION_ATI", 0x883D}, {"GL_ALL_CLIENT_ATTRIB_BITS", 0xFFFFFFFF}},
  -- The ARB and EXT extensions that GL 1.2-1.5 promoted into the core, and
  -- the few that GL 1.x programs use although no 1.x core took them
  -- (anisotropic filtering, point sprites, rectangle textures, S3TC).
  glext_h = {
    "GL_EXT_bgra", "GL_EXT_packed_pixels", "GL_EXT_rescale_normal", "GL_EXT_separate_specular_color",
    "GL_EXT_texture3D", "GL_SGIS_texture_edge_clamp", "GL_SGIS_texture_lod", "GL_EXT_draw_range_elements",
    "GL_EXT_blend_color", "GL_EXT_blend_minmax", "GL_EXT_blend_subtract",
    "GL_ARB_texture_compression", "GL_ARB_texture_cube_map", "GL_ARB_multisample",
    "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3",
    "GL_ARB_texture_border_clamp", "GL_ARB_transpose_matrix",
    "GL_SGIS_generate_mipmap", "GL_ARB_depth_texture", "GL_ARB_shadow", "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays", "GL_ARB_point_parameters", "GL_EXT_secondary_color",
    "GL_EXT_blend_func_separate", "GL_EXT_stencil_wrap", "GL_ARB_texture_mirrored_repeat",
    "GL_EXT_texture_lod_bias", "GL_ARB_window_pos",
    "GL_ARB_vertex_buffer_object", "GL_ARB_occlusion_query",
    "GL_EXT_texture_filter_anisotropic", "GL_ARB_point_sprite", "GL_ARB_texture_rectangle",
    "GL_EXT_texture_compression_s3tc", "GL_EXT_abgr",
  },
  -- Later names the sandbox has had: GL 2.0's glGetString and blend
  -- equation names and GL 3.0's framebuffer error, which GL 1.x code meets
  -- in Mesa's answers.
  later = {"GL_SHADING_LANGUAGE_VERSION", "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA",
           "GL_INVALID_FRAMEBUFFER_OPERATION",
           -- GL_CLIP_PLANE0 + 6 and + 7, which Mesa's 8 clip planes reach
           -- (GL_MAX_CLIP_PLANES), under GL 3.0's names for those values.
           "GL_CLIP_DISTANCE6", "GL_CLIP_DISTANCE7"},
}
