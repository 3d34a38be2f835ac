-- Picking lab, a correct variant: the hit records gathered into a table and sorted by zmin.
--
-- Four objects in front of the camera: a blue wall, a red cube pushed
-- through it, a green box standing before it and a purple tile. A left
-- click draws the scene again in GL_SELECT mode, through a pick matrix
-- around the click, with a name for each object; the nearest hit is the
-- object picked, drawn yellow from the next frame on. A click on nothing
-- lets go of it.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(512, 512)

HIGHLIGHT = {1, 0.9, 0.1}
WALL, CUBE, BOX, TILE = 1, 2, 3, 4

picked = nil   -- the name of the object picked, or nil

-- A box from its centre and half sizes, a shade of its colour per face
-- (or flat, for the picked object).
local faces = {
  {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
  {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
  {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
  {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
  {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
  {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
}
local shades = {1, 0.75, 0.85, 0.65, 0.95, 0.55}

function drawBox(c, h, color, flat)
  glBegin(GL_QUADS)
  for i, f in ipairs(faces) do
    local k = flat and 1 or shades[i]
    glColor3f(color[1] * k, color[2] * k, color[3] * k)
    for _, v in ipairs(f) do glVertex3f(c[1] + v[1] * h[1], c[2] + v[2] * h[2], c[3] + v[3] * h[3]) end
  end
  glEnd()
end

function drawQuad(x0, y0, x1, y1, z, color)
  glColor3f(color[1], color[2], color[3])
  glBegin(GL_QUADS)
  glVertex3f(x0, y0, z)
  glVertex3f(x1, y0, z)
  glVertex3f(x1, y1, z)
  glVertex3f(x0, y1, z)
  glEnd()
end

-- Each object in its colour, or in the highlight when it is the one picked.
local function colorOf(name, color)
  return picked == name and HIGHLIGHT or color
end

function drawScene(naming)
  if naming then glLoadName(WALL) end
  drawQuad(-2.2, -0.4, 0.8, 1.6, -1, colorOf(WALL, {0.25, 0.4, 0.85}))
  if naming then glLoadName(CUBE) end
  drawBox({-1.2, 0.9, -1}, {0.4, 0.4, 0.4}, colorOf(CUBE, {0.9, 0.2, 0.15}), picked == CUBE)
  if naming then glLoadName(BOX) end
  drawBox({0.1, -0.1, 0.2}, {0.45, 0.4, 0.35}, colorOf(BOX, {0.2, 0.75, 0.3}), picked == BOX)
  if naming then glLoadName(TILE) end
  drawQuad(1.3, 0.6, 2.1, 1.4, 0, colorOf(TILE, {0.6, 0.3, 0.7}))
end

function setProjection(w, h)
  gluPerspective(40, w / h, 1, 20)
end

function setView()
  glLoadIdentity()
  gluLookAt(0, 1.2, 7, 0, -0.6, 0, 0, 1, 0)
end

function init()
  glClearColor(0.92, 0.92, 0.88, 1)
  glEnable(GL_DEPTH_TEST)
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  setProjection(w, h)
  glMatrixMode(GL_MODELVIEW)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  setView()
  drawScene(false)
  glutSwapBuffers()
end

-- Step 1: the scene drawn again in GL_SELECT mode, through a pick matrix
-- 5 pixels around the click, with a name loaded for each object.
function pick(x, y)
  local viewport = glGetIntegerv(GL_VIEWPORT)
  glSelectBuffer(64)
  glRenderMode(GL_SELECT)
  glInitNames()
  glPushName(0)
  glMatrixMode(GL_PROJECTION)
  glPushMatrix()
  glLoadIdentity()
  -- GLUT's y runs down from the top, GL's up from the bottom.
  gluPickMatrix(x, viewport[4] - y, 5, 5, viewport)
  setProjection(viewport[3], viewport[4])
  glMatrixMode(GL_MODELVIEW)
  setView()
  drawScene(true)
  glMatrixMode(GL_PROJECTION)
  glPopMatrix()
  glMatrixMode(GL_MODELVIEW)
  local hits, records = glRenderMode(GL_RENDER)
  -- Step 2: the nearest hit. Each record is {names, zmin, zmax, name...}.
  local list, at = {}, 1
  for _ = 1, hits do
    local names = records[at]
    if names > 0 then list[#list + 1] = {zmin = records[at + 1], name = records[at + 3]} end
    at = at + 3 + names
  end
  table.sort(list, function(a, b) return a.zmin < b.zmin end)
  local nearest = list[1] and list[1].name
  -- Step 3: a click on nothing lets go of the pick.
  picked = nearest
end

function mouse(button, state, x, y)
  if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN then
    pick(x, y)
    glutPostRedisplay()
  end
end
glutMouseFunc(mouse)
