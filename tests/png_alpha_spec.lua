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

  -- The script's glColorMask as glGetBooleanv reads it back, at each step
  -- of a scene that turns alpha writes on and off, through glPushAttrib /
  -- glPopAttrib and a display list, and what destination alpha reads then:
  -- GL_DST_ALPHA over a clear of alpha 0.3, drawn with the script's alpha
  -- writes on and a source alpha of 0.5 that an alpha buffer would keep.
  local function mask_scene(mode)
    return ([[
glutInitDisplayMode(%s)
local function mask(label)
  local m = glGetBooleanv(GL_COLOR_WRITEMASK)
  local out = {}
  for i = 1, 4 do out[i] = tostring(m[i]) end
  print(label, table.concat(out, " "))
end
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  print("bits", glGetIntegerv(GL_ALPHA_BITS), glGetBooleanv(GL_ALPHA_BITS), glGetFloatv(GL_ALPHA_BITS),
        glGetDoublev(GL_ALPHA_BITS))
  mask("default")
  glColorMask(1, 1, 1, 0)
  mask("off")
  glPushAttrib(GL_COLOR_BUFFER_BIT)
  glColorMask(true, true, true, true)
  mask("pushed, on")
  glPopAttrib()
  mask("popped")
  local list = glGenLists(1)
  glNewList(list, GL_COMPILE)
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
  glEndList()
  mask("compiled")
  glCallList(list)
  mask("called")
  glClearColor(1, 0, 0, 0.3)
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_BLEND)
  glColor4f(0, 1, 0, 0.5)
  glBlendFunc(GL_ONE, GL_ZERO)
  glRectf(0, -1, 1, 1)
  glBlendFunc(GL_DST_ALPHA, GL_ZERO)
  glRectf(-1, -1, 0, 1)
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ZERO)
  glColor4f(1, 1, 1, 1)
  glRectf(-1, 0, 0, 1)
end
]]):format(mode)
  end

  local MASK_STEPS = "default\ttrue true true true\noff\ttrue true true false\n" ..
    "pushed, on\ttrue true true true\npopped\ttrue true true false\ncompiled\ttrue true true false\n" ..
    "called\ttrue true true true\n"

  it("without GLUT_ALPHA: 0 alpha bits in every glGet, the script's colour mask, destination alpha 1", function()
    local frame = assert(gs.render("mask.lua", {size = 16, source = mask_scene("GLUT_RGB"), trace = true}))
    assert.equal("bits\t0\tfalse\t0\t0\n" .. MASK_STEPS, frame.output)
    -- The clear's alpha 0.3 and the draw's 0.5 were never written: alpha
    -- reads 1 in the frame (glReadPixels) and in blending.
    assert.same({0, 255, 0, 255}, {frame:pixel(12, 8)}, "GL_ONE: the source, alpha read back as 1")
    assert.same({0, 255, 0, 255}, {frame:pixel(4, 4)}, "GL_DST_ALPHA: the source times 1")
    -- GL_SRC_ALPHA_SATURATE: min(source alpha 1, 1 - destination alpha 1) = 0.
    assert.same({0, 0, 0, 255}, {frame:pixel(4, 12)}, "GL_SRC_ALPHA_SATURATE: the source times 0")
    local draws = frame:trace().draws
    assert.equal(4, #draws, "the glCallList and the three rectangles")
    assert.same({true, true, true, true}, draws[4].state.GL_COLOR_WRITEMASK, "the trace shows the script's mask")
  end)

  it("with GLUT_ALPHA: 8 alpha bits, the same masks, and the alpha the scene wrote", function()
    local frame = assert(gs.render("mask.lua", {size = 16, source = mask_scene("GLUT_RGB | GLUT_ALPHA")}))
    assert.equal("bits\t8\ttrue\t8\t8\n" .. MASK_STEPS, frame.output)
    local r, g, b, a = frame:pixel(12, 8)
    assert.same({0, 255, 0}, {r, g, b})
    assert.is_true(math.abs(a - 128) <= 1, "the source's alpha 0.5 is kept: " .. a)
    local _, g2, _, a2 = frame:pixel(4, 4)
    assert.is_true(math.abs(g2 - 77) <= 2, "GL_DST_ALPHA: green times the cleared 0.3: " .. g2)
    assert.is_true(math.abs(a2 - 38) <= 2, "alpha 0.5 times 0.3: " .. a2)
  end)

  it("writes an opaque PNG without GLUT_ALPHA, and keeps alpha with it", function()
    local function png_alphas(mode)
      local script = temp.file("mask.lua", mask_scene(mode))
      return alphas(render(script, temp.path("mask.png")))
    end
    assert.same({[255] = 128 * 128}, png_alphas("GLUT_RGB"))
    local kept = png_alphas("GLUT_RGB | GLUT_ALPHA")
    assert.is_true((kept[128] or 0) + (kept[127] or 0) + (kept[129] or 0) >= 64 * 128 - 128,
                   "the right half keeps the source's alpha 0.5")
  end)

  it("reports 8 alpha bits to a scene with GLUT_ALPHA", function()
    local frame = assert(gs.render("bits.lua", {size = 8, source = [[
glutInitDisplayMode(GLUT_RGB | GLUT_ALPHA)
function display() print(glGetIntegerv(GL_ALPHA_BITS)) end
]]}))
    assert.equal("8\n", frame.output)
  end)
end)
