-- Twin of nurbs.c: a trimmed NURBS surface, as the Red Book's trim program
-- draws it: a bicubic hill of 4 x 4 control points, lit, with a hole cut
-- by a trimming loop made of a piecewise-linear curve and a NURBS curve,
-- inside the outer trim that bounds the whole domain.

local ctlpoints = {}
local nurb
local errors = 0

local function nurbs_error(code)
  errors = errors + 1
  print(("nurbs error %s"):format(gluErrorString(code)))
end

local function init_surface()
  for u = 0, 3 do
    ctlpoints[u + 1] = {}
    for v = 0, 3 do
      local z
      if (u == 1 or u == 2) and (v == 1 or v == 2) then z = 3.0
      else z = -3.0 end
      ctlpoints[u + 1][v + 1] = {2.0 * (u - 1.5), 2.0 * (v - 1.5), z}
    end
  end
end

function init()
  local diffuse = {0.7, 0.7, 0.7, 1.0}
  local specular = {1.0, 1.0, 1.0, 1.0}
  glClearColor(0.0, 0.0, 0.0, 0.0)
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
  glMaterialf(GL_FRONT, GL_SHININESS, 100.0)
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glEnable(GL_DEPTH_TEST)
  glEnable(GL_AUTO_NORMAL)
  glEnable(GL_NORMALIZE)
  init_surface()
  nurb = gluNewNurbsRenderer()
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0)
  gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL)
  gluNurbsCallback(nurb, GLU_ERROR, nurbs_error)
end

local knots = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0}
local edge_pt = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {0.0, 0.0}}
local curve_pt = {{0.25, 0.5}, {0.25, 0.75}, {0.75, 0.75}, {0.75, 0.5}}
local curve_knots = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0}
local pwl_pt = {{0.75, 0.5}, {0.5, 0.25}, {0.25, 0.5}}

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glPushMatrix()
  glRotatef(330.0, 1.0, 0.0, 0.0)
  glScalef(0.5, 0.5, 0.5)

  gluBeginSurface(nurb)
  gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, ctlpoints, 4, 4, GL_MAP2_VERTEX_3)
  gluBeginTrim(nurb)
  gluPwlCurve(nurb, 5, edge_pt, 2, GLU_MAP1_TRIM_2)
  gluEndTrim(nurb)
  gluBeginTrim(nurb)
  gluNurbsCurve(nurb, 8, curve_knots, 2, curve_pt, 4, GLU_MAP1_TRIM_2)
  gluPwlCurve(nurb, 3, pwl_pt, 2, GLU_MAP1_TRIM_2)
  gluEndTrim(nurb)
  gluEndSurface(nurb)

  glPopMatrix()
  print(("errors %d"):format(errors))
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluPerspective(45.0, w / h, 3.0, 8.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  glTranslatef(0.0, 0.0, -5.0)
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 160)
glutCreateWindow("twin nurbs")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
