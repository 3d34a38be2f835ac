-- Twin of tex_units.c: two textures bound at once on two units, the
-- second combined with the first through GL_COMBINE's GL_INTERPOLATE; a
-- sphere-mapped sphere (glTexGen GL_SPHERE_MAP); a cube map of six faces,
-- each given in another pixel type, on a sphere through
-- GL_REFLECTION_MAP; and a slice of a 3D texture.

local tex = {}
local quadric

function init()
  local lum = {{255, 0, 255, 0}, {0, 255, 0, 255}, {255, 0, 255, 0}, {0, 255, 0, 255}}
  local warm = {{{1.0, 0.5, 0.0}, {0.0, 0.25, 1.0}}, {{0.5, 1.0, 0.5}, {1.0, 0.0, 0.5}}}
  local px = {255, 0, 0}
  local nx = {0x07E0}                       -- green in 5_6_5
  local py = {0x0000FFFF}                   -- blue, alpha in 8_8_8_8
  local ny = {127, 127, 0}
  local pz = {0.0, 1.0, 1.0}
  local nz = {65535, 0, 65535}
  local vol = {
    {{{255, 0, 0}, {0, 255, 0}}, {{0, 0, 255}, {255, 255, 0}}},
    {{{0, 255, 255}, {255, 0, 255}}, {{255, 255, 255}, {64, 64, 64}}},
  }
  local constant = {0.0, 0.0, 0.0, 0.25}
  glClearColor(0.1, 0.1, 0.1, 1.0)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  tex = {glGenTextures(4)}

  glBindTexture(GL_TEXTURE_2D, tex[1])
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)

  glBindTexture(GL_TEXTURE_2D, tex[2])
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_FLOAT, warm)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)

  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3])
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, px)
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, nx)
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, py)
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_BYTE, ny)
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_FLOAT, pz)
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT, nz)
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST)

  glBindTexture(GL_TEXTURE_3D, tex[4])
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 2, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, vol)
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)

  glActiveTexture(GL_TEXTURE1)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE)
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE)
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS)
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT)
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA)
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant)
  glActiveTexture(GL_TEXTURE0)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
  quadric = gluNewQuadric()
end

local function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glEnable(GL_DEPTH_TEST)

  -- Two units at once.
  glActiveTexture(GL_TEXTURE0)
  glBindTexture(GL_TEXTURE_2D, tex[1])
  glEnable(GL_TEXTURE_2D)
  glActiveTexture(GL_TEXTURE1)
  glBindTexture(GL_TEXTURE_2D, tex[2])
  glEnable(GL_TEXTURE_2D)
  glBegin(GL_QUADS)
  glMultiTexCoord2f(GL_TEXTURE0, 0.0, 0.0) glMultiTexCoord2f(GL_TEXTURE1, 0.0, 0.0) glVertex2f(-0.9, 0.1)
  glMultiTexCoord2f(GL_TEXTURE0, 1.0, 0.0) glMultiTexCoord2f(GL_TEXTURE1, 1.0, 0.0) glVertex2f(-0.1, 0.1)
  glMultiTexCoord2f(GL_TEXTURE0, 1.0, 1.0) glMultiTexCoord2f(GL_TEXTURE1, 1.0, 1.0) glVertex2f(-0.1, 0.9)
  glMultiTexCoord2f(GL_TEXTURE0, 0.0, 1.0) glMultiTexCoord2f(GL_TEXTURE1, 0.0, 1.0) glVertex2f(-0.9, 0.9)
  glEnd()
  glDisable(GL_TEXTURE_2D)
  glActiveTexture(GL_TEXTURE0)

  -- Sphere mapping.
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
  glEnable(GL_TEXTURE_GEN_S)
  glEnable(GL_TEXTURE_GEN_T)
  glPushMatrix()
  glTranslatef(0.5, 0.5, 0.0)
  gluSphere(quadric, 0.4, 16, 12)
  glPopMatrix()
  glDisable(GL_TEXTURE_2D)

  -- The cube map.
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3])
  glEnable(GL_TEXTURE_CUBE_MAP)
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
  glEnable(GL_TEXTURE_GEN_R)
  glPushMatrix()
  glTranslatef(-0.5, -0.5, 0.0)
  glRotatef(30.0, 1.0, 1.0, 0.0)
  gluSphere(quadric, 0.4, 16, 12)
  glPopMatrix()
  glDisable(GL_TEXTURE_GEN_S)
  glDisable(GL_TEXTURE_GEN_T)
  glDisable(GL_TEXTURE_GEN_R)
  glDisable(GL_TEXTURE_CUBE_MAP)

  -- A slice of the 3D texture.
  glBindTexture(GL_TEXTURE_3D, tex[4])
  glEnable(GL_TEXTURE_3D)
  glBegin(GL_QUADS)
  glTexCoord3f(0.0, 0.0, 0.75) glVertex2f(0.1, -0.9)
  glTexCoord3f(1.0, 0.0, 0.75) glVertex2f(0.9, -0.9)
  glTexCoord3f(1.0, 1.0, 0.25) glVertex2f(0.9, -0.1)
  glTexCoord3f(0.0, 1.0, 0.25) glVertex2f(0.1, -0.1)
  glEnd()
  glDisable(GL_TEXTURE_3D)
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(96, 96)
glutCreateWindow("twin tex_units")
init()
glutDisplayFunc(display)
glutMainLoop()
