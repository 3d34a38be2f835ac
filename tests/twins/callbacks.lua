-- Twin of callbacks.c: every callback registered under a name of its own,
-- a menu on the right button, and a projection in window pixels set in
-- reshape. 'c' cycles the colour; the menu picks one.

local palette = {{0.8, 0.1, 0.1}, {0.1, 0.7, 0.2}, {0.2, 0.3, 0.9}}
local colour = 0
local width, height = 1, 1

local function drawScene()
  glClearColor(0.95, 0.95, 0.9, 1.0)
  glClear(GL_COLOR_BUFFER_BIT)
  glColor3fv(palette[colour + 1])
  glRectf(10, 10, width - 10, height // 2)
  glColor3f(0.0, 0.0, 0.0)
  glBegin(GL_LINES)
  glVertex2i(0, height - 5)
  glVertex2i(width, height - 5)
  glEnd()
  glutSwapBuffers()
end

local function resize(w, h)
  width = w
  height = h
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluOrtho2D(0.0, w, 0.0, h)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
end

local function keys(key, x, y)
  if key == "c" then colour = (colour + 1) % 3 end
  glutPostRedisplay()
end

local function specialKeys(key, x, y)
  if key == GLUT_KEY_UP then colour = 2 end
  glutPostRedisplay()
end

local function clicks(button, state, x, y) end

local function drags(x, y) end

local function entered(state) end

local function chosen(value)
  colour = value
  glutPostRedisplay()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(100, 80)
glutInitWindowPosition(50, 50)
glutCreateWindow("twin callbacks")
glutDisplayFunc(drawScene)
glutReshapeFunc(resize)
glutKeyboardFunc(keys)
glutSpecialFunc(specialKeys)
glutMouseFunc(clicks)
glutMotionFunc(drags)
glutPassiveMotionFunc(drags)
glutEntryFunc(entered)
glutCreateMenu(chosen)
glutAddMenuEntry("red", 0)
glutAddMenuEntry("green", 1)
glutAddMenuEntry("blue", 2)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
