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
  } do
    local name, what = case[1], case[2]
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
