-- Twin of fog_teapots.c: fog over a row of teapots: linear fog in init(),
-- exponential fog set with the integer forms on a second row, as a course
-- shows the modes.

function init()
  local fog_color = {0.5, 0.5, 0.5, 1.0}
  local light_pos = {1.0, 1.0, 1.0, 0.0}
  glClearColor(0.5, 0.5, 0.5, 1.0)
  glEnable(GL_DEPTH_TEST)
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos)
  glEnable(GL_FOG)
  glFogfv(GL_FOG_COLOR, fog_color)
  glHint(GL_FOG_HINT, GL_NICEST)
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluPerspective(40.0, w / h, 1.0, 30.0)
  glMatrixMode(GL_MODELVIEW)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glLoadIdentity()
  gluLookAt(0.0, 1.5, 4.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0)
  glFogi(GL_FOG_MODE, GL_LINEAR)
  glFogf(GL_FOG_START, 2.0)
  glFogf(GL_FOG_END, 14.0)
  for i = 0, 4 do
    glPushMatrix()
    glTranslatef(-1.2, 0.0, -3.0 * i)
    glutSolidTeapot(0.6)
    glPopMatrix()
  end
  glFogi(GL_FOG_MODE, GL_EXP2)
  glFogf(GL_FOG_DENSITY, 0.15)
  glFrontFace(GL_CW)
  for i = 0, 4 do
    glPushMatrix()
    glTranslatef(1.2, 0.0, -3.0 * i)
    glutSolidTeapot(0.6)
    glPopMatrix()
  end
  glFrontFace(GL_CCW)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(128, 96)
glutCreateWindow("twin fog teapots")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
