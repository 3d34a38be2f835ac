-- Depth precision: a red floor at y = 0, a grey mat 0.001 above it and a
-- blue cube standing on the mat. The benchmark rewrites the NEAR, FAR line
-- and counts the pixels that differ from a well-conditioned render: there
-- the depth buffer no longer separates the mat from the floor, or the cube
-- from the mat.

NEAR, FAR = 1, 10

glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)
glutInitWindowSize(512, 512)
camera{eye = {0, 2.5, 5}, target = {0, 0.3, 0}, near = NEAR, far = FAR}

local function quad(y, half)
  glVertex3f(-half, y, -half)
  glVertex3f(-half, y, half)
  glVertex3f(half, y, half)
  glVertex3f(half, y, -half)
end

local GAP = 0.001

local faces = {
  {1.00, {-1,-1, 1}, { 1,-1, 1}, { 1, 1, 1}, {-1, 1, 1}},
  {0.55, { 1,-1,-1}, {-1,-1,-1}, {-1, 1,-1}, { 1, 1,-1}},
  {0.80, { 1,-1, 1}, { 1,-1,-1}, { 1, 1,-1}, { 1, 1, 1}},
  {0.65, {-1,-1,-1}, {-1,-1, 1}, {-1, 1, 1}, {-1, 1,-1}},
  {0.90, {-1, 1, 1}, { 1, 1, 1}, { 1, 1,-1}, {-1, 1,-1}},
  {0.45, {-1,-1,-1}, { 1,-1,-1}, { 1,-1, 1}, {-1,-1, 1}},
}

function init()
  glClearColor(1, 1, 1, 1)
  glEnable(GL_DEPTH_TEST)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glBegin(GL_QUADS)
  glColor3f(0.8, 0.1, 0.1)
  quad(0, 2)
  glColor3f(0.3, 0.3, 0.3)
  quad(GAP, 0.8)
  glEnd()
  glPushMatrix()
  glTranslatef(0, 2 * GAP + 0.5, 0)
  glScalef(0.5, 0.5, 0.5)
  glBegin(GL_QUADS)
  for _, f in ipairs(faces) do
    glColor3f(0.1 * f[1], 0.2 * f[1], f[1])
    for k = 2, 5 do glVertex3f(f[k][1], f[k][2], f[k][3]) end
  end
  glEnd()
  glPopMatrix()
end
