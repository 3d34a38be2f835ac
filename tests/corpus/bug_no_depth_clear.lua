-- Bug: glClear leaves out GL_DEPTH_BUFFER_BIT, so every frame is depth-tested
-- against the depths of the one before. The first frame is right; once the
-- camera moves, parts of the scene hide behind things no longer there.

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

-- The cube floats above the floor: centre (0, 1, 0), edge 1. Each face has
-- its own shade of blue so that the cube reads as solid without lighting.
local faces = {
  -- shade, normal, four corners wound counter-clockwise seen from outside
  {1.00, { 0, 0, 1}, {-1,-1, 1}, { 1,-1, 1}, { 1, 1, 1}, {-1, 1, 1}},
  {0.55, { 0, 0,-1}, { 1,-1,-1}, {-1,-1,-1}, {-1, 1,-1}, { 1, 1,-1}},
  {0.80, { 1, 0, 0}, { 1,-1, 1}, { 1,-1,-1}, { 1, 1,-1}, { 1, 1, 1}},
  {0.65, {-1, 0, 0}, {-1,-1,-1}, {-1,-1, 1}, {-1, 1, 1}, {-1, 1,-1}},
  {0.90, { 0, 1, 0}, {-1, 1, 1}, { 1, 1, 1}, { 1, 1,-1}, {-1, 1,-1}},
  {0.45, { 0,-1, 0}, {-1,-1,-1}, { 1,-1,-1}, { 1,-1, 1}, {-1,-1, 1}},
}

function drawCube()
  glPushMatrix()
  glTranslatef(0, 1, 0)
  glScalef(0.5, 0.5, 0.5)
  glBegin(GL_QUADS)
  for _, f in ipairs(faces) do
    glColor3f(0.1 * f[1], 0.2 * f[1], f[1])
    glNormal3f(f[2][1], f[2][2], f[2][3])
    for k = 3, 6 do glVertex3f(f[k][1], f[k][2], f[k][3]) end
  end
  glEnd()
  glPopMatrix()
end

function init()
  glClearColor(1.0, 1.0, 1.0, 1.0)
  glEnable(GL_DEPTH_TEST)
  -- initialize stencil clear value
  glClearStencil(0.0);
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  -- Don't update color or depth.
  glDisable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  -- enable stencil buffering
  glEnable(GL_STENCIL_TEST);
  -- define stencil test
  glStencilFunc(GL_GREATER , 1, 3);
  -- define stencil operations
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  -- cull back faces
  glEnable(GL_CULL_FACE); glCullFace(GL_BACK);
  -- draw the floor
  drawFloor()
  -- Re-enable update of color and depth. Disable culling.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);

  -- draw reflected cube but only where top of floor
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 3);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glPushMatrix()
  glScalef(1, -1, 1)
  drawCube()
  glPopMatrix()
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_BLEND)
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
  drawFloor()
  glDisable(GL_BLEND)
  drawCube()
end
