-- Twin of picture.c: a picture from the script's folder, decoded to RGBA
-- (top row first, as libpng gives it), drawn with glDrawPixels and as a
-- texture. The C program decodes the same file with libpng.

local tex

local function init()
  local image = load_image("picture.png")
  local pixels = image.data
  local w, h = image.width, image.height

  glClearColor(0.3, 0.3, 0.3, 1.0)
  tex = glGenTextures(1)
  glBindTexture(GL_TEXTURE_2D, tex)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
  glNewList(1, GL_COMPILE)
  glWindowPos2i(4, 4)
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels)
  glEndList()
end

local function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_BLEND)
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
  glCallList(1)
  glEnable(GL_TEXTURE_2D)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
  glBegin(GL_QUADS)
  glTexCoord2f(0.0, 1.0) glVertex2f(-0.5, -0.2)
  glTexCoord2f(1.0, 1.0) glVertex2f(0.9, -0.2)
  glTexCoord2f(1.0, 0.0) glVertex2f(0.9, 0.9)
  glTexCoord2f(0.0, 0.0) glVertex2f(-0.5, 0.9)
  glEnd()
  glDisable(GL_TEXTURE_2D)
  glDisable(GL_BLEND)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(64, 64)
glutCreateWindow("twin picture")
init()
glutDisplayFunc(display)
glutMainLoop()
