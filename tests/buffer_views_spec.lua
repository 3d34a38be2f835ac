-- The stencil and depth pictures, headless (render/watch --buffer) as the
-- window draws them: a known stencil pattern maps to the legend's colours,
-- near and far depths to distinct grey levels in order, and --buffer all
-- puts colour, stencil and depth side by side.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"
local scene = require "helpers.scene"

local EXE = scene.ROOT .. "/build/glsandbox"
local SOLUTION = scene.ROOT .. "/examples/reflection/solution.lua"

-- The window's palette for the values 0..7, as `glsandbox run --help` names
-- it: 0 black, 1 yellow, 2 cyan, 3 magenta, 4 green, 5 orange, 6 blue, 7 lime.
local PALETTE = {
  [0] = {0, 0, 0}, {255, 225, 25}, {70, 240, 240}, {240, 50, 230}, {60, 180, 75},
  {245, 130, 48}, {0, 130, 200}, {210, 245, 60},
}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- Runs glsandbox with args; returns the exit code and its standard error.
local function run(args)
  local errf = temp.path("stderr")
  local parts = {q(EXE)}
  for _, a in ipairs(args) do parts[#parts + 1] = q(a) end
  local _, _, code = os.execute(table.concat(parts, " ") .. " >/dev/null 2>" .. q(errf))
  return code, scene.read(errf)
end

local function rgb(img, x, y)
  local r, g, b = img:pixel(x, y)
  return {r, g, b}
end

-- Eight vertical stripes across the top half, stripe k holding stencil k;
-- the bottom half, where the legend goes, is left at 0.
local STRIPES = [[
glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  glClearColor(0.2, 0.2, 0.2, 1)
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST)
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
  for k = 0, 7 do
    glStencilFunc(GL_ALWAYS, k, 0xFF)
    local x0 = -1 + k * 0.25
    glBegin(GL_QUADS)
    glVertex2f(x0, 0.2) glVertex2f(x0 + 0.25, 0.2) glVertex2f(x0 + 0.25, 1) glVertex2f(x0, 1)
    glEnd()
  end
end
]]

-- Three quads at NDC depths -0.5, 0 and 0.5 (window depth 0.25, 0.5, 0.75),
-- side by side above the legend, the rest cleared.
local DEPTHS = [[
glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH)
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
  glEnable(GL_DEPTH_TEST)
  for i, z in ipairs({-0.5, 0, 0.5}) do
    local x0 = -1 + (i - 1) * 0.6
    glBegin(GL_QUADS)
    glVertex3f(x0, 0.2, z) glVertex3f(x0 + 0.5, 0.2, z) glVertex3f(x0 + 0.5, 0.9, z) glVertex3f(x0, 0.9, z)
    glEnd()
  end
end
]]

local SIZE = 256

-- Pixel centre of stripe k (top half), in window coordinates.
local function stripe_xy(k) return math.floor((k + 0.5) * SIZE / 8), math.floor(SIZE * 0.8) end

describe("render --buffer stencil", function()
  local script = temp.file("stripes.lua", STRIPES)
  local png = temp.path("stencil.png")
  local code, err = run({"render", script, "-o", png, "--buffer", "stencil", "--size", SIZE .. "x" .. SIZE})

  it("writes the view at the scene's size", function()
    assert.equal(0, code, err)
    local img = assert(gs.load_png(png))
    assert.same({SIZE, SIZE}, {img.width, img.height})
  end)

  it("paints each stencil value 0..7 in the window's palette colour", function()
    local img = assert(gs.load_png(png))
    local frame = assert(gs.render(script, {size = SIZE}))
    for k = 0, 7 do
      local x, y = stripe_xy(k)
      assert.equal(k, frame:stencil(x, y), "the scene's stripe " .. k)
      assert.same(PALETTE[k], rgb(img, x, y), "stencil " .. k)
    end
  end)

  it("lists the values present in a legend whose swatches are the picture's colours", function()
    local img = assert(gs.load_png(png))
    -- The legend: a title row, then one 15-pixel row per value, ascending,
    -- each with an 11x11 swatch at x 6..16 (core/buffer_views.c).
    local bh = (8 + 1) * 15 + 6
    for k = 0, 7 do
      local baseline = bh - 15 + 2 - 15 * (k + 1)
      local swatch = rgb(img, 11, baseline + 4)
      local x, y = stripe_xy(k)
      assert.same(rgb(img, x, y), swatch, "the legend's swatch for " .. k)
    end
    -- The box behind the legend darkens the black it lies on no further,
    -- and ends at 208 pixels: beyond it the picture's own 0 (black) shows.
    assert.same({0, 0, 0}, rgb(img, 230, 5))
  end)

  it("shows the lab floor's stencil 1 in yellow", function()
    local lab = temp.path("lab.png")
    assert.equal(0, (run({"render", SOLUTION, "-o", lab, "--buffer", "stencil", "--size", "128x128"})))
    local img = assert(gs.load_png(lab))
    local frame = assert(gs.render(SOLUTION, {size = 128}))
    local floor, others = 0, 0
    for y = 60, 127, 3 do
      for x = 0, 127, 3 do
        if frame:stencil(x, y) == 1 then
          floor = floor + 1
          assert.same(PALETTE[1], rgb(img, x, y), ("x %d y %d"):format(x, y))
        elseif frame:stencil(x, y) == 0 then
          others = others + 1
          assert.same(PALETTE[0], rgb(img, x, y), ("x %d y %d"):format(x, y))
        end
      end
    end
    assert.is_true(floor > 50 and others > 50, ("probed %d floor and %d other pixels"):format(floor, others))
  end)

  it("keeps the raw values with --buffer stencil-raw", function()
    local raw = temp.path("raw.png")
    assert.equal(0, (run({"render", script, "-o", raw, "--buffer", "stencil-raw", "--size", SIZE .. "x" .. SIZE})))
    local img = assert(gs.load_png(raw))
    for k = 0, 7 do
      local x, y = stripe_xy(k)
      assert.same({k, k, k}, rgb(img, x, y))
    end
  end)

  it("refuses a scene without a stencil buffer, naming the flag to add", function()
    local plain = temp.file("plain.lua", "function display() glClear(GL_COLOR_BUFFER_BIT) end\n")
    local c, e = run({"render", plain, "-o", temp.path("x.png"), "--buffer", "stencil"})
    assert.equal(1, c)
    assert.equal(plain .. ": --buffer stencil: the scene has no stencil buffer; add GLUT_STENCIL to its glutInitDisplayMode\n", e)
  end)
end)

describe("render --buffer depth", function()
  local script = temp.file("depths.lua", DEPTHS)
  local png = temp.path("depth.png")
  local code, err = run({"render", script, "-o", png, "--buffer", "depth", "--size", SIZE .. "x" .. SIZE})

  local function grey(img, i)
    local x = math.floor(((-1 + (i - 1) * 0.6 + 0.25) + 1) / 2 * SIZE)
    local c = rgb(img, x, math.floor(SIZE * 0.8))
    assert.is_true(c[1] == c[2] and c[2] == c[3], "a grey level: " .. table.concat(c, " "))
    return c[1]
  end

  it("maps the nearest drawn depth to white, the farthest to dark grey, in between in order", function()
    assert.equal(0, code, err)
    local img = assert(gs.load_png(png))
    local near, mid, far = grey(img, 1), grey(img, 2), grey(img, 3)
    assert.equal(255, near)
    assert.equal(55, far)
    assert.is_true(near > mid and mid > far, ("near %d, middle %d, far %d"):format(near, mid, far))
    assert.is_true(math.abs(mid - 155) <= 1, "the middle depth halfway: " .. mid)
  end)

  it("leaves cleared pixels black", function()
    local img = assert(gs.load_png(png))
    assert.same({0, 0, 0}, rgb(img, SIZE - 2, SIZE - 2))
  end)
end)

describe("render --buffer all", function()
  it("writes colour, stencil and depth side by side, each as its own view shows it", function()
    local script = temp.file("stripes.lua", STRIPES)
    local strip, colour, stencil = temp.path("all.png"), temp.path("colour.png"), temp.path("stencil.png")
    local size = {"--size", "128x128"}
    assert.equal(0, (run({"render", script, "-o", strip, "--buffer", "all", table.unpack(size)})))
    assert.equal(0, (run({"render", script, "-o", colour, table.unpack(size)})))
    assert.equal(0, (run({"render", script, "-o", stencil, "--buffer", "stencil", table.unpack(size)})))
    local img, c, s = assert(gs.load_png(strip)), assert(gs.load_png(colour)), assert(gs.load_png(stencil))
    assert.same({3 * 128 + 2 * 4, 128}, {img.width, img.height})
    -- Below the labels at the top, each panel is its buffer's picture.
    for _, p in ipairs({{20, 90}, {100, 100}, {64, 10}}) do
      local x, y = p[1], p[2]
      assert.same(rgb(c, x, y), rgb(img, x, y), "colour panel")
      assert.same(rgb(s, x, y), rgb(img, 132 + x, y), "stencil panel")
    end
    -- The grey gaps between the panels.
    assert.same({128, 128, 128}, rgb(img, 129, 64))
    assert.same({128, 128, 128}, rgb(img, 262, 64))
  end)

  it("labels each panel at its top left", function()
    local script = temp.file("white.lua", [[
glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
function display() glClearColor(1, 1, 1, 1) glClear(GL_COLOR_BUFFER_BIT) end
]])
    local strip = temp.path("all.png")
    assert.equal(0, (run({"render", script, "-o", strip, "--buffer", "all", "--size", "64x64"})))
    local img = assert(gs.load_png(strip))
    -- "colour" in white on the box that darkens the white clear colour:
    -- both the box's grey and the letters' white lie in its first row.
    local box, letters = 0, 0
    for x = 6, 6 + 6 * 8 - 1 do
      local r = img:pixel(x, 64 - 9)
      if r == 255 then letters = letters + 1 elseif r < 100 then box = box + 1 end
    end
    assert.is_true(box > 10 and letters > 3, ("box %d, letters %d pixels"):format(box, letters))
    assert.same({255, 255, 255}, rgb(img, 60, 30), "the clear colour below the label")
  end)

  it("says where a buffer is missing instead of refusing", function()
    local plain = temp.file("plain.lua", "function display() glClear(GL_COLOR_BUFFER_BIT) end\n")
    local strip = temp.path("all.png")
    local c, e = run({"render", plain, "-o", strip, "--buffer", "all", "--size", "64x64"})
    assert.equal(0, c, e)
    assert.same({3 * 64 + 8, 64}, {(assert(gs.load_png(strip))).width, 64})
  end)
end)

describe("watch --buffer all", function()
  it("writes the same strip as render", function()
    local script = temp.file("stripes.lua", STRIPES)
    local watched, rendered = temp.path("watch.png"), temp.path("render.png")
    assert.equal(0, (run({"watch", script, "-o", watched, "--buffer", "all", "--size", "64x64", "--max-reloads", "0"})))
    assert.equal(0, (run({"render", script, "-o", rendered, "--buffer", "all", "--size", "64x64"})))
    local w, r = assert(gs.load_png(watched)), assert(gs.load_png(rendered))
    assert.equal(0, gs.compare(w, r, {threshold = 0, slack = 0}).mismatched)
  end)
end)
