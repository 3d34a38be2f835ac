-- The glsandbox Lua module's own options and helpers, as tests and the
-- grader use them: timing, frames and time, supersampling, the draw limit
-- of step mode, buffer PNGs, compare and triptych, structured errors, and
-- the test runner's TAP output.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"

local SOLUTION = "examples/reflection/solution.lua"

local function scene(body, opts)
  opts = opts or {}
  opts.source = "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)\n" .. body
  return gs.render("scene.lua", opts)
end

local function tmpname(suffix)
  return temp.path("out" .. suffix)
end

describe("gs.render", function()
  it("times each frame with timing = true", function()
    local frame, err, extras = gs.render(SOLUTION, {size = 64, frames = 5, timing = true})
    assert(frame, err and err.message)
    assert.equal(5, #extras.frame_ms)
    for _, ms in ipairs(extras.frame_ms) do assert.is_true(ms > 0 and ms < 10000) end
  end)

  it("steps frames at 1/60 s from `time`, visible through glutGet(GLUT_ELAPSED_TIME)", function()
    local frame, err = scene("function display() print(glutGet(GLUT_ELAPSED_TIME)) end",
                             {size = 8, frames = 31, time = 2})
    assert(frame, err and err.message)
    local last
    for line in frame.output:gmatch("[^\n]+") do last = line end
    assert.equal("2500", last)  -- 2 s + 30 frames of 1/60 s
  end)

  it("supersamples: same size, edges blended, closer to a finer render", function()
    local exact = assert(gs.render(SOLUTION, {size = 128, supersample = 8}))
    local one = assert(gs.render(SOLUTION, {size = 128}))
    local four = assert(gs.render(SOLUTION, {size = 128, supersample = 4}))
    assert.same({128, 128}, {four.width, four.height})
    local strict = {threshold = 3, slack = 0, allowed = 1}
    local e1 = gs.compare(one, exact, strict).mismatched
    local e4 = gs.compare(four, exact, strict).mismatched
    assert.is_true(e4 < e1, ("4x should be closer to 8x than 1x is: %d against %d pixels"):format(e4, e1))
  end)

  it("draws only the first N draws with draws = N, running every state call", function()
    -- The solution's first draw is the floor into the stencil only.
    local first = assert(gs.render(SOLUTION, {size = 64, draws = 1}))
    local white = first:count{color = {255, 255, 255}, tolerance = 0}
    assert.equal(64 * 64, white, "only the stencil pass ran, so the colour buffer is the clear colour")
    assert.is_true(first:count{nonzero_stencil = true} > 0, "the floor's top is tagged")
    local none = assert(gs.render(SOLUTION, {size = 64, draws = 0}))
    assert.equal(0, none:count{nonzero_stencil = true})
  end)

  it("reads `only` raw, so a proxy whose __len and __index answer differently each time changes nothing", function()
    local body = "function display()\n  glClear(GL_COLOR_BUFFER_BIT)\n"
      .. "  glColor3f(1, 0, 0) glRectf(-1, -1, 0, 1)\n  glColor3f(0, 1, 0) glRectf(0, -1, 1, 1)\nend\n"
    local calls = 0
    -- Before the raw reads, the first pass sized the buffer from 1 and the
    -- second wrote only[2^24 - 1]: past the end of the heap block.
    local proxy = setmetatable({2}, {
      __len = function() calls = calls + 1 return calls == 1 and 1 or 3 end,
      __index = function() calls = calls + 1 return calls == 1 and 1 or (1 << 24) end})
    local got = assert(scene(body, {size = 16, only = proxy}))
    local want = assert(scene(body, {size = 16, only = {2}}))
    assert.equal(0, calls)
    assert.equal(0, got:count{color = {255, 0, 0}, tolerance = 8})
    assert.equal(8 * 16, got:count{color = {0, 255, 0}, tolerance = 8})
    assert.equal(want:count{color = {0, 255, 0}, tolerance = 8}, got:count{color = {0, 255, 0}, tolerance = 8})
  end)

  it("returns a structured error, not a raise, for a failing script", function()
    local frame, err = scene("function display()\n  local t = nil\n  return t.x\nend\n")
    assert.is_nil(frame)
    -- Line 4: scene() puts glutInitDisplayMode on line 1.
    assert.same({"runtime", "scene.lua", 4}, {err.kind, err.source, err.line})
    assert.equal("scene.lua:4: attempt to index a nil value (local 't')", err.message)
    assert.truthy(err.traceback:find("in function 'display'", 1, true))
    assert.equal(err.message, tostring(err))
  end)
end)

describe("frame:save", function()
  it("writes the stencil as its raw values in grey", function()
    local frame = assert(gs.render(SOLUTION, {size = 64}))
    local path = tmpname(".png")
    frame:save(path, "stencil")
    local png = assert(gs.load_png(path))
    os.remove(path)
    for _, p in ipairs{{32, 20}, {2, 2}, {32, 60}} do
      local v = frame:stencil(p[1], p[2])
      local r, g, b = png:pixel(p[1], p[2])
      assert.same({v, v, v}, {r, g, b})
    end
  end)

  it("writes depth as grey that grows with distance", function()
    local frame = assert(gs.render(SOLUTION, {size = 64}))
    local path = tmpname(".png")
    frame:save(path, "depth")
    local png = assert(gs.load_png(path))
    os.remove(path)
    -- Up a column of the floor (the stencil tags its top) the floor
    -- recedes: its front row is nearer, so darker, than its back row. The
    -- cleared background is far, so white.
    local x, rows = 8, {}
    for y = 0, 63 do
      if frame:stencil(x, y) == 1 then rows[#rows + 1] = y end
    end
    assert.is_true(#rows > 4, "the floor crosses column 8")
    local front, back = rows[2], rows[#rows - 1]
    assert.is_true(frame:depth(x, front) < frame:depth(x, back))
    assert.is_true(png:pixel(x, front) < png:pixel(x, back))
    assert.equal(255, (png:pixel(1, 62)))
  end)
end)

describe("gs.compare", function()
  local a = assert(gs.render(SOLUTION, {size = 64}))

  it("passes a frame against itself with nothing mismatched", function()
    local r = gs.compare(a, a)
    assert.same({true, 0, 0, 0}, {r.passed, r.mismatched, r.slack_saved, r.max_diff})
  end)

  it("saves a one-pixel shift by the slack, and fails it without", function()
    local shifted = assert(gs.render(SOLUTION, {size = 64, eye = {0.02, 2.5, 5}}))
    local with_slack = gs.compare(a, shifted)
    local without = gs.compare(a, shifted, {slack = 0})
    assert.is_true(with_slack.slack_saved > 0)
    assert.is_true(without.mismatched > with_slack.mismatched)
  end)

  it("reports a real difference with its box and paints it red in the diff", function()
    local b = assert(gs.render("examples/reflection/step3_stencil.lua", {size = 64}))
    local r = gs.compare(a, b)
    assert.is_false(r.passed)
    assert.is_true(r.mismatched > 0)
    local x0, y0, x1, y1 = table.unpack(r.box)
    assert.is_true(x0 <= x1 and y0 <= y1)
    assert.equal(r.mismatched, (r.diff:count{color = {255, 0, 0}, tolerance = 0}))
    local t = gs.triptych(b, a, r.diff)
    assert.same({3 * 64 + 8, 64}, {t.width, t.height})
  end)
end)

describe("glsandbox test --tap", function()
  it("prints TAP lines and the plan, then the passed/failed line", function()
    local dir = temp.dir()
    local f = assert(io.open(dir .. "/tiny_spec.lua", "w"))
    f:write('describe("tiny", function() it("passes", function() assert.equal(2, 1 + 1) end) end)\n')
    f:close()
    local p = io.popen("build/glsandbox test --tap " .. dir .. " 2>&1")
    local out = p:read("a")
    p:close()
    os.execute("rm -rf " .. dir)
    assert.equal("ok 1 - tiny passes\n1..1\n1 passed, 0 failed\n", out)
  end)
end)
