-- Twin of timers_idle.c: animates with a timer that re-arms itself five
-- times and an idle function that stops itself after 40 calls: the last
-- frame is the same whatever the clock, headless or in a window.

local ticks = 0
local spins = 0

local function tick(value)
  ticks = ticks + value
  if ticks < 5 then glutTimerFunc(100, tick, 1) end
  glutPostRedisplay()
end

local function idle()
  spins = spins + 1
  if spins >= 40 then glutIdleFunc(nil) end
  glutPostRedisplay()
end

local function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glColor3f(0.2, 0.8, 0.2)
  for i = 0, ticks - 1 do glRectf(-0.9 + i * 0.35, -0.9, -0.65 + i * 0.35, -0.5) end
  glPushMatrix()
  glRotated(spins * 2.0, 0.0, 0.0, 1.0)
  glColor3f(0.9, 0.3, 0.1)
  glRectf(-0.3, -0.1, 0.3, 0.5)
  glPopMatrix()
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(96, 96)
glutInitWindowPosition(0, 0)
glutCreateWindow("twin timers_idle")
glutDisplayFunc(display)
glutIdleFunc(idle)
glutTimerFunc(100, tick, 1)
glutMainLoop()
