-- Call-heavy scene, immediate mode: a 400 x 250 grid of GL_POINTS, 10^5
-- glVertex2f calls a frame, one glColor3f per row. The scene sets its own
-- matrices in init(), so the host loads no camera and the C twin
-- (bench/twins/points.c) issues exactly these calls.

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
end

function display()
  glClear(GL_COLOR_BUFFER_BIT)
  drawGrid()
end
