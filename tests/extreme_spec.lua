-- Stiff and extreme cases: each ends in a correct image or in a clear error
-- naming the script's file:line, and none crashes or hangs. What each case
-- does is written down in docs/extreme-cases.md; the depth-precision test
-- checks the document's table against what it measures.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"

local ROOT = (debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or ".")
local EXE = ROOT .. "/build/glsandbox"
local SOLUTION = ROOT .. "/examples/reflection/solution.lua"
local LAB = ROOT .. "/examples/reflection/lab.lua"
local STEP1 = ROOT .. "/examples/reflection/step1_reflected_cube.lua"

local function read(path)
  local f = assert(io.open(path, "rb"))
  local text = f:read("a")
  f:close()
  return text
end

local SOLUTION_TEXT = read(SOLUTION)
local LAB_CAMERA = "camera{eye = {0, 2.5, 5}, target = {0, 0, 0}}"

-- The solution with its camera{} line replaced.
local function solution_with_camera(camera_line)
  local text, n = SOLUTION_TEXT:gsub(LAB_CAMERA:gsub("%p", "%%%0"), function() return camera_line end)
  assert(n == 1, "the solution's camera line moved")
  return text
end

local function render(source, opts)
  local o = {source = source, size = 32}
  for k, v in pairs(opts or {}) do o[k] = v end
  if o.size == false then o.size = nil end  -- the script's glutInitWindowSize decides
  return gs.render(o.name or "extreme.lua", o)
end

local function must_render(source, opts)
  local frame, err, extras = render(source, opts)
  assert(frame, err and err.message)
  return frame, extras
end

local function must_fail(source, opts)
  local frame, err, extras = render(source, opts)
  assert(not frame, "the script rendered but should have failed")
  return err, extras
end

local function shell_quote(s)
  return "'" .. s:gsub("'", "'\\''") .. "'"
end

local function run(args)
  local p = assert(io.popen(table.concat(args, " ") .. " 2>&1"))
  local out = p:read("a")
  local _, _, status = p:close()
  return status, out
end

-- The lab's colours: the cube is shades of blue, the floor red at alpha 0.6.
local function is_blue(r, g, b) return b > 100 and r < 80 end
local function is_floor(r, g, b) return r > 200 and g < 200 end

local function count(frame, pred, region)
  return (frame:count{where = function(r, g, b, a, x, y) return pred(r, g, b, x, y) end, region = region})
end

describe("the camera", function()
  local S = 128

  it("exactly on the floor plane: the floor is edge-on and covers no pixel, so nothing is tagged or reflected", function()
    local frame = assert(gs.render(SOLUTION, {size = S, eye = {0, 0, 5}}))
    assert.equal(0, frame:count{stencil = 1})
    assert.equal(0, count(frame, is_floor))
    -- The real cube stands above the horizon (the middle row); nothing blue below it.
    assert(count(frame, is_blue) > 500, "the real cube should show")
    assert.equal(0, count(frame, is_blue, {0, 0, S - 1, S / 2 - 2}))
    -- The same image as the lab's starting point from there: floor invisible, one cube.
    local lab = assert(gs.render(LAB, {size = S, eye = {0, 0, 5}}))
    assert.equal(0, gs.compare(frame, lab, {slack = 0, allowed = 0}).mismatched)
    -- Without the stencil buffer (step 1) the reflection does show below the horizon.
    local step1 = assert(gs.render(STEP1, {size = S, eye = {0, 0, 5}}))
    assert(count(step1, is_blue, {0, 0, S - 1, S / 2 - 2}) > 500, "step 1 shows its reflection from the plane")
  end)

  it("grazing the floor at 1e-4 rad, above and below: the floor is thinner than a pixel, same image as on the plane", function()
    local a = 1e-4
    local on = assert(gs.render(SOLUTION, {size = S, eye = {0, 0, 5}}))
    for _, sign in ipairs{1, -1} do
      local frame = assert(gs.render(SOLUTION, {size = S, eye = {0, sign * 5 * math.sin(a), 5 * math.cos(a)}}))
      assert.equal(0, frame:count{stencil = 1})
      assert.equal(0, count(frame, is_floor))
      assert.equal(0, count(frame, is_blue, {0, 0, S - 1, S / 2 - 2}))
      local c = gs.compare(frame, on, {threshold = 3, slack = 1})
      assert(c.passed, ("differs from the on-plane image in %d pixels"):format(c.mismatched))
    end
  end)

  it("straight below, with up = (0, 1, 0) along the view direction: camera{} is an error at its line", function()
    local err = must_fail(solution_with_camera("camera{eye = {0, -5, 0}, target = {0, 0, 0}}"), {name = "below.lua"})
    assert.equal("below.lua:10: camera: the up vector is parallel to the view direction, so the camera's roll " ..
                 "is undefined; pick another up", err.message)
  end)

  it("straight below from the command line: exit 2, and the message says to move --eye", function()
    local png = temp.path("out.png")
    local status, out = run{EXE, "render", shell_quote(SOLUTION), "-o", png, "--size", "16", "--eye", "0,-5,0"}
    os.remove(png)
    assert.equal(2, status)
    assert.equal(SOLUTION .. ": the camera is degenerate: the up vector is parallel to the view direction, so the " ..
                 "camera's roll is undefined; pick another up (eye 0,-5,0 and target 0,0,0 from the command line, " ..
                 "the script's up 0,1,0: move --eye a little sideways)\n", out)
  end)

  it("straight below with up = (0, 0, -1): nothing tagged, no reflection, the real cube hidden behind the floor", function()
    local frame = must_render(solution_with_camera("camera{eye = {0, -5, 0}, target = {0, 0, 0}, up = {0, 0, -1}}"),
                              {size = S})
    assert.equal(0, frame:count{stencil = 1})
    assert.equal(0, count(frame, is_blue))
    -- The floor, seen from below, is blended over the white background.
    assert(count(frame, is_floor) > 5000, "the floor's underside shows")
  end)
end)

-- {====== depth precision

local DOC = ROOT .. "/docs/extreme-cases.md"
local DEPTH_SIZE = 256
local DEPTH_FAR, DEPTH_NEAR = 10, 1
local REFERENCE = {near = 2, far = 10}   -- the scene spans depths 4.3 to 7.1

local function is_floor_over_cube(r, g, b) return r > 110 and r < 215 and b > 35 and g < 70 end

local function render_depth(near, far)
  local text = solution_with_camera(("camera{eye = {0, 2.5, 5}, target = {0, 0, 0}, near = %.17g, far = %.17g}")
                                    :format(near, far))
  return must_render(text, {size = DEPTH_SIZE, name = "solution.lua"})
end

-- For each ratio 1e-1 .. 1e-9: the pixels that differ from the reference
-- (threshold 3, slack 1), and those where the floor, blended over the
-- reflection in the reference, is lost (the depth test no longer puts the
-- floor in front of the reflected cube: z-fighting between them).
local function depth_table()
  local ref = render_depth(REFERENCE.near, REFERENCE.far)
  local rows = {}
  for e = 1, 9 do
    local ratio = 10 ^ -e
    local row = {exponent = e}
    for _, sweep in ipairs{"near", "far"} do
      local near, far
      if sweep == "near" then near, far = DEPTH_FAR * ratio, DEPTH_FAR
      else near, far = DEPTH_NEAR, DEPTH_NEAR / ratio end
      local frame = render_depth(near, far)
      local lost = ref:count{where = function(r, g, b, a, x, y)
        if not is_floor_over_cube(r, g, b) then return false end
        local r2, g2, b2 = frame:pixel(x, y)
        return not is_floor_over_cube(r2, g2, b2)
      end}
      row[sweep] = {pixels = gs.compare(frame, ref, {threshold = 3, slack = 1}).mismatched, lost = lost,
                    drawn = frame:count{where = function(r, g, b) return not (r == 255 and g == 255 and b == 255) end}}
    end
    rows[e] = row
  end
  return rows
end

-- The document's table: "| 1e-7 | 5755 | 1533 | 0 | 0 |" rows.
local function doc_table()
  local rows, onset = {}, nil
  for line in read(DOC):gmatch("[^\n]+") do
    local e, a, b, c, d = line:match("^| 1e%-(%d) | (%d+) | (%d+) | (%d+) | (%d+) |")
    if e then rows[tonumber(e)] = {near = {pixels = tonumber(a), lost = tonumber(b)},
                                   far = {pixels = tonumber(c), lost = tonumber(d)}} end
    onset = onset or line:match("z%-fighting between the floor and the cube begins at near/far = 1e%-(%d)")
  end
  return rows, tonumber(onset)
end

describe("depth precision, near/far from 1e-1 to 1e-9", function()
  local measured
  setup(function() measured = depth_table() end)

  it("matches the reference while near/far >= 1e-3, with near shrinking", function()
    for e = 1, 3 do assert.equal(0, measured[e].near.pixels, "1e-" .. e) end
  end)

  it("keeps the floor in front of the reflection down to 1e-6: only cube edges differ (under 1% of the image)", function()
    for e = 4, 6 do
      assert.equal(0, measured[e].near.lost, "1e-" .. e)
      assert(measured[e].near.pixels < DEPTH_SIZE * DEPTH_SIZE / 100, "1e-" .. e .. ": " .. measured[e].near.pixels)
    end
  end)

  it("z-fights between the floor and the reflected cube at 1e-7", function()
    assert(measured[7].near.lost > 100, "floor pixels lost over the reflection: " .. measured[7].near.lost)
  end)

  it("loses every depth-tested draw from 1e-8: window depth rounds to 1.0, the clear value, and GL_LESS fails", function()
    for e = 8, 9 do assert.equal(0, measured[e].near.drawn, "1e-" .. e) end
  end)

  it("is near-bound: growing far with near = 1 keeps the image, down to 1e-9", function()
    for e = 1, 9 do
      assert.equal(0, measured[e].far.lost, "1e-" .. e)
      assert(measured[e].far.pixels < 50, "1e-" .. e .. ": " .. measured[e].far.pixels)
    end
  end)

  it("agrees with the table in docs/extreme-cases.md", function()
    local doc, onset = doc_table()
    local first
    for e = 1, 9 do
      if not first and measured[e].near.lost > 0 then first = e end
    end
    assert.equal(first, onset, "the onset of z-fighting the document states")
    for e = 1, 9 do
      assert(doc[e], "the document has no row for 1e-" .. e)
      for _, sweep in ipairs{"near", "far"} do
        for _, k in ipairs{"pixels", "lost"} do
          local want, got = doc[e][sweep][k], measured[e][sweep][k]
          -- Zero is exact; other counts move a little with llvmpipe's arithmetic.
          local slack = want == 0 and 0 or math.max(25, want // 4)
          assert(math.abs(got - want) <= slack,
                 ("1e-%d, %s %s: measured %d, the document says %d"):format(e, sweep, k, got, want))
        end
      end
    end
  end)
end)

-- }======

describe("scales", function()
  local function cube_scene(transform)
    return ([[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH) camera{}
function display()
  glClearColor(1, 1, 1, 1)
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glEnable(GL_DEPTH_TEST)
  glEnable(GL_CULL_FACE)
  glColor3f(0, 0, 1)
  %s
  glutSolidCube(1)
end
]]):format(transform)
  end
  local function blue(frame) return (frame:count{color = {0, 0, 255}}) end

  local unscaled
  setup(function() unscaled = blue(must_render(cube_scene(""), {size = 64})) end)

  it("0 collapses the cube: to a point, nothing drawn; on one axis to a square, drawn unless seen edge-on", function()
    for _, case in ipairs{{"glScalef(0, 0, 0)", 0}, {"glScalef(0, 1, 1)", 0}, {"glScaled(1, 1, 0)", "some"}} do
      local t, want = case[1], case[2]
      local frame, extras = must_render(cube_scene(t), {size = 64, trace = true})
      if want == 0 then
        assert.equal(0, blue(frame), t)
      else
        -- z flattened: the front face stays, facing the camera; the back face is culled.
        local n = blue(frame)
        assert(n > 100 and n < unscaled, t .. ": " .. n)
      end
      assert.equal(0, frame:trace().draws[1].modelview_determinant)
      assert.same({}, extras.warnings)
    end
  end)

  it("1e-30 shrinks it below a pixel and 1e30 puts the camera inside it, its faces past the far plane", function()
    assert(unscaled > 200, "the unscaled cube covers " .. unscaled .. " pixels")
    for _, t in ipairs{"glScalef(1e-30, 1e-30, 1e-30)", "glScalef(1e30, 1e30, 1e30)", "glScaled(1e-30, 1, 1)"} do
      local frame, extras = must_render(cube_scene(t), {size = 64})
      assert.equal(0, blue(frame), t)
      assert.same({}, extras.warnings)
    end
  end)

  it("1e30 on one axis and 1e-30 on another keep a finite determinant and draw", function()
    local frame = must_render(cube_scene("glScalef(1e30, 1e-30, 1)"), {size = 64})
    assert(blue(frame) > 0)
  end)

  it("past a float: glScalef refuses it at the argument, glScaled overflows the matrix and a warning says so", function()
    local err = must_fail(cube_scene("glScalef(1e39, 1, 1)"))
    assert.equal("extreme.lua:8: bad argument #1 to 'glScalef' (1e+39 overflows a GLfloat; use the 'd' form of " ..
                 "the call)", err.message)
    for _, t in ipairs{"glScaled(1e300, 1e300, 1e300)", "glScalef(1e30, 1e30, 1e30) glScalef(1e30, 1e30, 1e30)"} do
      local frame, extras = must_render(cube_scene(t), {size = 64})
      assert.equal(0, blue(frame))
      assert.same({"extreme.lua:9: warning: the modelview matrix holds an infinity: a transform overflowed single " ..
                   "precision (GL keeps matrices as floats), so this draw is lost. Use smaller factors, or start " ..
                   "again from glLoadIdentity()"}, extras.warnings)
    end
  end)

  it("-1 on any one axis mirrors: the winding flips, and the trace warning says so at the draw's line", function()
    for _, t in ipairs{"glScalef(-1, 1, 1)", "glScalef(1, -1, 1)", "glScalef(1, 1, -1)"} do
      local frame, extras = must_render(cube_scene(t), {size = 64, trace = true})
      assert(frame:trace().draws[1].modelview_determinant < 0, t)
      assert.same({"extreme.lua:9: warning: mirrored geometry (the modelview has a negative determinant) drawn " ..
                   "with GL_CULL_FACE on and glFrontFace unchanged: mirroring flips the winding, so its front faces " ..
                   "are culled. Call glFrontFace(GL_CW) around mirrored draws, or disable culling"}, extras.warnings, t)
      -- Culling then keeps the cube's far faces: a uniform cube has the same silhouette.
      assert.equal(unscaled, blue(frame), t)
    end
  end)

  it("-1 on two axes is a rotation: no mirror, no warning; glFrontFace(GL_CW) silences a real mirror", function()
    for _, t in ipairs{"glScalef(-1, 1, -1)", "glFrontFace(GL_CW) glScalef(-1, 1, 1)"} do
      local _, extras = must_render(cube_scene(t), {size = 64})
      assert.same({}, extras.warnings, t)
    end
  end)
end)

describe("degenerate projections", function()
  local function projection(call)
    return "function display()\n  glMatrixMode(GL_PROJECTION)\n  glLoadIdentity()\n  " .. call .. "\nend\n"
  end
  local errors = {
    {"glFrustum(1, 1, -1, 1, 1, 10)", "glFrustum: left == right gives a frustum of zero width (GL would raise GL_INVALID_VALUE)"},
    {"glFrustum(-1, 1, 2, 2, 1, 10)", "glFrustum: bottom == top gives a frustum of zero height (GL would raise GL_INVALID_VALUE)"},
    {"glFrustum(-1, 1, -1, 1, 0, 10)", "glFrustum: near and far must both be > 0 for a perspective frustum (GL would raise GL_INVALID_VALUE)"},
    {"glFrustum(-1, 1, -1, 1, -1, 10)", "glFrustum: near and far must both be > 0 for a perspective frustum (GL would raise GL_INVALID_VALUE)"},
    {"glFrustum(-1, 1, -1, 1, 5, 5)", "glFrustum: near == far gives a frustum of zero depth (GL would raise GL_INVALID_VALUE)"},
    {"glOrtho(1, 1, -1, 1, -1, 1)", "glOrtho: left == right gives a box of zero width (GL would raise GL_INVALID_VALUE)"},
    {"glOrtho(-1, 1, -1, 1, 3, 3)", "glOrtho: near == far gives a box of zero depth (GL would raise GL_INVALID_VALUE)"},
    {"gluPerspective(45, 1, 0, 10)", "gluPerspective: near must be > 0 (a perspective projection divides by it)"},
    {"gluPerspective(45, 1, 10, 1)", "gluPerspective: far must be greater than near"},
    {"gluPerspective(180, 1, 1, 10)", "gluPerspective: fovy must be between 0 and 180 degrees, exclusive"},
    {"gluPerspective(45, 0, 1, 10)", "gluPerspective: aspect must be > 0"},
    {"gluLookAt(0, 5, 0, 0, 0, 0, 0, 1, 0)", "gluLookAt: the up vector is parallel to the view direction, so the camera's roll is undefined; pick another up"},
    {"gluLookAt(1, 2, 3, 1, 2, 3, 0, 1, 0)", "gluLookAt: eye and target are the same point, so there is no view direction"},
    {"gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 0)", "gluLookAt: the up vector has zero length"},
  }
  for _, case in ipairs(errors) do
    it("refuses " .. case[1] .. " at its line, leaving the matrix alone", function()
      local err = must_fail(projection(case[1]))
      assert.equal("extreme.lua:4: " .. case[2], err.message)
    end)
  end

  -- Two quads, red at depth 3 and blue at depth 6, drawn red first.
  local function two_quads(call)
    return ([[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)
function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glEnable(GL_DEPTH_TEST)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  %s
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  glColor3f(1, 0, 0)
  glRectf(-1, -1, 1, 1)
  glTranslatef(0, 0, -3)
  glColor3f(0, 0, 1)
  glRectf(-1, -1, 1, 1)
end
]]):format(call)
  end

  it("takes glFrustum with near > far as GL does: the depth order is reversed, so the farther quad wins", function()
    -- The translation in the projection puts red at eye depth 3 and blue at 6.
    local normal = must_render(two_quads("glFrustum(-1, 1, -1, 1, 1, 10) glTranslatef(0, 0, -3)"))
    local reversed = must_render(two_quads("glFrustum(-1, 1, -1, 1, 10, 1) glTranslatef(0, 0, -3)"))
    local r, g, b = normal:pixel(16, 16)
    assert.same({255, 0, 0}, {r, g, b}, "near < far: the nearer red quad is in front")
    r, g, b = reversed:pixel(16, 16)
    assert.same({0, 0, 255}, {r, g, b}, "near > far: the farther blue quad is in front")
  end)

  it("takes glOrtho with near > far as GL does (a legal box, the depth axis flipped)", function()
    local frame = must_render(two_quads("glOrtho(-2, 2, -2, 2, 10, -10)"))
    local r, g, b = frame:pixel(16, 16)
    assert.same({0, 0, 255}, {r, g, b})
  end)
end)

-- {====== NaN and infinities

-- Every numeric parameter of every binding, with valid values: "f" a
-- float, "i" an integer or an enum, "t" a table of floats. Each is given
-- NaN, +inf and -inf in turn, the others kept valid.
local NUMERIC = {
  {"glAlphaFunc", {"i", "GL_LESS"}, {"f", "0.5"}},
  {"glBegin", {"i", "GL_QUADS"}},
  {"glBlendColor", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}},
  {"glBlendEquation", {"i", "GL_FUNC_ADD"}},
  {"glBlendFunc", {"i", "GL_ONE"}, {"i", "GL_ZERO"}},
  {"glBlendFuncSeparate", {"i", "GL_ONE"}, {"i", "GL_ZERO"}, {"i", "GL_ONE"}, {"i", "GL_ZERO"}},
  {"glCallList", {"i", "1"}},
  {"glClear", {"i", "GL_COLOR_BUFFER_BIT"}},
  {"glClearColor", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}},
  {"glClearDepth", {"f", "1.0"}},
  {"glClearStencil", {"i", "0"}},
  {"glColorMaterial", {"i", "GL_FRONT"}, {"i", "GL_DIFFUSE"}},
  {"glCullFace", {"i", "GL_BACK"}},
  {"glDeleteLists", {"i", "1"}, {"i", "1"}},
  {"glDepthFunc", {"i", "GL_LESS"}},
  {"glDepthRange", {"f", "0.0"}, {"f", "1.0"}},
  {"glDisable", {"i", "GL_BLEND"}},
  {"glEnable", {"i", "GL_BLEND"}},
  {"glFrontFace", {"i", "GL_CCW"}},
  {"glFrustum", {"f", "-1.0"}, {"f", "1.0"}, {"f", "-1.0"}, {"f", "1.0"}, {"f", "1.0"}, {"f", "10.0"}},
  {"glGenLists", {"i", "1"}},
  {"glGetBooleanv", {"i", "GL_BLEND"}},
  {"glGetDoublev", {"i", "GL_BLEND"}},
  {"glGetFloatv", {"i", "GL_BLEND"}},
  {"glGetIntegerv", {"i", "GL_BLEND"}},
  {"glGetLightfv", {"i", "GL_LIGHT0"}, {"i", "GL_DIFFUSE"}},
  {"glGetMaterialfv", {"i", "GL_FRONT"}, {"i", "GL_DIFFUSE"}},
  {"glGetString", {"i", "GL_VENDOR"}},
  {"glHint", {"i", "GL_PERSPECTIVE_CORRECTION_HINT"}, {"i", "GL_NICEST"}},
  {"glIsEnabled", {"i", "GL_BLEND"}},
  {"glIsList", {"i", "1"}},
  {"glLightModelfv", {"i", "GL_LIGHT_MODEL_AMBIENT"}, {"t", "{0.0, 0.0, 0.0, 1.0}"}},
  {"glLightModeli", {"i", "GL_LIGHT_MODEL_TWO_SIDE"}, {"i", "0"}},
  {"glLightf", {"i", "GL_LIGHT0"}, {"i", "GL_SPOT_EXPONENT"}, {"f", "1.0"}},
  {"glLightfv", {"i", "GL_LIGHT0"}, {"i", "GL_DIFFUSE"}, {"t", "{1.0, 1.0, 1.0, 1.0}"}},
  {"glLineWidth", {"f", "1.0"}},
  {"glLoadMatrixd", {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}},
  {"glLoadMatrixf", {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}},
  {"glLogicOp", {"i", "GL_COPY"}},
  {"glMaterialf", {"i", "GL_FRONT"}, {"i", "GL_SHININESS"}, {"f", "1.0"}},
  {"glMaterialfv", {"i", "GL_FRONT"}, {"i", "GL_DIFFUSE"}, {"t", "{1.0, 1.0, 1.0, 1.0}"}},
  {"glMatrixMode", {"i", "GL_MODELVIEW"}},
  {"glMultMatrixd", {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}},
  {"glMultMatrixf", {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}},
  {"glNewList", {"i", "1"}, {"i", "GL_COMPILE"}},
  {"glOrtho", {"f", "-1.0"}, {"f", "1.0"}, {"f", "-1.0"}, {"f", "1.0"}, {"f", "-1.0"}, {"f", "1.0"}},
  {"glPointSize", {"f", "1.0"}},
  {"glPolygonMode", {"i", "GL_FRONT_AND_BACK"}, {"i", "GL_FILL"}},
  {"glPolygonOffset", {"f", "1.0"}, {"f", "1.0"}},
  {"glPushAttrib", {"i", "GL_COLOR_BUFFER_BIT"}},
  {"glRectf", {"f", "-1.0"}, {"f", "-1.0"}, {"f", "1.0"}, {"f", "1.0"}},
  {"glRectd", {"f", "-1.0"}, {"f", "-1.0"}, {"f", "1.0"}, {"f", "1.0"}},
  {"glRecti", {"i", "-1"}, {"i", "-1"}, {"i", "1"}, {"i", "1"}},
  {"glRects", {"i", "-1"}, {"i", "-1"}, {"i", "1"}, {"i", "1"}},
  {"glRectfv", {"t", "{-1.0, -1.0}"}, {"t", "{1.0, 1.0}"}},
  {"glRectdv", {"t", "{-1.0, -1.0}"}, {"t", "{1.0, 1.0}"}},
  {"glRectiv", {"t", "{-1, -1}"}, {"t", "{1, 1}"}},
  {"glRectsv", {"t", "{-1, -1}"}, {"t", "{1, 1}"}},
  {"glRotated", {"f", "30.0"}, {"f", "0.0"}, {"f", "1.0"}, {"f", "0.0"}},
  {"glRotatef", {"f", "30.0"}, {"f", "0.0"}, {"f", "1.0"}, {"f", "0.0"}},
  {"glScaled", {"f", "1.0"}, {"f", "1.0"}, {"f", "1.0"}},
  {"glScalef", {"f", "1.0"}, {"f", "1.0"}, {"f", "1.0"}},
  {"glScissor", {"i", "0"}, {"i", "0"}, {"i", "1"}, {"i", "1"}},
  {"glShadeModel", {"i", "GL_SMOOTH"}},
  {"glStencilFunc", {"i", "GL_ALWAYS"}, {"i", "0"}, {"i", "255"}},
  {"glStencilMask", {"i", "255"}},
  {"glStencilOp", {"i", "GL_KEEP"}, {"i", "GL_KEEP"}, {"i", "GL_KEEP"}},
  {"glTranslated", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}},
  {"glTranslatef", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}},
  {"glViewport", {"i", "0"}, {"i", "0"}, {"i", "16"}, {"i", "16"}},
  {"gluLookAt", {"f", "0.0"}, {"f", "2.0"}, {"f", "5.0"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"},
                {"f", "0.0"}, {"f", "1.0"}, {"f", "0.0"}},
  {"gluOrtho2D", {"f", "-1.0"}, {"f", "1.0"}, {"f", "-1.0"}, {"f", "1.0"}},
  {"gluPerspective", {"f", "45.0"}, {"f", "1.0"}, {"f", "0.1"}, {"f", "10.0"}},
  {"gluErrorString", {"i", "GLU_INVALID_ENUM"}},
  {"glMap1f", {"i", "GL_MAP1_VERTEX_3"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "3"}, {"i", "2"}, {"t", "{0.0, 0, 0, 1, 1, 1}"}},
  {"glMap1d", {"i", "GL_MAP1_VERTEX_3"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "3"}, {"i", "2"}, {"t", "{0.0, 0, 0, 1, 1, 1}"}},
  {"glMap2f", {"i", "GL_MAP2_VERTEX_3"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "3"}, {"i", "2"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "6"}, {"i", "2"},
             {"t", "{0.0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3}"}},
  {"glMap2d", {"i", "GL_MAP2_VERTEX_3"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "3"}, {"i", "2"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "6"}, {"i", "2"},
             {"t", "{0.0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3}"}},
  {"glMapGrid1f", {"i", "4"}, {"f", "0.0"}, {"f", "1.0"}},
  {"glMapGrid1d", {"i", "4"}, {"f", "0.0"}, {"f", "1.0"}},
  {"glMapGrid2f", {"i", "4"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "4"}, {"f", "0.0"}, {"f", "1.0"}},
  {"glMapGrid2d", {"i", "4"}, {"f", "0.0"}, {"f", "1.0"}, {"i", "4"}, {"f", "0.0"}, {"f", "1.0"}},
  {"glEvalCoord1f", {"f", "0.5"}},
  {"glEvalCoord1d", {"f", "0.5"}},
  {"glEvalCoord2f", {"f", "0.5"}, {"f", "0.5"}},
  {"glEvalCoord2d", {"f", "0.5"}, {"f", "0.5"}},
  {"glEvalCoord1fv", {"t", "{0.5, 0}"}},
  {"glEvalCoord1dv", {"t", "{0.5, 0}"}},
  {"glEvalCoord2fv", {"t", "{0.5, 0.5}"}},
  {"glEvalCoord2dv", {"t", "{0.5, 0.5}"}},
  {"glEvalPoint1", {"i", "1"}},
  {"glEvalPoint2", {"i", "1"}, {"i", "1"}},
  {"glEvalMesh1", {"i", "GL_LINE"}, {"i", "0"}, {"i", "4"}},
  {"glEvalMesh2", {"i", "GL_FILL"}, {"i", "0"}, {"i", "4"}, {"i", "0"}, {"i", "4"}},
  {"glGetMapfv", {"i", "GL_MAP1_VERTEX_3"}, {"i", "GL_ORDER"}},
  {"glGetMapdv", {"i", "GL_MAP1_VERTEX_3"}, {"i", "GL_ORDER"}},
  {"glGetMapiv", {"i", "GL_MAP1_VERTEX_3"}, {"i", "GL_ORDER"}},
  {"gluNurbsCallback", {"x", "gluNewNurbsRenderer()"}, {"i", "GLU_NURBS_ERROR"}, {"x", "nil"}},
  {"gluNurbsProperty", {"x", "gluNewNurbsRenderer()"}, {"i", "GLU_SAMPLING_TOLERANCE"}, {"f", "25.0"}},
  {"gluGetNurbsProperty", {"x", "gluNewNurbsRenderer()"}, {"i", "GLU_SAMPLING_TOLERANCE"}},
  {"gluLoadSamplingMatrices", {"x", "gluNewNurbsRenderer()"}, {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}, {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}, {"t", "{0.0, 0, 16, 16}"}},
  {"gluNurbsCurve", {"x", "gluNewNurbsRenderer()"}, {"i", "8"}, {"t", "{0.0, 0, 0, 0, 1, 1, 1, 1}"}, {"i", "3"},
                    {"t", "{0.0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}"}, {"i", "4"}, {"i", "GL_MAP1_VERTEX_3"}},
  {"gluNurbsSurface", {"x", "gluNewNurbsRenderer()"}, {"i", "8"}, {"t", "{0.0, 0, 0, 0, 1, 1, 1, 1}"}, {"i", "8"}, {"t", "{0.0, 0, 0, 0, 1, 1, 1, 1}"}, {"i", "12"}, {"i", "3"},
                      {"t", "{0.0" .. string.rep(", 0", 47) .. "}"}, {"i", "4"}, {"i", "4"}, {"i", "GL_MAP2_VERTEX_3"}},
  {"gluPwlCurve", {"x", "gluNewNurbsRenderer()"}, {"i", "2"}, {"t", "{0.0, 0, 1, 1}"}, {"i", "2"}, {"i", "GLU_MAP1_TRIM_2"}},
  {"gluTessCallback", {"x", "gluNewTess()"}, {"i", "GLU_TESS_BEGIN"}, {"x", "nil"}},
  {"gluTessProperty", {"x", "gluNewTess()"}, {"i", "GLU_TESS_TOLERANCE"}, {"f", "0.0"}},
  {"gluGetTessProperty", {"x", "gluNewTess()"}, {"i", "GLU_TESS_TOLERANCE"}},
  {"gluTessNormal", {"x", "gluNewTess()"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "1.0"}},
  {"gluTessVertex", {"x", "gluNewTess()"}, {"t", "{0.0, 0, 0}"}, {"x", "nil"}},
  {"gluNextContour", {"x", "gluNewTess()"}, {"i", "GLU_CW"}},
  {"glSelectBuffer", {"i", "8"}},
  {"glFeedbackBuffer", {"i", "8"}, {"i", "GL_2D"}},
  {"glRenderMode", {"i", "GL_RENDER"}},
  {"glPushName", {"i", "1"}},
  {"glLoadName", {"i", "1"}},
  {"glPassThrough", {"f", "1.0"}},
  {"gluPickMatrix", {"f", "8.0"}, {"f", "8.0"}, {"f", "2.0"}, {"f", "2.0"}, {"t", "{0.0, 0, 16, 16}"}},
  {"gluProject", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}, {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}, {"t", "{0.0, 0, 16, 16}"}},
  {"gluUnProject", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}, {"t", "{1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}"}, {"t", "{0.0, 0, 16, 16}"}},
  {"gluGetString", {"i", "GLU_VERSION"}},
  {"gluQuadricDrawStyle", {"x", "gluNewQuadric()"}, {"i", "GLU_FILL"}},
  {"gluQuadricNormals", {"x", "gluNewQuadric()"}, {"i", "GLU_SMOOTH"}},
  {"gluQuadricOrientation", {"x", "gluNewQuadric()"}, {"i", "GLU_OUTSIDE"}},
  {"gluSphere", {"x", "gluNewQuadric()"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"gluCylinder", {"x", "gluNewQuadric()"}, {"f", "1.0"}, {"f", "1.0"}, {"f", "1.0"}, {"i", "8"}, {"i", "2"}},
  {"gluDisk", {"x", "gluNewQuadric()"}, {"f", "0.5"}, {"f", "1.0"}, {"i", "8"}, {"i", "2"}},
  {"gluPartialDisk", {"x", "gluNewQuadric()"}, {"f", "0.5"}, {"f", "1.0"}, {"i", "8"}, {"i", "2"}, {"f", "0.0"},
                     {"f", "90.0"}},
  {"glutGet", {"i", "GLUT_ELAPSED_TIME"}},
  {"glutSolidCone", {"f", "1.0"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutSolidCube", {"f", "1.0"}},
  {"glutSolidSphere", {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutSolidTeapot", {"f", "1.0"}},
  {"glutSolidTorus", {"f", "0.5"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutWireCone", {"f", "1.0"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutWireCube", {"f", "1.0"}},
  {"glutWireSphere", {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutWireTeapot", {"f", "1.0"}},
  {"glutWireTorus", {"f", "0.5"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutSolidCylinder", {"f", "1.0"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutWireCylinder", {"f", "1.0"}, {"f", "1.0"}, {"i", "8"}, {"i", "8"}},
  {"glutSolidTeacup", {"f", "1.0"}},
  {"glutWireTeacup", {"f", "1.0"}},
  {"glutSolidTeaspoon", {"f", "1.0"}},
  {"glutWireTeaspoon", {"f", "1.0"}},
  {"glutSolidSierpinskiSponge", {"i", "1"}, {"t", "{0.0, 0.0, 0.0}"}, {"f", "1.0"}},
  {"glutWireSierpinskiSponge", {"i", "1"}, {"t", "{0.0, 0.0, 0.0}"}, {"f", "1.0"}},
  -- Top level only: they ask for the window before it exists.
  {"glutInitDisplayMode", {"i", "GLUT_RGBA"}, top = true},
  {"glutInitWindowSize", {"i", "16"}, {"i", "16"}, top = true},
  {"glutInitWindowPosition", {"i", "0"}, {"i", "0"}, top = true},
  -- "x": an argument that is not a number, left as it is.
  {"glutTimerFunc", {"i", "10"}, {"x", "function() end"}, {"i", "0"}},
  {"glutAddMenuEntry", {"x", "'entry'"}, {"i", "1"}},
  {"glutSetMenu", {"i", "1"}},
  {"glutAttachMenu", {"i", "GLUT_RIGHT_BUTTON"}},
  {"glutDetachMenu", {"i", "GLUT_RIGHT_BUTTON"}},
}

-- The image calls. "x" marks the pixel data (a table or string, whose
-- elements tests/images_spec.lua poisons) and one-element tables.
for _, e in ipairs{
  {"glPixelStorei", {"i", "GL_UNPACK_ALIGNMENT"}, {"i", "1"}},
  {"glPixelStoref", {"i", "GL_UNPACK_ALIGNMENT"}, {"f", "1.0"}},
  {"glPixelTransferi", {"i", "GL_INDEX_SHIFT"}, {"i", "0"}},
  {"glPixelTransferf", {"i", "GL_RED_SCALE"}, {"f", "1.0"}},
  {"glPixelZoom", {"f", "1.0"}, {"f", "1.0"}},
  {"glPixelMapfv", {"i", "GL_PIXEL_MAP_R_TO_R"}, {"i", "2"}, {"t", "{0.0, 1.0}"}},
  {"glPixelMapuiv", {"i", "GL_PIXEL_MAP_R_TO_R"}, {"i", "2"}, {"t", "{0, 1}"}},
  {"glPixelMapusv", {"i", "GL_PIXEL_MAP_R_TO_R"}, {"i", "2"}, {"t", "{0, 1}"}},
  {"glGetPixelMapfv", {"i", "GL_PIXEL_MAP_R_TO_R"}},
  {"glGetPixelMapuiv", {"i", "GL_PIXEL_MAP_R_TO_R"}},
  {"glGetPixelMapusv", {"i", "GL_PIXEL_MAP_R_TO_R"}},
  {"glDrawPixels", {"i", "1"}, {"i", "1"}, {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glReadPixels", {"i", "0"}, {"i", "0"}, {"i", "1"}, {"i", "1"}, {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}},
  {"glCopyPixels", {"i", "0"}, {"i", "0"}, {"i", "1"}, {"i", "1"}, {"i", "GL_COLOR"}},
  {"glBitmap", {"i", "0"}, {"i", "0"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"x", "nil"}},
  {"glTexImage1D", {"i", "GL_TEXTURE_1D"}, {"i", "0"}, {"i", "GL_RGBA"}, {"i", "1"}, {"i", "0"}, {"i", "GL_RGBA"},
   {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glTexImage2D", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "GL_RGBA"}, {"i", "1"}, {"i", "1"}, {"i", "0"},
   {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glTexImage3D", {"i", "GL_TEXTURE_3D"}, {"i", "0"}, {"i", "GL_RGBA"}, {"i", "1"}, {"i", "1"}, {"i", "1"},
   {"i", "0"}, {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glTexSubImage1D", {"i", "GL_TEXTURE_1D"}, {"i", "0"}, {"i", "0"}, {"i", "1"}, {"i", "GL_RGBA"},
   {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glTexSubImage2D", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "1"}, {"i", "1"},
   {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glTexSubImage3D", {"i", "GL_TEXTURE_3D"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "1"},
   {"i", "1"}, {"i", "1"}, {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"glCopyTexImage1D", {"i", "GL_TEXTURE_1D"}, {"i", "0"}, {"i", "GL_RGBA"}, {"i", "0"}, {"i", "0"}, {"i", "1"},
   {"i", "0"}},
  {"glCopyTexImage2D", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "GL_RGBA"}, {"i", "0"}, {"i", "0"}, {"i", "1"},
   {"i", "1"}, {"i", "0"}},
  {"glCopyTexSubImage1D", {"i", "GL_TEXTURE_1D"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "1"}},
  {"glCopyTexSubImage2D", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "0"},
   {"i", "1"}, {"i", "1"}},
  {"glCopyTexSubImage3D", {"i", "GL_TEXTURE_3D"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "0"},
   {"i", "0"}, {"i", "1"}, {"i", "1"}},
  {"glGetTexImage", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "GL_RGBA"}, {"i", "GL_UNSIGNED_BYTE"}},
  {"glGenTextures", {"i", "1"}},
  {"glDeleteTextures", {"i", "2"}, {"t", "{1, 2}"}},
  {"glBindTexture", {"i", "GL_TEXTURE_2D"}, {"i", "0"}},
  {"glIsTexture", {"i", "1"}},
  {"glPrioritizeTextures", {"i", "2"}, {"t", "{1, 2}"}, {"t", "{0.5, 0.5}"}},
  {"glAreTexturesResident", {"i", "2"}, {"t", "{1, 2}"}},
  {"glGetTexLevelParameteriv", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "GL_TEXTURE_WIDTH"}},
  {"glGetTexLevelParameterfv", {"i", "GL_TEXTURE_2D"}, {"i", "0"}, {"i", "GL_TEXTURE_WIDTH"}},
  {"glActiveTexture", {"i", "GL_TEXTURE0"}},
  {"glClientActiveTexture", {"i", "GL_TEXTURE0"}},
  {"glutBitmapCharacter", {"x", "GLUT_BITMAP_8_BY_13"}, {"i", "65"}},
  {"glutBitmapWidth", {"x", "GLUT_BITMAP_8_BY_13"}, {"i", "65"}},
  {"glutStrokeCharacter", {"x", "GLUT_STROKE_ROMAN"}, {"i", "65"}},
  {"glutStrokeWidth", {"x", "GLUT_STROKE_ROMAN"}, {"i", "65"}},
  {"glutStrokeWidthf", {"x", "GLUT_STROKE_ROMAN"}, {"i", "65"}},
  {"glListBase", {"i", "0"}},
  {"glCallLists", {"i", "2"}, {"i", "GL_INT"}, {"t", "{1, 2}"}},
  {"gluBuild2DMipmaps", {"i", "GL_TEXTURE_2D"}, {"i", "GL_RGBA"}, {"i", "1"}, {"i", "1"}, {"i", "GL_RGBA"},
   {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"gluBuild1DMipmaps", {"i", "GL_TEXTURE_1D"}, {"i", "GL_RGBA"}, {"i", "1"}, {"i", "GL_RGBA"},
   {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"}},
  {"gluScaleImage", {"i", "GL_RGBA"}, {"i", "1"}, {"i", "1"}, {"i", "GL_UNSIGNED_BYTE"}, {"x", "'abcd'"},
   {"i", "2"}, {"i", "2"}, {"i", "GL_UNSIGNED_BYTE"}},
} do NUMERIC[#NUMERIC + 1] = e end
for _, p in ipairs{{"TexParameter", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST", "GL_TEXTURE_BORDER_COLOR", "if"},
                   {"TexEnv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_MODULATE", "GL_TEXTURE_ENV_COLOR", "if"},
                   {"TexGen", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR", "GL_OBJECT_PLANE", "ifd"}} do
  for t in p[6]:gmatch(".") do
    local scalar = t == "i" and {"i", p[4]} or {"f", "1.0"}
    NUMERIC[#NUMERIC + 1] = {"gl" .. p[1] .. t, {"i", p[2]}, {"i", p[3]}, scalar}
    NUMERIC[#NUMERIC + 1] = {"gl" .. p[1] .. t .. "v", {"i", p[2]}, {"i", p[5]}, {"t", "{0.0, 0.0, 0.0, 0.0}"}}
    NUMERIC[#NUMERIC + 1] = {"glGet" .. p[1] .. t .. "v", {"i", p[2]}, {"i", p[3]}}
  end
end
-- The per-vertex families (bindings/gl_vertex.c), every count and type.
for _, f in ipairs{{"Vertex", {2, 3, 4}, "sifd"}, {"Color", {3, 4}, "bsifd", {"ub", "us", "ui"}},
                   {"Normal", {3}, "bsifd"}, {"TexCoord", {1, 2, 3, 4}, "sifd"}} do
  local types = {}
  for t in f[3]:gmatch(".") do types[#types + 1] = t end
  for _, t in ipairs(f[4] or {}) do types[#types + 1] = t end
  for _, n in ipairs(f[2]) do
    for _, t in ipairs(types) do
      local kind = (t == "f" or t == "d") and "f" or "i"
      local name = ("gl%s%d%s"):format(f[1], n, t)
      local args, values = {name}, {}
      for i = 1, n do
        args[#args + 1] = {kind, kind == "i" and "1" or "0.5"}
        values[i] = kind == "i" and "1" or "0.5"
      end
      NUMERIC[#NUMERIC + 1] = args
      NUMERIC[#NUMERIC + 1] = {name .. "v", {n > 1 and "t" or "x", "{" .. table.concat(values, ", ") .. "}"}}
    end
  end
end
for _, t in ipairs{"f", "d"} do
  NUMERIC[#NUMERIC + 1] = {"glFogCoord" .. t, {"f", "1.0"}}
  NUMERIC[#NUMERIC + 1] = {"glFogCoord" .. t .. "v", {"x", "{1.0}"}}
end
for _, e in ipairs{
  {"glClipPlane", {"i", "GL_CLIP_PLANE0"}, {"t", "{0.0, 0.0, 0.0, 0.0}"}},
  {"glGetClipPlane", {"i", "GL_CLIP_PLANE0"}},
  {"glFogf", {"i", "GL_FOG_DENSITY"}, {"f", "1.0"}},
  {"glFogi", {"i", "GL_FOG_MODE"}, {"i", "GL_LINEAR"}},
  {"glFogfv", {"i", "GL_FOG_COLOR"}, {"t", "{0.0, 0.0, 0.0, 0.0}"}},
  {"glFogiv", {"i", "GL_FOG_COLOR"}, {"t", "{0, 0, 0, 0}"}},
  {"glLineStipple", {"i", "1"}, {"i", "1"}},
  {"glPolygonStipple", {"x", "string.rep('a', 128)"}},
  {"glPointParameterf", {"i", "GL_POINT_SIZE_MIN"}, {"f", "1.0"}},
  {"glPointParameteri", {"i", "GL_POINT_SIZE_MIN"}, {"i", "1"}},
  {"glPointParameterfv", {"i", "GL_POINT_DISTANCE_ATTENUATION"}, {"t", "{1.0, 0.0, 0.0}"}},
  {"glPointParameteriv", {"i", "GL_POINT_DISTANCE_ATTENUATION"}, {"t", "{1, 0, 0}"}},
  {"glSampleCoverage", {"f", "1.0"}, {"x", "GL_FALSE"}},
  {"glAccum", {"i", "GL_LOAD"}, {"f", "1.0"}},
  {"glClearAccum", {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}, {"f", "0.0"}},
  {"glEnableClientState", {"i", "GL_VERTEX_ARRAY"}},
  {"glDisableClientState", {"i", "GL_VERTEX_ARRAY"}},
  {"glPushClientAttrib", {"i", "GL_CLIENT_VERTEX_ARRAY_BIT"}},
  {"glVertexPointer", {"i", "2"}, {"i", "GL_FLOAT"}, {"i", "0"}, {"x", "{}"}},
  {"glColorPointer", {"i", "3"}, {"i", "GL_FLOAT"}, {"i", "0"}, {"x", "{}"}},
  {"glTexCoordPointer", {"i", "2"}, {"i", "GL_FLOAT"}, {"i", "0"}, {"x", "{}"}},
  {"glNormalPointer", {"i", "GL_FLOAT"}, {"i", "0"}, {"x", "{}"}},
  {"glIndexPointer", {"i", "GL_FLOAT"}, {"i", "0"}, {"x", "{}"}},
  {"glEdgeFlagPointer", {"i", "0"}, {"x", "{}"}},
  {"glInterleavedArrays", {"i", "GL_V2F"}, {"i", "0"}, {"x", "{}"}},
  {"glDrawArrays", {"i", "GL_POINTS"}, {"i", "0"}, {"i", "0"}},
  {"glMultiDrawArrays", {"i", "GL_POINTS"}, {"x", "{0}"}, {"x", "{0}"}},
  {"glDrawElements", {"i", "GL_POINTS"}, {"i", "0"}, {"i", "GL_UNSIGNED_INT"}, {"x", "{}"}},
  {"glDrawRangeElements", {"i", "GL_POINTS"}, {"i", "0"}, {"i", "0"}, {"i", "0"}, {"i", "GL_UNSIGNED_INT"}, {"x", "{}"}},
} do NUMERIC[#NUMERIC + 1] = e end
for _, f in ipairs{{"glRasterPos%d%s", {2, 3, 4}}, {"glWindowPos%d%s", {2, 3}}, {"glMultiTexCoord%d%s", {1, 2, 3, 4}}} do
  for _, n in ipairs(f[2]) do
    for t in ("sifd"):gmatch(".") do
      local kind = (t == "s" or t == "i") and "i" or "f"
      local args, vec = {f[1]:format(n, t)}, {f[1]:format(n, t) .. "v"}
      if f[1]:match("Multi") then
        args[#args + 1] = {"i", "GL_TEXTURE0"}
        vec[#vec + 1] = {"i", "GL_TEXTURE0"}
      end
      local values = {}
      for i = 1, n do
        args[#args + 1] = {kind, kind == "i" and "1" or "1.0"}
        values[i] = kind == "i" and "1" or "1.0"
      end
      vec[#vec + 1] = {n > 1 and "t" or "x", "{" .. table.concat(values, ", ") .. "}"}
      NUMERIC[#NUMERIC + 1] = args
      NUMERIC[#NUMERIC + 1] = vec
    end
  end
end

-- The bindings that take no number: nothing to poison.
local NOT_NUMERIC = {
  glEnd = true, glEndList = true, glFinish = true, glFlush = true, glGetError = true, glLoadIdentity = true,
  glPopAttrib = true, glPopMatrix = true, glPushMatrix = true, glutPostRedisplay = true, glutSwapBuffers = true,
  glutInit = true, glutCreateWindow = true, glutMainLoop = true, glutDisplayFunc = true, glutReshapeFunc = true,
  glutKeyboardFunc = true, glutSpecialFunc = true, glutMouseFunc = true, glutMotionFunc = true,
  glutPassiveMotionFunc = true, glutIdleFunc = true, glutVisibilityFunc = true, glutEntryFunc = true,
  glutCreateMenu = true, glutGetMenu = true, glutGetModifiers = true,
  glColorMask = "booleans", glDepthMask = "a boolean",
  glutSolidTetrahedron = true, glutWireTetrahedron = true, glutSolidOctahedron = true, glutWireOctahedron = true,
  glutSolidDodecahedron = true, glutWireDodecahedron = true, glutSolidIcosahedron = true, glutWireIcosahedron = true,
  glutSolidRhombicDodecahedron = true, glutWireRhombicDodecahedron = true,
  gluNewQuadric = true, gluDeleteQuadric = true, gluQuadricTexture = "a boolean",
  glEdgeFlag = "a boolean", glEdgeFlagv = "a table of a boolean", glGetPolygonStipple = true,
  glInitNames = true, glPopName = true, glPopClientAttrib = true,
  glArrayElement = "an index, only between glBegin and glEnd",
  -- A font and a string: no number.
  glutBitmapString = true, glutBitmapLength = true, glutBitmapHeight = true, glutStrokeString = true,
  glutStrokeLength = true, glutStrokeLengthf = true, glutStrokeHeight = true,
  gluNewTess = true, gluDeleteTess = true, gluTessBeginPolygon = true, gluTessBeginContour = true,
  gluTessEndContour = true, gluTessEndPolygon = true, gluBeginPolygon = true, gluEndPolygon = true,
  gluNewNurbsRenderer = true, gluDeleteNurbsRenderer = true, gluBeginSurface = true, gluEndSurface = true,
  gluBeginCurve = true, gluEndCurve = true, gluBeginTrim = true, gluEndTrim = true,
}

local POISONS = {{"0/0", "NaN"}, {"1/0", "infinite"}, {"-1/0", "infinite"}}

local function reason(kind, poison)
  if kind == "i" then return "number has no integer representation" end
  if kind == "t" then return ("element 1 is %s; pass finite numbers"):format(poison) end
  return ("number is %s; pass a finite number"):format(poison)
end

-- One scene calls every poisoned call on a line of its own, in pcall, and
-- prints only the messages that differ from the expected one.
local function nan_scene()
  local top, body, expected = {}, {}, {}
  local header = 3  -- lines before the first case line of each block
  local lines = {
    "local function check(i, f) local ok, msg = pcall(f) if msg ~= EXPECTED[i] then print(i, msg) end end",
    "EXPECTED = {}",
    "CASES = {}",
  }
  local n = 0
  local case_lines = {}
  for _, entry in ipairs(NUMERIC) do
    for k = 1, #entry - 0 do
      local param = entry[k + 1]
      if not param then break end
      for _, p in ipairs(param[1] == "x" and {} or POISONS) do
        local args = {}
        for j = 2, #entry do
          local a = entry[j]
          local v = a[2]
          if j == k + 1 then
            v = a[1] == "t" and ("{" .. p[1] .. ", " .. a[2]:match("^{[^,]*,%s*(.*)$")) or p[1]
          end
          args[#args + 1] = v
        end
        n = n + 1
        case_lines[#case_lines + 1] = {entry = entry, k = k, poison = p[2], top = entry.top,
          text = ("CASES[%d] = function() return %s(%s) end"):format(n, entry[1], table.concat(args, ", "))}
      end
    end
  end
  -- Case functions are defined at the top, one a line; their line is the
  -- one in each message. Then the top-level ones run, then display runs
  -- the rest.
  for i, c in ipairs(case_lines) do
    local line = header + i
    c.line = line
    lines[#lines + 1] = c.text
    expected[i] = ("nan.lua:%d: bad argument #%d to '%s' (%s)"):format(line, c.k, c.entry[1], reason(c.entry[c.k + 1][1], c.poison))
  end
  for i, e in ipairs(expected) do lines[#lines + 1] = ("EXPECTED[%d] = %q"):format(i, e) end
  lines[#lines + 1] = "local checked = 0"
  for i, c in ipairs(case_lines) do
    if c.top then lines[#lines + 1] = ("check(%d, CASES[%d]) checked = checked + 1"):format(i, i) end
    top[#top + 1] = c.top and i or nil
  end
  lines[#lines + 1] = "function display()"
  for i, c in ipairs(case_lines) do
    if not c.top then body[#body + 1] = i end
  end
  lines[#lines + 1] = ("  for _, i in ipairs{%s} do check(i, CASES[i]) checked = checked + 1 end"):format(table.concat(body, ", "))
  lines[#lines + 1] = "  print('checked', checked)"
  lines[#lines + 1] = "end"
  return table.concat(lines, "\n") .. "\n", #case_lines
end

describe("NaN and infinities", function()
  it("are refused by every numeric argument of every binding, with an error naming the argument", function()
    local source, n = nan_scene()
    local frame, err, extras = gs.render("nan.lua", {source = source, size = 8})
    assert(frame, err and err.message)
    assert(n > 400, "cases: " .. n)
    assert.equal("checked\t" .. n .. "\n", extras.output)
  end)

  it("covers every binding: each one is in the table above or takes no number", function()
    local frame, err, extras = render([[
function display()
  local names = {}
  for k, v in pairs(_G) do
    if type(v) == "function" and k:match("^glu?t?%u") then names[#names + 1] = k end
  end
  table.sort(names)
  print(table.concat(names, " "))
end
]])
    assert(frame, err and err.message)
    local listed = {}
    for _, e in ipairs(NUMERIC) do listed[e[1]] = true end
    local missing = {}
    for name in extras.output:gmatch("%S+") do
      if not listed[name] and not NOT_NUMERIC[name] then missing[#missing + 1] = name end
    end
    assert(#missing == 0, "bindings the NaN test doesn't cover: " .. table.concat(missing, ", "))
  end)

  it("in camera{} name the field", function()
    local cases = {
      {"camera{eye = {0, 0/0, 5}}", "camera: eye, target and up must be finite numbers"},
      {"camera{fovy = 1/0}", "camera: fovy, aspect, near and far must be finite numbers"},
      {"camera{near = 0/0}", "camera: fovy, aspect, near and far must be finite numbers"},
    }
    for _, c in ipairs(cases) do
      local err = must_fail(c[1] .. "\nfunction display() end\n")
      assert.equal("extreme.lua:1: " .. c[2], err.message)
    end
  end)

  it("given to a boolean parameter count as C counts them: non-zero, so GL_TRUE", function()
    local frame, extras = must_render([[
function display()
  glColorMask(0/0, 1/0, -1/0, 0)
  local m = glGetBooleanv(GL_COLOR_WRITEMASK)
  print(m[1], m[2], m[3], m[4])
  glColorMask(true, true, true, true)
end
]])
    assert.equal("true\ttrue\ttrue\tfalse\n", extras.output)
    assert(frame)
  end)
end)

-- }======

describe("sizes", function()
  local function render_cli(...)
    local png = temp.path("out.png")
    local status, out = run{EXE, "render", shell_quote(SOLUTION), "-o", shell_quote(png), ...}
    local frame = status == 0 and gs.load_png(png) or nil
    os.remove(png)
    return status, out, frame
  end

  it("1x1 renders one pixel", function()
    local status, out, frame = render_cli("--size", "1x1")
    assert.equal(0, status, out)
    assert.same({1, 1}, {frame.width, frame.height})
  end)

  it("16384 wide, the largest OSMesa allows, renders (16384x16)", function()
    local status, out, frame = render_cli("--size", "16384x16")
    assert.equal(0, status, out)
    assert.same({16384, 16}, {frame.width, frame.height})
  end)

  for _, case in ipairs{
    {"16385x16", "glsandbox --size: 16385x16 is outside 1x1..16384x16384\n"},
    {"16x16385", "glsandbox --size: 16x16385 is outside 1x1..16384x16384\n"},
    {"0", "glsandbox --size: 0x0 is outside 1x1..16384x16384\n"},
    {"0x5", "glsandbox --size: 0x5 is outside 1x1..16384x16384\n"},
    {"-5x5", "glsandbox --size: -5x5 is outside 1x1..16384x16384\n"},
    {"--size=-5", "glsandbox --size: -5x-5 is outside 1x1..16384x16384\n"},
    {"big", "glsandbox --size: expected WIDTHxHEIGHT such as 512x512, got 'big'\n"},
  } do
    it("refuses --size " .. case[1] .. " with exit status 2", function()
      local args = case[1]:match("^%-%-") and {case[1]} or {"--size", case[1]}
      local status, out = render_cli(table.unpack(args))
      assert.equal(2, status)
      assert.equal(case[2], out)
    end)
  end

  it("refuses a supersampled size past the limit with exit status 2", function()
    local status, out = render_cli("--size", "16384x16", "--supersample", "2")
    assert.equal(2, status)
    assert.equal(SOLUTION .. ": 16384x16 supersampled is larger than the " .. gs.backend() ..
                 " backend's limit of 16384\n", out)
  end)

  it("refuses glutInitWindowSize past the limit at the script's line", function()
    local err = must_fail("glutInitWindowSize(16385, 16)\nfunction display() end\n", {size = false})
    assert.equal("extreme.lua:1: bad argument #1 to 'glutInitWindowSize' (16385 is out of range [1, 16384])", err.message)
    err = must_fail("glutInitWindowSize(16, 0)\nfunction display() end\n", {size = false})
    assert.equal("extreme.lua:1: bad argument #2 to 'glutInitWindowSize' (0 is out of range [1, 16384])", err.message)
  end)

  it("refuses gs.render{size} outside 1..16384 before rendering", function()
    for _, size in ipairs{0, -1, 16385} do
      local ok, msg = pcall(gs.render, SOLUTION, {size = size})
      assert.is_false(ok)
      assert.equal(("render: size %dx%d is outside 1x1..16384x16384"):format(size, size), msg)
    end
  end)
end)

describe("matrix stacks", function()
  for _, mode in ipairs{"MODELVIEW", "PROJECTION", "TEXTURE"} do
    it("GL_" .. mode .. ": pushed to GL_MAX_" .. mode .. "_STACK_DEPTH and popped back; one more push or pop is an error naming the stack", function()
      local fill = ([[
function display()
  glMatrixMode(GL_%s)
  local max = glGetIntegerv(GL_MAX_%s_STACK_DEPTH)
  for i = 2, max do glPushMatrix() end
  print(max, glGetIntegerv(GL_%s_STACK_DEPTH))
  %s
  for i = 2, max do glPopMatrix() end
  print(glGetIntegerv(GL_%s_STACK_DEPTH))
  glMatrixMode(GL_MODELVIEW)
end
]])
      local max = mode == "TEXTURE" and 10 or 32
      local frame, extras = must_render(fill:format(mode, mode, mode, "", mode))
      assert.equal(("%d\t%d\n1\n"):format(max, max), extras.output)
      local err = must_fail(fill:format(mode, mode, mode, "glPushMatrix()", mode))
      assert.equal(("extreme.lua:6: glPushMatrix: GL_STACK_OVERFLOW: the GL_%s stack is full (%d matrices); every " ..
                    "glPushMatrix needs a glPopMatrix (the newest open push is at line 4)"):format(mode, max), err.message)
      err = must_fail((fill:format(mode, mode, mode, "", mode):gsub("  print%(glGet", "  glPopMatrix() print(glGet")))
      assert.equal(("extreme.lua:8: glPopMatrix: GL_STACK_UNDERFLOW: nothing to pop on the GL_%s stack; this " ..
                    "glPopMatrix has no matching glPushMatrix"):format(mode), err.message)
      assert(frame)
    end)
  end
end)

describe("10^6 vertices a frame", function()
  -- 500 x 500 quads of 4 vertices tile the whole view: every pixel is blue.
  local scene = [[
local N = 500
function quads()
  local step = 2 / N
  glBegin(GL_QUADS)
  for i = 0, N - 1 do
    local x0 = -1 + i * step
    local x1 = x0 + step
    for j = 0, N - 1 do
      local y0 = -1 + j * step
      local y1 = y0 + step
      glVertex2f(x0, y0) glVertex2f(x1, y0) glVertex2f(x1, y1) glVertex2f(x0, y1)
    end
  end
  glEnd()
end
function init()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  %s
end
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glColor3f(0, 0, 1)
  %s
end
]]
  it("immediate mode draws them all within the default budgets", function()
    local frame = must_render(scene:format("", "quads()"), {size = 256})
    assert.equal(256 * 256, (frame:count{color = {0, 0, 255}}))
  end)

  it("a display list compiled in init() draws them all", function()
    local frame = must_render(scene:format("glNewList(1, GL_COMPILE) quads() glEndList()", "glCallList(1)"),
                              {size = 256, frames = 2})
    assert.equal(256 * 256, (frame:count{color = {0, 0, 255}}))
  end)
end)

describe("stencil reference and masks beyond the buffer's 8 bits", function()
  local function stencil_scene(body)
    return "glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)\nfunction display()\n" .. body .. "\nend\n"
  end

  it("a reference of 300 is clamped to 255: the warning says so, glGet reads 255, and the test compares 255", function()
    local frame, extras = must_render(stencil_scene([[
  glClearStencil(255)
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST)
  glStencilFunc(GL_EQUAL, 300, 255)
  print(glGetIntegerv(GL_STENCIL_REF))
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  glRectf(-1, -1, 1, 1)]]))
    assert.same({"extreme.lua:6: warning: glStencilFunc: reference 300 does not fit the 8-bit stencil buffer; " ..
                 "GL clamps it to 255"}, extras.warnings)
    assert.equal("255\n", extras.output)
    local r, g, b = frame:pixel(16, 16)
    assert.same({255, 255, 255}, {r, g, b}, "EQUAL 300 passes against 255")
  end)

  it("a negative reference is clamped to 0", function()
    local _, extras = must_render(stencil_scene("  glStencilFunc(GL_EQUAL, -5, 255)\n  print(glGetIntegerv(GL_STENCIL_REF))"))
    assert.same({"extreme.lua:3: warning: glStencilFunc: reference -5 does not fit the 8-bit stencil buffer; " ..
                 "GL clamps it to 0"}, extras.warnings)
    assert.equal("0\n", extras.output)
  end)

  it("masks keep the bits given (Mesa reads 0x103 back) and the test uses the low 8 (0x3); the warning names it", function()
    local _, extras = must_render(stencil_scene([[
  glStencilFunc(GL_EQUAL, 1, 0x103)
  glStencilMask(0x1ff)
  print(glGetIntegerv(GL_STENCIL_VALUE_MASK), glGetIntegerv(GL_STENCIL_WRITEMASK))]]))
    assert.same({"extreme.lua:3: warning: glStencilFunc: mask 0x103 has bits beyond the 8-bit stencil buffer; " ..
                 "the effective mask is 0x3"}, extras.warnings)
    assert.equal("259\t511\n", extras.output)
  end)

  it("a clear value of 256 clears to 0 (GL masks it), though glGet reads 256 back", function()
    local frame, extras = must_render(stencil_scene([[
  glClearStencil(256)
  glClear(GL_STENCIL_BUFFER_BIT)
  print(glGetIntegerv(GL_STENCIL_CLEAR_VALUE))]]))
    assert.equal("256\n", extras.output)
    assert.equal(32 * 32, frame:count{stencil = 0})
  end)
end)

describe("runaway scripts", function()
  local small = {max_instructions = 1000000, max_memory = 16, max_seconds = 5}
  local cases = {
    {"an endless loop", "function display()\n  while true do end\nend\n", small,
     "extreme.lua:2: instruction budget exceeded: display() ran more than 1000000 Lua instructions (an endless " ..
     "loop?); raise it with --max-instructions"},
    {"an endless loop of C calls, on the clock", "function display()\n  while true do math.sin(1) end\nend\n",
     {max_instructions = 1 << 50, max_seconds = 0.2},
     "extreme.lua:2: time budget exceeded: display() ran longer than 0.2 s; raise it with --max-seconds"},
    {"an endless loop inside pcall, retried", "function display()\n  while true do pcall(function() while true do end end) end\nend\n",
     small,
     "extreme.lua:2: instruction budget exceeded: display() ran more than 1000000 Lua instructions (an endless " ..
     "loop?); raise it with --max-instructions"},
    {"an endless loop at the top level", "while true do end\nfunction display() end\n", small,
     "extreme.lua:1: instruction budget exceeded: the script's top level ran more than 1000000 Lua instructions " ..
     "(an endless loop?); raise it with --max-instructions"},
    {"deep recursion", "local function f(n) return 1 + f(n + 1) end\nfunction display()\n  f(1)\nend\n", {},
     "extreme.lua:1: stack overflow (the call-depth budget: Lua allows about 200 nested C calls and 1,000,000 stack " ..
     "slots; is a recursion missing its base case?)"},
    {"recursion through a C function", "local function f(s) return (string.gsub(s, '.', f)) end\nfunction display()\n  f('ab')\nend\n", {},
     "extreme.lua:1: C stack overflow (the call-depth budget: Lua allows about 200 nested C calls and 1,000,000 " ..
     "stack slots; is a recursion missing its base case?)"},
    {"recursion through coroutines", "local function f() return coroutine.wrap(f)() end\nfunction display()\n  f()\nend\n", {},
     "extreme.lua:1: C stack overflow (the call-depth budget: Lua allows about 200 nested C calls and 1,000,000 " ..
     "stack slots; is a recursion missing its base case?)"},
    {"string.rep past the memory cap", "function display()\n  local s = string.rep('x', 1 << 25)\nend\n", small,
     "extreme.lua:2: memory budget exceeded: the script asked for more than 16 MiB; raise it with --max-memory"},
    {"a table that grows without end", "function display()\n  local t = {}\n  for i = 1, 1e12 do t[i] = i end\nend\n",
     {max_memory = 16},
     "extreme.lua:3: memory budget exceeded: the script asked for more than 16 MiB; raise it with --max-memory"},
    {"a string doubled without end", "function display()\n  local s = 'x'\n  while true do s = s .. s end\nend\n", small,
     "extreme.lua:3: memory budget exceeded: the script asked for more than 16 MiB; raise it with --max-memory"},
    {"string.rep past Lua's own string limit", "function display()\n  local s = string.rep('x', 1 << 40)\nend\n", {},
     "extreme.lua:2: resulting string too large"},
  }
  for _, case in ipairs(cases) do
    it(case[1] .. " ends in an error naming the budget", function()
      local err = must_fail(case[2], case[3])
      assert.equal(case[4], err.message)
    end)
  end

  it("a memory error caught by pcall leaves the script within its cap, and an endless retry hits the instruction budget", function()
    local err = must_fail("function display()\n  while true do pcall(string.rep, 'x', 1 << 25) end\nend\n", small)
    assert.equal("extreme.lua:2: instruction budget exceeded: display() ran more than 1000000 Lua instructions " ..
                 "(an endless loop?); raise it with --max-instructions", err.message)
  end)
end)

describe("C calls the instruction hook can't see", function()
  -- string.find backtracking over a*?: 3x slower for each 2 more characters.
  local function backtracking(n)
    return ("string.find(string.rep('a', %d), string.rep('a?', %d) .. string.rep('a', %d))"):format(n, n, n)
  end

  it("a long C call overruns the time budget, which stops the script at its next Lua line", function()
    local t0 = gs.clock()
    local err = must_fail("function display()\n  " .. backtracking(22) .. "\n  for i = 1, 10000 do end\nend\n",
                          {max_seconds = 0.05, max_instructions = 1 << 50})
    local took = gs.clock() - t0
    assert.equal("extreme.lua:3: time budget exceeded: display() ran longer than 0.05 s; raise it with --max-seconds",
                 err.message)
    assert(took > 0.05, "the C call itself ran past the budget")
  end)

  it("a C call that never returns is ended by gs.parallel's wall-time limit, as the grader runs scripts", function()
    local stuck = "string.find(string.rep('a', 100000), '.-.-.-.-b')\nfunction display() end\n"
    local results = gs.parallel(1, 1, function()
      local frame, err = gs.render("stuck.lua", {source = stuck, max_seconds = 0.1})
      return err and err.message or "rendered"
    end, {timeout = 1.5})
    assert.is_false(results[1].ok)
    assert.equal("killed after the wall-time budget of 1.5 s (a hang, or an endless loop in C)", results[1].reason)
  end)

  -- render, watch and the window end such a call by their watchdog (tests/budgets_spec.lua);
  -- a library caller's gs.render has no watchdog and waits for the call.
  pending("a C call that never returns ends at max_seconds in a library caller's gs.render: needs the " ..
          "matcher step counter described in docs/extreme-cases.md")
end)

describe("GLU, selection and feedback at their limits", function()
  it("a select buffer too small for its hits: glRenderMode returns GL's -1 and the script is warned", function()
    local _, extras = must_render([[
function display()
  glSelectBuffer(5)
  glRenderMode(GL_SELECT)
  glInitNames() glPushName(0)
  for i = 1, 3 do glLoadName(i) glRectf(-1, -1, 1, 1) end
  local hits, buffer = glRenderMode(GL_RENDER)
  print(hits, #buffer, table.concat(buffer, " ", 1, 4))
end
]])
    -- One record of 1 name at depth 0.5 (2^31), and the first value of the next.
    assert.equal("-1\t5\t1 2147483648 2147483648 1\n", extras.output)
    assert.same({"extreme.lua:6: warning: glRenderMode: the selection buffer overflowed, so GL returned -1 and the "
      .. "values are only those that fitted in its 5; ask glSelectBuffer for more"}, extras.warnings)
  end)

  it("a tessellated polygon of a million vertices is refused at the vertex past the limit, quickly", function()
    local t0 = gs.clock()
    local err = must_fail([[
function display()
  local t = gluNewTess()
  gluTessBeginPolygon(t, nil) gluTessBeginContour(t)
  local p = {0, 0, 0}
  for i = 1, 1000000 do
    p[1], p[2] = math.cos(i), math.sin(i)
    gluTessVertex(t, p, nil)
  end
  gluTessEndContour(t) gluTessEndPolygon(t)
end
]])
    assert.equal("extreme.lua:7: gluTessVertex: this polygon already has 16384 vertices, the most a tessellator "
      .. "takes here (GLU's sweep runs in one call the time budget can't stop, and grows with the square of the "
      .. "vertices); split the polygon", err.message)
    assert(gs.clock() - t0 < 5, "refused before GLU's sweep")
  end)

  it("a tessellated polygon near the limit is charged to the memory budget: refused cleanly by a small one", function()
    local err = must_fail([[
function display()
  local t = gluNewTess()
  gluTessBeginPolygon(t, nil) gluTessBeginContour(t)
  for i = 1, 16000 do gluTessVertex(t, {i, i % 7, 0}, nil) end
end
]], {max_memory = 4})
    assert.matches("^extreme.lua:4: gluTessVertex: not enough memory in the script's budget for GLU's copy of "
      .. "vertex %d+ %(about 512 bytes each%)$", err.message)
  end)

  it("a self-intersecting polygon: with a combine callback it tessellates, without one it is GLU's error", function()
    local frame = must_render([[
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  local t = gluNewTess()
  gluTessCallback(t, GLU_TESS_BEGIN, glBegin)
  gluTessCallback(t, GLU_TESS_VERTEX, glVertex3fv)
  gluTessCallback(t, GLU_TESS_END, glEnd)
  gluTessCallback(t, GLU_TESS_COMBINE, function(c) return c end)
  gluTessBeginPolygon(t, nil) gluTessBeginContour(t)
  for _, p in ipairs{{-0.9, -0.9, 0}, {0.9, 0.9, 0}, {0.9, -0.9, 0}, {-0.9, 0.9, 0}} do gluTessVertex(t, p, p) end
  gluTessEndContour(t) gluTessEndPolygon(t)
end
]])
    assert(frame:count{color = {255, 255, 255}} > 100, "the bow tie is drawn")
    assert.equal(0, frame:count{where = function(x, y) return x == 16 and y == 2 end, color = {255, 255, 255}},
      "nothing between its wings")
    local err = must_fail([[
function display()
  local t = gluNewTess()
  gluTessBeginPolygon(t, nil) gluTessBeginContour(t)
  for _, p in ipairs{{-0.9, -0.9, 0}, {0.9, 0.9, 0}, {0.9, -0.9, 0}, {-0.9, 0.9, 0}} do gluTessVertex(t, p, p) end
  gluTessEndContour(t) gluTessEndPolygon(t)
end
]])
    assert.equal("extreme.lua:5: gluTessEndPolygon: GLU reports need combine callback (GLU_TESS_NEED_COMBINE_CALLBACK)",
      err.message)
  end)

  it("glMap with order 1 is a constant map, and with GL_MAX_EVAL_ORDER one past it is refused at the argument", function()
    local _, extras = must_render([[
function display()
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, {{0.25, 0.5, 0}})
  glEnable(GL_MAP1_VERTEX_3)
  glFeedbackBuffer(64, GL_3D)
  glRenderMode(GL_FEEDBACK)
  glBegin(GL_POINTS) glEvalCoord1f(0) glEvalCoord1f(0.9) glEnd()
  local n, v = glRenderMode(GL_RENDER)
  print(n, v[2], v[3], v[6], v[7])
  local max = glGetIntegerv(GL_MAX_EVAL_ORDER)
  local pts = {}
  for i = 1, max do pts[i] = {math.cos(i), math.sin(i), 0, 1} end
  glMap1d(GL_MAP1_VERTEX_4, 0, 1, 4, max, pts)
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3 * max, max, 0, 1, 3, max, (function()
    local g = {}
    for u = 1, max do g[u] = {} for v = 1, max do g[u][v] = {u, v, 0} end end
    return g
  end)())
  print(max, glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER), table.concat(glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER), " "))
  print(select(2, pcall(glMap1d, GL_MAP1_VERTEX_4, 0, 1, 4, max + 1, pts)))
end
]])
    -- Two points at the map's one control point, wherever u is (window coordinates of a 32 x 32 frame).
    assert.equal("8\t20.0\t24.0\t20.0\t24.0\n30\t30\t30 30\n"
      .. "bad argument #5 to 'glMap1d' (the order must be 1 to GL_MAX_EVAL_ORDER (30), got 31)\n",
      extras.output)
  end)

  it("a NURBS surface with its knots out of order is GLU's own error at the line, not a crash", function()
    local err = must_fail([[
function display()
  local nurb = gluNewNurbsRenderer()
  local ctl = {}
  for u = 1, 4 do ctl[u] = {} for v = 1, 4 do ctl[u][v] = {u - 2.5, v - 2.5, 0} end end
  local knots = {0, 0, 0, 0, 1, 0.5, 1, 1}
  gluBeginSurface(nurb)
  gluNurbsSurface(nurb, 8, knots, 8, knots, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)
  gluEndSurface(nurb)
end
]])
    assert.equal("extreme.lua:7: gluNurbsSurface: GLU reports decreasing knot sequence knot (GLU_NURBS_ERROR4)",
      err.message)
  end)
end)

describe("Images at their limits", function()
  it("a 1x1 texture covers a quad in its one texel; 16384 texels wide is GL's maximum, and a proxy says so as in C", function()
    local frame, extras = must_render([[
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, {10, 200, 30})
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glEnable(GL_TEXTURE_2D)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
  glBegin(GL_QUADS) glTexCoord2f(0, 0) glVertex2f(-1, -1) glVertex2f(1, -1) glVertex2f(1, 1) glVertex2f(-1, 1) glEnd()
  glDisable(GL_TEXTURE_2D)
  local max = glGetIntegerv(GL_MAX_TEXTURE_SIZE)
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, max, max, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  local fits = glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH)
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, max * 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  local too_wide = glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH)
  glBindTexture(GL_TEXTURE_1D, 2)
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, max, 0, GL_RGBA, GL_UNSIGNED_BYTE, string.rep("\1\2\3\4", max))
  print(max, fits, too_wide, glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH))
end
]], {size = 8})
    assert.equal(64, frame:count{color = {10, 200, 30}})
    assert.equal("16384\t16384\t0\t16384\n", extras.output)
  end)

  it("a maximum-size 2D texture is refused by the memory budget before GL allocates its 1 GiB", function()
    local err = must_fail("function display()\n  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, "
      .. "GL_UNSIGNED_BYTE, nil)\nend\n")
    assert.matches("^extreme.lua:2: glTexImage2D: this texture level takes 1024 MiB of GL memory, more than the "
      .. "script's memory budget has left", err.message)
  end)

  it("a 0x0 image needs no data, and nil is C's NULL for it", function()
    local _, extras = must_render([[
function display()
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, "")
  print(glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), #glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE))
end
]], {size = 4})
    assert.equal("0\t0\n", extras.output)
  end)

  it("a 16384-wide glDrawPixels is clipped to the frame, each visible pixel where C puts it", function()
    local frame = must_render([[
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  local row = {}
  for x = 0, 16383 do row[#row + 1] = string.char(x % 256, 255 - x % 256, 7) end
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  glWindowPos2i(-16380, 0)
  glDrawPixels(16384, 1, GL_RGB, GL_UNSIGNED_BYTE, table.concat(row))
end
]], {size = 8})
    -- window x 0 is image column 16380: 16380 % 256 = 252
    local function rgb(x) local r, g, b = frame:pixel(x, 0) return {r, g, b} end
    assert.same({252, 3, 7}, rgb(0))
    assert.same({255, 0, 7}, rgb(3))
    assert.equal(4, frame:count{where = function(_, _, b) return b == 7 end})
  end)
end)

describe("fog and clip planes at their limits", function()
  -- A red square at eye distance 0.5, blue fog; the centre pixel's colour.
  local function fogged(setup)
    local frame = must_render(([[
glutInitDisplayMode(GLUT_RGB)
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_FOG)
  glFogfv(GL_FOG_COLOR, {0, 0, 1, 1})
  %s
  glColor3f(1, 0, 0)
  glTranslatef(0, 0, -0.5)
  glRectf(-1, -1, 1, 1)
end
]]):format(setup), {size = 8})
    return {frame:pixel(4, 4)}
  end

  it("fog with start = end, density 0 and density 1e30 renders, as Mesa computes it", function()
    local r = fogged("glFogi(GL_FOG_MODE, GL_LINEAR) glFogf(GL_FOG_START, 0.5) glFogf(GL_FOG_END, 0.5)")
    assert.same({0, 0, 255}, {r[1], r[2], r[3]})
    r = fogged("glFogi(GL_FOG_MODE, GL_LINEAR) glFogf(GL_FOG_START, 0.1) glFogf(GL_FOG_END, 0.1)")
    assert(r[1] > 0 and r[3] > 0, "a start = end nearer than the surface leaves part of its colour")
    r = fogged("glFogi(GL_FOG_MODE, GL_EXP) glFogf(GL_FOG_DENSITY, 0)")
    assert.same({255, 0, 0}, {r[1], r[2], r[3]})
    for _, mode in ipairs({"GL_EXP", "GL_EXP2"}) do
      r = fogged("glFogi(GL_FOG_MODE, " .. mode .. ") glFogf(GL_FOG_DENSITY, 1e30)")
      assert.same({0, 0, 255}, {r[1], r[2], r[3]})
    end
    local err = must_fail("function display() glFogf(GL_FOG_DENSITY, 1e39) end")
    assert.matches("extreme.lua:1: bad argument #2 to 'glFogf' (overflows a GLfloat)", err.message, 1, true)
  end)

  it("a clip plane of all zeros clips nothing; {0, 0, 0, -1} clips everything", function()
    local function centre(eq)
      local frame = must_render(([[
glutInitDisplayMode(GLUT_RGB)
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glClipPlane(GL_CLIP_PLANE0, %s)
  glEnable(GL_CLIP_PLANE0)
  glColor3f(1, 0, 0)
  glRectf(-1, -1, 1, 1)
end
]]):format(eq), {size = 8})
      return frame:pixel(4, 4)
    end
    assert.equal(255, centre("{0, 0, 0, 0}"))
    assert.equal(0, centre("{0, 0, 0, -1}"))
  end)
end)
