-- Twin of identity.c: never sets a matrix: GL's identity modelview and
-- projection, so the coordinates are normalised device coordinates.

function display()
  glClearColor(0.1, 0.2, 0.3, 1.0)
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glEnable(GL_DEPTH_TEST)
  glBegin(GL_TRIANGLES)
  glColor3f(1.0, 0.0, 0.0)
  glVertex3f(-0.8, -0.8, 0.5)
  glColor3f(0.0, 1.0, 0.0)
  glVertex3f(0.8, -0.8, -0.5)
  glColor3f(0.0, 0.0, 1.0)
  glVertex3f(0.0, 0.8, 0.0)
  glEnd()
  glColor3f(1.0, 1.0, 0.0)
  glRectf(-0.5, -0.2, 0.5, 0.2)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(96, 96)
glutInitWindowPosition(0, 0)
glutCreateWindow("twin identity")
glutDisplayFunc(display)
glutMainLoop()
