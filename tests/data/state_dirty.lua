-- Changes every piece of state the bindings can reach, and leaves it so:
-- what a context kept for reuse must be cleaned of.
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(16, 16)

function display()
  for name, value in pairs(_G) do
    if type(value) == "number" and name:match("^GL_") then pcall(glEnable, value) end
  end
  glStencilFunc(GL_EQUAL, 3, 7); glStencilOp(GL_INCR, GL_DECR, GL_INVERT); glStencilMask(5)
  glClearStencil(2); glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE); glDepthMask(GL_FALSE)
  glDepthFunc(GL_GREATER); glDepthRange(0.2, 0.8); glClearDepth(0.5)
  glCullFace(GL_FRONT); glFrontFace(GL_CW); glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_DST_COLOR)
  glBlendEquation(GL_MAX); glBlendColor(0.1, 0.2, 0.3, 0.4); glClearColor(0.5, 0.6, 0.7, 0.8)
  glViewport(1, 2, 3, 4); glScissor(4, 3, 2, 1); glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
  glPolygonOffset(2, 3); glLineWidth(3); glPointSize(4); glShadeModel(GL_FLAT)
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST); glAlphaFunc(GL_LESS, 0.5); glLogicOp(GL_XOR)
  glLightfv(GL_LIGHT3, GL_DIFFUSE, {0.3, 0.3, 0.3, 1}); glLightfv(GL_LIGHT0, GL_POSITION, {1, 2, 3, 1})
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30); glMaterialfv(GL_FRONT, GL_AMBIENT, {0.9, 0.1, 0.1, 1})
  glMaterialf(GL_BACK, GL_SHININESS, 40); glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0.5, 0.5, 0.5, 1}); glColorMaterial(GL_FRONT, GL_SPECULAR)
  glColor4f(0.1, 0.2, 0.3, 0.4); glNormal3f(1, 0, 0); glTexCoord4f(1, 2, 3, 4)
  local list = glGenLists(2); glNewList(list, GL_COMPILE); glRectf(0, 0, 1, 1); glEndList()
  glMatrixMode(GL_PROJECTION); glTranslatef(1, 2, 3); glPushMatrix(); glScalef(2, 2, 2)
  glMatrixMode(GL_TEXTURE); glRotatef(30, 0, 0, 1)
  glMatrixMode(GL_MODELVIEW); glPushMatrix(); glTranslatef(4, 5, 6)
  -- The rest of GL 1.x: clip planes, fog, stipples, points, evaluators,
  -- the accumulation clear value and the current values with no draw.
  for i = 0, 5 do glClipPlane(GL_CLIP_PLANE0 + i, {1, 2, 3, 4 + i}) end
  glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_DENSITY, 0.3); glFogf(GL_FOG_START, 2); glFogf(GL_FOG_END, 5)
  glFogfv(GL_FOG_COLOR, {0.1, 0.2, 0.3, 0.4}); glFogf(GL_FOG_INDEX, 3); glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
  glLineStipple(3, 0xAAAA); glPolygonStipple(string.rep("\x55", 128))
  glPointParameterf(GL_POINT_SIZE_MIN, 2); glPointParameterf(GL_POINT_SIZE_MAX, 9)
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3); glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, {1, 2, 3})
  glSampleCoverage(0.5, GL_TRUE)
  glMap1f(GL_MAP1_VERTEX_3, 2, 5, 3, 2, {1, 2, 3, 4, 5, 6}); glMap1f(GL_MAP1_COLOR_4, -1, 1, 4, 1, {0.5, 0.5, 0.5, 0.5})
  glMap2f(GL_MAP2_VERTEX_3, 0, 2, 3, 2, 0, 3, 6, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12})
  glMap2f(GL_MAP2_TEXTURE_COORD_2, 1, 2, 2, 1, 1, 2, 2, 1, {0.3, 0.7})
  glMapGrid1f(7, 1, 3); glMapGrid2f(4, 0, 2, 5, 1, 3)
  glClearAccum(0.1, 0.2, 0.3, 0.4); glEdgeFlag(GL_FALSE); glFogCoordf(7)
  glListBase(9)
  glPushAttrib(GL_ALL_ATTRIB_BITS)
  glMatrixMode(GL_PROJECTION); glPopMatrix(); glMatrixMode(GL_MODELVIEW); glPopMatrix()
  glPopAttrib()
  glPushAttrib(GL_ENABLE_BIT)
  glMatrixMode(GL_TEXTURE)
end
