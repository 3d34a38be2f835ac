-- Every frame uploads a 512x512 RGBA picture loaded with load_image (the
-- PNG beside the scene; bench/textures.lua puts both in its own folder)
-- and draws it on a quad filling the frame
-- (bench/twins/teximage.c --picture).
local N = 512
local picture = load_image("teximage.png")
local image = picture.data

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
