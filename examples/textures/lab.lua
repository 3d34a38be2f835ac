-- Texture mapping lab: the starting point (no textures yet).
--
-- A checkerboard floor running into the distance, made in code, and a
-- white ball.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(512, 512)
camera{eye = {0, 1.2, 3}, target = {0, 0.4, -3}}

local ball

-- A 64 x 64 RGB checkerboard of 8 x 8 squares, as the bytes glTexImage2D
-- takes: rows from the bottom, three bytes a texel.
function checkerBytes()
  local texels = {}
  for y = 0, 63 do
    for x = 0, 63 do
      local v = ((x // 8 + y // 8) % 2 == 0) and 235 or 40
      texels[#texels + 1] = string.char(v, v, v)
    end
  end
  return table.concat(texels)
end

-- The floor: y = 0 from x = -2 to 2 and z = 2 to -12, with texture
-- coordinates running 0..4 across and 0..14 along it.
function drawFloor()
  glColor3f(1, 1, 1)
  glBegin(GL_QUADS)
  glTexCoord2f(0, 0) glVertex3f(-2, 0, 2)
  glTexCoord2f(4, 0) glVertex3f(2, 0, 2)
  glTexCoord2f(4, 14) glVertex3f(2, 0, -12)
  glTexCoord2f(0, 14) glVertex3f(-2, 0, -12)
  glEnd()
end

function init()
  glClearColor(0.7, 0.8, 0.95, 1)
  glEnable(GL_DEPTH_TEST)

  ball = gluNewQuadric()
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  drawFloor()

  glPushMatrix()
  glTranslatef(0.6, 0.6, -1.5)
  glRotatef(-90, 1, 0, 0)
  gluSphere(ball, 0.6, 24, 16)
  glPopMatrix()
end
