-- Call-heavy scene, display list: the same 10^5 points as
-- points_immediate.lua, compiled once in init() and replayed each frame
-- with one glCallList.

glutInitDisplayMode(GLUT_RGBA)
glutInitWindowSize(512, 512)

COLS, ROWS = 400, 250

function drawGrid()
  glBegin(GL_POINTS)
  for j = 0, ROWS - 1 do
    glColor3f(j / ROWS, 0.5, 1 - j / ROWS)
    local y = j + 0.5
    for i = 0, COLS - 1 do
      glVertex2f(i + 0.5, y)
    end
  end
  glEnd()
end

function init()
  glClearColor(0, 0, 0, 1)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(0, COLS, 0, ROWS, -1, 1)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  grid = glGenLists(1)
  glNewList(grid, GL_COMPILE)
  drawGrid()
  glEndList()
end

function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glCallList(grid)
end
