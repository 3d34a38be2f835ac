-- A PNG carries alpha only when the scene asked for an alpha buffer
-- (GLUT_ALPHA): without one GL reads alpha back as 1, so image viewers show
-- the lab's blended floor solid, as the window does.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"
local scene = require "helpers.scene"

local EXE = scene.ROOT .. "/build/glsandbox"
local SOLUTION = scene.ROOT .. "/examples/reflection/solution.lua"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local function render(script, png)
  local cmd = ("%s render %s -o %s --size 128x128 >/dev/null 2>&1"):format(q(EXE), q(script), q(png))
  local _, _, code = os.execute(cmd)
  assert.equal(0, code, cmd)
  return assert(gs.load_png(png))
end

-- How many pixels hold each alpha value.
local function alphas(img)
  local n = {}
  for y = 0, img.height - 1 do
    for x = 0, img.width - 1 do
      local _, _, _, a = img:pixel(x, y)
      n[a] = (n[a] or 0) + 1
    end
  end
  return n
end

describe("PNG alpha", function()
  it("is 255 in every pixel of the lab, which asks for no GLUT_ALPHA", function()
    local img = render(SOLUTION, temp.path("lab.png"))
    assert.same({[255] = 128 * 128}, alphas(img))
  end)

  it("is 255 where a scene without GLUT_ALPHA clears to alpha 0", function()
    local script = temp.file("clear0.lua", [[
glutInitDisplayMode(GLUT_RGB)
function display() glClearColor(0.5, 0.5, 0.5, 0) glClear(GL_COLOR_BUFFER_BIT) end
]])
    assert.same({[255] = 128 * 128}, alphas(render(script, temp.path("clear0.png"))))
  end)

  it("keeps the lab floor's blended alpha 0.76 (194) with GLUT_ALPHA", function()
    local text = assert(scene.read(SOLUTION))
    local with_alpha, n = text:gsub("GLUT_RGBA |", "GLUT_RGBA | GLUT_ALPHA |", 1)
    assert.equal(1, n, "the lab's glutInitDisplayMode line")
    local script = temp.file("solution.lua", with_alpha)
    local img = render(script, temp.path("alpha.png"))
    local n_alpha = alphas(img)
    assert.is_true((n_alpha[194] or 0) > 1000, "the floor's pixels keep alpha 194")
    local frame = assert(gs.render(script, {size = 128}))
    local _, _, _, a = frame:pixel(64, 40)
    local _, _, _, png_a = img:pixel(64, 40)
    assert.equal(194, a, "a floor pixel")
    assert.equal(a, png_a, "the PNG holds the frame's alpha")
  end)

  -- GL_DST_ALPHA over a clear of alpha 0.3, then GL_ONE_MINUS_DST_ALPHA
  -- over that: with an alpha buffer each reads 0.3; without one, 1.
  local function dst_alpha_scene(mode)
    return ([[
glutInitDisplayMode(%s)
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  print(glGetIntegerv(GL_ALPHA_BITS))
  glClearColor(1, 0, 0, 0.3)
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_BLEND)
  glBlendFunc(GL_DST_ALPHA, GL_ZERO)
  glColor4f(0, 1, 0, 1)
  glRectf(-1, -1, 0, 1)
  glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE)
  glColor4f(0, 0, 1, 1)
  glRectf(0, -1, 1, 1)
end
]]):format(mode)
  end

  it("has 0 alpha bits without GLUT_ALPHA, and destination alpha reads 1", function()
    local frame = assert(gs.render("dst.lua", {size = 16, source = dst_alpha_scene("GLUT_RGB")}))
    assert.equal("0\n", frame.output)
    assert.same({0, 255, 0, 255}, {frame:pixel(4, 8)}, "GL_DST_ALPHA: the source times 1")
    assert.same({255, 0, 0, 255}, {frame:pixel(12, 8)}, "GL_ONE_MINUS_DST_ALPHA: the source times 0, over red")
  end)

  it("has 8 alpha bits with GLUT_ALPHA, and destination alpha reads what was cleared", function()
    local frame = assert(gs.render("dst.lua", {size = 16, source = dst_alpha_scene("GLUT_RGB | GLUT_ALPHA")}))
    assert.equal("8\n", frame.output)
    -- llvmpipe's rounding may move a level or two between CPUs.
    local function near(want, got, what)
      for i = 1, 3 do
        assert.is_true(math.abs(want[i] - got[i]) <= 2, ("%s: %s, want %s"):format(what, table.concat(got, " "),
                                                                                  table.concat(want, " ")))
      end
    end
    near({0, 77, 0}, {frame:pixel(4, 8)}, "green times 0.3")
    near({255, 0, 178}, {frame:pixel(12, 8)}, "red plus blue times 0.7")
  end)

  it("reports 8 alpha bits to a scene with GLUT_ALPHA", function()
    local frame = assert(gs.render("bits.lua", {size = 8, source = [[
glutInitDisplayMode(GLUT_RGB | GLUT_ALPHA)
function display() print(glGetIntegerv(GL_ALPHA_BITS)) end
]]}))
    assert.equal("8\n", frame.output)
  end)
end)
