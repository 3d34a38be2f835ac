-- Texture mapping lab, solution: every step of the text done.
--
-- A checkerboard floor running into the distance, made in code, filtered
-- through mipmaps; and a ball wrapped in brick.png, from this folder.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(512, 512)
camera{eye = {0, 1.2, 3}, target = {0, 0.4, -3}}

local checker, brick, ball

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

  -- The checkerboard: tiled (GL_REPEAT), mipmapped, filtered trilinearly.
  checker = glGenTextures(1)
  glBindTexture(GL_TEXTURE_2D, checker)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checkerBytes())

  -- The brick picture, for the ball.
  local p = load_image("brick.png")
  brick = glGenTextures(1)
  glBindTexture(GL_TEXTURE_2D, brick)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, p.width, p.height, 0, p.format, p.type, p.data)

  ball = gluNewQuadric()
  gluQuadricTexture(ball, GL_TRUE)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glEnable(GL_TEXTURE_2D)

  glBindTexture(GL_TEXTURE_2D, checker)
  drawFloor()

  glBindTexture(GL_TEXTURE_2D, brick)
  glPushMatrix()
  glTranslatef(0.6, 0.6, -1.5)
  glRotatef(-90, 1, 0, 0)
  gluSphere(ball, 0.6, 24, 16)
  glPopMatrix()

  glDisable(GL_TEXTURE_2D)
end
