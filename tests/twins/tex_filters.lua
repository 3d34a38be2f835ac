-- Twin of tex_filters.c: a procedural checkerboard texture drawn six
-- times, once with each filter and wrap mode: nearest and linear
-- magnification, repeat, clamp, clamp to edge, mirrored repeat and clamp
-- to a border colour, and mipmaps given level by level on a receding
-- floor, and mipmaps built by gluBuild2DMipmaps. A glTexSubImage2D paints a square into the texture between the
-- first and later draws.

local N = 8
local checker = {}
local tex = {}

local function make_checker()
  for i = 0, N - 1 do
    checker[i + 1] = {}
    for j = 0, N - 1 do
      local c = ((i + j) % 2 == 0) and 255 or 0
      checker[i + 1][j + 1] = {c, j * 32, 255 - c, 255}
    end
  end
end

function init()
  glClearColor(0.2, 0.2, 0.2, 1.0)
  make_checker()
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  tex = {glGenTextures(3)}
  glBindTexture(GL_TEXTURE_2D, tex[1])
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker)

  -- The mipmapped one: each level a flat colour, halving down to 1x1.
  glBindTexture(GL_TEXTURE_2D, tex[2])
  local level = {}
  local size = 16
  local l = 0
  while size >= 1 do
    for k = 0, size * size - 1 do
      level[k * 3 + 1] = l * 50
      level[k * 3 + 2] = 255 - l * 50
      level[k * 3 + 3] = (k % 2) * 200
    end
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level)
    l = l + 1
    size = size // 2
  end
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

  -- The checkerboard again, its mipmaps built by GLU.
  glBindTexture(GL_TEXTURE_2D, tex[3])
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, N, N, GL_RGBA, GL_UNSIGNED_BYTE, checker)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
end

local function quad(x, y, s0, s1)
  glBegin(GL_QUADS)
  glTexCoord2d(s0, s0) glVertex2d(x, y)
  glTexCoord2d(s1, s0) glVertex2d(x + 0.6, y)
  glTexCoord2d(s1, s1) glVertex2d(x + 0.6, y + 0.6)
  glTexCoord2d(s0, s1) glVertex2d(x, y + 0.6)
  glEnd()
end

local function mode(filter, wrap)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
end

local function display()
  local border = {1.0, 1.0, 0.0, 1.0}
  local square = {{{0, 255, 0, 255}, {0, 255, 0, 255}}, {{0, 255, 0, 255}, {0, 0, 0, 255}}}
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_TEXTURE_2D)
  glBindTexture(GL_TEXTURE_2D, tex[1])
  mode(GL_NEAREST, GL_REPEAT)
  quad(-0.95, 0.3, -0.5, 1.5)
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, square)
  mode(GL_LINEAR, GL_CLAMP)
  quad(-0.3, 0.3, -0.5, 1.5)
  mode(GL_LINEAR, GL_CLAMP_TO_EDGE)
  quad(0.35, 0.3, -0.5, 1.5)
  mode(GL_NEAREST, GL_MIRRORED_REPEAT)
  quad(-0.95, -0.4, -1.0, 2.0)
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border)
  mode(GL_NEAREST, GL_CLAMP_TO_BORDER)
  quad(-0.3, -0.4, -0.5, 1.5)
  glBindTexture(GL_TEXTURE_2D, tex[3])
  quad(0.35, -0.4, 0.0, 5.0)

  glBindTexture(GL_TEXTURE_2D, tex[2])
  glMatrixMode(GL_PROJECTION)
  glPushMatrix()
  glLoadIdentity()
  glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 20.0)
  glMatrixMode(GL_MODELVIEW)
  glPushMatrix()
  glLoadIdentity()
  glTranslatef(0.4, -1.0, -1.5)
  glBegin(GL_QUADS)
  glTexCoord2f(0.0, 0.0) glVertex3f(-0.3, 0.0, 0.0)
  glTexCoord2f(8.0, 0.0) glVertex3f(0.3, 0.0, 0.0)
  glTexCoord2f(8.0, 64.0) glVertex3f(0.3, 0.0, -15.0)
  glTexCoord2f(0.0, 64.0) glVertex3f(-0.3, 0.0, -15.0)
  glEnd()
  glPopMatrix()
  glMatrixMode(GL_PROJECTION)
  glPopMatrix()
  glMatrixMode(GL_MODELVIEW)
  glDisable(GL_TEXTURE_2D)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(96, 96)
glutCreateWindow("twin tex_filters")
init()
glutDisplayFunc(display)
glutMainLoop()
