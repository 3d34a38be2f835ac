-- Twin of pixel_ops.c: glDrawPixels of one image, zoomed, and of part of
-- it through GL_UNPACK_ROW_LENGTH and the skips, with odd rows padded to
-- GL_UNPACK_ALIGNMENT 2; a glReadPixels read back and drawn again
-- elsewhere; glCopyPixels; a red-scaled glDrawPixels; the image scaled by
-- gluScaleImage; and the Red Book's
-- "F" drawn with glBitmap, which moves the raster position.

local W, H = 5, 4
-- Rows of 5 RGB pixels, 15 bytes, padded to 16 for alignment 2.
local image = {}
local readback
local scaled

local letter_f = {
  0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0x00,
  0xff, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0,
}

function init()
  for y = 0, H - 1 do
    image[y + 1] = {}
    for k = 1, 16 do image[y + 1][k] = 0 end
    for x = 0, W - 1 do
      image[y + 1][x * 3 + 1] = x * 60
      image[y + 1][x * 3 + 2] = y * 80
      image[y + 1][x * 3 + 3] = 255 - x * 40
    end
  end
  glClearColor(0.0, 0.0, 0.3, 1.0)
end

local function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
  glRasterPos2f(-0.9, -0.9)
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image)

  glPixelZoom(3.0, 2.0)
  glRasterPos2f(-0.9, -0.6)
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image)
  glPixelZoom(1.0, 1.0)

  -- The 3x2 pixels from column 1, row 1 of the same array.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 16 // 3)
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1)
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1)
  glWindowPos2i(60, 10)
  glDrawPixels(3, 2, GL_RGB, GL_UNSIGNED_BYTE, image)
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)

  -- Read back the zoomed image and draw it again above.
  glPixelStorei(GL_PACK_ALIGNMENT, 1)
  readback = glReadPixels(5, 14, 12, 10, GL_RGBA, GL_UNSIGNED_BYTE)
  glWindowPos2i(40, 40)
  glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, readback)

  glWindowPos2i(60, 60)
  glCopyPixels(5, 14, 12, 10, GL_COLOR)

  -- The alignment the array was first drawn with: Mesa 22.3.6 reuses the
  -- texture it made of an array drawn before with the same bytes, whatever
  -- the alignment says now.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
  glPixelTransferf(GL_RED_SCALE, 0.5)
  glWindowPos2i(75, 30)
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image)
  glPixelTransferf(GL_RED_SCALE, 1.0)

  -- GLU scales the image to 9x8, packed with alignment 1.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
  scaled = gluScaleImage(GL_RGB, W, H, GL_UNSIGNED_BYTE, image, 9, 8, GL_UNSIGNED_BYTE)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  glWindowPos2i(80, 80)
  glDrawPixels(9, 8, GL_RGB, GL_UNSIGNED_BYTE, scaled)

  glColor3f(1.0, 1.0, 0.0)
  glRasterPos2i(-1, 0)
  glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f)
  glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f)
  glColor3f(0.0, 1.0, 1.0)
  glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(96, 96)
glutCreateWindow("twin pixel_ops")
init()
glutDisplayFunc(display)
glutMainLoop()
