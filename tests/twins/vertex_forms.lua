-- Twin of vertex_forms.c: every type of the per-vertex calls: integer
-- colours and normals that GL scales, short and integer vertices, double
-- vectors, texture coordinates and an edge flag, lit so the normals show.

function display()
  local light_pos = {0.0, 0.0, 1.0, 0.0}
  local corner = {4.0, 4.0, 0.0}
  local low = {-4, -4}
  local normal_b = {0, 0, 127}
  local grey = {40000, 40000, 40000, 65535}
  local int_corner = {0, 4}
  local yellow = {4294967295, 4294967295, 0}
  local edge_off = {GL_FALSE}

  glClearColor(0.0, 0.0, 0.0, 1.0)
  glClear(GL_COLOR_BUFFER_BIT)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(-4, 4, -4, 4, -1, 1)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()

  -- Unlit: the colour forms.
  glBegin(GL_QUADS)
  glColor3ub(255, 0, 0)
  glVertex2sv(low)
  glColor3b(0, 127, 0)
  glVertex2s(0, -4)
  glColor4usv(grey)
  glVertex3i(0, 0, 0)
  glColor3uiv(yellow)
  glVertex2i(-4, 0)
  glEnd()

  glBegin(GL_TRIANGLES)
  glColor3s(16383, 0, 32767)
  glVertex2f(0.5, -4.0)
  glColor4i(2147483647, 0, 0, 2147483647)
  glVertex2d(4.0, -4.0)
  glColor3dv({0.25, 0.5, 0.75})
  glVertex4s(4, 0, 0, 1)
  glEnd()

  -- Lit: the normal forms.
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos)
  glBegin(GL_TRIANGLES)
  glNormal3bv(normal_b)
  glVertex2iv(int_corner)
  glNormal3s(0, 16000, 16000)
  glVertex3dv(corner)
  glNormal3i(0, 0, 2147483647)
  glTexCoord2s(1, 1)
  glVertex4i(0, 0, 0, 1)
  glEnd()
  glDisable(GL_LIGHTING)

  -- A wireframe polygon whose first edge is hidden by the edge flag.
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
  glColor4ub(255, 255, 255, 255)
  glBegin(GL_POLYGON)
  glEdgeFlagv(edge_off)
  glTexCoord1i(0)
  glVertex3s(-3, 1, 0)
  glEdgeFlag(GL_TRUE)
  glTexCoord3d(0.5, 0.5, 0.0)
  glVertex3f(-1.0, 1.0, 0.0)
  glTexCoord4f(1.0, 1.0, 0.0, 1.0)
  glVertex3fv({-1.0, 3.0, 0.0})
  glVertex4d(-3.0, 3.0, 0.0, 1.0)
  glEnd()
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(64, 64)
glutCreateWindow("twin vertex forms")
glutDisplayFunc(display)
glutMainLoop()
