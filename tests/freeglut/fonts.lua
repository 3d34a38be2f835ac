-- The Lua translation of tests/freeglut/fonts.c, call for call: every
-- freeglut font drawn by glsandbox's glut* font calls, and the metrics
-- printed.

local SIZE = 320
local TEXT = "AaBbQq 0123 !?{}~\n\xe9\xfc\xdf glsandbox"

glutInitWindowSize(SIZE, SIZE)

function display()
  local bitmaps = {GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13, GLUT_BITMAP_TIMES_ROMAN_10,
                   GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                   GLUT_BITMAP_HELVETICA_18}
  local strokes = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN}
  glViewport(0, 0, SIZE, SIZE)
  glClearColor(0.0, 0.0, 0.2, 1.0)
  glClear(GL_COLOR_BUFFER_BIT)
  glColor3f(1.0, 1.0, 0.5)
  for i = 0, 6 do
    glWindowPos2i(2, 300 - i * 40)
    glutBitmapString(bitmaps[i + 1], TEXT)
    glutBitmapCharacter(bitmaps[i + 1], "Z")
    glutBitmapCharacter(bitmaps[i + 1], 0xe9)
    print(("%d %d %d %d"):format(glutBitmapLength(bitmaps[i + 1], TEXT), glutBitmapWidth(bitmaps[i + 1], "W"),
      glutBitmapWidth(bitmaps[i + 1], 0xe9), glutBitmapHeight(bitmaps[i + 1])))
  end
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0)
  glMatrixMode(GL_MODELVIEW)
  glColor3f(0.5, 1.0, 1.0)
  for i = 0, 1 do
    glLoadIdentity()
    glTranslatef(170.0, 60.0 - i * 50.0, 0.0)
    glScalef(0.12, 0.12, 1.0)
    glutStrokeString(strokes[i + 1], "Stroke 42\nRoman ~")
    glutStrokeCharacter(strokes[i + 1], "Q")
    print(("%d %d %.9g %.9g %.9g"):format(glutStrokeLength(strokes[i + 1], "Stroke 42\nRoman ~"),
      glutStrokeWidth(strokes[i + 1], "W"), glutStrokeLengthf(strokes[i + 1], "Stroke"),
      glutStrokeWidthf(strokes[i + 1], "m"), glutStrokeHeight(strokes[i + 1])))
  end
end
