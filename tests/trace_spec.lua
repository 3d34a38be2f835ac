-- The per-draw state trace and the teaching warnings drawn from it: what
-- each draw records, `glsandbox render --trace OUT.json`, and every
-- warning's whole text with the line it names.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"
local json = require "dkjson"

local ROOT = (debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or ".")
local EXE = ROOT .. "/build/glsandbox"
local LAB = ROOT .. "/examples/reflection/"
local VARIANTS = ROOT .. "/examples/variants/"

local function render(name, source, opts)
  local o = {source = source, size = 16}
  for k, v in pairs(opts or {}) do o[k] = v end
  local frame, err, extras = gs.render(name, o)
  assert(frame, err and err.message)
  return frame, extras.warnings
end

local function shell_quote(s)
  return "'" .. s:gsub("'", "'\\''") .. "'"
end

-- Runs the command line; returns its exit status and what it printed.
local function run(args)
  local p = assert(io.popen(table.concat(args, " ") .. " 2>&1"))
  local out = p:read("a")
  local _, _, status = p:close()
  return status, out
end

local function tmpname(ext)
  return temp.path("out" .. ext)
end

describe("teaching warnings", function()
  local cases = {
    {"mirrored geometry with culling on and the front face unchanged", "mirror.lua", [[
function display()
  glEnable(GL_CULL_FACE)
  glScalef(1, -1, 1)
  glutSolidCube(1)
end
]], {"mirror.lua:4: warning: mirrored geometry (the modelview has a negative determinant) drawn with " ..
     "GL_CULL_FACE on and glFrontFace unchanged: mirroring flips the winding, so its front faces are culled. " ..
     "Call glFrontFace(GL_CW) around mirrored draws, or disable culling"}},

    {"no warning for mirrored geometry once glFrontFace(GL_CW) is set", "mirror_cw.lua", [[
function display()
  glEnable(GL_CULL_FACE)
  glFrontFace(GL_CW)
  glScalef(1, -1, 1)
  glutSolidCube(1)
  glFrontFace(GL_CCW)
end
]], {}},

    {"the colour and depth masks left off at the end of display()", "masks.lua", [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)
function display()
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
  glDepthMask(GL_FALSE)
end
]], {"masks.lua:3: warning: the colour mask set off here is still off when display() returns, so later " ..
     "frames draw no colour; restore it with glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)",
     "masks.lua:4: warning: the depth mask set off here is still off when display() returns, so glClear " ..
     "can't clear depth next frame; restore it with glDepthMask(GL_TRUE)"}},

    {"the stencil test in a scene without a stencil buffer", "nostencil.lua", [[
function display()
  glEnable(GL_STENCIL_TEST)
end
]], {"nostencil.lua:2: warning: glEnable(GL_STENCIL_TEST) in a scene with no stencil buffer: the test " ..
     "always passes and nothing is tagged. Add GLUT_STENCIL to glutInitDisplayMode at the top of the script"}},

    {"the depth test in a scene without a depth buffer", "nodepth.lua", [[
function display()
  glEnable(GL_DEPTH_TEST)
end
]], {"nodepth.lua:2: warning: glEnable(GL_DEPTH_TEST) in a scene with no depth buffer: the test always " ..
     "passes. Add GLUT_DEPTH to glutInitDisplayMode at the top of the script"}},

    {"a stencil reference beyond the buffer's bits", "ref.lua", [[
glutInitDisplayMode(GLUT_STENCIL)
function display()
  glStencilFunc(GL_EQUAL, 256, 255)
end
]], {"ref.lua:3: warning: glStencilFunc: reference 256 does not fit the 8-bit stencil buffer; GL clamps it to 255"}},

    {"a stencil mask beyond the buffer's bits", "mask.lua", [[
glutInitDisplayMode(GLUT_STENCIL)
function display()
  glStencilFunc(GL_EQUAL, 1, 0x103)
end
]], {"mask.lua:3: warning: glStencilFunc: mask 0x103 has bits beyond the 8-bit stencil buffer; the " ..
     "effective mask is 0x3"}},

    {"the stencil test read in a frame nothing cleared the stencil buffer in", "noclear.lua", [[
glutInitDisplayMode(GLUT_STENCIL)
function drawQuad() glRectf(-1, -1, 1, 1) end
function display()
  glEnable(GL_STENCIL_TEST)
  drawQuad()
end
]], {"noclear.lua:2: warning: this draw uses the stencil test, but nothing cleared the stencil buffer in " ..
     "this frame: the test reads the values the last frame left. Start display() with " ..
     "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) (in drawQuad(), called " ..
     "from line 5)"}},

    {"blending with destination alpha and no alpha buffer asked for", "dstalpha.lua", [[
function display()
  glEnable(GL_BLEND)
  glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ONE_MINUS_DST_ALPHA)
  glRectf(-1, -1, 1, 1)
end
]], {"dstalpha.lua:4: warning: this draw blends with GL_ONE_MINUS_DST_ALPHA, which reads the destination " ..
     "alpha, but glutInitDisplayMode asked for no alpha buffer: without one destination alpha is always 1, " ..
     "so GL_ONE_MINUS_DST_ALPHA acts as GL_ZERO. Add GLUT_ALPHA to glutInitDisplayMode"}},

    {"no warning for destination alpha with GLUT_ALPHA", "dstalpha_ok.lua", [[
glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA)
function display()
  glEnable(GL_BLEND)
  glBlendFunc(GL_DST_ALPHA, GL_ZERO)
  glRectf(-1, -1, 1, 1)
end
]], {}},

    {"a draw that writes no buffer because every stencil op keeps", "keep.lua", [[
glutInitDisplayMode(GLUT_STENCIL)
function display()
  glClear(GL_STENCIL_BUFFER_BIT)
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
  glEnable(GL_STENCIL_TEST)
  glRectf(-1, -1, 1, 1)
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
end
]], {"keep.lua:6: warning: this draw changes no buffer: glColorMask has colour writes off, depth is not " ..
     "written (no depth buffer), and glStencilOp is GL_KEEP in all three cases; to write the reference " ..
     "value, use glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)"}},

    {"a draw that writes no buffer because the stencil write mask misses the buffer", "wmask.lua", [[
glutInitDisplayMode(GLUT_STENCIL | GLUT_DEPTH)
function display()
  glClear(GL_STENCIL_BUFFER_BIT)
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
  glEnable(GL_STENCIL_TEST)
  glEnable(GL_DEPTH_TEST)
  glDepthMask(GL_FALSE)
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
  glStencilMask(0x100)
  glRectf(-1, -1, 1, 1)
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
  glDepthMask(GL_TRUE)
end
]], {"wmask.lua:10: warning: this draw changes no buffer: glColorMask has colour writes off, depth is not " ..
     "written (glDepthMask is off), and the stencil write mask is 0; restore it with glStencilMask(0xFF) " ..
     "before this draw"}},
  }
  for _, case in ipairs(cases) do
    it(case[1], function()
      local _, warnings = render(case[2], case[3])
      assert.same(case[4], warnings)
    end)
  end

  it("warns once a scene, not once a frame", function()
    local _, warnings = render("mirror.lua", cases[1][3], {frames = 3})
    assert.same(cases[1][4], warnings)
  end)

  -- The lab's own mistakes, in the variants the lab's checks are tested on.
  local lab_cases = {
    {"the stencil pass without the stencil test on", "no_stencil_pass_test.lua",
     "no_stencil_pass_test.lua:20: warning: this draw changes no buffer: glColorMask has colour writes off, " ..
     "depth is not written (GL_DEPTH_TEST is off), and GL_STENCIL_TEST is off, so the stencil buffer is not " ..
     "written either; to tag pixels in the stencil buffer, call glEnable(GL_STENCIL_TEST) before this draw " ..
     "(in drawFloor(), called from line 82)"},
    {"the stencil buffer left out of display()'s glClear", "no_stencil_clear.lua",
     "no_stencil_clear.lua:68: warning: this glClear does not clear the stencil buffer, but the draw at " ..
     "line 20 (in drawFloor(), called from line 82) uses the stencil test: it reads the values the last frame " ..
     "left. Add GL_STENCIL_BUFFER_BIT to this glClear"},
    {"the colour mask not restored after the stencil pass", "no_color_mask_restore.lua",
     "no_color_mask_restore.lua:72: warning: the colour mask set off here is still off when display() " ..
     "returns, so later frames draw no colour; restore it with glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)"},
  }
  for _, case in ipairs(lab_cases) do
    it("in the lab: " .. case[1], function()
      local frame, err, extras = gs.render(VARIANTS .. case[2], {size = 32})
      assert(frame, err and err.message)
      assert.same({VARIANTS .. case[3]}, extras.warnings)
    end)
  end

  it("says nothing about the lab's own scripts", function()
    for _, name in ipairs{"lab", "step1_reflected_cube", "step2_blend", "step3_stencil", "solution"} do
      local frame, err, extras = gs.render(LAB .. name .. ".lua", {size = 32})
      assert(frame, err and err.message)
      assert.same({}, extras.warnings, name)
    end
  end)

  it("are printed by glsandbox render on stderr, with the line, and --quiet drops them", function()
    local out = tmpname(".png")
    local status, text = run{EXE, "render", shell_quote(VARIANTS .. "no_stencil_clear.lua"), "-o", shell_quote(out), "--size", "32"}
    assert.equal(0, status, text)
    assert.equal(VARIANTS .. lab_cases[2][3] .. "\n", text)
    status, text = run{EXE, "render", shell_quote(VARIANTS .. "no_stencil_clear.lua"), "-o", shell_quote(out), "--size", "32", "--quiet"}
    assert.equal(0, status, text)
    assert.equal("", text)
    os.remove(out)
  end)
end)

describe("the trace", function()
  it("records each draw's source, line, call chain, call and pixels changed", function()
    local frame = render("draws.lua", [[
glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)
function quad()
  glBegin(GL_QUADS)
  glVertex2f(-1, -1) glVertex2f(0, -1) glVertex2f(0, 1) glVertex2f(-1, 1)
  glEnd()
end
function init()
  glNewList(1, GL_COMPILE)
  glRectf(0, -1, 1, 1)
  glEndList()
end
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST)
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
  glStencilFunc(GL_ALWAYS, 1, 255)
  quad()
  glDisable(GL_STENCIL_TEST)
  glCallList(1)
  glutSolidCube(0.5)
end
]], {trace = true})
    local draws = frame:trace().draws
    assert.equal(3, #draws)
    local d = draws[1]
    assert.same({"draws.lua", 3, {3, 18}, "glBegin", "GL_QUADS"}, {d.source, d.line, d.lines, d.call, d.primitive})
    -- The left half of a 16x16 frame: 128 pixels, each changed in colour
    -- (white over black) and in stencil (0 to 1).
    assert.same({128, 128}, {d.changed_color, d.changed_stencil})
    assert.same({true, "GL_ALWAYS", 1, "GL_REPLACE"},
                {d.state.GL_STENCIL_TEST, d.state.GL_STENCIL_FUNC, d.state.GL_STENCIL_REF, d.state.GL_STENCIL_PASS_DEPTH_PASS})
    assert.same({"glCallList", 20, 128, 0}, {draws[2].call, draws[2].line, draws[2].changed_color, draws[2].changed_stencil})
    assert.same({"glutSolidCube", 21, false}, {draws[3].call, draws[3].line, draws[3].state.GL_STENCIL_TEST})
    assert.is_nil(draws[2].primitive)
  end)

  -- The trace reads back only the buffers a draw can write (a write mask
  -- on; for stencil the test on and an operation other than GL_KEEP); a
  -- display list can change that state while it runs, so it is always read.
  it("counts the pixels a draw changed whether or not the buffers were read back", function()
    local frame = render("skips.lua", [[
glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)
function init()
  glNewList(1, GL_COMPILE)
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
  glEnable(GL_STENCIL_TEST)
  glStencilOp(GL_INCR, GL_INCR, GL_INCR)
  glRectf(0, 0, 1, 1)
  glEndList()
end
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST)
  glStencilFunc(GL_ALWAYS, 1, 255)
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
  glRectf(-1, -1, 0, 1)
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
  glRectf(-1, -1, 1, 0)
  glStencilMask(0)
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)
  glRectf(0, -1, 1, 1)
  glStencilMask(255)
  glDisable(GL_STENCIL_TEST)
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
  glCallList(1)
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
  glDisable(GL_STENCIL_TEST)
end
]], {trace = true})
    local counts = {}
    for i, d in ipairs(frame:trace().draws) do counts[i] = {d.call, d.changed_color, d.changed_stencil} end
    assert.same({
      {"glRectf", 0, 128},    -- colour masked off: only the left half's stencil
      {"glRectf", 128, 0},    -- GL_KEEP: the bottom half's colour only
      {"glRectf", 64, 0},     -- stencil mask 0: the right half's 64 new white pixels only
      {"glCallList", 0, 64},  -- the list turns the test and GL_INCR on itself: the top right quarter
    }, counts)
  end)

  it("reads stencil masks as unsigned values, 0xFFFFFFFF included", function()
    local frame = render("masks.lua", [[
glutInitDisplayMode(GLUT_STENCIL)
function display()
  glStencilFunc(GL_ALWAYS, 0, 0xFFFFFFFF)
  glStencilMask(0xFFFFFFFF)
  glRectf(-1, -1, 1, 1)
end
]], {trace = true})
    local s = frame:trace().draws[1].state
    assert.same({4294967295, 4294967295}, {s.GL_STENCIL_VALUE_MASK, s.GL_STENCIL_WRITEMASK})
  end)

  it("keeps the shading, normal, polygon offset and light state of each draw, lights in eye coordinates", function()
    local frame = render("lights.lua", [[
function display()
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  glLightfv(GL_LIGHT1, GL_POSITION, {1, 2, 3, 0})
  glTranslatef(0, 0, -5)
  glLightfv(GL_LIGHT0, GL_POSITION, {1, 0, 0, 1})
  glEnable(GL_LIGHT0)
  glShadeModel(GL_FLAT)
  glEnable(GL_NORMALIZE)
  glEnable(GL_POLYGON_OFFSET_FILL)
  glPolygonOffset(-1, -2)
  glRectf(-1, -1, 1, 1)
  glShadeModel(GL_SMOOTH)
  glRectf(-1, -1, 1, 1)
end
]], {trace = true})
    local d = frame:trace().draws
    local s = d[1].state
    assert.same({"GL_FLAT", true, false, true, -1, -2}, {s.GL_SHADE_MODEL, s.GL_NORMALIZE, s.GL_RESCALE_NORMAL,
      s.GL_POLYGON_OFFSET_FILL, s.GL_POLYGON_OFFSET_FACTOR, s.GL_POLYGON_OFFSET_UNITS})
    assert.same({true, false}, {s.GL_LIGHT0, s.GL_LIGHT1})
    assert.same({1, 0, -5, 1}, s.lights[1].position)
    assert.is_true(s.lights[1].enabled)
    -- Set before the translate: a direction, which no translate moves.
    assert.same({1, 2, 3, 0}, s.lights[2].position)
    assert.are.equal(8, #s.lights)
    assert.are.equal("GL_SMOOTH", d[2].state.GL_SHADE_MODEL)
  end)

  it("keeps the bound 2D texture's size, filters, wraps and whether it has mipmaps", function()
    local frame = render("tex.lua", [[
function display()
  local t = glGenTextures(1)
  glBindTexture(GL_TEXTURE_2D, t)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, string.rep("\255", 24))
  glEnable(GL_TEXTURE_2D)
  glRectf(-1, -1, 1, 1)
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, string.rep("\255", 24))
  glRectf(-1, -1, 1, 1)
  glDeleteTextures(1, t)
end
]], {trace = true})
    local d = frame:trace().draws
    local s = d[1].state
    assert.same({true, 4, 2, "GL_LINEAR", "GL_LINEAR", "GL_CLAMP_TO_EDGE", "GL_REPEAT", false},
      {s.GL_TEXTURE_2D, s.GL_TEXTURE_WIDTH, s.GL_TEXTURE_HEIGHT, s.GL_TEXTURE_MIN_FILTER, s.GL_TEXTURE_MAG_FILTER,
       s.GL_TEXTURE_WRAP_S, s.GL_TEXTURE_WRAP_T, s.mipmapped})
    assert.is_true(s.GL_TEXTURE_BINDING_2D > 0)
    assert.is_true(d[2].state.mipmapped)
  end)

  it("keeps fog, clip planes, stipple, point and line state and the render mode of each draw", function()
    local frame = render("fog.lua", [[
function display()
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  glRectf(-1, -1, 1, 1)
  glEnable(GL_FOG)
  glFogi(GL_FOG_MODE, GL_LINEAR)
  glFogf(GL_FOG_DENSITY, 0.5)
  glFogf(GL_FOG_START, 2)
  glFogf(GL_FOG_END, 8)
  glFogfv(GL_FOG_COLOR, {0.25, 0.5, 0.75, 1})
  glTranslatef(0, 0, -2)
  glClipPlane(GL_CLIP_PLANE1, {0, 1, 0, 0.5})
  glEnable(GL_CLIP_PLANE1)
  glLoadIdentity()
  glEnable(GL_LINE_STIPPLE)
  glLineStipple(3, 0x0F0F)
  glEnable(GL_POLYGON_STIPPLE)
  glEnable(GL_POINT_SMOOTH)
  glEnable(GL_LINE_SMOOTH)
  glPointSize(4)
  glLineWidth(2)
  glRectf(-1, -1, 1, 1)
  glSelectBuffer(16)
  glRenderMode(GL_SELECT)
  glRectf(-1, -1, 1, 1)
  glRenderMode(GL_RENDER)
end
]], {trace = true})
    local d = frame:trace().draws
    local off, on = d[1].state, d[2].state
    assert.same({false, "GL_EXP", 1, 0, 1, {0, 0, 0, 0}},
      {off.GL_FOG, off.GL_FOG_MODE, off.GL_FOG_DENSITY, off.GL_FOG_START, off.GL_FOG_END, off.GL_FOG_COLOR})
    assert.same({true, "GL_LINEAR", 0.5, 2, 8, {0.25, 0.5, 0.75, 1}},
      {on.GL_FOG, on.GL_FOG_MODE, on.GL_FOG_DENSITY, on.GL_FOG_START, on.GL_FOG_END, on.GL_FOG_COLOR})
    assert.same({false, false, false}, {off.GL_CLIP_PLANE0, off.GL_CLIP_PLANE1, off.clip_planes[2].enabled})
    assert.is_nil(off.clip_planes[2].equation)
    assert.same({false, true}, {on.GL_CLIP_PLANE0, on.GL_CLIP_PLANE1})
    -- Given under a translate by -2 in z, kept in eye coordinates: y + 0.5 >= 0 moves along z only.
    assert.same({0, 1, 0, 0.5}, on.clip_planes[2].equation)
    assert.is_nil(on.clip_planes[1].equation)
    assert.is_true(#on.clip_planes >= 6)
    assert.same({false, 0xFFFF, 1, false, false, false, 1, 1},
      {off.GL_LINE_STIPPLE, off.GL_LINE_STIPPLE_PATTERN, off.GL_LINE_STIPPLE_REPEAT, off.GL_POLYGON_STIPPLE,
       off.GL_POINT_SMOOTH, off.GL_LINE_SMOOTH, off.GL_POINT_SIZE, off.GL_LINE_WIDTH})
    assert.same({true, 0x0F0F, 3, true, true, true, 4, 2},
      {on.GL_LINE_STIPPLE, on.GL_LINE_STIPPLE_PATTERN, on.GL_LINE_STIPPLE_REPEAT, on.GL_POLYGON_STIPPLE,
       on.GL_POINT_SMOOTH, on.GL_LINE_SMOOTH, on.GL_POINT_SIZE, on.GL_LINE_WIDTH})
    assert.same({"GL_RENDER", "GL_RENDER"}, {off.GL_RENDER_MODE, on.GL_RENDER_MODE})
    assert.equal(3, #d)
    assert.equal("GL_SELECT", d[3].state.GL_RENDER_MODE)
  end)

  it("keeps every texture unit with a target enabled, keyed by unit, with its environment mode", function()
    local frame = render("units.lua", [[
function display()
  local a, b = glGenTextures(2)
  glBindTexture(GL_TEXTURE_2D, a)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, string.rep("\255", 24))
  glEnable(GL_TEXTURE_2D)
  glRectf(-1, -1, 1, 1)
  glActiveTexture(GL_TEXTURE1)
  glBindTexture(GL_TEXTURE_1D, b)
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, string.rep("\255", 24))
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
  glEnable(GL_TEXTURE_1D)
  glRectf(-1, -1, 1, 1)
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
  glRectf(-1, -1, 1, 1)
  glDeleteTextures(1, a)
  glDeleteTextures(1, b)
end
]], {trace = true})
    local d = frame:trace().draws
    local u1, u2 = d[1].state.texture_units, d[2].state.texture_units
    assert.same({"GL_TEXTURE0"}, (function() local k = {} for name in pairs(u1) do k[#k + 1] = name end return k end)())
    local t0 = u1.GL_TEXTURE0
    assert.same({true, "GL_MODULATE", 4, 2, "GL_NEAREST_MIPMAP_LINEAR", "GL_REPEAT", false},
      {t0.GL_TEXTURE_2D, t0.GL_TEXTURE_ENV_MODE, t0.GL_TEXTURE_WIDTH, t0.GL_TEXTURE_HEIGHT, t0.GL_TEXTURE_MIN_FILTER,
       t0.GL_TEXTURE_WRAP_S, t0.mipmapped})
    assert.equal(d[1].state.GL_TEXTURE_BINDING_2D, t0.GL_TEXTURE_BINDING_2D)
    local t1 = u2.GL_TEXTURE1
    assert.same({true, "GL_REPLACE", 8, 1, "GL_NEAREST"},
      {t1.GL_TEXTURE_1D, t1.GL_TEXTURE_ENV_MODE, t1.GL_TEXTURE_WIDTH, t1.GL_TEXTURE_HEIGHT, t1.GL_TEXTURE_MIN_FILTER})
    assert.is_true(t1.GL_TEXTURE_BINDING_1D > 0)
    assert.is_nil(t1.GL_TEXTURE_2D)
    assert.equal("GL_MODULATE", u2.GL_TEXTURE0.GL_TEXTURE_ENV_MODE)
    -- The trace put back the unit the script left active: its glTexEnvi went to unit 1.
    local u3 = d[3].state.texture_units
    assert.same({"GL_MODULATE", "GL_DECAL"}, {u3.GL_TEXTURE0.GL_TEXTURE_ENV_MODE, u3.GL_TEXTURE1.GL_TEXTURE_ENV_MODE})
    -- Unit 0's own fields stay unit 0's.
    assert.same({4, 2}, {d[2].state.GL_TEXTURE_WIDTH, d[2].state.GL_TEXTURE_HEIGHT})
  end)

  it("stops at 20000 draws and says it was truncated", function()
    -- The trace reads the framebuffer around each draw: 20001 of them take
    -- about 4 s here, past the 10 s default under the sanitizers on a loaded
    -- machine. The time is not what this tests.
    local frame = render("many.lua", "function display() for i = 1, 20001 do glRectf(-1, -1, 1, 1) end end",
                         {trace = true, size = 4, max_seconds = 120})
    local t = frame:trace()
    assert.same({20000, true}, {#t.draws, t.truncated})
  end)
end)

-- Column-major 4x4 helpers for the matrix checks below.
local function mul(a, b)
  local c = {}
  for col = 0, 3 do
    for row = 0, 3 do
      local s = 0
      for k = 0, 3 do s = s + a[k * 4 + row + 1] * b[col * 4 + k + 1] end
      c[col * 4 + row + 1] = s
    end
  end
  return c
end

local function look_at(eye, target, up)
  local f = {target[1] - eye[1], target[2] - eye[2], target[3] - eye[3]}
  local n = math.sqrt(f[1] ^ 2 + f[2] ^ 2 + f[3] ^ 2)
  f = {f[1] / n, f[2] / n, f[3] / n}
  local s = {f[2] * up[3] - f[3] * up[2], f[3] * up[1] - f[1] * up[3], f[1] * up[2] - f[2] * up[1]}
  n = math.sqrt(s[1] ^ 2 + s[2] ^ 2 + s[3] ^ 2)
  s = {s[1] / n, s[2] / n, s[3] / n}
  local u = {s[2] * f[3] - s[3] * f[2], s[3] * f[1] - s[1] * f[3], s[1] * f[2] - s[2] * f[1]}
  local dot = function(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
  return {s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, s[3], u[3], -f[3], 0,
          -dot(s, eye), -dot(u, eye), dot(f, eye), 1}
end

local function scale(x, y, z) return {x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1} end
local function translate(x, y, z) return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1} end

local function det3(m)
  return m[1] * (m[6] * m[11] - m[10] * m[7]) - m[5] * (m[2] * m[11] - m[10] * m[3])
       + m[9] * (m[2] * m[7] - m[6] * m[3])
end

describe("glsandbox render --trace OUT.json", function()
  local doc, status, text
  local STATE_KEYS = {
    bool = {"GL_STENCIL_TEST", "GL_DEPTH_TEST", "GL_DEPTH_WRITEMASK", "GL_CULL_FACE", "GL_BLEND"},
    enum = {"GL_STENCIL_FUNC", "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS",
            "GL_DEPTH_FUNC", "GL_CULL_FACE_MODE", "GL_FRONT_FACE", "GL_BLEND_SRC", "GL_BLEND_DST", "GL_MATRIX_MODE"},
    int = {"GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_WRITEMASK"},
  }

  setup(function()
    local png, out = tmpname(".png"), tmpname(".json")
    status, text = run{EXE, "render", shell_quote(LAB .. "solution.lua"), "-o", shell_quote(png), "--size", "64",
                       "--trace", shell_quote(out)}
    local f = io.open(out, "rb")
    local body = f and f:read("a")
    if f then f:close() end
    doc = body and json.decode(body)
    os.remove(png)
    os.remove(out)
  end)

  it("writes valid JSON of the shape {draws = [{source, line, call, state}]}", function()
    assert.equal(0, status, text)
    assert.is_table(doc, "OUT.json is not valid JSON")
    assert.is_table(doc.draws)
    assert.equal(4, #doc.draws)
    for i, d in ipairs(doc.draws) do
      assert.equal(LAB .. "solution.lua", d.source, "draw " .. i)
      assert.equal("glBegin", d.call)
      assert.is_number(d.line)
      assert.is_table(d.state)
    end
  end)

  it("keys the state by glGet names: booleans as booleans, enums as names, matrices as 16 numbers", function()
    for _, d in ipairs(doc.draws) do
      local s = d.state
      for _, k in ipairs(STATE_KEYS.bool) do assert.is_boolean(s[k], k) end
      for _, k in ipairs(STATE_KEYS.enum) do
        assert.is_string(s[k], k)
        assert.matches("^GL_[A-Z_]+$", s[k])
      end
      for _, k in ipairs(STATE_KEYS.int) do assert(math.type(s[k]) == "integer", k .. " is not an integer") end
      assert.equal(4, #s.GL_COLOR_WRITEMASK)
      for i = 1, 4 do assert.is_boolean(s.GL_COLOR_WRITEMASK[i]) end
      assert.equal(4, #s.GL_CURRENT_COLOR)
      for _, k in ipairs{"GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX"} do
        assert.equal(16, #s[k], k)
        for i = 1, 16 do assert.is_number(s[k][i]) end
      end
    end
  end)

  it("writes the matrices column-major, as glGet returns them", function()
    -- The solution's last draw is the real cube: view * translate(0, 1, 0) * scale(0.5).
    local view = look_at({0, 2.5, 5}, {0, 0, 0}, {0, 1, 0})
    local want = mul(mul(view, translate(0, 1, 0)), scale(0.5, 0.5, 0.5))
    local got = doc.draws[4].state.GL_MODELVIEW_MATRIX
    for i = 1, 16 do assert(math.abs(got[i] - want[i]) < 1e-6, ("element %d: %g, want %g"):format(i, got[i], want[i])) end
    -- The reflected cube has the mirror between the view and the cube.
    want = mul(mul(mul(view, scale(1, -1, 1)), translate(0, 1, 0)), scale(0.5, 0.5, 0.5))
    got = doc.draws[2].state.GL_MODELVIEW_MATRIX
    for i = 1, 16 do assert(math.abs(got[i] - want[i]) < 1e-6, ("element %d: %g, want %g"):format(i, got[i], want[i])) end
  end)

  it("lets a check say: the draw whose modelview has a negative determinant had GL_STENCIL_TEST on with GL_STENCIL_FUNC GL_EQUAL", function()
    local mirrored = {}
    for _, d in ipairs(doc.draws) do
      if det3(d.state.GL_MODELVIEW_MATRIX) < 0 then mirrored[#mirrored + 1] = d end
    end
    assert.equal(1, #mirrored)
    assert.is_true(mirrored[1].state.GL_STENCIL_TEST)
    assert.equal("GL_EQUAL", mirrored[1].state.GL_STENCIL_FUNC)
    assert.equal(1, mirrored[1].state.GL_STENCIL_REF)
    assert(mirrored[1].modelview_determinant < 0, "modelview_determinant agrees with the matrix")
  end)

  it("is an error with exit status 2 when OUT.json can't be written", function()
    local png = tmpname(".png")
    local bad = "/nonexistent-folder/out.json"
    local st, out = run{EXE, "render", shell_quote(LAB .. "solution.lua"), "-o", shell_quote(png), "--size", "16",
                        "--trace", bad}
    os.remove(png)
    assert.equal(2, st)
    assert.equal("glsandbox render: cannot write " .. bad .. ": No such file or directory\n", out)
  end)
end)
