-- Planar shadows lab, a student's variant: the floor pushed back with glPolygonOffset(1, 1) instead of the shadow pulled forward (correct).
--
-- A cube floating over a floor, lit by a lamp. Its shadow is the cube drawn
-- again, squashed onto the floor by the shadow matrix, pulled in front of
-- the floor with glPolygonOffset, and blended once per pixel, on the floor
-- only, through the stencil buffer.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(512, 512)
camera{eye = {0, 3, 5.5}, target = {0, 0.5, 0}}

-- The lamp, a point light (w = 1), and the floor's plane y = 0 as
-- {a, b, c, d} with a x + b y + c z + d = 0.
LIGHT = {1.5, 3.5, 1.0, 1}
FLOOR = {0, 1, 0, 0}

-- The matrix that projects every point onto the plane along the line from
-- the light through it: (plane . light) I - light plane^T, column-major.
function shadowMatrix(plane, light)
  local dot = plane[1] * light[1] + plane[2] * light[2] + plane[3] * light[3] + plane[4] * light[4]
  local m = {}
  for col = 1, 4 do
    for row = 1, 4 do
      m[(col - 1) * 4 + row] = (row == col and dot or 0) - light[row] * plane[col]
    end
  end
  return m
end

-- The floor: a grid of quads in y = 0, from -2 to 2, facing up.
function drawFloor()
  local n, half = 8, 2
  local step = 2 * half / n
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, {0.55, 0.65, 0.5, 1})
  glNormal3f(0, 1, 0)
  glBegin(GL_QUADS)
  for i = 0, n - 1 do
    for j = 0, n - 1 do
      local x0, z0 = -half + i * step, -half + j * step
      glVertex3f(x0, 0, z0)
      glVertex3f(x0, 0, z0 + step)
      glVertex3f(x0 + step, 0, z0 + step)
      glVertex3f(x0 + step, 0, z0)
    end
  end
  glEnd()
end

local faces = {
  {{0, 0, 1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
  {{0, 0, -1}, {1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
  {{1, 0, 0}, {1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
  {{-1, 0, 0}, {-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
  {{0, 1, 0}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
  {{0, -1, 0}, {-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
}

-- The cube, edge 0.8, floating at (-0.6, 1.2, -0.4), turned 30 degrees.
-- It sets no colour: the lit cube takes its material, the shadow the
-- colour current when it is drawn.
function drawCube()
  glPushMatrix()
  glTranslatef(-0.6, 1.2, -0.4)
  glRotatef(30, 0, 1, 0)
  glScalef(0.4, 0.4, 0.4)
  glBegin(GL_QUADS)
  for _, f in ipairs(faces) do
    glNormal3f(f[1][1], f[1][2], f[1][3])
    for k = 2, 5 do glVertex3f(f[k][1], f[k][2], f[k][3]) end
  end
  glEnd()
  glPopMatrix()
end

function init()
  glClearColor(0.8, 0.85, 0.95, 1.0)
  glClearStencil(0)
  glEnable(GL_DEPTH_TEST)
  glEnable(GL_NORMALIZE)
  glEnable(GL_LIGHT0)
  glLightfv(GL_LIGHT0, GL_DIFFUSE, {0.9, 0.9, 0.85, 1})
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0.35, 0.35, 0.35, 1})
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glLightfv(GL_LIGHT0, GL_POSITION, LIGHT)
  glEnable(GL_LIGHTING)

  -- The floor, marking its pixels 1 in the stencil buffer.
  glEnable(GL_STENCIL_TEST)
  glStencilFunc(GL_ALWAYS, 1, 0xFF)
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
  glEnable(GL_POLYGON_OFFSET_FILL)
  glPolygonOffset(1, 1)
  drawFloor()
  glDisable(GL_POLYGON_OFFSET_FILL)

  -- The shadow: the cube squashed onto the floor, unlit, half black,
  -- pulled towards the eye so it wins the depth test against the floor,
  -- and drawn only where the mark is 1, raising it to 2 as it blends there.
  glDisable(GL_LIGHTING)
  glColor4f(0, 0, 0, 0.5)
  glEnable(GL_BLEND)
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
  glStencilFunc(GL_EQUAL, 1, 0xFF)
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
  glPushMatrix()
  glMultMatrixf(shadowMatrix(FLOOR, LIGHT))
  drawCube()
  glPopMatrix()
  glDisable(GL_BLEND)
  glDisable(GL_STENCIL_TEST)

  -- The cube itself.
  glEnable(GL_LIGHTING)
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, {0.9, 0.4, 0.2, 1})
  drawCube()
end
