-- The rest of fixed-function GL 1.x: every per-vertex form, fog, clip
-- planes, stipple, point parameters, multisample, vertex arrays and the
-- accumulation buffer. Each area has a C twin in tests/twins that renders
-- bit for bit what its Lua translation renders; the rest checks the Lua
-- forms' arguments, their errors at the script's line and their state.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local gs = require "glsandbox"
local temp = require "helpers.temp"

local TWINS = scene.ROOT .. "/tests/twins"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}
local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- {====== the C twins

local built, build_log
local function build_twins()
  if built ~= nil then return built end
  local log = temp.path("build.log")
  built = os.execute(("cd %s && make -s -f tests/twins/Makefile >%s 2>&1"):format(q(scene.ROOT), q(log))) == true
  build_log = scene.read(log) or ""
  return built
end

describe("the fixed-function twins", function()
  for _, case in ipairs{
    {"vertex_forms", "every type of glVertex, glColor, glNormal, glTexCoord and glEdgeFlag, scaled by GL"},
    {"fog_teapots", "linear and GL_EXP2 fog over two rows of teapots"},
    {"clip_sphere", "two clip planes cutting a sphere, one set under a rotation and read back"},
    {"stipple", "line stipple patterns and factors, glPushAttrib(GL_LINE_BIT), a 128-byte polygon mask"},
    {"accum_aa", "an antialiased scene from eight jittered passes averaged with glAccum", accum = true},
    {"arrays_mesh", "a grid by glDrawElements (its colour table changed between draws), a lit cube by glDrawArrays"},
  } do
    local name, what = case[1], case[2]
    -- The C twins render through OSMesa. EGL's configs have no accumulation
    -- buffer, so on EGL the accumulation twin's Lua side must stop at its
    -- first glAccum with the message that names the backend to use instead.
    if case.accum and gs.backend() ~= "osmesa" then
      it(name .. ".lua on the " .. gs.backend() .. " backend, which has no accumulation buffer, stops at glAccum "
        .. "and names the backend that has one", function()
        local got, err = gs.render(TWINS .. "/" .. name .. ".lua", {frames = 1})
        assert.is_nil(got)
        assert.equal("./tests/twins/accum_aa.lua:39: glAccum: GL_INVALID_OPERATION: this backend gave no accumulation "
          .. "buffer for GLUT_ACCUM; render with --backend osmesa", (err.message:gsub("^.*/tests/twins/", "./tests/twins/")))
      end)
      goto next_case
    end
    it(name .. ".lua (" .. what .. ") renders bit for bit what " .. name .. ".c renders", function()
      assert(build_twins(), build_log)
      local png = temp.path(name .. ".png")
      assert(os.execute(("TWIN_FRAMES=1 TWIN_OUT=%s %s/build/twins/%s-headless"):format(q(png), q(scene.ROOT), name)) == true)
      local want = assert(gs.load_png(png))
      local got, err, extras = gs.render(TWINS .. "/" .. name .. ".lua", {frames = 1})
      assert(got, err and err.message)
      assert.same({}, extras.warnings)
      assert.same({want.width, want.height}, {got.width, got.height})
      local r = gs.compare(got, want, EXACT)
      assert.equal(0, r.mismatched, name .. ": max difference " .. tostring(r.max_diff))
      local r0, g0, b0 = got:pixel(0, 0)
      assert(got:count{color = {r0, g0, b0}} < got.width * got.height - 100, name .. " draws more than its clear colour")
    end)
    ::next_case::
  end
end)

-- }======

-- {====== per-vertex forms

describe("the per-vertex forms", function()
  it("pass the C type to GL, which scales the integer types as the GL specification says", function()
    local R = scene.state([[
  glColor3b(127, -128, 0) emit("b", glGetDoublev(GL_CURRENT_COLOR))
  glColor4us(65535, 0, 32768, 65535) emit("us", glGetDoublev(GL_CURRENT_COLOR))
  glColor3uiv({4294967295, 0, 0}) emit("ui", glGetDoublev(GL_CURRENT_COLOR))
  glNormal3s(32767, 0, -32768) emit("n", glGetDoublev(GL_CURRENT_NORMAL))
  glTexCoord3iv({1, -2, 3}) emit("t", glGetDoublev(GL_CURRENT_TEXTURE_COORDS))
  glEdgeFlag(0) emit("e", glGetBooleanv(GL_EDGE_FLAG))
]])
    local function near(want, got)
      for i = 1, #want do assert(math.abs(want[i] - got[i]) < 1e-6, ("%d: %s vs %s"):format(i, want[i], got[i])) end
    end
    -- Colours: c / (2^b - 1) for unsigned, (2c + 1) / (2^b - 1) for signed.
    near({1, (2 * -128 + 1) / 255, 1 / 255, 1}, R.b)
    near({1, 0, 32768 / 65535, 1}, R.us)
    near({1, 0, 0, 1}, R.ui)
    near({1, 1 / 65535, -1}, R.n)
    near({1, -2, 3, 1}, R.t)
    assert.is_false(R.e)
  end)

  it("glVertex3dv is a value like any other function, passed and called later", function()
    local frame = assert(scene.render([[
local emit_vertex = glVertex3dv
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glBegin(GL_TRIANGLES)
  for _, v in ipairs({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}) do emit_vertex(v) end
  glEnd()
end
]]))
    local r = frame:pixel(8, 6)
    assert.equal(255, r)
  end)

  for _, case in ipairs{
    {"glColor3ub(1, 2, 256)", "bad argument #3 to 'glColor3ub' (256 is out of range [0, 255])"},
    {"glVertex2s(1, 40000)", "bad argument #2 to 'glVertex2s' (40000 is out of range [-32768, 32767])"},
    {"glNormal3bv({1, 2, -129})", "element 3 (-129) is out of range [-128, 127]"},
    {"glTexCoord2dv({1})", "table of 2 numbers expected, got 1"},
    {"glColor4fv({1, 2, 'x', 4})", "element 3 is string, number expected"},
    {"glVertex3fv({1, 2, 1e300})", "element 3 (1e+300) overflows a GLfloat; use the 'd' form of the call"},
    {"glVertex4i(1, 2, 3)", "number expected, got no value"},
    {"glEdgeFlagv({'yes'})", "element 1 is string, boolean (GL_TRUE or GL_FALSE) expected"},
  } do
    it("refuse " .. case[1] .. " at its line", function()
      local err = scene.fail(scene.source("  glBegin(GL_POINTS)\n  " .. case[1] .. "\n  glEnd()"))
      assert.matches(scene.CHUNK .. ":4:", err.message, 1, true)  -- the header, then display()
      assert.matches(case[2], err.message, 1, true)
    end)
  end
end)

-- }======

-- {====== fog, clip planes, stipple, point parameters, multisample

describe("fog", function()
  it("keeps every value as GL state, read back by its glGet name and restored by glPopAttrib(GL_FOG_BIT)", function()
    local R = scene.state([[
  glFogi(GL_FOG_MODE, GL_EXP2) glFogf(GL_FOG_DENSITY, 0.25) glFogfv(GL_FOG_START, 2) glFogiv(GL_FOG_END, {9})
  glFogfv(GL_FOG_COLOR, {0.5, 0.25, 1, 1}) glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD) glFogCoordf(3)
  emit("mode", glGetIntegerv(GL_FOG_MODE)) emit("density", glGetFloatv(GL_FOG_DENSITY))
  emit("start", glGetFloatv(GL_FOG_START)) emit("end", glGetFloatv(GL_FOG_END))
  emit("color", glGetFloatv(GL_FOG_COLOR)) emit("src", glGetIntegerv(GL_FOG_COORD_SRC))
  emit("coord", glGetFloatv(GL_CURRENT_FOG_COORD))
  glPushAttrib(GL_FOG_BIT) glFogi(GL_FOG_MODE, GL_LINEAR) glFogf(GL_FOG_DENSITY, 3) glPopAttrib()
  emit("mode2", glGetIntegerv(GL_FOG_MODE)) emit("density2", glGetFloatv(GL_FOG_DENSITY))
]])
    assert.equal(0x0801, R.mode)  -- GL_EXP2
    assert.equal(0.25, R.density)
    assert.same({2, 9}, {R.start, R["end"]})
    assert.same({0.5, 0.25, 1, 1}, R.color)
    assert.equal(0x8451, R.src)  -- GL_FOG_COORD
    assert.equal(3, R.coord)
    assert.same({0x0801, 0.25}, {R.mode2, R.density2})
  end)

  it("gives GL's error at the line for a negative density, and its own for GL_FOG_COLOR's count", function()
    local err = scene.fail(scene.source("  glFogf(GL_FOG_DENSITY, -1)"))
    assert.matches("inline.lua:3: glFogf: GL_INVALID_VALUE", err.message, 1, true)
    err = scene.fail(scene.source("  glFogf(GL_FOG_COLOR, 1)"))
    assert.matches("inline.lua:3: bad argument #1 to 'glFogf' (GL_FOG_COLOR takes 4 values: use glFogfv", err.message, 1, true)
    err = scene.fail(scene.source("  glFogfv(GL_FOG_COLOR, {1, 1, 1})"))
    assert.matches("table of 4 numbers expected, got 3", err.message, 1, true)
    err = scene.fail(scene.source("  glFogi(GL_FOG_MODE, GL_LESS)"))
    assert.matches("inline.lua:3: glFogi: GL_INVALID_ENUM", err.message, 1, true)
  end)
end)

describe("clip planes", function()
  it("reach every plane GL_MAX_CLIP_PLANES gives, and refuse the next with the range", function()
    local R = scene.state([[
  local max = glGetIntegerv(GL_MAX_CLIP_PLANES)
  emit("max", max)
  glClipPlane(GL_CLIP_PLANE0 + max - 1, {1, 2, 3, 4})
  emit("last", glGetClipPlane(GL_CLIP_PLANE0 + max - 1))
  glPushAttrib(GL_TRANSFORM_BIT) glClipPlane(GL_CLIP_PLANE0 + max - 1, {0, 0, 0, 0}) glPopAttrib()
  emit("popped", glGetClipPlane(GL_CLIP_PLANE0 + max - 1))
  emit("ok", pcall(glClipPlane, GL_CLIP_PLANE0 + max, {0, 0, 0, 0}))
]])
    assert(R.max >= 6)
    assert.same({1, 2, 3, 4}, R.last)
    assert.same({1, 2, 3, 4}, R.popped)
    assert.is_false(R.ok)
    local err = scene.fail(scene.source("  glClipPlane(GL_CLIP_PLANE0 + 99, {0, 0, 0, 0})"))
    assert.matches("inline.lua:3: bad argument #1 to 'glClipPlane' (12387 is no clip plane", err.message, 1, true)
  end)
end)

describe("stipple", function()
  it("takes the polygon mask as a string or a table, returns it as a string, whatever the pixel store says", function()
    local R = scene.state([[
  local t = {}
  for i = 1, 128 do t[i] = (i * 37) % 256 end
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8) glPixelStorei(GL_UNPACK_ROW_LENGTH, 100) glPixelStorei(GL_PACK_SKIP_ROWS, 5)
  glPolygonStipple(t)
  local back = glGetPolygonStipple()
  emit("same", back == string.char(table.unpack(t)))
  glPolygonStipple(string.rep("\170", 128))
  emit("s", glGetPolygonStipple() == string.rep("\170", 128))
  emit("align", glGetIntegerv(GL_UNPACK_ALIGNMENT))
  glLineStipple(3, 0xF0F0)
  emit("pattern", glGetIntegerv(GL_LINE_STIPPLE_PATTERN)) emit("repeat", glGetIntegerv(GL_LINE_STIPPLE_REPEAT))
]])
    assert.is_true(R.same)
    assert.is_true(R.s)
    assert.equal(8, R.align)
    assert.same({0xF0F0, 3}, {R.pattern, R["repeat"]})
    local err = scene.fail(scene.source("  glPolygonStipple(string.rep('x', 127))"))
    assert.matches("inline.lua:3: bad argument #1 to 'glPolygonStipple' (a mask is 32x32 bits, 128 bytes: this string has 127)",
      err.message, 1, true)
    err = scene.fail(scene.source("  glLineStipple(1, 0x10000)"))
    assert.matches("65536 is out of range [0, 65535]", err.message, 1, true)
  end)
end)

describe("point parameters and multisample", function()
  it("keep the point parameters as GL state and name the pnames they take", function()
    local R = scene.state([[
  glPointParameterf(GL_POINT_SIZE_MIN, 2) glPointParameteri(GL_POINT_SIZE_MAX, 9)
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, {1, 0.5, 0.25})
  emit("min", glGetFloatv(GL_POINT_SIZE_MIN)) emit("max", glGetFloatv(GL_POINT_SIZE_MAX))
  emit("att", glGetFloatv(GL_POINT_DISTANCE_ATTENUATION))
  glSampleCoverage(0.5, GL_TRUE)
  emit("cov", glGetFloatv(GL_SAMPLE_COVERAGE_VALUE)) emit("inv", glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT))
]])
    assert.same({2, 9}, {R.min, R.max})
    assert.same({1, 0.5, 0.25}, R.att)
    assert.same({0.5, true}, {R.cov, R.inv})
    local err = scene.fail(scene.source("  glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1)"))
    assert.matches("GL_POINT_DISTANCE_ATTENUATION takes 3 values", err.message, 1, true)
    err = scene.fail(scene.source("  glPointParameterf(GL_FOG, 1)"))
    assert.matches("inline.lua:3: bad argument #1 to 'glPointParameterf' (not a point parameter", err.message, 1, true)
  end)

  it("GLUT_MULTISAMPLE where the backend has no sample buffers: GL_SAMPLE_BUFFERS is 0 and a warning says so", function()
    local R, _, extras = scene.state([[
  emit("buffers", glGetIntegerv(GL_SAMPLE_BUFFERS))
]], {header = "glutInitDisplayMode(GLUT_RGB | GLUT_MULTISAMPLE)\n"})
    if R.buffers == 0 then
      assert.equal(1, #extras.warnings)
      assert.matches("GLUT_MULTISAMPLE: the %w+ backend gives no multisample buffers", extras.warnings[1])
    else
      assert.same({}, extras.warnings)
    end
    local R2 = scene.state([[ emit("buffers", glGetIntegerv(GL_SAMPLE_BUFFERS)) ]])
    assert.equal(0, R2.buffers)
  end)
end)

-- }======

-- {====== the accumulation buffer

describe("the accumulation buffer", function()
  it("exists only with GLUT_ACCUM: GL_ACCUM_*_BITS say so, and glAccum without it is GL's error at the line", function()
    local R = scene.state([[
  emit("bits", {glGetIntegerv(GL_ACCUM_RED_BITS), glGetIntegerv(GL_ACCUM_GREEN_BITS),
                glGetIntegerv(GL_ACCUM_BLUE_BITS), glGetIntegerv(GL_ACCUM_ALPHA_BITS)})
]])
    assert.same({0, 0, 0, 0}, R.bits)
    local err = scene.fail(scene.source("  glAccum(GL_LOAD, 1)"))
    assert.matches("inline.lua:3: glAccum: GL_INVALID_OPERATION: there is no accumulation buffer; add GLUT_ACCUM",
      err.message, 1, true)
    local header = "glutInitDisplayMode(GLUT_RGB | GLUT_ACCUM)\n"
    local A, _, extras = scene.state([[
  emit("red", glGetIntegerv(GL_ACCUM_RED_BITS))
  glClearAccum(0.25, 0.5, 0.75, 1)
  glPushAttrib(GL_ACCUM_BUFFER_BIT) glClearAccum(0, 0, 0, 0) glPopAttrib()
  emit("clear", glGetFloatv(GL_ACCUM_CLEAR_VALUE))
]], {header = header})
    if A.red == 0 then
      -- A backend without accumulation buffers (EGL has none) says so.
      assert.matches("GLUT_ACCUM: the %w+ backend gives no accumulation buffer", extras.warnings[1])
    else
      assert(A.red >= 16, "16 bits a channel")
    end
    assert.same({0.25, 0.5, 0.75, 1}, A.clear)
    err = scene.fail(scene.source("  glAccum(GL_LESS, 1)", {header = header}))
    assert.matches("not an accumulation operation", err.message, 1, true)
  end)
end)

-- }======
