-- Call-heavy scene, vertex arrays: the same 10^5 points as
-- points_immediate.lua, from a vertex and a colour table built once in
-- init() and drawn with one glDrawArrays a frame. A table is read when GL
-- reads it, at the draw, so every frame converts all 10^5 vertices: that
-- is the cost measured against immediate mode and against the C twin
-- (bench/twins/points_arrays.c).

glutInitDisplayMode(GLUT_RGBA)
glutInitWindowSize(512, 512)

COLS, ROWS = 400, 250

function init()
  glClearColor(0, 0, 0, 1)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(0, COLS, 0, ROWS, -1, 1)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  vertices, colours = {}, {}
  for j = 0, ROWS - 1 do
    local y = j + 0.5
    for i = 0, COLS - 1 do
      vertices[#vertices + 1] = i + 0.5
      vertices[#vertices + 1] = y
      colours[#colours + 1] = j / ROWS
      colours[#colours + 1] = 0.5
      colours[#colours + 1] = 1 - j / ROWS
    end
  end
  glVertexPointer(2, GL_FLOAT, 0, vertices)
  glColorPointer(3, GL_FLOAT, 0, colours)
  glEnableClientState(GL_VERTEX_ARRAY)
  glEnableClientState(GL_COLOR_ARRAY)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glDrawArrays(GL_POINTS, 0, COLS * ROWS)
end
