-- Twin of select.c: a picked square via selection, as a course's picking
-- lab does it: the squares are drawn once with names under gluPickMatrix
-- in GL_SELECT mode around the pixel a click would give, the hit records
-- are printed as read from the buffer, and the square nearest the eye is
-- drawn highlighted.

local BUFSIZE = 64

local squares = {{1.0, 1.0, -0.5}, {1.6, 1.4, -0.2}, {2.6, 2.6, -0.8}}
local picked = 0

local function draw_squares(mode)
  for i = 1, 3 do
    if mode == GL_SELECT then glLoadName(i) end
    if mode == GL_SELECT and i == 2 then glPushName(7) end
    if picked == i then glColor3f(1.0, 1.0, 0.2)
    else glColor3f(0.2, 0.3 + 0.3 * (i - 1), 0.8) end
    glBegin(GL_QUADS)
    glVertex3f(squares[i][1], squares[i][2], squares[i][3])
    glVertex3f(squares[i][1] + 1.0, squares[i][2], squares[i][3])
    glVertex3f(squares[i][1] + 1.0, squares[i][2] + 1.0, squares[i][3])
    glVertex3f(squares[i][1], squares[i][2] + 1.0, squares[i][3])
    glEnd()
    if mode == GL_SELECT and i == 2 then glPopName() end
  end
end

local function pick(x, y)
  local viewport = glGetIntegerv(GL_VIEWPORT)
  glSelectBuffer(BUFSIZE)
  glRenderMode(GL_SELECT)
  glInitNames()
  glPushName(0)
  glMatrixMode(GL_PROJECTION)
  glPushMatrix()
  glLoadIdentity()
  gluPickMatrix(x, viewport[4] - y, 5.0, 5.0, viewport)
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
  glMatrixMode(GL_MODELVIEW)
  draw_squares(GL_SELECT)
  glMatrixMode(GL_PROJECTION)
  glPopMatrix()
  glMatrixMode(GL_MODELVIEW)
  local hits, select_buf = glRenderMode(GL_RENDER)
  print(("hits %d"):format(hits))
  local ptr = 1
  local nearest = 0xffffffff
  for _ = 1, hits do
    local names = select_buf[ptr]; ptr = ptr + 1
    local z1 = select_buf[ptr]; ptr = ptr + 1
    local z2 = select_buf[ptr]; ptr = ptr + 1
    local line = ("names %d z1 %d z2 %d:"):format(names, z1, z2)
    if names > 0 and z1 < nearest then
      nearest = z1
      picked = select_buf[ptr]
    end
    for _ = 1, names do line = line .. (" %d"):format(select_buf[ptr]); ptr = ptr + 1 end
    print(line)
  end
  print(("picked %d"):format(picked))
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  pick(45, 55)
  draw_squares(GL_RENDER)
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(100, 100)
glutCreateWindow("twin select")
glClearColor(0.0, 0.0, 0.0, 1.0)
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
