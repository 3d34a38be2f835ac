-- gs.compare's diff picture: made only for a failing compare when asked
-- (diff = "failed"), the same picture either way, and white wherever no
-- pixel was compared; and the fraction of pixels it allows to differ.

local gs = require "glsandbox"

local function scene(x0)
  return ([[
glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)
function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glColor3f(0.2, 0.6, 1)
  glRectf(%g, -0.5, 0.5, 0.5)
end
]]):format(x0)
end

local function render(x0)
  return assert(gs.render("rect.lua", {source = scene(x0), size = 32}))
end

local function same_pixels(a, b)
  for y = 0, a.height - 1 do
    for x = 0, a.width - 1 do
      local p, q = {a:pixel(x, y)}, {b:pixel(x, y)}
      for k = 1, 4 do
        if p[k] ~= q[k] then return false, ("(%d, %d): %s against %s"):format(x, y, table.concat(p, ","),
          table.concat(q, ",")) end
      end
    end
  end
  return true
end

describe("gs.compare's diff", function()
  local ref, moved = render(-0.5), render(-0.25)

  it("is left out of a compare that passes when asked for only on failure", function()
    local r = gs.compare(ref, render(-0.5), {diff = "failed"})
    assert.is_true(r.passed)
    assert.is_nil(r.diff)
  end)

  it("is the same picture for a failing compare whether made always or only on failure", function()
    for _, o in ipairs({{}, {slack = 0, threshold = 0}, {within = ref, within_stencil = "zero"}}) do
      local always, failed = {diff = "always"}, {diff = "failed"}
      for k, v in pairs(o) do always[k], failed[k] = v, v end
      local a, f = gs.compare(moved, ref, always), gs.compare(moved, ref, failed)
      assert.is_false(f.passed)
      assert.same({a.mismatched, a.slack_saved, a.compared, a.max_diff}, {f.mismatched, f.slack_saved, f.compared,
        f.max_diff})
      assert(same_pixels(a.diff, f.diff))
    end
  end)

  it("is white outside the compared region, red where the frames differ inside it", function()
    local r = gs.compare(moved, ref, {region = {0, 0, 15, 31}, slack = 0, diff = "failed"})
    assert.is_false(r.passed)
    assert.same({255, 255, 255, 255}, {r.diff:pixel(31, 16)})   -- outside the region
    -- Column 8 is inside ref's rectangle (from x = 8) but not moved's (from x = 12).
    assert.same({255, 0, 0, 255}, {r.diff:pixel(8, 16)})
  end)
end)

describe("gs.compare's allowed", function()
  local ref = render(-0.5)

  it("is a fraction in 0..1: below 0 or NaN, which no compare could meet, is refused", function()
    for _, bad in ipairs({-1, 0 / 0, 1.5}) do
      local ok, err = pcall(gs.compare, ref, ref, {allowed = bad, diff = "failed"})
      assert.is_false(ok)
      assert.is_truthy(tostring(err):find("compare: allowed is the fraction of pixels that may differ, in 0..1", 1, true),
        tostring(err))
    end
    assert.is_true(gs.compare(ref, ref, {allowed = 0}).passed)
    assert.is_true(gs.compare(ref, render(-0.25), {allowed = 1}).passed)
  end)
end)
