-- Twin of accum_aa.c: an antialiased scene from jittered accumulation, as
-- the Red Book's accpersp does: the scene drawn eight times, each with its
-- projection moved by a fraction of a pixel, averaged in the accumulation
-- buffer.

local jitter = {
  {-0.334818, 0.435331}, {0.286438, -0.393495}, {0.459462, 0.141540}, {-0.414498, -0.192829},
  {-0.183790, 0.082102}, {-0.079263, -0.317383}, {0.102254, 0.299133}, {0.164216, -0.054399},
}

local function scene()
  glColor3f(1.0, 0.8, 0.2)
  glBegin(GL_TRIANGLES)
  glVertex3f(-0.9, -0.7, 0.0)
  glVertex3f(0.8, -0.4, 0.0)
  glVertex3f(-0.2, 0.9, 0.0)
  glEnd()
  glColor3f(0.2, 0.6, 1.0)
  glLineWidth(1.0)
  glBegin(GL_LINES)
  glVertex2f(-0.9, 0.6)
  glVertex2f(0.9, -0.9)
  glEnd()
end

function display()
  local viewport = glGetIntegerv(GL_VIEWPORT)
  glClearAccum(0.0, 0.0, 0.0, 0.0)
  glClear(GL_ACCUM_BUFFER_BIT)
  for j = 1, 8 do
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glTranslatef(jitter[j][1] * 2.0 / viewport[3], jitter[j][2] * 2.0 / viewport[4], 0.0)
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    scene()
    glAccum(GL_ACCUM, 1.0 / 8.0)
  end
  glAccum(GL_RETURN, 1.0)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_ACCUM)
glutInitWindowSize(64, 64)
glutCreateWindow("twin accum aa")
glClearColor(0.0, 0.0, 0.0, 0.0)
glutDisplayFunc(display)
glutMainLoop()
