-- Twin of bezier.c: a Bezier curve and a Bezier surface from evaluators,
-- as the Red Book's bezcurve and bezmesh programs draw them: the curve
-- point by point with glEvalCoord1f in a line strip, the surface lit with
-- GL_AUTO_NORMAL from glMapGrid2f and glEvalMesh2, and what glGetMap reads
-- back printed.

local curve_pts = {
  {-4.0, -4.0, 0.0}, {-2.0, 4.0, 0.0}, {2.0, -4.0, 0.0}, {4.0, 4.0, 0.0}}
local surface_pts = {}

function init()
  local ambient = {0.2, 0.2, 0.2, 1.0}
  local position = {0.0, 0.0, 2.0, 1.0}
  local diffuse = {0.6, 0.6, 0.6, 1.0}
  local specular = {1.0, 1.0, 1.0, 1.0}
  for u = 0, 3 do
    surface_pts[u + 1] = {}
    for v = 0, 3 do
      surface_pts[u + 1][v + 1] = {1.5 * (u - 1.5), 1.5 * (v - 1.5),
        ((u == 1 or u == 2) and (v == 1 or v == 2)) and 2.5 or -1.5}
    end
  end
  glClearColor(0.0, 0.0, 0.0, 0.0)
  glEnable(GL_DEPTH_TEST)
  glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, curve_pts)
  glEnable(GL_MAP1_VERTEX_3)
  glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, 0.0, 1.0, 12, 4, surface_pts)
  glEnable(GL_MAP2_VERTEX_3)
  glEnable(GL_AUTO_NORMAL)
  glMapGrid2f(16, 0.0, 1.0, 16, 0.0, 1.0)
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
  glLightfv(GL_LIGHT0, GL_POSITION, position)
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0)

  local order = glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER)
  local domain = glGetMapfv(GL_MAP2_VERTEX_3, GL_DOMAIN)
  local coeff = glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF)
  print(("order %d %d domain %g %g %g %g"):format(order[1], order[2], domain[1], domain[2], domain[3], domain[4]))
  print(("curve coeff %g %g %g ... %g"):format(coeff[1], coeff[2], coeff[3], coeff[12]))
end

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glPushMatrix()
  glTranslatef(-4.5, 0.0, 0.0)
  glScalef(0.6, 0.6, 0.6)
  glColor3f(1.0, 1.0, 0.2)
  glBegin(GL_LINE_STRIP)
  for i = 0, 30 do glEvalCoord1f(i / 30.0) end
  glEnd()
  glPointSize(4.0)
  glColor3f(1.0, 0.3, 0.3)
  glBegin(GL_POINTS)
  for i = 1, 4 do glVertex3fv(curve_pts[i]) end
  glEnd()
  glPopMatrix()

  glPushMatrix()
  glTranslatef(2.5, 0.0, 0.0)
  glRotatef(60.0, 1.0, 1.0, 1.0)
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glEvalMesh2(GL_FILL, 0, 16, 0, 16)
  glDisable(GL_LIGHTING)
  glPopMatrix()
  glutSwapBuffers()
end

function reshape(w, h)
  glViewport(0, 0, w, h)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(-8.0, 8.0, -4.0 * h / w * 2.0, 4.0 * h / w * 2.0, -10.0, 10.0)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
end

glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(200, 100)
glutCreateWindow("twin bezier")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
