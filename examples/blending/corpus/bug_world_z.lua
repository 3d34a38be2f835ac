-- Blending lab, a student's variant: the panes sorted by their world z, which is right only from the front.
--
-- Three translucent panes in front of a yellow pillar on a grey floor.
-- Opaque things first; then the panes blended, with depth writes off,
-- farthest from the eye first.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(512, 512)
camera{eye = {0, 1.8, 5}, target = {0, 0.7, 0}}

-- The panes: centre and colour; each is 1.4 wide and 1.2 high, facing +z,
-- half transparent (alpha 0.5).
local panes = {
  {x = -0.5, y = 0.8, z = -0.6, color = {1.0, 0.1, 0.1}},
  {x = 0.0, y = 0.8, z = 0.0, color = {0.1, 0.8, 0.1}},
  {x = 0.5, y = 0.8, z = 0.6, color = {0.1, 0.3, 1.0}},
}

function drawPane(p)
  glColor4f(p.color[1], p.color[2], p.color[3], 0.5)
  glBegin(GL_QUADS)
  glVertex3f(p.x - 0.7, p.y - 0.6, p.z)
  glVertex3f(p.x + 0.7, p.y - 0.6, p.z)
  glVertex3f(p.x + 0.7, p.y + 0.6, p.z)
  glVertex3f(p.x - 0.7, p.y + 0.6, p.z)
  glEnd()
end

function drawFloor()
  glColor3f(0.5, 0.5, 0.5)
  glBegin(GL_QUADS)
  glVertex3f(-3, 0, -3)
  glVertex3f(-3, 0, 3)
  glVertex3f(3, 0, 3)
  glVertex3f(3, 0, -3)
  glEnd()
end

-- A box from (x0, y0, z0) to (x1, y1, z1), its faces in two shades.
function drawBox(x0, y0, z0, x1, y1, z1)
  glBegin(GL_QUADS)
  glColor3f(0.95, 0.85, 0.2)
  glVertex3f(x0, y0, z1) glVertex3f(x1, y0, z1) glVertex3f(x1, y1, z1) glVertex3f(x0, y1, z1)
  glVertex3f(x1, y0, z0) glVertex3f(x0, y0, z0) glVertex3f(x0, y1, z0) glVertex3f(x1, y1, z0)
  glColor3f(0.75, 0.65, 0.1)
  glVertex3f(x1, y0, z1) glVertex3f(x1, y0, z0) glVertex3f(x1, y1, z0) glVertex3f(x1, y1, z1)
  glVertex3f(x0, y0, z0) glVertex3f(x0, y0, z1) glVertex3f(x0, y1, z1) glVertex3f(x0, y1, z0)
  glVertex3f(x0, y1, z1) glVertex3f(x1, y1, z1) glVertex3f(x1, y1, z0) glVertex3f(x0, y1, z0)
  glEnd()
end

function drawPillar() drawBox(-0.35, 0, -2.35, 0.35, 1.6, -1.65) end

-- How far in front of the eye a point is: the view is the modelview at
-- the start of display(), and the eye looks down its -z.
function depth(view, p)
  return -(view[3] * p.x + view[7] * p.y + view[11] * p.z + view[15])
end

function init()
  glClearColor(0.85, 0.9, 1.0, 1.0)
  glEnable(GL_DEPTH_TEST)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  local view = glGetFloatv(GL_MODELVIEW_MATRIX)

  -- Opaque things first, with depth writes on.
  drawFloor()
  drawPillar()

  -- The panes, blended, farthest first, without writing depth.
  local order = {}
  for i, p in ipairs(panes) do order[i] = p end
  table.sort(order, function(a, b) return a.z < b.z end)
  glEnable(GL_BLEND)
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
  glDepthMask(GL_FALSE)
  for _, p in ipairs(order) do drawPane(p) end
  glDepthMask(GL_TRUE)
  glDisable(GL_BLEND)
end
