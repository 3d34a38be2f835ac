-- Twin of reshape_projection.c: sets its projection and view in reshape,
-- as most C labs do; main() calls init() after glutCreateWindow.

local faces = {
  {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
  {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
  {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
  {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
  {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
  {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
}
local colors = {
  {0.1, 0.2, 1.0}, {0.05, 0.1, 0.55}, {0.08, 0.16, 0.8},
  {0.06, 0.13, 0.65}, {0.09, 0.18, 0.9}, {0.04, 0.09, 0.45},
}

function init()
  glClearColor(1.0, 1.0, 1.0, 1.0)
  glEnable(GL_DEPTH_TEST)
  glShadeModel(GL_FLAT)
end

local function cube()
  glBegin(GL_QUADS)
  for f = 1, 6 do
    glColor3fv(colors[f])
    for k = 1, 4 do glVertex3f(faces[f][k][1], faces[f][k][2], faces[f][k][3]) end
  end
  glEnd()
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glPushMatrix()
  glRotatef(20.0, 0.0, 1.0, 0.0)
  cube()
  glPopMatrix()
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluPerspective(50.0, w / h, 1.0, 20.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  gluLookAt(3.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(120, 90)
glutInitWindowPosition(0, 0)
glutCreateWindow("twin reshape_projection")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
