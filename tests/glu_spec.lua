-- GLU from Mesa's own libGLU: the quadrics, and later selection, feedback,
-- tessellation, NURBS and the evaluators beside it. Each area has a C twin
-- in tests/twins, linked with the same static libGLU and run headless on
-- OSMesa by tests/twins/glut_headless.c; its Lua translation must render the
-- same frame bit for bit, and print the same values.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local ROOT = scene.ROOT
local TWINS = ROOT .. "/tests/twins"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local tmp
local function dir()
  tmp = tmp or temp.dir()
  return tmp
end

local built, build_log
local function build_twins()
  if built ~= nil then return built end
  local log = dir() .. "/build.log"
  built = os.execute(("cd %s && make -s -f tests/twins/Makefile >%s 2>&1"):format(q(ROOT), q(log))) == true
  build_log = scene.read(log) or ""
  return built
end

-- Runs the C twin: its last frame and what it printed.
local function c_twin(name)
  assert(build_twins(), build_log)
  local png, out = dir() .. "/" .. name .. "-c.png", dir() .. "/" .. name .. "-c.txt"
  local ok = os.execute(("TWIN_FRAMES=1 TWIN_OUT=%s %s/build/twins/%s-headless >%s"):format(q(png), q(ROOT), name, q(out)))
  assert(ok == true, name .. "-headless failed: " .. (scene.read(out) or ""))
  return assert(gs.load_png(png)), scene.read(out) or ""
end

local function lua_twin(name)
  local got, err, extras = gs.render(TWINS .. "/" .. name .. ".lua", {frames = 1})
  assert(got, err and err.message)
  assert.same({}, extras.warnings)
  return got, extras.output
end

local function colours(frame)
  local seen, n = {}, 0
  for y = 0, frame.height - 1, 2 do
    for x = 0, frame.width - 1, 2 do
      local key = table.concat({frame:pixel(x, y)}, ",")
      if not seen[key] then seen[key], n = true, n + 1 end
    end
  end
  return n
end

-- The twin's frames are identical, its printed values equal, and the frame
-- is not one colour (which would match anything drawn wrongly the same way).
local function same_as_c(name)
  local want, c_out = c_twin(name)
  local got, lua_out = lua_twin(name)
  assert.same({want.width, want.height}, {got.width, got.height})
  local r = gs.compare(got, want, EXACT)
  assert.equal(0, r.mismatched, name .. ": max difference " .. tostring(r.max_diff))
  assert(colours(got) > 2, name .. " draws more than its clear colour")
  assert.equal(c_out, lua_out)
  return got, lua_out
end

local function fails(body, header)
  local err = scene.fail(scene.source(body, header and {header = header}))
  return err.message
end

describe("GLU quadrics", function()
  it("quadrics.lua renders bit for bit what quadrics.c renders with Mesa's libGLU", function()
    same_as_c("quadrics")
  end)

  it("gluGetString and gluErrorString are GLU's own", function()
    local R = scene.state([[
emit("version", gluGetString(GLU_VERSION))
emit("glu", gluErrorString(GLU_INVALID_ENUM))
emit("gl", gluErrorString(GL_INVALID_OPERATION))
emit("unknown", gluErrorString(12345) == nil)]])
    assert.matches("^1%.3", R.version)
    assert.equal("invalid enumerant", R.glu)
    assert.equal("invalid operation", R.gl)
    assert.is_true(R.unknown)
  end)

  it("refuse a deleted quadric, a negative size, too few slices and a wrong enum at the line", function()
    assert.equal("inline.lua:5: gluSphere: this quadric was deleted with gluDeleteQuadric; make another with gluNewQuadric()",
      fails("local q = gluNewQuadric()\ngluDeleteQuadric(q)\ngluSphere(q, 1, 8, 8)"))
    assert.equal("inline.lua:3: bad argument #2 to 'gluSphere' (the radius is negative (GLU would draw nothing))",
      fails("gluSphere(gluNewQuadric(), -1, 8, 8)"))
    assert.equal("inline.lua:3: bad argument #4 to 'gluDisk' (slices must be 3 to 1024, got 2 (GLU draws nothing below 3))",
      fails("gluDisk(gluNewQuadric(), 0, 1, 2, 1)"))
    assert.equal("inline.lua:3: gluQuadricDrawStyle: argument 2 is 7, which this call does not take; "
      .. "pass GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT", fails("gluQuadricDrawStyle(gluNewQuadric(), 7)"))
    assert.equal("inline.lua:3: gluCylinder: argument 1 must be a quadric from gluNewQuadric(), got table",
      fails("gluCylinder({}, 1, 1, 1, 8, 1)"))
  end)

  it("a quadric the script drops is collected, and one compiled into a list draws from the list", function()
    local frame = scene.render(scene.source([[
for _ = 1, 200 do gluNewQuadric() end
collectgarbage()
local q = gluNewQuadric()
glNewList(1, GL_COMPILE) gluSphere(q, 0.8, 12, 6) glEndList()
gluDeleteQuadric(q)
collectgarbage()
glClear(GL_COLOR_BUFFER_BIT)
glCallList(1)]]))
    assert(frame)
    assert(frame:count{color = {255, 255, 255}} > 50, "the list's sphere is drawn")
  end)
end)

describe("selection and feedback", function()
  it("select.lua picks the square select.c picks: the same frame and the same hit records, value for value", function()
    local _, out = same_as_c("select")
    assert.matches("hits 2\n", out)
  end)

  it("feedback.lua prints the tokens feedback.c reads from its buffer", function()
    local _, out = same_as_c("feedback")
    assert.matches("GL_POLYGON_TOKEN 3\n", out)
  end)

  local OVERFLOW = [[
glSelectBuffer(SIZE)
glRenderMode(GL_SELECT)
glInitNames() glPushName(0)
for i = 1, 4 do glLoadName(i) glRectf(-1, -1, 1, 1) end
local hits, buf = glRenderMode(GL_RENDER)
emit("hits", hits) emit("n", #buf) emit("first", buf[1])]]

  it("a select buffer too small for its hits gives GL's -1, the values that fitted, and a warning", function()
    local R, _, extras = scene.state((OVERFLOW:gsub("SIZE", "6")))
    assert.equal(-1, R.hits)
    assert.equal(6, R.n)
    assert.equal(1, R.first)
    assert.same({"inline.lua:7: warning: glRenderMode: the selection buffer overflowed, so GL returned -1 and the "
      .. "values are only those that fitted in its 6; ask glSelectBuffer for more"}, extras.warnings)
    R = scene.state((OVERFLOW:gsub("SIZE", "16")))
    assert.equal(4, R.hits)
    assert.equal(16, R.n)
  end)

  it("refuse a mode without its buffer, a new buffer while GL writes the old, and a bad size, at the line", function()
    assert.equal("inline.lua:3: glRenderMode(GL_SELECT) before glSelectBuffer: GL has no buffer to write into "
      .. "(GL_INVALID_OPERATION); call glSelectBuffer(size) first", fails("glRenderMode(GL_SELECT)"))
    assert.equal("inline.lua:4: glSelectBuffer: GL is in GL_SELECT mode and writing the buffer it has "
      .. "(GL_INVALID_OPERATION); call glRenderMode(GL_RENDER) first",
      fails("glSelectBuffer(8) glRenderMode(GL_SELECT)\nglSelectBuffer(8)"))
    assert.equal("inline.lua:3: bad argument #1 to 'glSelectBuffer' (the size must be 1 to 16777216 values, got 0)",
      fails("glSelectBuffer(0)"))
    assert.equal("inline.lua:4: glPopName: GL_STACK_UNDERFLOW: the stack is empty; a pop without its push",
      fails("glSelectBuffer(8) glRenderMode(GL_SELECT) glInitNames()\nglPopName()"))
    assert.equal("inline.lua:4: glLoadName: the name stack is empty, so there is no name to replace "
      .. "(GL_INVALID_OPERATION); call glPushName first (glInitNames empties the stack)",
      fails("glSelectBuffer(8) glRenderMode(GL_SELECT) glInitNames()\nglLoadName(1)"))
  end)

  it("a buffer bigger than the memory budget is refused by it", function()
    local err = scene.fail(scene.source("glSelectBuffer(16000000)"), {max_memory = 32})
    assert.matches("memory", err.message)
  end)

  it("a scene that ends in GL_SELECT mode leaves GL no pointer into its freed buffer", function()
    for _ = 1, 3 do
      local frame, err = scene.render(scene.source("glSelectBuffer(4) glRenderMode(GL_SELECT) glRectf(-1, -1, 1, 1)"))
      assert(frame, err and err.message)
    end
    local R = scene.state("emit('mode', glGetIntegerv(GL_RENDER_MODE) == GL_RENDER)")
    assert.is_true(R.mode)
  end)

  it("gluProject and gluUnProject return the window and object coordinates, or GLU's GL_FALSE", function()
    local R = scene.state([[
local m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, -3, 1}
glMatrixMode(GL_PROJECTION) glLoadIdentity() gluPerspective(60, 1, 1, 10)
local p = glGetDoublev(GL_PROJECTION_MATRIX)
local v = {0, 0, 16, 16}
local wx, wy, wz = gluProject(0.25, -0.5, 0.75, m, p, v)
emit("win", {wx, wy, wz})
emit("back", {gluUnProject(wx, wy, wz, m, p, v)})
emit("singular", {gluUnProject(1, 1, 0.5, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, p, v)})]])
    assert(R.win[1] > 8 and R.win[2] < 8 and R.win[3] > 0 and R.win[3] < 1, "inside the viewport")
    for i, want in ipairs{0.25, -0.5, 0.75} do assert(math.abs(R.back[i] - want) < 1e-9, "round trip " .. i) end
    assert.same({false}, R.singular)
  end)
end)

describe("GLU tessellation", function()
  it("tess.lua tessellates the star with a hole bit for bit as tess.c does, combine callback and all", function()
    local _, out = same_as_c("tess")
    assert.equal("vertices 22 combined 5\n", out)
  end)

  -- A square with its data, drawn through the callbacks set in `setup`.
  local function square(setup, body)
    return scene.source([[
local t = gluNewTess()
]] .. setup .. [[

local function poly()
  gluTessBeginPolygon(t, "poly")
  gluTessBeginContour(t)
  for _, p in ipairs{{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}} do gluTessVertex(t, p, p) end
  gluTessEndContour(t)
  gluTessEndPolygon(t)
end
]] .. body)
  end

  it("an error in a callback names its line, skips the rest, closes GL's glBegin, and leaves the tessellator usable", function()
    local frame, err, extras = scene.render(square([[
local calls = 0
gluTessCallback(t, GLU_TESS_BEGIN, glBegin)
gluTessCallback(t, GLU_TESS_END, glEnd)
gluTessCallback(t, GLU_TESS_VERTEX, function(v) calls = calls + 1 if calls == 2 then error("bad vertex") end glVertex3f(v[1], v[2], v[3]) end)]], [[
local ok, e = pcall(poly)
print(e)
print(calls)
gluTessCallback(t, GLU_TESS_VERTEX, glVertex3fv)
glClear(GL_COLOR_BUFFER_BIT)
poly()]]))
    assert(frame, err and err.message)
    assert.equal("inline.lua:7: bad vertex (in a callback gluTessEndPolygon ran)\n2\n", extras.output)
    assert(frame:count{color = {255, 255, 255}} > 40, "the second polygon is drawn")
  end)

  it("a callback that spends the instruction budget is stopped like any Lua", function()
    local err = scene.fail(square([[
gluTessCallback(t, GLU_TESS_VERTEX, function() while true do end end)]], "poly()"), {max_instructions = 100000})
    assert.equal("budget", err.kind)
    assert.matches("inline.lua:4:", err.message)
  end)

  it("combine's vertices stay alive until gluTessEndPolygon, and the data callbacks get the polygon's data", function()
    local R = scene.state([[
local t = gluNewTess()
local seen = {}
gluTessCallback(t, GLU_TESS_COMBINE_DATA, function(c, d, w, poly)
  collectgarbage()
  return {c[1], c[2], c[3], tag = poly}
end)
gluTessCallback(t, GLU_TESS_VERTEX_DATA, function(v, poly) collectgarbage() seen[#seen + 1] = (v.tag or "") .. poly end)
gluTessBeginPolygon(t, "P")
gluTessBeginContour(t)
for _, p in ipairs{{-1, -1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}} do gluTessVertex(t, p, {p[1], p[2], p[3]}) end
gluTessEndContour(t)
gluTessEndPolygon(t)
local combined = 0
for _, s in ipairs(seen) do if s == "PP" then combined = combined + 1 end end
emit("n", #seen) emit("combined", combined)]])
    assert.equal(6, R.n)
    assert.equal(2, R.combined)
  end)

  it("a self-intersecting contour without a combine callback is GLU's error at gluTessEndPolygon's line", function()
    assert.equal("inline.lua:7: gluTessEndPolygon: GLU reports need combine callback (GLU_TESS_NEED_COMBINE_CALLBACK)",
      fails([[local t = gluNewTess()
gluTessBeginPolygon(t, nil) gluTessBeginContour(t)
for _, p in ipairs{{-1, -1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}} do gluTessVertex(t, p, p) end
gluTessEndContour(t)
gluTessEndPolygon(t)]]))
  end)

  it("GLU's errors go to the script's GLU_TESS_ERROR callback when it has one, as in C", function()
    local R = scene.state([[
local t = gluNewTess()
local errs = {}
gluTessCallback(t, GLU_TESS_ERROR, function(e) errs[#errs + 1] = gluErrorString(e) end)
gluTessVertex(t, {0, 0, 0}, nil)
emit("errs", errs)]])
    assert.same({"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
      "gluTessBeginContour() must precede a gluTessEndContour()"}, R.errs)
  end)

  it("refuse a deleted tessellator, a call from inside its own callback, and a bad callback", function()
    assert.equal("inline.lua:5: gluTessBeginPolygon: this tessellator was deleted with gluDeleteTess; "
      .. "make another with gluNewTess()", fails("local t = gluNewTess()\ngluDeleteTess(t)\ngluTessBeginPolygon(t, nil)"))
    assert.matches("inline.lua:4: gluTessEndPolygon: the tessellator is running this callback from inside a GLU call",
      scene.fail(square("gluTessCallback(t, GLU_TESS_BEGIN, function() gluTessEndPolygon(t) end)", "poly()")).message)
    assert.equal("inline.lua:4: bad argument #3 to 'gluTessCallback' (a function (or a GL binding such as "
      .. "glVertex3dv) or nil, got number)", fails("local t = gluNewTess()\ngluTessCallback(t, GLU_TESS_BEGIN, 1)"))
  end)

  it("an edge-flag callback makes GLU emit only triangles; the old gluBeginPolygon API draws the same", function()
    local R = scene.state([[
local t = gluNewTess()
local modes = {}
gluTessCallback(t, GLU_TESS_BEGIN, function(m) modes[#modes + 1] = m end)
gluTessCallback(t, GLU_TESS_EDGE_FLAG, function() end)
gluBeginPolygon(t)
for _, p in ipairs{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {0, 2, 0}, {-1, 1, 0}} do gluTessVertex(t, p, p) end
gluNextContour(t, GLU_INTERIOR)
for _, p in ipairs{{-0.2, -0.2, 0}, {-0.2, 0.2, 0}, {0.2, 0.2, 0}, {0.2, -0.2, 0}} do gluTessVertex(t, p, p) end
gluEndPolygon(t)
emit("modes", #modes) emit("triangles", modes[1] == GL_TRIANGLES)]])
    assert.equal(1, R.modes)
    assert.is_true(R.triangles)
  end)
end)

describe("GLU NURBS", function()
  it("nurbs.lua draws the trimmed surface bit for bit as nurbs.c does", function()
    local _, out = same_as_c("nurbs")
    assert.equal("errors 0\n", out)
  end)

  local SURFACE = [[
local nurb = gluNewNurbsRenderer()
local ctl = {}
for u = 1, 4 do ctl[u] = {} for v = 1, 4 do ctl[u][v] = {u - 2.5, v - 2.5, 0} end end
KNOTS
gluBeginSurface(nurb)
gluNurbsSurface(nurb, 8, knots, 8, knots, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)
gluEndSurface(nurb)]]

  local function surface(knots) return (SURFACE:gsub("KNOTS", "local knots = " .. knots)) end

  it("knots out of order are GLU's error, raised at the line GLU reports it, and the renderer stays usable", function()
    assert.equal("inline.lua:8: gluNurbsSurface: GLU reports decreasing knot sequence knot (GLU_NURBS_ERROR4)",
      fails(surface("{0, 0, 0, 0, 1, 0.5, 1, 1}")))
    local body = surface("{0, 0, 0, 0, 1, 0.5, 1, 1}"):gsub("gluNurbsSurface%(", "ok, e = pcall(gluNurbsSurface, ", 1)
    local frame, err = scene.render(scene.source("local ok, e\n" .. body .. [[

glClear(GL_COLOR_BUFFER_BIT)
glScalef(0.4, 0.4, 0.4)
knots = {0, 0, 0, 0, 1, 1, 1, 1}
gluBeginSurface(nurb)
gluNurbsSurface(nurb, 8, knots, 8, knots, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)
gluEndSurface(nurb)
print(ok, e)]]))
    assert(frame, err and err.message)
    assert(frame:count{color = {255, 255, 255}} > 20, "the good surface after it is drawn")
  end)

  it("refuse counts that don't fit the order, strides past the table and a deleted renderer, before GLU sees them", function()
    assert.equal("inline.lua:8: bad argument #9 to 'gluNurbsSurface' (order 8 needs more than 8 knots in s "
      .. "(control points = knots - order), got 8)",
      fails((surface("{0, 0, 0, 0, 1, 1, 1, 1}"):gsub("12, 3, ctl, 4, 4", "12, 3, ctl, 8, 4"))))
    assert.equal("inline.lua:8: bad argument #8 to 'gluNurbsSurface' (the control points reach value 51 but the "
      .. "table holds 48 (C would read past its array))",
      fails((surface("{0, 0, 0, 0, 1, 1, 1, 1}"):gsub("12, 3, ctl", "13, 3, ctl"))))
    assert.equal("inline.lua:8: bad argument #3 to 'gluNurbsSurface' (8 knots were promised but the table holds 7)",
      fails(surface("{0, 0, 0, 0, 1, 1, 1}")))
    assert.equal("inline.lua:5: gluBeginCurve: this NURBS renderer was deleted with gluDeleteNurbsRenderer; "
      .. "make another with gluNewNurbsRenderer()",
      fails("local n = gluNewNurbsRenderer()\ngluDeleteNurbsRenderer(n)\ngluBeginCurve(n)"))
    assert.matches("bad argument #3 to 'gluNurbsProperty' %(the tolerance must be 0.5",
      fails("gluNurbsProperty(gluNewNurbsRenderer(), GLU_SAMPLING_TOLERANCE, 0.001)"))
  end)

  it("refuse a surface or curve GLU would sample at more than 4096 points a direction, before GLU sees it", function()
    local header = "local nurb = gluNewNurbsRenderer()\n"
      .. "local ctl = {} for i = 1, 48 do ctl[i] = i % 5 end\n"
      .. "local u = {0, 0, 0, 0, 5, 5, 5, 5}\n"
    -- A knot range of 1e6 at 1024 samples a unit: 1e9 x 1e9 points in one gluEndSurface.
    assert.equal("inline.lua:9: gluNurbsSurface: GLU_DOMAIN_DISTANCE at GLU_U_STEP 1024.0 over a knot range of "
      .. "1000000.0 samples 1024000000.0 points in u, more than 4096 (one GLU call the time budget can't stop); "
      .. "lower GLU_U_STEP or use knots spanning a smaller range", fails(header
      .. "local k = {0, 0, 0, 0, 1e6, 1e6, 1e6, 1e6}\n"
      .. "gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)\n"
      .. "gluNurbsProperty(nurb, GLU_U_STEP, 1024) gluNurbsProperty(nurb, GLU_V_STEP, 1024) gluBeginSurface(nurb)\n"
      .. "gluNurbsSurface(nurb, 8, k, 8, k, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)"))
    -- GLU samples at gluEndSurface with the properties of then: a step raised after the surface counts too.
    assert.equal("inline.lua:9: gluNurbsProperty: GLU_DOMAIN_DISTANCE at GLU_V_STEP 1000.0 over a knot range of "
      .. "5.0 samples 5000.0 points in v, more than 4096 (one GLU call the time budget can't stop); "
      .. "lower GLU_V_STEP or use knots spanning a smaller range", fails(header
      .. "gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)\n"
      .. "gluNurbsProperty(nurb, GLU_U_STEP, 800) gluNurbsProperty(nurb, GLU_V_STEP, 800) gluBeginSurface(nurb)\n"
      .. "gluNurbsSurface(nurb, 8, {0, 0, 0, 0, 0.1, 0.1, 0.1, 0.1}, 8, u, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)\n"
      .. "gluNurbsProperty(nurb, GLU_V_STEP, 1000)"))
    -- Each direction inside 4096, but together 2.56M points.
    assert.equal("inline.lua:8: gluNurbsSurface: GLU_DOMAIN_DISTANCE at GLU_U_STEP 800.0 and GLU_V_STEP 800.0 over "
      .. "knot ranges of 2.0 by 2.0 samples 2560000.0 points, more than 2097152 (one GLU call the time budget can't "
      .. "stop); lower the steps or use knots spanning a smaller range", fails(header
      .. "gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)\n"
      .. "gluNurbsProperty(nurb, GLU_U_STEP, 800) gluNurbsProperty(nurb, GLU_V_STEP, 800) gluBeginSurface(nurb)\n"
      .. "u = {0, 0, 0, 0, 2, 2, 2, 2} gluNurbsSurface(nurb, 8, u, 8, u, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)"))
    -- In object units a tolerance of 0.5 over a net 1e7 long is 2.5e7 samples.
    assert.equal("inline.lua:9: gluNurbsCurve: GLU_OBJECT_PATH_LENGTH at GLU_SAMPLING_TOLERANCE 0.5 over a control "
      .. "polygon 12277623.000579 long samples up to 24555246.001158 points in u, more than 4096 (one GLU call the "
      .. "time budget can't stop); raise GLU_SAMPLING_TOLERANCE or make the control points span less", fails(header
      .. "gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH)\n"
      .. "gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 0.5) for i = 1, 48 do ctl[i] = ctl[i] * 1e6 end\n"
      .. "gluBeginCurve(nurb)\n"
      .. "gluNurbsCurve(nurb, 8, u, 3, ctl, 4, GL_MAP1_VERTEX_3)"))
    -- In pixels (GLU_PATH_LENGTH, the default): a net 2048 pixels wide at 0.5 a sample.
    assert.equal("inline.lua:9: gluNurbsSurface: GLU_PATH_LENGTH at GLU_SAMPLING_TOLERANCE 0.5 over a control net "
      .. "2048.0 by 2048.0 pixels on screen samples up to 16777216.0 points, more than 2097152 (one GLU call the "
      .. "time budget can't stop); raise GLU_SAMPLING_TOLERANCE or draw it smaller", fails(header
      .. "local I = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1} gluNurbsProperty(nurb, GLU_AUTO_LOAD_MATRIX, false)\n"
      .. "gluLoadSamplingMatrices(nurb, I, I, {0, 0, 4096, 4096}) gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 0.5)\n"
      .. "for i = 0, 15 do ctl[3 * i + 1] = (i // 4) / 3 ctl[3 * i + 2] = (i % 4) / 3 ctl[3 * i + 3] = 0 end\n"
      .. "gluBeginSurface(nurb) gluNurbsSurface(nurb, 8, u, 8, u, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3)"))
    local R = scene.state(header .. "gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)\n"
      .. "gluNurbsProperty(nurb, GLU_U_STEP, 800) gluNurbsProperty(nurb, GLU_V_STEP, 800)\n"
      .. "gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR) n = 0\n"
      .. "gluNurbsCallback(nurb, GLU_NURBS_VERTEX, function() n = n + 1 end)\n"
      .. "u = {0, 0, 0, 0, 0.1, 0.1, 0.1, 0.1} gluBeginSurface(nurb)\n"
      .. "gluNurbsSurface(nurb, 8, u, 8, u, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3) gluEndSurface(nurb)\n"
      .. "emit('n', n)")
    assert.is_true(R.n > 80 * 80, "a 0.1-wide range at 800 a unit samples 80 a direction, got " .. R.n)
  end)

  it("in GLU_NURBS_TESSELLATOR mode the callbacks get the vertices; an error in one is raised after GLU returns", function()
    local R = scene.state(surface("{0, 0, 0, 0, 1, 1, 1, 1}"):gsub("gluBeginSurface%(nurb%)", [[
gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR)
local n, begins, last = 0, 0
gluNurbsCallback(nurb, GLU_NURBS_BEGIN, function() begins = begins + 1 end)
gluNurbsCallback(nurb, GLU_NURBS_VERTEX, function(v) n = n + 1 last = v end)
gluBeginSurface(nurb)]]) .. "\nemit('n', n) emit('begins', begins) emit('last', last)\n"
      .. "gluNurbsCallback(nurb, GLU_NURBS_VERTEX, function() error('in vertex') end)\n"
      .. "local ok, e = pcall(function() gluBeginSurface(nurb) "
      .. "gluNurbsSurface(nurb, 8, knots, 8, knots, 12, 3, ctl, 4, 4, GL_MAP2_VERTEX_3) gluEndSurface(nurb) end)\n"
      .. "emit('e', e)")
    assert(R.n > 8 and R.begins > 0, "vertices: " .. R.n)
    assert.equal(3, #R.last)
    assert.equal("inline.lua:15: in vertex (in a callback gluEndSurface ran)", R.e)
  end)
end)

describe("evaluators", function()
  it("bezier.lua draws the Bezier curve and surface bit for bit as bezier.c does, and reads the same maps back", function()
    local _, out = same_as_c("bezier")
    assert.equal("order 4 4 domain 0 1 0 1\ncurve coeff -4 -4 0 ... 0\n", out)
  end)

  it("refuse orders outside 1..GL_MAX_EVAL_ORDER, strides that read past the table and an empty domain", function()
    assert.equal("inline.lua:3: bad argument #5 to 'glMap1f' (the order must be 1 to GL_MAX_EVAL_ORDER (30), got 31)",
      fails("glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, {})"))
    assert.equal("inline.lua:3: bad argument #6 to 'glMap1f' (the orders and strides reach value 12 but the table "
      .. "holds 9 (C would read past its array))", fails("glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}})"))
    assert.equal("inline.lua:3: bad argument #3 to 'glMap2d' (the domain is empty: u1 == u2 (GL would raise "
      .. "GL_INVALID_VALUE))", fails("glMap2d(GL_MAP2_VERTEX_3, 1, 1, 3, 2, 0, 1, 6, 2, {})"))
    assert.equal("inline.lua:3: glEvalMesh2: 4198401 grid points in one mesh, more than 4194304 (one C call the time "
      .. "budget can't stop); draw it in parts or use a coarser glMapGrid", fails("glEvalMesh2(GL_FILL, 0, 2048, 0, 2048)"))
    -- An order-30x30 map on a 1024x1024 grid ran 27 s inside one glEvalMesh2.
    local order30 = "local p = {} for i = 1, 30 * 30 * 3 do p[i] = i % 7 end\n"
      .. "glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 30, 0, 1, 90, 30, p) glEnable(GL_MAP2_VERTEX_3)\n"
      .. "glMapGrid2f(1024, 0, 1, 1024, 0, 1)\n"
    assert.equal("inline.lua:6: glEvalMesh2: 1050625 grid points times the enabled maps' orders (uorder x vorder "
      .. "summed, more with GL_AUTO_NORMAL) is 945562500, more than 67108864 (one C call the time budget can't "
      .. "stop); draw it in parts, use a coarser glMapGrid or lower the maps' orders",
      fails(order30 .. "glEvalMesh2(GL_FILL, 0, 1024, 0, 1024)"))
    assert.equal("inline.lua:6: glEvalMesh2: 16641 grid points times the enabled maps' orders (uorder x vorder "
      .. "summed, more with GL_AUTO_NORMAL) is 127303650, more than 67108864 (one C call the time budget can't "
      .. "stop); draw it in parts, use a coarser glMapGrid or lower the maps' orders",
      fails(order30 .. "glEnable(GL_AUTO_NORMAL) glEvalMesh2(GL_FILL, 0, 128, 0, 128)"))
  end)

  it("glPushAttrib(GL_EVAL_BIT) keeps GL_AUTO_NORMAL and the maps' enables; glGetMap gives one value as itself", function()
    local R = scene.state([[
glMap1d(GL_MAP1_VERTEX_3, 0, 2, 3, 2, {0, 0, 0, 1, 1, 1})
glPushAttrib(GL_EVAL_BIT)
glEnable(GL_AUTO_NORMAL) glEnable(GL_MAP1_VERTEX_3)
emit("inside", {glIsEnabled(GL_AUTO_NORMAL), glIsEnabled(GL_MAP1_VERTEX_3)})
glPopAttrib()
emit("after", {glIsEnabled(GL_AUTO_NORMAL), glIsEnabled(GL_MAP1_VERTEX_3)})
emit("order", glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER))
emit("domain", glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN))]])
    assert.same({true, true}, R.inside)
    assert.same({false, false}, R.after)
    assert.equal(2, R.order)
    assert.same({0, 2}, R.domain)
  end)
end)
