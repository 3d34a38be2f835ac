-- Lighting lab, a student's variant: the sun's direction given twice as long (correct: only the direction counts).
--
-- Three balls on a floor, lit by a directional light (the sun) and a
-- positional one (a lamp). The left ball is shaded flat, the others
-- smoothly; the small one is scaled, so its normals need GL_NORMALIZE.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(512, 512)
camera{eye = {0, 3, 6}, target = {0, 0.4, 0}}

-- A ball of the given radius centred on the origin: quads between lines of
-- latitude and longitude, each vertex with its normal (of length 1), so
-- smooth shading can interpolate between them.
function drawBall(radius)
  local slices, stacks = 20, 12
  glBegin(GL_QUADS)
  for i = 0, slices - 1 do
    for j = 0, stacks - 1 do
      for _, c in ipairs({{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}) do
        local lon = c[1] / slices * 2 * math.pi
        local lat = (c[2] / stacks - 0.5) * math.pi
        local x, y, z = math.cos(lat) * math.sin(lon), math.sin(lat), math.cos(lat) * math.cos(lon)
        glNormal3f(x, y, z)
        glVertex3f(radius * x, radius * y, radius * z)
      end
    end
  end
  glEnd()
end

-- The floor: a grid of quads in the plane y = 0, facing up. Lighting is
-- computed at vertices, so a lamp's bright spot needs many of them.
function drawFloor()
  local n, half = 16, 3
  local step = 2 * half / n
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

-- The colour of what is drawn next: glMaterial for lighting, glColor for
-- when lighting is off.
function material(r, g, b, shiny)
  glColor3f(r, g, b)
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, {r, g, b, 1})
  glMaterialfv(GL_FRONT, GL_SPECULAR, shiny and {0.6, 0.6, 0.6, 1} or {0, 0, 0, 1})
  glMaterialf(GL_FRONT, GL_SHININESS, shiny and 40 or 0)
end

function init()
  glClearColor(0.55, 0.65, 0.8, 1.0)
  glEnable(GL_DEPTH_TEST)
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glLightfv(GL_LIGHT0, GL_DIFFUSE, {0.8, 0.8, 0.75, 1})
  glLightfv(GL_LIGHT0, GL_SPECULAR, {0.8, 0.8, 0.75, 1})
  glEnable(GL_LIGHT1)
  glLightfv(GL_LIGHT1, GL_DIFFUSE, {1.0, 0.6, 0.2, 1})
  glLightfv(GL_LIGHT1, GL_SPECULAR, {0, 0, 0, 1})
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.6)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

  -- The lights' positions, after the view: in world coordinates.
  glLightfv(GL_LIGHT0, GL_POSITION, {-2, 4, 3, 0})
  glLightfv(GL_LIGHT1, GL_POSITION, {0.8, 0.5, 1.6, 1})

  material(0.5, 0.5, 0.5, false)
  drawFloor()

  -- Left: flat shading, one colour per quad.
  glShadeModel(GL_FLAT)
  material(0.9, 0.2, 0.2, true)
  glPushMatrix()
  glTranslatef(-1.6, 0.7, 0)
  drawBall(0.7)
  glPopMatrix()
  glShadeModel(GL_SMOOTH)

  -- Middle: smooth (Gouraud) shading.
  material(0.2, 0.8, 0.3, true)
  glPushMatrix()
  glTranslatef(0, 0.7, 0)
  drawBall(0.7)
  glPopMatrix()

  -- Right: a unit ball scaled down. The scale shortens its normals too,
  -- which GL_NORMALIZE undoes.
  material(0.2, 0.4, 0.95, true)
  glPushMatrix()
  glTranslatef(1.6, 0.4, 0)
  glScalef(0.4, 0.4, 0.4)
  glEnable(GL_NORMALIZE)
  drawBall(1)
  glDisable(GL_NORMALIZE)
  glPopMatrix()
end
