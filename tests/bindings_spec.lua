-- Every binding, checked by reading GL's state back: a small inline scene
-- calls the binding in display() (or init()), reads the state with
-- glGet*/glIsEnabled and emits it; the spec compares with what the call
-- means in C. Where a call's effect is on pixels (vertices, lighting,
-- blending, culling, display lists), the rendered frame is the read-back.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local gs = require "glsandbox"

local TOL = 1e-6  -- GL keeps matrices and colours as floats

-- Element by element, within tol relative to max(1, |expected|).
local function near_all(expected, actual, tol, what)
  assert.are.equal(#expected, #actual, what .. ": length")
  for i = 1, #expected do
    assert.is_true(math.abs(expected[i] - actual[i]) <= tol * math.max(1, math.abs(expected[i])),
      ("%s[%d]: expected %.9g, got %.9g"):format(what, i, expected[i], actual[i]))
  end
end

-- Pixels: each channel within levels of the expected 0..255 value.
local function near_pixel(expected, actual, levels, what)
  assert.are.equal(#expected, #actual, what .. ": length")
  for i = 1, #expected do
    assert.is_true(math.abs(expected[i] - actual[i]) <= levels,
      ("%s: channel %d is %d, expected %d +- %d"):format(what, i, actual[i], expected[i], levels))
  end
end

-- The names listed with a kind in bindings/enum_list.h, so a capability
-- added there is covered here without editing this file.
local function enum_names_with(kind)
  local text = assert(scene.read(scene.ROOT .. "/bindings/enum_list.h"), "bindings/enum_list.h")
  local names = {}
  for name, kinds in text:gmatch("X%((GL_[%w_]+),%s*([^)]*)%)") do
    if kinds:find(kind, 1, true) then names[#names + 1] = name end
  end
  return names
end

describe("capabilities", function()
  it("glEnable turns each capability on and glDisable off, as glIsEnabled and glGet read them", function()
    local caps = enum_names_with("K_CAP")
    assert.is_true(#caps >= 30, "enum_list.h lists the course's capabilities")
    local body = {}
    for _, c in ipairs(caps) do
      body[#body + 1] = ("glEnable(%s); emit('%s on', {glIsEnabled(%s), glGetBooleanv(%s), glGetIntegerv(%s), glIsEnabled(%s) == GL_TRUE})")
        :format(c, c, c, c, c, c)
      body[#body + 1] = ("glDisable(%s); emit('%s off', {glIsEnabled(%s), glGetBooleanv(%s), glGetIntegerv(%s), glIsEnabled(%s) == GL_FALSE})")
        :format(c, c, c, c, c, c)
    end
    local R = scene.state(table.concat(body, "\n"))
    for _, c in ipairs(caps) do
      assert.are.same({true, true, true, true}, R[c .. " on"], c .. " on")
      assert.are.same({false, false, false, true}, R[c .. " off"], c .. " off")
    end
  end)
end)

describe("stencil state", function()
  it("glStencilFunc, glStencilOp, glStencilMask and glClearStencil set what glGet reads", function()
    local R = scene.state [[
      glStencilFunc(GL_EQUAL, 1, 3)
      emit("func", {glGetIntegerv(GL_STENCIL_FUNC), glGetIntegerv(GL_STENCIL_REF), glGetIntegerv(GL_STENCIL_VALUE_MASK)})
      glStencilOp(GL_INCR, GL_DECR, GL_REPLACE)
      emit("op", {glGetIntegerv(GL_STENCIL_FAIL), glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL), glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS)})
      glStencilOp(GL_KEEP, GL_ZERO, GL_INVERT)
      emit("op2", {glGetIntegerv(GL_STENCIL_FAIL), glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL), glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS)})
      glStencilMask(0x0F)
      emit("mask", glGetIntegerv(GL_STENCIL_WRITEMASK))
      glStencilMask(0xFFFFFFFF)
      glStencilFunc(GL_ALWAYS, 0, 0xFFFFFFFF)
      emit("all ones", {glGetIntegerv(GL_STENCIL_WRITEMASK), glGetIntegerv(GL_STENCIL_VALUE_MASK)})
      glClearStencil(5)
      emit("clear", glGetIntegerv(GL_STENCIL_CLEAR_VALUE))
      glClear(GL_STENCIL_BUFFER_BIT)
    ]]
    assert.are.same({0x0202, 1, 3}, R.func)        -- GL_EQUAL
    assert.are.same({0x1E02, 0x1E03, 0x1E01}, R.op)        -- GL_INCR, GL_DECR, GL_REPLACE
    assert.are.same({0x1E00, 0, 0x150A}, R.op2)           -- GL_KEEP, GL_ZERO, GL_INVERT
    assert.are.equal(15, R.mask)
    -- an all-ones mask reads as its unsigned value, not -1 or INT_MAX
    assert.are.same({0xFFFFFFFF, 0xFFFFFFFF}, R["all ones"])
    assert.are.equal(5, R.clear)
  end)

  it("glClear(GL_STENCIL_BUFFER_BIT) fills the stencil buffer with the glClearStencil value", function()
    local _, frame = scene.state [[
      glClearStencil(5)
      glClear(GL_STENCIL_BUFFER_BIT)
    ]]
    assert.are.equal(16 * 16, (frame:count{stencil = 5}))
  end)
end)

describe("colour and depth masks, depth state", function()
  it("glColorMask and glDepthMask take GL_TRUE/GL_FALSE and 0/1 alike", function()
    local R = scene.state [[
      glColorMask(GL_FALSE, GL_TRUE, 0, 1)
      emit("color", glGetBooleanv(GL_COLOR_WRITEMASK))
      glColorMask(true, false, 1, 0)
      emit("color2", glGetBooleanv(GL_COLOR_WRITEMASK))
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
      glDepthMask(GL_FALSE); emit("depth false", glGetBooleanv(GL_DEPTH_WRITEMASK))
      glDepthMask(1); emit("depth 1", glGetBooleanv(GL_DEPTH_WRITEMASK))
      glDepthMask(0); emit("depth 0", glGetIntegerv(GL_DEPTH_WRITEMASK))
      glDepthMask(GL_TRUE); emit("depth true", glGetIntegerv(GL_DEPTH_WRITEMASK) == GL_TRUE)
    ]]
    assert.are.same({false, true, false, true}, R.color)
    assert.are.same({true, false, true, false}, R.color2)
    assert.is_false(R["depth false"])
    assert.is_true(R["depth 1"])
    assert.is_false(R["depth 0"])
    assert.is_true(R["depth true"])
  end)

  it("glColorMask(GL_FALSE, ...) keeps a glClear from writing colour", function()
    local _, frame = scene.state [[
      glClearColor(1, 0, 0, 1)
      glClear(GL_COLOR_BUFFER_BIT)
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
      glClearColor(0, 0, 1, 1)
      glClear(GL_COLOR_BUFFER_BIT)
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    ]]
    assert.are.same({255, 0, 0, 255}, {frame:pixel(8, 8)})
  end)

  it("glDepthFunc, glDepthRange and glClearDepth set what glGet reads, and the clear writes that depth", function()
    local R, frame = scene.state [[
      glDepthFunc(GL_LEQUAL); emit("func", glGetIntegerv(GL_DEPTH_FUNC))
      glDepthFunc(GL_GREATER); emit("func2", glGetIntegerv(GL_DEPTH_FUNC))
      glDepthRange(0.25, 0.75); emit("range", glGetFloatv(GL_DEPTH_RANGE))
      glDepthRange(0, 1)
      glClearDepth(0.5); emit("clear", glGetDoublev(GL_DEPTH_CLEAR_VALUE))
      glClear(GL_DEPTH_BUFFER_BIT)
    ]]
    assert.are.equal(0x0203, R.func)   -- GL_LEQUAL
    assert.are.equal(0x0204, R.func2)  -- GL_GREATER
    near_all({0.25, 0.75}, R.range, TOL, "GL_DEPTH_RANGE")
    assert.are.near(0.5, R.clear, TOL)
    assert.are.near(0.5, frame:depth(3, 4), 1e-6)  -- 24-bit depth: 2^-24 steps
  end)
end)

describe("culling and winding", function()
  it("glCullFace and glFrontFace set GL_CULL_FACE_MODE and GL_FRONT_FACE", function()
    local R = scene.state [[
      glCullFace(GL_FRONT); emit("front", glGetIntegerv(GL_CULL_FACE_MODE))
      glCullFace(GL_FRONT_AND_BACK); emit("both", glGetIntegerv(GL_CULL_FACE_MODE))
      glCullFace(GL_BACK); emit("back", glGetIntegerv(GL_CULL_FACE_MODE))
      glFrontFace(GL_CW); emit("cw", glGetIntegerv(GL_FRONT_FACE))
      glFrontFace(GL_CCW); emit("ccw", glGetIntegerv(GL_FRONT_FACE))
    ]]
    assert.are.same({0x0404, 0x0408, 0x0405, 0x0900, 0x0901},
      {R.front, R.both, R.back, R.cw, R.ccw})
  end)

  it("a quad wound clockwise is culled as a back face and drawn once glFrontFace(GL_CW) says it is front", function()
    local function draw(front)
      local _, frame = scene.state(([[
        glClearColor(1, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 16, 0, 16)
        glMatrixMode(GL_MODELVIEW); glLoadIdentity()
        glEnable(GL_CULL_FACE); glFrontFace(%s)
        glColor3f(0, 0, 0)
        glBegin(GL_QUADS)  -- clockwise seen from +z
        glVertex2f(0, 0); glVertex2f(0, 16); glVertex2f(16, 16); glVertex2f(16, 0)
        glEnd()
      ]]):format(front))
      return frame
    end
    assert.are.same({255, 255, 255, 255}, {draw("GL_CCW"):pixel(8, 8)})
    assert.are.same({0, 0, 0, 255}, {draw("GL_CW"):pixel(8, 8)})
  end)
end)

describe("blending", function()
  it("glBlendFunc, glBlendFuncSeparate, glBlendEquation and glBlendColor set what glGet reads", function()
    local R = scene.state [[
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
      emit("func", {glGetIntegerv(GL_BLEND_SRC), glGetIntegerv(GL_BLEND_DST), glGetIntegerv(GL_BLEND_SRC_ALPHA), glGetIntegerv(GL_BLEND_DST_ALPHA)})
      glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_COLOR, GL_ONE_MINUS_DST_ALPHA)
      emit("separate", {glGetIntegerv(GL_BLEND_SRC_RGB), glGetIntegerv(GL_BLEND_DST_RGB), glGetIntegerv(GL_BLEND_SRC_ALPHA), glGetIntegerv(GL_BLEND_DST_ALPHA)})
      glBlendEquation(GL_FUNC_REVERSE_SUBTRACT)
      emit("equation", {glGetIntegerv(GL_BLEND_EQUATION), glGetIntegerv(GL_BLEND_EQUATION_ALPHA)})
      glBlendEquation(GL_MAX); emit("max", glGetIntegerv(GL_BLEND_EQUATION))
      glBlendColor(0.1, 0.2, 0.3, 0.4); emit("color", glGetFloatv(GL_BLEND_COLOR))
    ]]
    assert.are.same({0x0302, 0x0303, 0x0302, 0x0303}, R.func)
    assert.are.same({1, 0, 0x0306, 0x0305}, R.separate)
    assert.are.same({0x800B, 0x800B}, R.equation)
    assert.are.equal(0x8008, R.max)
    near_all({0.1, 0.2, 0.3, 0.4}, R.color, TOL, "GL_BLEND_COLOR")
  end)

  it("a half-transparent quad over white blends to src*a + dst*(1-a)", function()
    local _, frame = scene.state [[
      glClearColor(1, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
      glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 1, 0, 1)
      glMatrixMode(GL_MODELVIEW); glLoadIdentity()
      glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
      glColor4f(1, 0, 0, 0.6)
      glRectf(0, 0, 1, 1)
    ]]
    local r, g, b = frame:pixel(8, 8)
    assert.are.equal(255, r)
    assert.is_true(math.abs(g - 102) <= 1 and math.abs(b - 102) <= 1, ("g, b = %d, %d; want 102"):format(g, b))
  end)
end)

describe("clearing", function()
  it("glClearColor sets GL_COLOR_CLEAR_VALUE and glClear fills the frame with it", function()
    local R, frame = scene.state [[
      glClearColor(0.25, 0.5, 0.75, 1.0)
      emit("value", glGetFloatv(GL_COLOR_CLEAR_VALUE))
      glClear(GL_COLOR_BUFFER_BIT)
    ]]
    near_all({0.25, 0.5, 0.75, 1}, R.value, TOL, "GL_COLOR_CLEAR_VALUE")
    local r, g, b, a = frame:pixel(0, 0)
    near_pixel({64, 128, 191, 255}, {r, g, b, a}, 1, "cleared pixel")  -- x*255 rounded, +-1 for rounding mode
    assert.are.equal(256, (frame:count{color = {r, g, b, a}, tolerance = 0}))
  end)
end)

describe("matrices", function()
  local function translate(x, y, z) return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1} end
  local function scale(x, y, z) return {x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1} end
  local function rotate(deg, x, y, z)
    local len = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / len, y / len, z / len
    local c, s = math.cos(math.rad(deg)), math.sin(math.rad(deg))
    local k = 1 - c
    return {x * x * k + c, y * x * k + z * s, x * z * k - y * s, 0,
            x * y * k - z * s, y * y * k + c, y * z * k + x * s, 0,
            x * z * k + y * s, y * z * k - x * s, z * z * k + c, 0,
            0, 0, 0, 1}
  end
  local function frustum(l, r, b, t, n, f)
    return {2 * n / (r - l), 0, 0, 0, 0, 2 * n / (t - b), 0, 0,
            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1,
            0, 0, -2 * f * n / (f - n), 0}
  end
  local function ortho(l, r, b, t, n, f)
    return {2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, -2 / (f - n), 0,
            -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1}
  end
  local function perspective(fovy, aspect, n, f)
    local c = 1 / math.tan(math.rad(fovy) / 2)
    return {c / aspect, 0, 0, 0, 0, c, 0, 0, 0, 0, (f + n) / (n - f), -1, 0, 0, 2 * f * n / (n - f), 0}
  end
  local function look_at(e, c, up)
    local function norm(v) local l = math.sqrt(v[1]^2 + v[2]^2 + v[3]^2) return {v[1] / l, v[2] / l, v[3] / l} end
    local function cross(a, b) return {a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1]} end
    local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
    local f = norm{c[1] - e[1], c[2] - e[2], c[3] - e[3]}
    local s = norm(cross(f, up))
    local u = cross(s, f)
    return {s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, s[3], u[3], -f[3], 0,
            -dot(s, e), -dot(u, e), dot(f, e), 1}
  end
  local mul = scene.mat.mul

  it("each transform call multiplies the current matrix by the matrix of its man page (within 1e-6)", function()
    local R = scene.state [[
      local function mv() return glGetDoublev(GL_MODELVIEW_MATRIX) end
      glMatrixMode(GL_MODELVIEW)
      glLoadIdentity(); emit("identity", mv())
      glLoadIdentity(); glTranslatef(1, -2, 3.5); emit("translatef", mv())
      glLoadIdentity(); glTranslated(0.1, 0.2, -0.3); emit("translated", mv())
      glLoadIdentity(); glScalef(2, -1, 0.5); emit("scalef", mv())
      glLoadIdentity(); glScaled(3, 4, 5); emit("scaled", mv())
      glLoadIdentity(); glRotatef(30, 0, 1, 0); emit("rotatef", mv())
      glLoadIdentity(); glRotated(-75, 1, 2, 3); emit("rotated", mv())
      glLoadIdentity(); glTranslatef(1, 2, 3); glRotatef(45, 0, 0, 1); glScalef(2, 2, 2); emit("trs", mv())
      glLoadIdentity(); glFrustum(-1, 2, -0.5, 1.5, 1, 100); emit("frustum", mv())
      glLoadIdentity(); glOrtho(-4, 4, -3, 3, -10, 10); emit("ortho", mv())
      glLoadIdentity(); gluOrtho2D(0, 640, 0, 480); emit("ortho2d", mv())
      glLoadIdentity(); gluPerspective(60, 4 / 3, 0.1, 50); emit("perspective", mv())
      glLoadIdentity(); gluLookAt(3, 4, 5, 0, 1, 0, 0, 1, 0); emit("lookat", mv())
      glLoadIdentity(); gluLookAt(0, 2.5, 5, 0, 0, 0, 0, 1, 0); emit("lab camera", mv())
    ]]
    near_all(scene.mat.identity(), R.identity, TOL, "glLoadIdentity")
    near_all(translate(1, -2, 3.5), R.translatef, TOL, "glTranslatef")
    near_all(translate(0.1, 0.2, -0.3), R.translated, TOL, "glTranslated")
    near_all(scale(2, -1, 0.5), R.scalef, TOL, "glScalef")
    near_all(scale(3, 4, 5), R.scaled, TOL, "glScaled")
    near_all(rotate(30, 0, 1, 0), R.rotatef, TOL, "glRotatef")
    near_all(rotate(-75, 1, 2, 3), R.rotated, TOL, "glRotated")
    near_all(mul(mul(translate(1, 2, 3), rotate(45, 0, 0, 1)), scale(2, 2, 2)), R.trs, TOL, "T*R*S")
    near_all(frustum(-1, 2, -0.5, 1.5, 1, 100), R.frustum, TOL, "glFrustum")
    near_all(ortho(-4, 4, -3, 3, -10, 10), R.ortho, TOL, "glOrtho")
    near_all(ortho(0, 640, 0, 480, -1, 1), R.ortho2d, TOL, "gluOrtho2D")
    near_all(perspective(60, 4 / 3, 0.1, 50), R.perspective, TOL, "gluPerspective")
    near_all(look_at({3, 4, 5}, {0, 1, 0}, {0, 1, 0}), R.lookat, TOL, "gluLookAt")
    near_all(look_at({0, 2.5, 5}, {0, 0, 0}, {0, 1, 0}), R["lab camera"], TOL, "gluLookAt (lab camera)")
  end)

  it("glLoadMatrix and glMultMatrix take a table of 16 in column-major order, as C's arrays", function()
    local A = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1}
    local B = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1}
    local R = scene.state [[
      local A = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1}
      local B = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1}
      glLoadMatrixf({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}); emit("load translation", glGetFloatv(GL_MODELVIEW_MATRIX))
      glLoadIdentity(); glTranslatef(5, 6, 7); emit("translatef", glGetFloatv(GL_MODELVIEW_MATRIX))
      glLoadMatrixd(A); emit("loadd", glGetDoublev(GL_MODELVIEW_MATRIX))
      glLoadMatrixf(A); glMultMatrixf(B); emit("multf", glGetDoublev(GL_MODELVIEW_MATRIX))
      glLoadMatrixd(A); glMultMatrixd(B); emit("multd", glGetDoublev(GL_MODELVIEW_MATRIX))
    ]]
    assert.are.same(R.translatef, R["load translation"])
    near_all(A, R.loadd, TOL, "glLoadMatrixd")
    near_all(mul(A, B), R.multf, TOL, "glMultMatrixf")
    near_all(mul(A, B), R.multd, TOL, "glMultMatrixd")
  end)

  it("glMatrixMode selects the stack that glPushMatrix, glPopMatrix and the transforms work on", function()
    local R = scene.state [[
      glMatrixMode(GL_PROJECTION); emit("mode", glGetIntegerv(GL_MATRIX_MODE))
      glLoadIdentity()
      glPushMatrix(); emit("pushed", glGetIntegerv(GL_PROJECTION_STACK_DEPTH))
      glScalef(2, 2, 2); emit("scaled", glGetFloatv(GL_PROJECTION_MATRIX)[1])
      glPopMatrix(); emit("popped", {glGetIntegerv(GL_PROJECTION_STACK_DEPTH), glGetFloatv(GL_PROJECTION_MATRIX)[1]})
      glMatrixMode(GL_TEXTURE); emit("texture mode", glGetIntegerv(GL_MATRIX_MODE))
      glPushMatrix(); glTranslatef(1, 0, 0)
      emit("texture", {glGetIntegerv(GL_TEXTURE_STACK_DEPTH), glGetFloatv(GL_TEXTURE_MATRIX)[13], glGetIntegerv(GL_MODELVIEW_STACK_DEPTH)})
      glPopMatrix()
      glMatrixMode(GL_MODELVIEW); emit("modelview mode", glGetIntegerv(GL_MATRIX_MODE))
      glPushMatrix(); glPushMatrix(); emit("two deep", glGetIntegerv(GL_MODELVIEW_STACK_DEPTH))
      glPopMatrix(); glPopMatrix(); emit("back", glGetIntegerv(GL_MODELVIEW_STACK_DEPTH))
    ]]
    assert.are.equal(0x1701, R.mode)   -- GL_PROJECTION
    assert.are.equal(2, R.pushed)
    assert.are.equal(2, R.scaled)
    assert.are.same({1, 1}, R.popped)
    assert.are.equal(0x1702, R["texture mode"])
    assert.are.same({2, 1, 1}, R.texture)
    assert.are.equal(0x1700, R["modelview mode"])
    assert.are.equal(3, R["two deep"])
    assert.are.equal(1, R.back)
  end)
end)

describe("drawing", function()
  it("glColor, glNormal and glTexCoord in each arity set GL_CURRENT_COLOR, _NORMAL and _TEXTURE_COORDS", function()
    local R = scene.state [[
      local function col() return glGetFloatv(GL_CURRENT_COLOR) end
      glBegin(GL_POINTS)
      glColor3f(0.1, 0.2, 0.3)
      glEnd()
      emit("3f in glBegin", col())
      glColor4f(0.5, 0.25, 0.125, 0.75); emit("4f", col())
      glColor3d(0.2, 0.4, 0.6); emit("3d", col())
      glColor4d(0.9, 0.8, 0.7, 0.6); emit("4d", col())
      glColor3ub(255, 51, 0); emit("3ub", col())
      glColor4ub(0, 102, 204, 153); emit("4ub", col())
      glColor3fv({0.3, 0.6, 0.9}); emit("3fv", col())
      glColor4fv({0.4, 0.3, 0.2, 0.1}); emit("4fv", col())
      glNormal3f(0, 1, 0); emit("normal3f", glGetFloatv(GL_CURRENT_NORMAL))
      glNormal3d(0.6, 0, 0.8); emit("normal3d", glGetFloatv(GL_CURRENT_NORMAL))
      glNormal3fv({1, 0, 0}); emit("normal3fv", glGetFloatv(GL_CURRENT_NORMAL))
      glTexCoord1f(0.5); emit("tex1f", glGetFloatv(GL_CURRENT_TEXTURE_COORDS))
      glTexCoord2f(0.25, 0.75); emit("tex2f", glGetFloatv(GL_CURRENT_TEXTURE_COORDS))
      glTexCoord3f(1, 2, 3); emit("tex3f", glGetFloatv(GL_CURRENT_TEXTURE_COORDS))
      glTexCoord4f(1, 2, 3, 4); emit("tex4f", glGetFloatv(GL_CURRENT_TEXTURE_COORDS))
      glTexCoord2d(0.125, 0.5); emit("tex2d", glGetFloatv(GL_CURRENT_TEXTURE_COORDS))
    ]]
    near_all({0.1, 0.2, 0.3, 1}, R["3f in glBegin"], TOL, "glColor3f")
    near_all({0.5, 0.25, 0.125, 0.75}, R["4f"], TOL, "glColor4f")
    near_all({0.2, 0.4, 0.6, 1}, R["3d"], TOL, "glColor3d")
    near_all({0.9, 0.8, 0.7, 0.6}, R["4d"], TOL, "glColor4d")
    near_all({1, 0.2, 0, 1}, R["3ub"], TOL, "glColor3ub")
    near_all({0, 0.4, 0.8, 0.6}, R["4ub"], TOL, "glColor4ub")
    near_all({0.3, 0.6, 0.9, 1}, R["3fv"], TOL, "glColor3fv")
    near_all({0.4, 0.3, 0.2, 0.1}, R["4fv"], TOL, "glColor4fv")
    near_all({0, 1, 0}, R.normal3f, TOL, "glNormal3f")
    near_all({0.6, 0, 0.8}, R.normal3d, TOL, "glNormal3d")
    near_all({1, 0, 0}, R.normal3fv, TOL, "glNormal3fv")
    near_all({0.5, 0, 0, 1}, R.tex1f, TOL, "glTexCoord1f")
    near_all({0.25, 0.75, 0, 1}, R.tex2f, TOL, "glTexCoord2f")
    near_all({1, 2, 3, 1}, R.tex3f, TOL, "glTexCoord3f")
    near_all({1, 2, 3, 4}, R.tex4f, TOL, "glTexCoord4f")
    near_all({0.125, 0.5, 0, 1}, R.tex2d, TOL, "glTexCoord2d")
  end)

  it("every glVertex arity puts its vertex where C's would go (4-component forms divide by w)", function()
    -- Column i of the 16x16 frame is a quad drawn with the i-th form, in
    -- the colour (10 * i, 255 - 10 * i, 0).
    local forms = {
      "glVertex2f(x, y)", "glVertex3f(x, y, 0)", "glVertex4f(2 * x, 2 * y, 0, 2)",
      "glVertex2d(x, y)", "glVertex3d(x, y, 0)", "glVertex4d(4 * x, 4 * y, 0, 4)",
      "glVertex2i(x, y)", "glVertex3i(x, y, 0)", "glVertex2fv({x, y})", "glVertex3fv({x, y, 0})",
    }
    local body = {[[
      glClearColor(1, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
      glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 16, 0, 16)
      glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    ]]}
    for i, form in ipairs(forms) do
      body[#body + 1] = ([[
        glColor3ub(%d, %d, 0)
        glBegin(GL_QUADS)
        for _, c in ipairs({{%d, 0}, {%d, 0}, {%d, 16}, {%d, 16}}) do
          local x, y = c[1], c[2]
          %s
        end
        glEnd()
      ]]):format(10 * i, 255 - 10 * i, i - 1, i, i, i - 1, form)
    end
    local _, frame = scene.state(table.concat(body, "\n"))
    for i, form in ipairs(forms) do
      for _, y in ipairs({0, 8, 15}) do
        assert.are.same({10 * i, 255 - 10 * i, 0, 255}, {frame:pixel(i - 1, y)}, form)
      end
    end
    assert.are.same({255, 255, 255, 255}, {frame:pixel(#forms, 8)}, "nothing drawn past the last column")
  end)

  it("glRectf fills the rectangle's pixels and no others", function()
    local _, frame = scene.state [[
      glClearColor(0, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT)
      glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 16, 0, 16)
      glMatrixMode(GL_MODELVIEW); glLoadIdentity()
      glColor3f(1, 1, 1)
      glRectf(2, 3, 6, 11)
    ]]
    local n, box = frame:count{color = {255, 255, 255}, tolerance = 0}
    assert.are.equal(4 * 8, n)
    assert.are.same({2, 3, 5, 10}, box)
  end)
end)

describe("lighting and material", function()
  -- A quad facing the camera, lit by a directional light along its normal:
  -- with no ambient and no specular, GL's lighting equation gives
  -- emission + diffuse_light * diffuse_material.
  local LIT = [[
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, {0, 0, 1, 0})
    glLightfv(GL_LIGHT0, GL_DIFFUSE, {1.0, 0.5, 0.25, 1})
    glLightfv(GL_LIGHT0, GL_AMBIENT, {0, 0, 0, 1})
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1})
    glMaterialfv(GL_FRONT, GL_AMBIENT, {0, 0, 0, 1})
    glMaterialfv(GL_FRONT, GL_SPECULAR, {0, 0, 0, 1})
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    %s
    glNormal3f(0, 0, 1)
    glBegin(GL_QUADS)
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1)
    glEnd()
  ]]
  local function lit(extra)
    local _, frame = scene.state(LIT:format(extra))
    return {frame:pixel(8, 8)}
  end

  it("glLightfv and glMaterialfv reach GL's lighting equation", function()
    near_pixel({204, 102, 51, 255}, lit("glMaterialfv(GL_FRONT, GL_DIFFUSE, {0.8, 0.8, 0.8, 1})"), 1,
      "diffuse 0.8 under light (1, 0.5, 0.25)")
    near_pixel({204, 102, 255, 255},
      lit("glMaterialfv(GL_FRONT, GL_DIFFUSE, {0.8, 0.8, 0.8, 1}); glMaterialfv(GL_FRONT, GL_EMISSION, {0, 0, 1, 1})"), 1,
      "plus a blue emission")
    near_pixel({0, 0, 0, 255}, lit("glMaterialfv(GL_FRONT, GL_DIFFUSE, {0.8, 0.8, 0.8, 1}); glDisable(GL_LIGHT0)"), 1,
      "light 0 off")
  end)

  it("glLightfv/glLightf and glMaterialfv/glMaterialf set what glGetLightfv and glGetMaterialfv read", function()
    local R = scene.state [[
      glMatrixMode(GL_MODELVIEW); glLoadIdentity()
      glLightfv(GL_LIGHT1, GL_DIFFUSE, {0.1, 0.2, 0.3, 0.4}); emit("diffuse", glGetLightfv(GL_LIGHT1, GL_DIFFUSE))
      glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45); emit("cutoff", glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF))
      glLightfv(GL_LIGHT1, GL_SPOT_EXPONENT, 2); emit("exponent", glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT))
      glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, {0, -1, 0}); emit("direction", glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION))
      glTranslatef(1, 2, 3)
      glLightfv(GL_LIGHT2, GL_POSITION, {0, 0, 0, 1}); emit("position", glGetLightfv(GL_LIGHT2, GL_POSITION))
      glMaterialfv(GL_FRONT, GL_SPECULAR, {0.5, 0.6, 0.7, 0.8}); emit("specular", glGetMaterialfv(GL_FRONT, GL_SPECULAR))
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32)
      emit("shininess", {glGetMaterialfv(GL_FRONT, GL_SHININESS), glGetMaterialfv(GL_BACK, GL_SHININESS)})
      glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, {0.25, 0.5, 0.75, 1})
      emit("back", {glGetMaterialfv(GL_BACK, GL_AMBIENT), glGetMaterialfv(GL_BACK, GL_DIFFUSE)})
    ]]
    near_all({0.1, 0.2, 0.3, 0.4}, R.diffuse, TOL, "GL_DIFFUSE")
    assert.are.equal(45, R.cutoff)
    assert.are.equal(2, R.exponent)
    near_all({0, -1, 0}, R.direction, TOL, "GL_SPOT_DIRECTION")
    near_all({1, 2, 3, 1}, R.position, TOL, "GL_POSITION, kept in eye coordinates as GL does")
    near_all({0.5, 0.6, 0.7, 0.8}, R.specular, TOL, "GL_SPECULAR")
    assert.are.same({32, 32}, R.shininess)
    near_all({0.25, 0.5, 0.75, 1}, R.back[1], TOL, "GL_AMBIENT of GL_AMBIENT_AND_DIFFUSE")
    near_all({0.25, 0.5, 0.75, 1}, R.back[2], TOL, "GL_DIFFUSE of GL_AMBIENT_AND_DIFFUSE")
  end)

  it("glColorMaterial makes the current colour the material's diffuse colour", function()
    near_pixel({128, 64, 32, 255},
      lit("glColorMaterial(GL_FRONT, GL_DIFFUSE); glEnable(GL_COLOR_MATERIAL); glColor3f(0.5, 0.5, 0.5)"), 1,
      "colour material 0.5 under light (1, 0.5, 0.25)")
  end)

  it("glLightModelfv/i, glColorMaterial and glShadeModel set what glGet reads", function()
    local R = scene.state [[
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {0.1, 0.2, 0.3, 1}); emit("ambient", glGetFloatv(GL_LIGHT_MODEL_AMBIENT))
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); emit("two side", glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE))
      glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE); emit("two side off", glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE))
      glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1); emit("local", glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER))
      glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, {0}); emit("local off", glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER))
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); emit("control", glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL))
      glColorMaterial(GL_BACK, GL_SPECULAR)
      emit("color material", {glGetIntegerv(GL_COLOR_MATERIAL_FACE), glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER)})
      glShadeModel(GL_FLAT); emit("flat", glGetIntegerv(GL_SHADE_MODEL))
      glShadeModel(GL_SMOOTH); emit("smooth", glGetIntegerv(GL_SHADE_MODEL))
    ]]
    near_all({0.1, 0.2, 0.3, 1}, R.ambient, TOL, "GL_LIGHT_MODEL_AMBIENT")
    assert.is_true(R["two side"])
    assert.is_false(R["two side off"])
    assert.is_true(R["local"])
    assert.is_false(R["local off"])
    assert.are.equal(0x81FA, R.control)  -- GL_SEPARATE_SPECULAR_COLOR
    assert.are.same({0x0405, 0x1202}, R["color material"])  -- GL_BACK, GL_SPECULAR
    assert.are.equal(0x1D00, R.flat)
    assert.are.equal(0x1D01, R.smooth)
  end)

  it("glShadeModel(GL_FLAT) colours a triangle with its last vertex's colour", function()
    local _, frame = scene.state [[
      glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1)
      glMatrixMode(GL_MODELVIEW); glLoadIdentity()
      glShadeModel(GL_FLAT)
      glBegin(GL_TRIANGLES)
      glColor3f(1, 0, 0); glVertex2f(-1, -1)
      glColor3f(0, 1, 0); glVertex2f(3, -1)
      glColor3f(0, 0, 1); glVertex2f(-1, 3)
      glEnd()
    ]]
    assert.are.equal(256, (frame:count{color = {0, 0, 255}, tolerance = 0}))
  end)
end)

describe("rasterisation settings", function()
  it("glPolygonMode, glLineWidth and glPointSize set what glGet reads", function()
    local R = scene.state [[
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); emit("line", glGetIntegerv(GL_POLYGON_MODE))
      glPolygonMode(GL_FRONT, GL_POINT); emit("point", glGetIntegerv(GL_POLYGON_MODE))
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
      glLineWidth(3); emit("width", glGetFloatv(GL_LINE_WIDTH))
      glPointSize(4.5); emit("size", glGetFloatv(GL_POINT_SIZE))
    ]]
    assert.are.same({0x1B01, 0x1B01}, R.line)
    assert.are.same({0x1B00, 0x1B01}, R.point)
    assert.are.equal(3, R.width)
    assert.are.equal(4.5, R.size)
  end)

  it("a quad in GL_LINE mode leaves its inside unfilled", function()
    local _, frame = scene.state [[
      glClearColor(0, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT)
      glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0, 16, 0, 16)
      glMatrixMode(GL_MODELVIEW); glLoadIdentity()
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
      glColor3f(1, 1, 1)
      glRectf(2.5, 2.5, 13.5, 13.5)
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    ]]
    assert.are.same({0, 0, 0, 255}, {frame:pixel(8, 8)})
    assert.is_true(frame:count{color = {255, 255, 255}, tolerance = 0} > 0, "the outline is drawn")
  end)
end)

describe("display lists", function()
  local QUAD = [[
    glColor3f(0.2, 0.4, 0.8)
    glBegin(GL_QUADS)
    glVertex3f(-0.5, -0.5, 0); glVertex3f(0.5, -0.5, 0); glVertex3f(0.5, 0.5, 0); glVertex3f(-0.5, 0.5, 0)
    glEnd()
  ]]

  it("glGenLists, glNewList, glEndList, glIsList and glDeleteLists manage list names", function()
    local R = scene.state([[
      local list = glGenLists(2)
      emit("first", list)
      glNewList(list, GL_COMPILE)
      emit("compiling", {glGetIntegerv(GL_LIST_INDEX), glGetIntegerv(GL_LIST_MODE)})
    ]] .. QUAD .. [[
      glEndList()
      emit("after", {glIsList(list), glGetIntegerv(GL_LIST_INDEX)})
      glDeleteLists(list, 2)
      emit("deleted", glIsList(list))
      emit("never made", glIsList(list + 1000))
    ]])
    assert.is_true(math.type(R.first) == "integer" and R.first > 0)
    assert.are.same({R.first, 0x1300}, R.compiling)  -- GL_COMPILE
    assert.are.same({true, 0}, R.after)
    assert.is_false(R.deleted)
    assert.is_false(R["never made"])
  end)

  it("a list compiled in init() and called in display() renders the same pixels as immediate mode", function()
    local header = scene.ALL_BUFFERS
    local immediate = scene.render(header .. "function display()\nglClear(GL_COLOR_BUFFER_BIT)\n" .. QUAD .. "end\n",
      {size = 64})
    local listed = scene.render(header .. "local list\nfunction init()\nlist = glGenLists(1)\nglNewList(list, GL_COMPILE)\n"
      .. QUAD .. "glEndList()\nend\nfunction display()\nglClear(GL_COLOR_BUFFER_BIT)\nglCallList(list)\nend\n", {size = 64})
    local compiled_and_run = scene.render(header .. "function display()\nglClear(GL_COLOR_BUFFER_BIT)\n"
      .. "local list = glGenLists(1)\nglNewList(list, GL_COMPILE_AND_EXECUTE)\n" .. QUAD .. "glEndList()\nend\n", {size = 64})
    assert.is_truthy(immediate and listed and compiled_and_run)
    assert.is_true(immediate:count{color = {51, 102, 204}, tolerance = 0} > 100, "the quad is drawn")
    for name, frame in pairs({list = listed, ["compile and execute"] = compiled_and_run}) do
      local cmp = gs.compare(immediate, frame, {threshold = 0, slack = 0, allowed = 0})
      assert.is_true(cmp.passed, name .. ": " .. cmp.mismatched .. " pixels differ")
    end
  end)
end)

describe("glGet, glGetError, glGetString and glutGet", function()
  it("glGet returns one value as itself and several as a table, booleans as Lua booleans", function()
    local R = scene.state [[
      emit("bits type", math.type(glGetIntegerv(GL_STENCIL_BITS)))
      emit("clear colour", glGetFloatv(GL_COLOR_CLEAR_VALUE))
      emit("matrix length", #glGetDoublev(GL_MODELVIEW_MATRIX))
      emit("viewport", glGetIntegerv(GL_VIEWPORT))
      emit("writemask", glGetBooleanv(GL_COLOR_WRITEMASK))
      emit("depth test", glGetIntegerv(GL_DEPTH_TEST))
      emit("stencil bits as boolean", glGetBooleanv(GL_STENCIL_BITS))
      emit("line width", glGetIntegerv(GL_LINE_WIDTH))
    ]]
    assert.are.equal("integer", R["bits type"])
    assert.are.same({0, 0, 0, 0}, R["clear colour"])
    assert.are.equal(16, R["matrix length"])
    assert.are.same({0, 0, 16, 16}, R.viewport)
    assert.are.same({true, true, true, true}, R.writemask)
    assert.is_false(R["depth test"])                 -- a boolean state: false, not 0 (0 is true in Lua)
    assert.is_true(R["stencil bits as boolean"])     -- glGetBooleanv converts as in C: 8 is GL_TRUE
    assert.are.equal(1, R["line width"])
  end)

  it("glGetError is GL_NO_ERROR after calls GL accepts", function()
    local R = scene.state [[
      glEnable(GL_BLEND); glStencilFunc(GL_EQUAL, 1, 3); glPushMatrix(); glPopMatrix()
      emit("error", glGetError())
      emit("is no error", glGetError() == GL_NO_ERROR)
    ]]
    assert.are.equal(0, R.error)
    assert.is_true(R["is no error"])
  end)

  it("glGetString names the GL version, vendor and renderer", function()
    local R = scene.state [[
      emit("version", glGetString(GL_VERSION))
      emit("vendor", glGetString(GL_VENDOR))
      emit("renderer", glGetString(GL_RENDERER))
    ]]
    assert.is_truthy(R.version and R.version:match("^%d+%.%d+"), "GL_VERSION starts with major.minor: " .. tostring(R.version))
    assert.is_true(#R.vendor > 0 and #R.renderer > 0)
  end)

  it("glutGet gives the window size and the elapsed time of the frame (1/60 s steps)", function()
    local R = scene.state([[
      emit("size", {glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)})
      emit("time", glutGet(GLUT_ELAPSED_TIME))
    ]], {render = {size = {20, 12}, time = 2, frames = 3}})
    assert.are.same({20, 12}, R.size)
    assert.are.equal(2033, R.time)  -- the third frame: 2 s + 2/60 s, in whole ms
  end)
end)

describe("buffers", function()
  local cases = {
    {"GLUT_RGBA", 0, 0},
    {"GLUT_RGBA | GLUT_DEPTH", 24, 0},
    {"GLUT_RGBA | GLUT_STENCIL", 0, 8},
    {"GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL", 24, 8},
  }
  for _, c in ipairs(cases) do
    it(("GL_DEPTH_BITS and GL_STENCIL_BITS tell the truth for glutInitDisplayMode(%s): %d and %d"):format(c[1], c[2], c[3]), function()
      local R, frame = scene.state([[emit("bits", {glGetIntegerv(GL_DEPTH_BITS), glGetIntegerv(GL_STENCIL_BITS)})]],
        {header = "glutInitDisplayMode(" .. c[1] .. ")\n"})
      assert.are.same({c[2], c[3]}, R.bits)
      assert.are.same({c[2], c[3]}, {frame.depth_bits, frame.stencil_bits})
    end)
  end
end)

describe("C idioms", function()
  it("GL_TRUE and GL_FALSE are Lua booleans, so `if glIsEnabled(x)` and `== GL_TRUE` keep their C meaning", function()
    local R = scene.state [[
      emit("types", {type(GL_TRUE), type(GL_FALSE)})
      emit("off", {glIsEnabled(GL_BLEND) == GL_FALSE, glIsEnabled(GL_BLEND) == GL_TRUE, not glIsEnabled(GL_BLEND)})
      glEnable(GL_BLEND)
      emit("on", {glIsEnabled(GL_BLEND) == GL_TRUE, glIsEnabled(GL_BLEND) and true or false})
    ]]
    assert.are.same({"boolean", "boolean"}, R.types)
    assert.are.same({true, false, true}, R.off)
    assert.are.same({true, true}, R.on)
  end)

  it("0.0 passes where GL takes an integer, as C converts it", function()
    local R = scene.state [[
      glClearStencil(0.0); emit("clear", glGetIntegerv(GL_STENCIL_CLEAR_VALUE))
      glStencilFunc(GL_EQUAL, 1.0, 3.0); emit("func", {glGetIntegerv(GL_STENCIL_REF), glGetIntegerv(GL_STENCIL_VALUE_MASK)})
      glColor3ub(255.0, 0.0, 0.0); emit("ub", glGetFloatv(GL_CURRENT_COLOR)[1])
    ]]
    assert.are.equal(0, R.clear)
    assert.are.same({1, 3}, R.func)
    assert.are.equal(1, R.ub)
  end)

  it("1.5 where GL takes an integer is an error: C would truncate it silently", function()
    local err = scene.fail(scene.source("glClearStencil(1.5)"))
    assert.are.equal("inline.lua:3: bad argument #1 to 'glClearStencil' (number has no integer representation)", err.message)
  end)

  it("statements ending in `;` parse, as the lab's C lines do", function()
    local R = scene.state [[
      glClearStencil(0.0);
      glEnable(GL_STENCIL_TEST); glStencilFunc(GL_GREATER , 1, 3);
      glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);;
      emit("func", glGetIntegerv(GL_STENCIL_FUNC));
    ]]
    assert.are.equal(0x0204, R.func)
  end)
end)

describe("the host leaves GL's state at OpenGL's defaults", function()
  -- GL 4.5 compatibility specification, chapter 23 (state tables), for a
  -- 16x16 surface with 8 stencil bits.
  local DEFAULTS = {
    GL_STENCIL_FUNC = 0x0207, GL_STENCIL_REF = 0, GL_STENCIL_FAIL = 0x1E00,
    GL_STENCIL_PASS_DEPTH_FAIL = 0x1E00, GL_STENCIL_PASS_DEPTH_PASS = 0x1E00,
    GL_STENCIL_CLEAR_VALUE = 0, GL_COLOR_WRITEMASK = {true, true, true, true},
    GL_DEPTH_WRITEMASK = true, GL_DEPTH_FUNC = 0x0201, GL_DEPTH_RANGE = {0, 1},
    GL_DEPTH_CLEAR_VALUE = 1, GL_COLOR_CLEAR_VALUE = {0, 0, 0, 0},
    GL_CULL_FACE_MODE = 0x0405, GL_FRONT_FACE = 0x0901,
    GL_BLEND_SRC = 1, GL_BLEND_DST = 0, GL_BLEND_SRC_ALPHA = 1, GL_BLEND_DST_ALPHA = 0,
    GL_BLEND_EQUATION = 0x8006, GL_BLEND_EQUATION_ALPHA = 0x8006, GL_BLEND_COLOR = {0, 0, 0, 0},
    GL_LOGIC_OP_MODE = 0x1503, GL_CURRENT_COLOR = {1, 1, 1, 1}, GL_CURRENT_NORMAL = {0, 0, 1},
    GL_CURRENT_TEXTURE_COORDS = {0, 0, 0, 1}, GL_MATRIX_MODE = 0x1700,
    GL_MODELVIEW_STACK_DEPTH = 1, GL_PROJECTION_STACK_DEPTH = 1, GL_TEXTURE_STACK_DEPTH = 1,
    GL_ATTRIB_STACK_DEPTH = 0, GL_VIEWPORT = {0, 0, 16, 16}, GL_SCISSOR_BOX = {0, 0, 16, 16},
    GL_POLYGON_MODE = {0x1B02, 0x1B02}, GL_POLYGON_OFFSET_FACTOR = 0, GL_POLYGON_OFFSET_UNITS = 0,
    GL_LINE_WIDTH = 1, GL_POINT_SIZE = 1, GL_LINE_STIPPLE_PATTERN = 0xFFFF, GL_LINE_STIPPLE_REPEAT = 1,
    GL_SHADE_MODEL = 0x1D01, GL_LIGHT_MODEL_AMBIENT = {0.2, 0.2, 0.2, 1},
    GL_LIGHT_MODEL_TWO_SIDE = false, GL_LIGHT_MODEL_LOCAL_VIEWER = false,
    GL_LIGHT_MODEL_COLOR_CONTROL = 0x81F9, GL_COLOR_MATERIAL_FACE = 0x0408,
    GL_COLOR_MATERIAL_PARAMETER = 0x1602, GL_ALPHA_TEST_FUNC = 0x0207, GL_ALPHA_TEST_REF = 0,
    GL_FOG_MODE = 0x0800, GL_FOG_DENSITY = 1, GL_FOG_START = 0, GL_FOG_END = 1, GL_FOG_COLOR = {0, 0, 0, 0},
    GL_PERSPECTIVE_CORRECTION_HINT = 0x1100, GL_POINT_SMOOTH_HINT = 0x1100,
    GL_LINE_SMOOTH_HINT = 0x1100, GL_POLYGON_SMOOTH_HINT = 0x1100, GL_FOG_HINT = 0x1100,
    GL_LIST_INDEX = 0, GL_LIST_MODE = 0, GL_TEXTURE_BINDING_2D = 0,
    GL_UNPACK_ALIGNMENT = 4, GL_PACK_ALIGNMENT = 4,
  }
  -- every capability is off but these two
  local ON_BY_DEFAULT = {GL_DITHER = true, GL_MULTISAMPLE = true}

  local function read_all(callback, header)
    local body = {}
    for name in pairs(DEFAULTS) do
      body[#body + 1] = ("emit(%q, glGetDoublev(%s))"):format(name, name)
    end
    for _, cap in ipairs(enum_names_with("K_CAP")) do
      body[#body + 1] = ("emit(%q, glIsEnabled(%s))"):format(cap, cap)
    end
    body[#body + 1] = 'emit("masks", {glGetIntegerv(GL_STENCIL_VALUE_MASK), glGetIntegerv(GL_STENCIL_WRITEMASK)})'
    body[#body + 1] = 'emit("matrices", {glGetDoublev(GL_PROJECTION_MATRIX), glGetDoublev(GL_MODELVIEW_MATRIX), glGetDoublev(GL_TEXTURE_MATRIX)})'
    return scene.state(table.concat(body, "\n"), {callback = callback, header = header and scene.ALL_BUFFERS .. header})
  end

  local function check(R)
    for name, want in pairs(DEFAULTS) do
      local got = R[name]
      if type(want) == "table" then
        if type(want[1]) == "boolean" then assert.are.same(want, got, name)
        else near_all(want, got, TOL, name) end
      elseif type(want) == "boolean" then
        assert.are.equal(want, got, name)
      else
        assert.are.near(want, got, TOL, name)
      end
    end
    for _, cap in ipairs(enum_names_with("K_CAP")) do
      assert.are.equal(ON_BY_DEFAULT[cap] or false, R[cap], cap)
    end
    -- "all ones" of the 8-bit stencil buffer (GL masks the value to its bits or keeps ~0)
    for i, m in ipairs(R.masks) do
      assert.is_true(m == 0xFF or m == 0xFFFFFFFF, ("stencil mask %d is all ones: %d"):format(i, m))
    end
  end

  it("init() sees every listed state at its default, the matrices identity", function()
    local R = read_all("init")
    check(R)
    for i, m in ipairs(R.matrices) do near_all(scene.mat.identity(), m, 0, "matrix " .. i) end
  end)

  it("display() sees the same, its matrices GL's identity when the script asks for no camera", function()
    local R = read_all("display")
    check(R)
    for i, m in ipairs(R.matrices) do near_all(scene.mat.identity(), m, 0, "matrix " .. i) end
  end)

  it("display() of a script that says camera{} gets only the camera loaded into GL_PROJECTION and GL_MODELVIEW", function()
    local R = read_all("display", "camera{}\n")
    check(R)
    assert.is_true(scene.mat.max_error(R.matrices[1], scene.mat.identity()) > 0.1, "the camera's projection")
    assert.is_true(scene.mat.max_error(R.matrices[2], scene.mat.identity()) > 0.1, "the camera's view")
    near_all(scene.mat.identity(), R.matrices[3], 0, "the texture matrix")
  end)
end)
