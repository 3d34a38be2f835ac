-- Twin of quadrics.c: the four GLU quadrics side by side, lit, as a
-- course's first GLU lab draws them: a sphere, a cylinder, a disk and a
-- partial disk, each with its own draw style and normals.

local quadric

function init()
  local light_pos = {2.0, 3.0, 4.0, 0.0}
  glClearColor(0.1, 0.1, 0.2, 1.0)
  glEnable(GL_DEPTH_TEST)
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos)
  glEnable(GL_COLOR_MATERIAL)
  quadric = gluNewQuadric()
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  gluQuadricDrawStyle(quadric, GLU_FILL)
  gluQuadricNormals(quadric, GLU_SMOOTH)
  glPushMatrix()
  glTranslatef(-1.2, 1.2, 0.0)
  glColor3f(0.9, 0.3, 0.2)
  gluSphere(quadric, 0.8, 24, 16)
  glPopMatrix()

  gluQuadricNormals(quadric, GLU_FLAT)
  glPushMatrix()
  glTranslatef(1.2, 1.2, 0.0)
  glRotatef(-60.0, 1.0, 0.0, 0.0)
  glColor3f(0.2, 0.8, 0.3)
  gluCylinder(quadric, 0.6, 0.2, 1.2, 20, 4)
  glPopMatrix()

  gluQuadricDrawStyle(quadric, GLU_LINE)
  gluQuadricOrientation(quadric, GLU_OUTSIDE)
  glPushMatrix()
  glTranslatef(-1.2, -1.2, 0.0)
  glColor3f(0.3, 0.4, 0.9)
  gluDisk(quadric, 0.3, 0.8, 16, 3)
  glPopMatrix()

  gluQuadricDrawStyle(quadric, GLU_FILL)
  gluQuadricOrientation(quadric, GLU_INSIDE)
  gluQuadricNormals(quadric, GLU_SMOOTH)
  glPushMatrix()
  glTranslatef(1.2, -1.2, 0.0)
  glColor3f(0.9, 0.8, 0.2)
  gluPartialDisk(quadric, 0.2, 0.8, 20, 4, 30.0, 250.0)
  glPopMatrix()
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluPerspective(45.0, w / h, 1.0, 20.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  gluLookAt(0.0, 0.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 160)
glutCreateWindow("twin quadrics")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
