-- Twin of clip_sphere.c: a clip plane cutting a sphere: two planes in eye
-- coordinates, set under a rotation as the textbook does, one reached as
-- GL_CLIP_PLANE0 + 1, and read back with glGetClipPlane.

function display()
  local cut_y = {0.0, 1.0, 0.0, 0.0}
  local cut_x = {1.0, 0.0, 0.0, 0.2}
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glColor3f(1.0, 1.0, 1.0)
  glLoadIdentity()
  glTranslatef(0.0, 0.0, -5.0)
  glPushMatrix()
  glClipPlane(GL_CLIP_PLANE0, cut_y)
  glEnable(GL_CLIP_PLANE0)
  glRotatef(30.0, 0.0, 0.0, 1.0)
  glClipPlane(GL_CLIP_PLANE0 + 1, cut_x)
  glEnable(GL_CLIP_PLANE1)
  local back = glGetClipPlane(GL_CLIP_PLANE1)
  print(string.format("%.6f %.6f %.6f %.6f", back[1], back[2], back[3], back[4]))
  glRotatef(90.0, 1.0, 0.0, 0.0)
  glutSolidSphere(1.5, 20, 16)
  glPopMatrix()
  glDisable(GL_CLIP_PLANE0)
  glDisable(GL_CLIP_PLANE1)
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluPerspective(60.0, w / h, 1.0, 20.0)
  glMatrixMode(GL_MODELVIEW)
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(96, 96)
glutCreateWindow("twin clip sphere")
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
