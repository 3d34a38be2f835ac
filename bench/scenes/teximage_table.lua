-- Every frame uploads a 512x512 RGBA image from a Lua table with
-- glTexImage2D and draws it on a quad filling the frame (bench/twins/teximage.c).
local N = 512
local image = {}
for y = 0, N - 1 do
  for x = 0, N - 1 do
    local i = (y * N + x) * 4
    image[i + 1] = x // 2
    image[i + 2] = y // 2
    image[i + 3] = ((x // 32 + y // 32) % 2) * 255
    image[i + 4] = 255
  end
end

glutInitWindowSize(512, 512)

function init()
  glClearColor(0, 0, 0, 1)
  glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
  glEnable(GL_TEXTURE_2D)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
  glBegin(GL_QUADS)
  glTexCoord2f(0, 0) glVertex2f(-1, -1)
  glTexCoord2f(1, 0) glVertex2f(1, -1)
  glTexCoord2f(1, 1) glVertex2f(1, 1)
  glTexCoord2f(0, 1) glVertex2f(-1, 1)
  glEnd()
end
