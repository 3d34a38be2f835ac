-- The reflection lab's steps, rendered from above and from below the floor
-- and probed on colour and stencil.
--
-- The probes are world points of the lab's geometry (a red floor |x|, |z| <=
-- 1.5 in y = 0, a cube of edge 1 centred at (0, 1, 0), its reflection
-- centred at (0, -1, 0)), projected to pixels with the matrices the host
-- loads for each camera, so they follow the camera if it changes. Each probe
-- also checks its own premise (where its line of sight crosses the floor's
-- plane), so a camera that no longer sees the point that way fails loudly.
-- Colour tolerance: 4 levels (llvmpipe moves 2-3 between CPUs); stencil exact.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local gs = require "glsandbox"

local LAB = scene.ROOT .. "/examples/reflection/"
local STEPS = {"lab", "step1_reflected_cube", "step2_blend", "step3_stencil", "solution"}
local SIZE = 256
local TOLERANCE = 4
local VIEWS = {above = {0, 2.5, 5}, below = {0, -2.5, 5}}
local FLOOR_HALF = 1.5

-- The lab's colours (drawFloor, drawCube): floor red at alpha 0.6, each
-- cube face (0.1, 0.2, 1) times its shade; the reflection shows the real
-- cube's front face (shade 1) and, mirrored to its top, the real bottom (0.45).
local FLOOR, ALPHA = {1, 0, 0}, 0.6
local FRONT = {0.1, 0.2, 1.0}
local BOTTOM = {0.045, 0.09, 0.45}
local WHITE = {255, 255, 255}

local function to8(c) return {c[1] * 255, c[2] * 255, c[3] * 255} end
local function over(src, a, dst)  -- glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
  return {src[1] * a + dst[1] * (1 - a), src[2] * a + dst[2] * (1 - a), src[3] * a + dst[3] * (1 - a)}
end
local FLOOR_OVER_WHITE = to8(over(FLOOR, ALPHA, {1, 1, 1}))
local FLOOR_OVER_FRONT = to8(over(FLOOR, ALPHA, FRONT))
local FLOOR_OVER_BOTTOM = to8(over(FLOOR, ALPHA, BOTTOM))

local frames = {}
local function render(step, view, opts)
  local key = step .. "/" .. view .. (opts and "/traced" or "")
  if not frames[key] then
    local o = {size = SIZE, eye = VIEWS[view]}
    for k, v in pairs(opts or {}) do o[k] = v end
    local frame, err = gs.render(LAB .. step .. ".lua", o)
    assert(frame, err and err.message)
    frames[key] = frame
  end
  return frames[key]
end

-- The camera's matrices as the host loads them before display().
local cameras = {}
local function camera(view)
  if not cameras[view] then
    local text = assert(scene.read(LAB .. "solution.lua"))
    local source = scene.with_emit(text .. [[

function display()
  emit("projection", glGetDoublev(GL_PROJECTION_MATRIX))
  emit("modelview", glGetDoublev(GL_MODELVIEW_MATRIX))
  emit("viewport", glGetIntegerv(GL_VIEWPORT))
end
]])
    local frame, err, extras = gs.render(LAB .. "solution.lua", {source = source, size = SIZE, eye = VIEWS[view]})
    assert(frame, err and err.message)
    cameras[view] = scene.parse(extras.output)
  end
  return cameras[view]
end

-- The pixel a world point projects to.
local function pixel_of(view, point)
  local c = camera(view)
  local x, y = scene.project(point, c.projection, c.modelview, c.viewport)
  return math.floor(x), math.floor(y)
end

-- Where the line from the eye through point crosses y = 0, and whether
-- that is on the floor.
local function crossing(view, point)
  local e = VIEWS[view]
  local t = e[2] / (e[2] - point[2])
  local x, z = e[1] + (point[1] - e[1]) * t, e[3] + (point[3] - e[3]) * t
  return math.abs(x) < FLOOR_HALF and math.abs(z) < FLOOR_HALF, x, z
end

local function assert_colour(frame, view, point, want, what)
  local x, y = pixel_of(view, point)
  local r, g, b = frame:pixel(x, y)
  local ok = math.abs(r - want[1]) <= TOLERANCE and math.abs(g - want[2]) <= TOLERANCE
    and math.abs(b - want[3]) <= TOLERANCE
  assert.is_true(ok, ("%s: pixel (%d, %d) is %d, %d, %d; expected %.0f, %.0f, %.0f +- %d")
    :format(what, x, y, r, g, b, want[1], want[2], want[3], TOLERANCE))
end

-- Probe points, each with the premise that makes its expected colour right.
local REFLECTED_FRONT_ON_FLOOR = {0, -0.6, 0.5}    -- seen from above through the floor
local REFLECTED_TOP_ON_FLOOR = {0, -0.5, 0.25}     -- the mirrored bottom face, through the floor
local REFLECTED_FRONT_OFF_FLOOR = {0, -1.2, 0.5}   -- seen from above past the floor's front edge
local FLOOR_CORNER = {1.2, 0, 1.2}                 -- floor with nothing behind it
local CUBE_FRONT_OVER_FLOOR = {0, 0.6, 0.5}        -- the real cube, with the floor behind it
local CUBE_FRONT_OVER_SKY = {0, 1.2, 0.5}          -- the real cube, with the background behind it
local REFLECTED_FRONT_FROM_BELOW = {0, -1.2, 0.5}  -- seen directly from below, background behind
local REFLECTED_FRONT_BELOW_FLOOR = {0, -0.6, 0.5} -- seen from below with the floor behind it

describe("the probes' premises", function()
  it("hold for the lab's camera", function()
    assert.is_true((crossing("above", REFLECTED_FRONT_ON_FLOOR)), "the reflected front face is seen through the floor")
    assert.is_true((crossing("above", REFLECTED_TOP_ON_FLOOR)), "the reflected top face is seen through the floor")
    assert.is_false((crossing("above", REFLECTED_FRONT_OFF_FLOOR)), "that part of the reflection lies past the floor")
    assert.is_true((crossing("above", CUBE_FRONT_OVER_FLOOR)), "the floor is behind this part of the cube")
    assert.is_false((crossing("above", CUBE_FRONT_OVER_SKY)), "the background is behind this part of the cube")
    -- from below the eye is under the floor: the ray's crossing is behind the point
    assert.is_false((crossing("below", REFLECTED_FRONT_FROM_BELOW)), "nothing but background behind it")
    assert.is_true((crossing("below", REFLECTED_FRONT_BELOW_FLOOR)), "the floor behind it")
  end)
end)

describe("from above", function()
  it("the solution shows the reflection through the floor, blended with its red", function()
    local f = render("solution", "above")
    assert_colour(f, "above", REFLECTED_FRONT_ON_FLOOR, FLOOR_OVER_FRONT, "reflected front face under the floor")
    assert_colour(f, "above", REFLECTED_TOP_ON_FLOOR, FLOOR_OVER_BOTTOM, "reflected top face under the floor")
  end)

  it("the solution cuts the reflection off at the floor's edge: background where it would lie outside", function()
    local f = render("solution", "above")
    assert_colour(f, "above", REFLECTED_FRONT_OFF_FLOOR, WHITE, "reflection past the floor's edge")
    -- everywhere off the floor (stencil 0) the solution is the lab, which has no reflection at all
    local lab = render("lab", "above")
    local differ = f:count{where = function(r, g, b, _, x, y)
      if f:stencil(x, y) ~= 0 then return false end
      local lr, lg, lb = lab:pixel(x, y)
      return math.abs(r - lr) > TOLERANCE or math.abs(g - lg) > TOLERANCE or math.abs(b - lb) > TOLERANCE
    end}
    assert.are.equal(0, differ, "pixels off the floor that differ from the lab without reflection")
  end)

  it("the stencil is 1 exactly where the floor's top is visible, and 0 elsewhere", function()
    local f = render("solution", "above")
    -- the floor alone, drawn with the stencil pass's culling, in flat red
    local floor_only = scene.read(LAB .. "solution.lua") .. [[

function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glDisable(GL_DEPTH_TEST)
  glEnable(GL_CULL_FACE)
  drawFloor()
end
]]
    local floor, err = gs.render(LAB .. "solution.lua", {source = floor_only, size = SIZE, eye = VIEWS.above})
    assert(floor, err and err.message)
    local floor_pixels = floor:count{color = to8(FLOOR), tolerance = 0}
    assert.is_true(floor_pixels > SIZE * SIZE / 8, "the floor covers a good part of the frame: " .. floor_pixels)
    assert.are.equal(floor_pixels, (f:count{stencil = 1}))
    assert.are.equal(floor_pixels, (f:count{nonzero_stencil = true}))
    local misplaced = floor:count{where = function(r, g, b, _, x, y)
      return (r == 255 and g == 0 and b == 0) ~= (f:stencil(x, y) == 1)
    end}
    assert.are.equal(0, misplaced, "pixels where the stencil and the floor disagree")
  end)

  it("step 1 shows the reflected cube, also where it lies outside the floor, and hides it behind the opaque floor", function()
    local f = render("step1_reflected_cube", "above")
    assert_colour(f, "above", REFLECTED_FRONT_OFF_FLOOR, to8(FRONT), "reflected cube past the floor")
    assert_colour(f, "above", REFLECTED_FRONT_ON_FLOOR, to8(FLOOR), "floor in front of the reflection")
    assert_colour(render("lab", "above"), "above", REFLECTED_FRONT_OFF_FLOOR, WHITE, "the lab has no reflection")
  end)

  it("step 2 shows the floor semi-transparent: the background and the reflection show through it", function()
    local f = render("step2_blend", "above")
    assert_colour(f, "above", FLOOR_CORNER, FLOOR_OVER_WHITE, "floor over the background")
    assert_colour(render("step1_reflected_cube", "above"), "above", FLOOR_CORNER, to8(FLOOR), "step 1's floor is opaque")
    assert_colour(f, "above", REFLECTED_FRONT_ON_FLOOR, FLOOR_OVER_FRONT, "reflection through the floor")
    assert_colour(f, "above", REFLECTED_FRONT_OFF_FLOOR, to8(FRONT), "the reflection still lies outside the floor")
  end)

  it("step 3, with the stencil test left on, hides the real cube outside the floor", function()
    local f = render("step3_stencil", "above")
    assert_colour(f, "above", CUBE_FRONT_OVER_SKY, WHITE, "real cube outside the floor")
    assert_colour(f, "above", CUBE_FRONT_OVER_FLOOR, to8(FRONT), "real cube over the floor")
    assert_colour(f, "above", REFLECTED_FRONT_OFF_FLOOR, WHITE, "the reflection is cut off")
    local solution = render("solution", "above")
    assert_colour(solution, "above", CUBE_FRONT_OVER_SKY, to8(FRONT), "the solution shows the whole cube")
    assert_colour(solution, "above", CUBE_FRONT_OVER_FLOOR, to8(FRONT), "the solution shows the whole cube")
  end)
end)

describe("from below", function()
  it("the solution's reflection is gone: its draw changes no pixel, and the floor shows the background", function()
    local f = render("solution", "below")
    assert_colour(f, "below", REFLECTED_FRONT_FROM_BELOW, WHITE, "no reflected cube against the background")
    assert_colour(f, "below", REFLECTED_FRONT_BELOW_FLOOR, FLOOR_OVER_WHITE, "no reflected cube in front of the floor")
    -- the mirrored draw (negative modelview determinant) is drawn from above and masked away from below
    local function mirrored(frame)
      local found = {}
      for _, d in ipairs(frame:trace().draws) do
        if d.modelview_determinant < 0 then found[#found + 1] = d end
      end
      assert.are.equal(1, #found, "one mirrored draw")
      return found[1]
    end
    assert.are.equal(0, mirrored(render("solution", "below", {trace = true})).changed_color)
    assert.is_true(mirrored(render("solution", "above", {trace = true})).changed_color > 0)
  end)

  it("the stencil stays 0: the floor's top faces away and is culled", function()
    assert.are.equal(SIZE * SIZE, (render("solution", "below"):count{stencil = 0}))
    assert.are.equal(SIZE * SIZE, (render("step3_stencil", "below"):count{stencil = 0}))
  end)

  it("steps 1 and 2 still show the reflected cube, with the stencil that hides it still to come", function()
    for _, step in ipairs({"step1_reflected_cube", "step2_blend"}) do
      local f = render(step, "below")
      assert_colour(f, "below", REFLECTED_FRONT_FROM_BELOW, to8(FRONT), step .. ": reflected cube")
      assert_colour(f, "below", REFLECTED_FRONT_BELOW_FLOOR, to8(FRONT), step .. ": reflected cube in front of the floor")
    end
  end)

  it("step 3 draws nothing but the background: with no stencil tagged and the test left on, every draw fails it", function()
    local f = render("step3_stencil", "below")
    assert.are.equal(SIZE * SIZE, (f:count{color = WHITE, tolerance = 0}))
  end)
end)

describe("every step", function()
  it("renders from above and from below without an error; the lab and the solution without a warning", function()
    for _, step in ipairs(STEPS) do
      for view in pairs(VIEWS) do
        local frame, err, extras = gs.render(LAB .. step .. ".lua", {size = 32, eye = VIEWS[view]})
        assert.is_nil(err and err.message, step .. " " .. view)
        assert.is_truthy(frame)
        if step == "lab" or step == "solution" then assert.are.same({}, extras.warnings, step .. " " .. view) end
      end
    end
  end)
end)
