-- Twin of arrays_mesh.c: vertex arrays: a coloured grid drawn with
-- glDrawElements from an index array, and a lit cube drawn with glDrawArrays
-- from double positions and float normals, the grid's colours changed
-- between its two draws. C's arrays are flat tables (index v of C is v + 1).

local N = 6   -- grid cells per side

local grid, colors, indices = {}, {}, {}

local cube = {
  -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1,      -1, -1, -1, -1, 1, -1, 1, 1, -1, 1, -1, -1,
  -1, 1, -1, -1, 1, 1, 1, 1, 1, 1, 1, -1,      -1, -1, -1, 1, -1, -1, 1, -1, 1, -1, -1, 1,
  1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1,      -1, -1, -1, -1, -1, 1, -1, 1, 1, -1, 1, -1,
}
local normals = {
  0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1,          0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1,
  0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0,          0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1, 0,
  1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0,          -1, 0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0,
}

function init()
  local k = 0
  for j = 0, N do
    for i = 0, N do
      local v = j * (N + 1) + i
      grid[2 * v + 1] = i * 0.3 - 0.9
      grid[2 * v + 2] = j * 0.3 - 0.9
      colors[3 * v + 1] = i * 255 // N
      colors[3 * v + 2] = j * 255 // N
      colors[3 * v + 3] = 128
    end
  end
  for j = 0, N - 1 do
    for i = 0, N - 1 do
      local a = j * (N + 1) + i
      local b, c = a + 1, a + N + 1
      local d = c + 1
      indices[k + 1] = a; indices[k + 2] = b; indices[k + 3] = d
      indices[k + 4] = a; indices[k + 5] = d; indices[k + 6] = c
      k = k + 6
    end
  end
  glClearColor(0.1, 0.1, 0.1, 1.0)
  glEnable(GL_DEPTH_TEST)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()

  glEnableClientState(GL_VERTEX_ARRAY)
  glEnableClientState(GL_COLOR_ARRAY)
  glVertexPointer(2, GL_FLOAT, 0, grid)
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors)
  glPushMatrix()
  glTranslatef(-0.5, 0.5, -5.0)
  glScalef(0.45, 0.45, 1.0)
  glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_SHORT, indices)
  glPopMatrix()
  for v = 0, (N + 1) * (N + 1) - 1 do colors[3 * v + 3] = 255 end
  glPushMatrix()
  glTranslatef(0.5, 0.5, -5.0)
  glScalef(0.45, 0.45, 1.0)
  glDrawElements(GL_LINES, N * 6, GL_UNSIGNED_SHORT, indices)
  glPopMatrix()
  glDisableClientState(GL_COLOR_ARRAY)

  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glEnable(GL_NORMALIZE)
  glEnableClientState(GL_NORMAL_ARRAY)
  glVertexPointer(3, GL_DOUBLE, 0, cube)
  glNormalPointer(GL_FLOAT, 0, normals)
  glPushMatrix()
  glTranslatef(0.0, -0.5, 0.0)
  glRotatef(30.0, 1.0, 0.0, 0.0)
  glRotatef(40.0, 0.0, 1.0, 0.0)
  glScalef(0.3, 0.3, 0.3)
  glDrawArrays(GL_QUADS, 0, 24)
  glPopMatrix()
  glDisableClientState(GL_NORMAL_ARRAY)
  glDisableClientState(GL_VERTEX_ARRAY)
  glDisable(GL_LIGHTING)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(96, 96)
glutCreateWindow("twin arrays_mesh")
init()
glutDisplayFunc(display)
glutMainLoop()
