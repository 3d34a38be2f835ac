-- Twin of tess.c: a tessellated star with a hole, as the Red Book's tess
-- program builds one: a self-intersecting five-pointed star (the combine
-- callback makes its crossing points, blending the colours of the corners)
-- and a square hole in its top point wound the other way, under
-- GLU_TESS_WINDING_NONZERO (the centre, wound twice, stays filled).
-- glBegin and glEnd are the begin and end callbacks themselves.

local star = {}
local hole = {
  {-0.06, 0.49, 0.0, 1.0, 1.0, 1.0}, {-0.06, 0.61, 0.0, 1.0, 1.0, 1.0},
  {0.06, 0.61, 0.0, 1.0, 1.0, 1.0}, {0.06, 0.49, 0.0, 1.0, 1.0, 1.0},
}
local vertices, combined = 0, 0

local function vertex_cb(v)
  glColor3d(v[4], v[5], v[6])
  glVertex3d(v[1], v[2], v[3])
  vertices = vertices + 1
end

local function combine_cb(coords, data, weight)
  local v = {coords[1], coords[2], coords[3]}
  for i = 4, 6 do
    v[i] = 0.0
    for k = 1, 4 do
      if data[k] then v[i] = v[i] + weight[k] * data[k][i] end
    end
  end
  combined = combined + 1
  return v
end

function init()
  for i = 0, 4 do
    local a = 3.14159265358979323846 / 2 + i * 4 * 3.14159265358979323846 / 5
    star[i + 1] = {0.9 * math.cos(a), 0.9 * math.sin(a), 0.0, 0.2 + 0.2 * i, 0.9 - 0.15 * i, 0.3}
  end
  glClearColor(0.05, 0.05, 0.1, 1.0)
  glShadeModel(GL_SMOOTH)
end

function display()
  glClear(GL_COLOR_BUFFER_BIT)
  local tess = gluNewTess()
  gluTessCallback(tess, GLU_TESS_BEGIN, glBegin)
  gluTessCallback(tess, GLU_TESS_VERTEX, vertex_cb)
  gluTessCallback(tess, GLU_TESS_END, glEnd)
  gluTessCallback(tess, GLU_TESS_COMBINE, combine_cb)
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO)
  gluTessBeginPolygon(tess, nil)
  gluTessBeginContour(tess)
  for i = 1, 5 do gluTessVertex(tess, star[i], star[i]) end
  gluTessEndContour(tess)
  gluTessBeginContour(tess)
  for i = 1, 4 do gluTessVertex(tess, hole[i], hole[i]) end
  gluTessEndContour(tess)
  gluTessEndPolygon(tess)
  gluDeleteTess(tess)
  print(("vertices %d combined %d"):format(vertices, combined))
  glutSwapBuffers()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(120, 120)
glutCreateWindow("twin tess")
init()
glutDisplayFunc(display)
glutMainLoop()
