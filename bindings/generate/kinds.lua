-- The kinds of GL constant the bindings' argument checks use, each the
-- union of gl.xml enum groups (of the GL 1.x constants in them), with the
-- registry's gaps filled and its over-wide groups cut, each with the reason.
--
-- The order is the bit order of bindings/kind_list.h, and it matters: when
-- a value must be described by one phrase the lowest bit wins, so the more
-- telling kinds come first and K_GET, which almost everything also is, comes
-- last. Kinds are unsigned int bits: at most 31.
--
-- phrase  completes "GL_GREATER is ..." and "..., not ..." in messages
-- groups  gl.xml groups whose GL 1.x members are of the kind
-- add     names the kind has although gl.xml's groups lack them
-- drop    names of the groups that are not of the kind
-- K_GET's members are the glGet table's names (glget.lua), not a group.
return {
  {"K_CAP", "a capability for glEnable/glDisable/glIsEnabled", groups = {"EnableCap"},
   -- The GL 1.2-1.5 capabilities gl.xml leaves out of EnableCap.
   -- GL_LOGIC_OP is GL 1.0's name of GL_INDEX_LOGIC_OP, listed first.
   add = {"GL_RESCALE_NORMAL", "GL_COLOR_SUM", "GL_TEXTURE_3D", "GL_LOGIC_OP", "GL_CLIP_DISTANCE6", "GL_CLIP_DISTANCE7"},
   -- Client-side arrays are EnableCap for glIsEnabled, but glEnable refuses
   -- them: they are glEnableClientState's.
   drop = {"GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_INDEX_ARRAY",
           "GL_TEXTURE_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY", "GL_SECONDARY_COLOR_ARRAY",
           "GL_FOG_COORD_ARRAY",
           -- The color tables of GL_ARB_imaging, which <GL/gl.h> declares but
           -- Mesa does not implement: its glEnable refuses them.
           "GL_COLOR_TABLE", "GL_POST_CONVOLUTION_COLOR_TABLE", "GL_POST_COLOR_MATRIX_COLOR_TABLE",
           -- Mesa's compatibility context refuses glEnable of it too (only
           -- shaders sample rectangle textures there).
           "GL_TEXTURE_RECTANGLE_ARB"}},
  {"K_FUNC", "a comparison function", groups = {"StencilFunction", "DepthFunction", "AlphaFunction"}},
  {"K_STENCIL_OP", "a stencil operation", groups = {"StencilOp"}},
  {"K_BLEND_FACTOR", "a blend factor", groups = {"BlendingFactor"},
   -- GL 1.5 renamed the combiner's GL_SOURCE1_ALPHA GL_SRC1_ALPHA; the dual
   -- source blend factor of that name is GL 3.3's.
   drop = {"GL_SRC1_ALPHA"}},
  {"K_BLEND_EQ", "a blend equation", groups = {"BlendEquationModeEXT"}},
  {"K_FACE", "a face", groups = {"CullFaceMode", "MaterialFace"}},
  {"K_WINDING", "a winding", groups = {"FrontFaceDirection"}},
  {"K_MATRIX_MODE", "a matrix mode", groups = {"MatrixMode"}},
  {"K_PRIMITIVE", "a primitive", groups = {"PrimitiveType"}},
  {"K_CLEAR_BIT", "a buffer bit for glClear", groups = {"ClearBufferMask"}},
  {"K_ATTRIB_BIT", "an attribute bit for glPushAttrib", groups = {"AttribMask"}},
  {"K_POLYGON_MODE", "a polygon mode", groups = {"PolygonMode"}},
  {"K_SHADE_MODEL", "a shade model", groups = {"ShadingModel"}},
  {"K_LIGHT", "a light", groups = {"LightName"}},
  {"K_LIGHT_PARAM", "a light parameter", groups = {"LightParameter"},
   -- glLight takes the three colours too (GL 1.5 spec, table 2.10).
   add = {"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"}},
  {"K_MATERIAL_PARAM", "a material parameter", groups = {"MaterialParameter"}},
  {"K_COLOR_MATERIAL_MODE", "a color-material mode", groups = {"ColorMaterialParameter"}},
  {"K_LIGHT_MODEL", "a light-model parameter", groups = {"LightModelParameter"}},
  {"K_LIST_MODE", "a display-list mode", groups = {"ListMode"}},
  {"K_HINT_TARGET", "a hint target", groups = {"HintTarget"}},
  {"K_HINT_MODE", "a hint mode", groups = {"HintMode"}},
  {"K_LOGIC_OP", "a logic operation", groups = {"LogicOp"}},
  {"K_ERROR", "an error code", groups = {"ErrorCode"},
   add = {"GL_INVALID_FRAMEBUFFER_OPERATION"}},
  {"K_STRING", "a string name for glGetString", groups = {"StringName"},
   add = {"GL_SHADING_LANGUAGE_VERSION"}},
  {"K_TEX_TARGET", "a texture target", groups = {"TextureTarget"}},
  {"K_TEX_PARAM", "a texture parameter", groups = {"TextureParameterName"},
   -- gl.xml's group also holds glGetTexLevelParameter's names, which
   -- glTexParameter refuses.
   drop = {"GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH", "GL_TEXTURE_COMPONENTS",
           "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_BORDER", "GL_TEXTURE_RED_SIZE",
           "GL_TEXTURE_GREEN_SIZE", "GL_TEXTURE_BLUE_SIZE", "GL_TEXTURE_ALPHA_SIZE",
           "GL_TEXTURE_LUMINANCE_SIZE", "GL_TEXTURE_INTENSITY_SIZE", "GL_TEXTURE_RESIDENT"}},
  {"K_TEX_VALUE", "a texture filter, wrap or environment mode",
   groups = {"TextureMinFilter", "TextureMagFilter", "TextureWrapMode", "TextureEnvMode"},
   -- GL_TEXTURE_ENV_MODE's GL 1.1 value (GL 1.5 spec, table 3.23).
   add = {"GL_REPLACE"}},
  {"K_TEX_ENV_PARAM", "a texture-environment target or parameter",
   groups = {"TextureEnvTarget", "TextureEnvParameter"}},
  {"K_PIXEL", "a pixel format or type", groups = {"PixelFormat", "PixelType"}},
  {"K_FOG_PARAM", "a fog parameter", groups = {"FogParameter"}},
  {"K_GET", "a state name for glGet"},
}
