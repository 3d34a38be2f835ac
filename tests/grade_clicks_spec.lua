-- Grading views with clicks: the spec's clicks field, checked with the
-- spec's file and line in every error, and the grader clicking a picking
-- reference by itself when there is no spec.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local temp = require "helpers.temp"
local specs = require "glsandbox.grade_spec"
local views = require "glsandbox.grade_views"
local gs = require "glsandbox"

local ROOT = here .. "/.."
local PICKING = ROOT .. "/examples/picking/solution.lua"

-- Loads a spec whose views are `views_text` (Lua source, one view a line
-- from line 3); returns the error's message, or nil and the spec.
local function load(views_text)
  local path = temp.file("spec.lua", "return {\n  views = {\n" .. views_text ..
    "  },\n  tests = {{name = 't', view = 'v', points = 1}},\n}\n")
  local ok, value = pcall(specs.load, path)
  if ok then return nil, value end
  assert.is_true(specs.is_spec_error(value), tostring(value))
  return value.message:gsub("^" .. path:gsub("%p", "%%%0"), "spec.lua"), nil
end

describe("a view's clicks in a grading spec", function()
  it("are kept in order, with the left button by default, and named in the view's label", function()
    local err, spec = load("    {name = 'v', own = true, size = 64, clicks = {{x = 1, y = 2}, {x = 63, y = 0, button = 'right'}}},\n")
    assert.is_nil(err)
    local v = spec.views[1]
    assert.are.same({{x = 1, y = 2, button = "left"}, {x = 63, y = 0, button = "right"}}, v.clicks)
    assert.are.equal("the script's own view after clicks at (1, 2), then (63, 0) with the right button", v.label)
  end)

  it("refuse a click outside the view, naming the spec's line and the click", function()
    assert.are.equal("spec.lua:3: views[1].clicks[1]: the click (64, 10) is outside the view's 64x64 pixels: x in " ..
      "0..63 and y in 0..63, y counted from the top as GLUT gives it",
      load("    {name = 'v', own = true, size = 64, clicks = {{x = 64, y = 10}}},\n"))
  end)

  it("name the line of the very click, when the clicks take several lines", function()
    assert.are.equal("spec.lua:6: views[2].clicks[2]: button must be \"left\", \"middle\" or \"right\", not 'wheel'",
      load("    {name = 'w', own = true, clicks = {{x = 1, y = 1}}},\n" ..
           "    {name = 'v', own = true, clicks = {\n" ..
           "      {x = 1, y = 1},\n" ..
           "      {x = 2, y = 2, button = 'wheel'},\n" ..
           "    }},\n"))
  end)

  it("name the click's line whatever the field order, the line breaks and the comments around it", function()
    -- The clicks before the name, the name on the next line, a comment that
    -- reads like the view, and another view with clicks after it.
    assert.are.equal("spec.lua:4: views[1].clicks[1]: the click (500, 1) is outside the view's 256x256 pixels: x in " ..
      "0..255 and y in 0..255, y counted from the top as GLUT gives it",
      load("    -- {name = 'v', clicks = {{x = 1, y = 1}}} was the old view\n" ..
           "    {own = true, clicks = {{x = 500, y = 1}},\n" ..
           "     name = 'v'},\n" ..
           "    {name = 'q', own = true, clicks = {{x = 1, y = 1}}},\n"))
  end)

  it("refuse coordinates that are not whole numbers, unknown fields and an empty list", function()
    assert.are.equal("spec.lua:3: views[1].clicks[1]: x must be a whole number of pixels, not 1.5",
      load("    {name = 'v', own = true, clicks = {{x = 1.5, y = 1}}},\n"))
    assert.are.equal("spec.lua:3: views[1].clicks[1]: y must be a whole number of pixels, not string",
      load("    {name = 'v', own = true, clicks = {{x = 1, y = '1'}}},\n"))
    assert.are.equal("spec.lua:3: views[1].clicks[1]: unknown field 'z' (a click has x, y and button)",
      load("    {name = 'v', own = true, clicks = {{x = 1, y = 1, z = 0}}},\n"))
    assert.are.equal("spec.lua:3: views[1]: clicks must be a list of 1..16 clicks {x = X, y = Y, button = \"left\"}",
      load("    {name = 'v', own = true, clicks = {}},\n"))
  end)

  it("move with the view when grade --size changes it", function()
    assert.are.same({{x = 127, y = 1, button = "left"}, {x = 51, y = 99, button = "middle"}},
      specs.scale_clicks({{x = 63, y = 0, button = "left"}, {x = 25, y = 49, button = "middle"}}, {64, 50}, {128, 100}))
  end)
end)

describe("the default views of a reference with a mouse callback", function()
  it("click well inside each object on screen, and beside them all", function()
    local frame = assert(gs.render(PICKING, {size = 128, trace = true}))
    local points, nothing = views.click_points(frame, frame:trace())
    assert.are.equal(4, #points)
    for _, p in ipairs(points) do
      -- Inside a surface: every pixel 3 around has the centre's colour.
      local r0, g0, b0 = frame:pixel(p.x, 127 - p.y)
      for dy = -3, 3 do
        for dx = -3, 3 do
          local r, g, b = frame:pixel(p.x + dx, 127 - p.y - dy)
          assert.is_true(math.abs(r - r0) <= 8 and math.abs(g - g0) <= 8 and math.abs(b - b0) <= 8)
        end
      end
    end
    -- The cube's centre, its first click, is where the lab's spec clicks it.
    assert.is_true(math.abs(points[2].x - 35) <= 3 and math.abs(points[2].y - 25) <= 3)
    assert.are.equal(1, frame:depth(nothing.x, 127 - nothing.y))
  end)

  it("are the own view and a view per click, each a colour compare", function()
    local spec = specs.default(false, true, {from = {name = "own", own = true, label = "the script's own view"},
      size = {128, 128}, points = {{x = 10, y = 20}, {x = 30, y = 40}}, nothing = {x = 1, y = 1}})
    local names = {}
    for i, v in ipairs(spec.views) do names[i] = v.name end
    assert.are.same({"own", "click-1", "click-2", "click-away"}, names)
    assert.are.same({{x = 10, y = 20, button = "left"}, {x = 1, y = 1, button = "left"}}, spec.views[4].clicks)
    assert.are.equal(4, #spec.tests)
    assert.are.equal("Colour the script's own view after a click at (30, 40)", spec.tests[3].name)
  end)
end)
