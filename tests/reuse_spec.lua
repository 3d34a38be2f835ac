-- A GL context kept for reuse (the grader renders a submission's views in
-- one context) must be indistinguishable from a fresh one: every readable
-- piece of state, and every pixel.

local gs = require "glsandbox"

local function dump(opts)
  local frame, err = gs.render("tests/data/state_dump.lua", opts)
  assert(frame, err and err.message)
  return frame.output
end

local function lines(text)
  local t = {}
  for line in text:gmatch("[^\n]+") do t[#t + 1] = line end
  return t
end

describe("a reused context", function()
  it("reads back exactly the state of a fresh context after a script changed everything", function()
    local fresh = lines(dump({}))
    assert.is_true(#fresh > 150, "the dump should cover the state tables, got " .. #fresh .. " lines")
    local dirty, err = gs.render("tests/data/state_dirty.lua", {reuse_context = true})
    assert(dirty, err and err.message)
    local reused = lines(dump({reuse_context = true}))
    local differ = {}
    for i = 1, math.max(#fresh, #reused) do
      if fresh[i] ~= reused[i] then
        differ[#differ + 1] = ("fresh %s | reused %s"):format(fresh[i], reused[i])
      end
    end
    assert(#differ == 0, "state left behind:\n" .. table.concat(differ, "\n"))
  end)

  it("renders every lab step pixel for pixel as a fresh context does", function()
    local steps = {"lab", "step1_reflected_cube", "step2_blend", "step3_stencil", "solution"}
    for _, step in ipairs(steps) do
      local path = "examples/reflection/" .. step .. ".lua"
      local fresh = assert(gs.render(path, {size = 96}))
      assert(gs.render("tests/data/state_dirty.lua", {reuse_context = true}))
      local reused = assert(gs.render(path, {size = 96, reuse_context = true}))
      local colour = gs.compare(fresh, reused, {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false})
      assert.are.equal(0, colour.mismatched, step .. ": colour differs in " .. colour.mismatched .. " pixels")
      if fresh.stencil_bits > 0 then
        local stencil = gs.compare(fresh, reused, {buffer = "stencil", slack = 0, allowed = 0})
        assert.are.equal(0, stencil.mismatched, step .. ": stencil differs")
      end
    end
  end)
end)
