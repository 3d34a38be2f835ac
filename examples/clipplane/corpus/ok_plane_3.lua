-- Correct: clip plane 3 instead of 0.
--
-- Clip-plane reflection lab, a student variant of solution.lua.
--
-- The reflection lab's red floor and blue cube, with a green crate under
-- the floor. Mirrored through the floor, the crate would float above it: a
-- clip plane cuts the reflection at the floor's plane, and the stencil
-- buffer keeps it to the floor's pixels. Drag with the left mouse button to
-- orbit the camera, the wheel to zoom; save the file and the window reloads.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(512, 512)
camera{eye = {0, 2.5, 5}, target = {0, 0, 0}}

-- The floor is a grid of quads in the plane y = 0. Each quad is wound
-- counter-clockwise seen from above, so its front face points up (+y).
function drawFloor()
  local n, half = 8, 1.5
  local step = 2 * half / n
  glColor4f(1.0, 0.0, 0.0, 0.6)
  glNormal3f(0, 1, 0)
  glBegin(GL_QUADS)
  for i = 0, n - 1 do
    for j = 0, n - 1 do
      local x0, z0 = -half + i * step, -half + j * step
      local x1, z1 = x0 + step, z0 + step
      glVertex3f(x0, 0, z0)
      glVertex3f(x0, 0, z1)
      glVertex3f(x1, 0, z1)
      glVertex3f(x1, 0, z0)
    end
  end
  glEnd()
end

-- The cube floats above the floor: centre (0, 1, 0), edge 1. Under the
-- floor, at (0.8, -0.75, 0.8), stands a green box (a crate under a glass
-- floor): nothing of it is above the floor, so nothing of it may show in
-- the floor's mirror. Each face has its own shade, so the boxes read as
-- solid without lighting.
local faces = {
  -- shade, normal, four corners wound counter-clockwise seen from outside
  {1.00, { 0, 0, 1}, {-1,-1, 1}, { 1,-1, 1}, { 1, 1, 1}, {-1, 1, 1}},
  {0.55, { 0, 0,-1}, { 1,-1,-1}, {-1,-1,-1}, {-1, 1,-1}, { 1, 1,-1}},
  {0.80, { 1, 0, 0}, { 1,-1, 1}, { 1,-1,-1}, { 1, 1,-1}, { 1, 1, 1}},
  {0.65, {-1, 0, 0}, {-1,-1,-1}, {-1,-1, 1}, {-1, 1, 1}, {-1, 1,-1}},
  {0.90, { 0, 1, 0}, {-1, 1, 1}, { 1, 1, 1}, { 1, 1,-1}, {-1, 1,-1}},
  {0.45, { 0,-1, 0}, {-1,-1,-1}, { 1,-1,-1}, { 1,-1, 1}, {-1,-1, 1}},
}

-- A box of half-edge `half` at (x, y, z), each face `color` times its shade.
local function drawBox(x, y, z, half, color)
  glPushMatrix()
  glTranslatef(x, y, z)
  glScalef(half, half, half)
  glBegin(GL_QUADS)
  for _, f in ipairs(faces) do
    glColor3f(color[1] * f[1], color[2] * f[1], color[3] * f[1])
    glNormal3f(f[2][1], f[2][2], f[2][3])
    for k = 3, 6 do glVertex3f(f[k][1], f[k][2], f[k][3]) end
  end
  glEnd()
  glPopMatrix()
end

-- Everything the floor mirrors: the cube above it and the crate below it.
function drawObjects()
  drawBox(0, 1, 0, 0.5, {0.1, 0.2, 1.0})
  drawBox(0.8, -0.75, 0.8, 0.35, {0.1, 0.8, 0.2})
end

function init()
  glClearColor(1.0, 1.0, 1.0, 1.0)
  glClearStencil(0)
  glEnable(GL_DEPTH_TEST)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

  -- Mark the floor's top with 1 in the stencil buffer, drawing nothing:
  -- colour writes and the depth test off, the underside culled.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
  glDisable(GL_DEPTH_TEST)
  glEnable(GL_CULL_FACE)
  glCullFace(GL_BACK)
  glEnable(GL_STENCIL_TEST)
  glStencilFunc(GL_ALWAYS, 1, 0xFF)
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
  drawFloor()
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
  glEnable(GL_DEPTH_TEST)
  glDisable(GL_CULL_FACE)

  -- The reflection, cut at the floor's plane by the clip plane and
  -- kept to the floor's pixels by the stencil test. The plane is given
  -- before the mirror, where the modelview is the camera's view alone, so
  -- GL reads {0, -1, 0, 0} in world coordinates: -y >= 0, the half below
  -- the floor.
  glStencilFunc(GL_EQUAL, 1, 0xFF)
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
  glClipPlane(GL_CLIP_PLANE3, {0, -1, 0, 0})
  glEnable(GL_CLIP_PLANE3)
  glPushMatrix()
  glScalef(1, -1, 1)
  drawObjects()
  glPopMatrix()
  -- Only the reflection is cut and confined: the floor and the objects themselves
  -- are whole.
  glDisable(GL_CLIP_PLANE3)
  glDisable(GL_STENCIL_TEST)

  -- The floor blended over the reflection, then the objects themselves.
  glEnable(GL_BLEND)
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
  drawFloor()
  glDisable(GL_BLEND)
  drawObjects()
end
