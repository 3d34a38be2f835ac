-- Twin of feedback.c: feedback tokens printed, as the Red Book's feedback
-- program does: a point, a line and a triangle drawn in GL_FEEDBACK mode
-- with markers from glPassThrough, the buffer walked token by token, then
-- the same scene drawn for real.

local BUFSIZE = 256

local function scene()
  glBegin(GL_POINTS)
  glColor3f(1.0, 0.0, 0.0)
  glVertex2f(10.0, 10.0)
  glEnd()
  glPassThrough(1.0)
  glBegin(GL_LINES)
  glColor3f(0.0, 1.0, 0.0)
  glVertex2f(20.0, 30.0)
  glVertex2f(70.0, 40.0)
  glEnd()
  glPassThrough(2.0)
  glBegin(GL_TRIANGLES)
  glColor3f(0.2, 0.4, 1.0)
  glVertex2f(30.0, 50.0)
  glVertex2f(90.0, 60.0)
  glVertex2f(50.0, 95.0)
  glEnd()
end

local function print_vertex(buffer, i)
  local line = "  vertex"
  for _ = 1, 7 do line = line .. (" %g"):format(buffer[i]); i = i + 1 end
  print(line)
  return i
end

local function print_buffer(size, buffer)
  local i = 1
  while i <= size do
    local token = buffer[i]; i = i + 1
    if token == GL_PASS_THROUGH_TOKEN then
      print(("GL_PASS_THROUGH_TOKEN %g"):format(buffer[i])); i = i + 1
    elseif token == GL_POINT_TOKEN then
      print("GL_POINT_TOKEN")
      i = print_vertex(buffer, i)
    elseif token == GL_LINE_RESET_TOKEN or token == GL_LINE_TOKEN then
      print(token == GL_LINE_TOKEN and "GL_LINE_TOKEN" or "GL_LINE_RESET_TOKEN")
      i = print_vertex(buffer, i)
      i = print_vertex(buffer, i)
    elseif token == GL_POLYGON_TOKEN then
      local n = math.tointeger(buffer[i]); i = i + 1
      print(("GL_POLYGON_TOKEN %d"):format(n))
      for _ = 1, n do i = print_vertex(buffer, i) end
    end
  end
end

function display()
  glFeedbackBuffer(BUFSIZE, GL_3D_COLOR)
  glRenderMode(GL_FEEDBACK)
  scene()
  local size, feed_buffer = glRenderMode(GL_RENDER)
  print(("values %d"):format(size))
  print_buffer(size, feed_buffer)
  glClear(GL_COLOR_BUFFER_BIT)
  scene()
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(100, 100)
glutCreateWindow("twin feedback")
glPointSize(3.0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
