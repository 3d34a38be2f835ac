-- Transformations lab, a student's variant: the Earth's day popped after the moon instead of before: the moon turns with it.
--
-- A sun, the Earth with its moon, and Mars, placed with glRotatef,
-- glTranslatef and glPushMatrix/glPopMatrix. Press 'n' for the next day.

glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(512, 512)
camera{eye = {0, 5, 6}, target = {0, 0, 0}}

keep.days = keep.days or 0

-- The angles of the day shown, in degrees about the y axis.
function angles()
  local d = keep.days
  return {year = 50 + 10 * d, day = 130 + 90 * d, month = 210 + 25 * d, mars = 160 + 5 * d}
end

-- A ball of the given radius centred on the origin, one draw of quads. Its
-- half towards +x is bright and the other half dark, so its spin shows.
function drawBall(radius, r, g, b)
  local slices, stacks = 16, 8
  glBegin(GL_QUADS)
  for i = 0, slices - 1 do
    local shade = i < slices / 2 and 1.0 or 0.45
    glColor3f(r * shade, g * shade, b * shade)
    for j = 0, stacks - 1 do
      local corners = {{i, j}, {i, j + 1}, {i + 1, j + 1}, {i + 1, j}}
      for _, c in ipairs(corners) do
        local lon = (c[1] / slices - 0.25) * 2 * math.pi
        local lat = (c[2] / stacks - 0.5) * math.pi
        local x, y, z = math.cos(lat) * math.cos(lon), math.sin(lat), -math.cos(lat) * math.sin(lon)
        glNormal3f(x, y, z)
        glVertex3f(radius * x, radius * y, radius * z)
      end
    end
  end
  glEnd()
end

-- An orbit: a grey circle in the plane y = 0.
function drawOrbit(radius)
  glColor3f(0.4, 0.4, 0.45)
  glBegin(GL_LINE_LOOP)
  for i = 0, 63 do
    local a = i / 64 * 2 * math.pi
    glVertex3f(radius * math.cos(a), 0, radius * math.sin(a))
  end
  glEnd()
end

function drawSun() drawBall(0.6, 1.0, 0.85, 0.2) end
function drawEarth() drawBall(0.3, 0.25, 0.45, 1.0) end
function drawMoon() drawBall(0.18, 0.8, 0.8, 0.8) end
function drawMars() drawBall(0.22, 1.0, 0.35, 0.15) end

function init()
  glClearColor(0.02, 0.02, 0.08, 1.0)
  glEnable(GL_DEPTH_TEST)
end

function keyboard(key)
  if key == "n" then
    keep.days = keep.days + 1
    glutPostRedisplay()
  end
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  local a = angles()
  drawOrbit(2)
  drawOrbit(3.2)
  drawSun()

  -- The Earth and its moon.
  glPushMatrix()
  glRotatef(a.year, 0, 1, 0)
  glTranslatef(2, 0, 0)
  glPushMatrix()
  glRotatef(a.day, 0, 1, 0)
  drawEarth()
  glRotatef(a.month, 0, 1, 0)
  glTranslatef(0.7, 0, 0)
  drawMoon()
  glPopMatrix()
  glPopMatrix()

  -- Mars.
  glPushMatrix()
  glRotatef(a.mars, 0, 1, 0)
  glTranslatef(3.2, 0, 0)
  drawMars()
  glPopMatrix()
end
