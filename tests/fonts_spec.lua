-- freeglut's fonts, headless: every GLUT_BITMAP_* and GLUT_STROKE_* font
-- drawn by glsandbox (tests/freeglut/fonts.lua) against the same scene
-- drawn by libglut itself into OSMesa (tests/freeglut/fonts.c, under a
-- private Xvfb, since glutInit opens the display): the pixels and the
-- metrics must be freeglut's exactly. Then glListBase and glCallLists,
-- text the classic way, one list per character.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local xvfb = require "helpers.xvfb"

local ROOT = scene.ROOT
local REF = ROOT .. "/build/tests/freeglut-fonts-osmesa"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

describe("GLUT fonts", function()
  it("every bitmap and stroke font draws freeglut's pixels, and measures as freeglut does", function()
    assert(io.open(REF), REF .. " is missing: `make freeglut-ref` builds it (make test does)"):close()
    local dir = temp.dir()
    local display, pid = xvfb.start(dir, "320x240x24")
    local png, out = dir .. "/ref.png", dir .. "/ref.txt"
    local ok = os.execute(("DISPLAY=:%s %s %s >%s 2>&1"):format(display, q(REF), q(png), q(out)))
    os.execute("kill " .. pid)
    assert(ok == true, scene.read(out))
    local want = assert(gs.load_png(png))
    local got, err, extras = gs.render(ROOT .. "/tests/freeglut/fonts.lua")
    assert(got, err and err.message)
    assert.equal(scene.read(out), extras.output)
    local r = gs.compare(got, want, EXACT)
    assert.equal(0, r.mismatched, "max difference " .. tostring(r.max_diff))
    assert(got:count{color = {255, 255, 128}} > 2000, "the bitmap text is drawn")
  end)

  it("a stroke font is refused where a bitmap font belongs, and the other way round", function()
    local err = scene.fail(scene.source("glutBitmapString(GLUT_STROKE_ROMAN, 'x')"))
    assert.equal("inline.lua:3: bad argument #1 to 'glutBitmapString' (glutBitmapString takes a bitmap font "
      .. "(GLUT_BITMAP_*), not a stroke font)", err.message)
    err = scene.fail(scene.source("glutStrokeCharacter(GLUT_BITMAP_8_BY_13, 65)"))
    assert.equal("inline.lua:3: bad argument #1 to 'glutStrokeCharacter' (glutStrokeCharacter takes a stroke font "
      .. "(GLUT_STROKE_ROMAN or GLUT_STROKE_MONO_ROMAN), not a bitmap font)", err.message)
  end)

  it("glCallLists of one list per character draws what glutBitmapString draws, with every name type", function()
    local R = scene.state([[
  local base = glGenLists(256)
  for c = 1, 255 do
    glNewList(base + c, GL_COMPILE)
    glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, c)
    glEndList()
  end
  local function shot() return glReadPixels(0, 0, 64, 16, GL_RGB, GL_UNSIGNED_BYTE) end
  glClear(GL_COLOR_BUFFER_BIT)
  glWindowPos2i(1, 3)
  glutBitmapString(GLUT_BITMAP_HELVETICA_12, "Hi!")
  local want = shot()
  local cases = {
    {GL_UNSIGNED_BYTE, "Hi!"}, {GL_UNSIGNED_BYTE, {72, 105, 33}}, {GL_BYTE, {72, 105, 33}},
    {GL_SHORT, {72, 105, 33}}, {GL_UNSIGNED_SHORT, {72, 105, 33}}, {GL_INT, {72, 105, 33}},
    {GL_UNSIGNED_INT, {72, 105, 33}}, {GL_FLOAT, {72.0, 105.0, 33.0}}, {GL_2_BYTES, {0, 72, 0, 105, 0, 33}},
    {GL_3_BYTES, {0, 0, 72, 0, 0, 105, 0, 0, 33}}, {GL_4_BYTES, {0, 0, 0, 72, 0, 0, 0, 105, 0, 0, 0, 33}},
  }
  glListBase(base)
  local same = 0
  for _, c in ipairs(cases) do
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2i(1, 3)
    glCallLists(3, c[1], c[2])
    if shot() == want then same = same + 1 end
  end
  -- compiled into a list of its own, through glCallList's checks
  glNewList(base, GL_COMPILE)
  glCallLists(3, GL_UNSIGNED_BYTE, "Hi!")
  glEndList()
  glClear(GL_COLOR_BUFFER_BIT)
  glWindowPos2i(1, 3)
  glListBase(0)
  glCallList(base)
  emit("compiled", shot() == want)
  emit("same", same)
  emit("lit", select(2, want:gsub("\255", "")))
]], {render = {size = 64}})
    assert.equal(11, R.same)
    assert.is_true(R.compiled)
    assert(R.lit > 20, "the text is drawn")
  end)
end)
