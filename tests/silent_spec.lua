-- Silent mistakes: calls GL accepts without an error that draw a wrong
-- picture. Each gets a warning at its line, once per line however often the
-- line runs, in the words the window, `render` and gs.render all show, and a
-- hint in the grader. Correct scenes (the examples, the corpus) get none.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local gs = require "glsandbox"
local json = require "dkjson"
local grade_hints = require "glsandbox.grade_hints"

local LIGHT = "glEnable(GL_LIGHTING)\nglEnable(GL_LIGHT0)\n"

local function warnings_of(body, opts)
  local frame, err, extras = scene.render(scene.source(body), opts)
  assert.is_truthy(frame, err and err.message)
  return extras.warnings
end

local function clamped(call, given, to, ub)
  return "inline.lua:3: warning: " .. call .. "(" .. given .. "): the float colour calls take components in [0, 1] "
    .. "and GL clamps the rest, so this colour is (" .. to .. ")"
    .. (ub and ("; did you mean " .. ub .. "(" .. given .. "), which takes 0 to 255?") or "")
end

describe("a float colour outside [0, 1]", function()
  it("warns with the colour GL draws, and suggests glColor3ub for whole numbers up to 255", function()
    assert.are.same({clamped("glColor3f", "255, 0, 0", "1, 0, 0", "glColor3ub")}, warnings_of("glColor3f(255, 0, 0)"))
    assert.are.same({clamped("glColor4f", "255, 128, 0, 255", "1, 1, 0, 1", "glColor4ub")},
      warnings_of("glColor4f(255, 128, 0, 255)"))
    assert.are.same({clamped("glColor3fv", "0, 200, 100", "0, 1, 1", "glColor3ub")},
      warnings_of("glColor3fv({0, 200, 100})"))
  end)

  it("warns without glColor3ub when the components are not bytes", function()
    assert.are.same({clamped("glColor4d", "1, 0.5, 0, 2.5", "1, 0.5, 0, 1")}, warnings_of("glColor4d(1, 0.5, 0, 2.5)"))
    assert.are.same({clamped("glColor3d", "-0.5, 0.5, 1.5", "0, 0.5, 1")}, warnings_of("glColor3d(-0.5, 0.5, 1.5)"))
  end)

  it("warns once per line, over a loop and over frames", function()
    assert.are.same({clamped("glColor3f", "255, 0, 0", "1, 0, 0", "glColor3ub")},
      warnings_of("for i = 1, 3 do glColor3f(255, 0, 0) end", {frames = 3}))
  end)

  it("is quiet for colours in range and for the byte calls", function()
    assert.are.same({}, warnings_of("glColor3f(0, 1, 0.5)\nglColor4f(1, 1, 1, 0)\nglColor3ub(255, 0, 0)\n"
      .. "glColor4ub(255, 255, 0, 128)\nglColor4fv({0.2, 0.4, 0.6, 1})"))
  end)
end)

describe("lighting", function()
  it("on with no light enabled warns at the draw", function()
    local said = "draws with GL_LIGHTING on but no light enabled, so lit faces get only the ambient light and come "
      .. "out almost black: glEnable(GL_LIGHT0) (and place it with glLightfv), or glDisable(GL_LIGHTING)"
    assert.are.same({"inline.lua:4: warning: glBegin " .. said, "inline.lua:8: warning: glutSolidCube " .. said},
      warnings_of("glEnable(GL_LIGHTING)\nglBegin(GL_QUADS)\nglNormal3f(0, 1, 0)\nglVertex3f(0, 0, 0)\nglEnd()\n"
        .. "glutSolidCube(1)"))
  end)

  it("with a light on and no normal ever given warns at the glBegin's line and at a glRect", function()
    local said = "this draw is lit (GL_LIGHTING and GL_LIGHT0 are on) but the script has given no normal, so every "
      .. "vertex has the default normal (0, 0, 1) and every face is shaded as if it faced +z: give each face its "
      .. "normal with glNormal3f before its vertices"
    assert.are.same({"inline.lua:5: warning: " .. said, "inline.lua:9: warning: " .. said},
      warnings_of(LIGHT .. "glBegin(GL_TRIANGLES)\nglVertex3f(0, 0, 0) glVertex3f(1, 0, 0)\nglVertex3f(0, 1, 0)\n"
        .. "glEnd()\nglRectf(0, 0, 1, 1)"))
  end)

  it("is quiet with normals given inside the glBegin, for shapes, and with lighting off", function()
    assert.are.same({}, warnings_of(LIGHT .. "glBegin(GL_QUADS)\nglNormal3f(0, 1, 0)\nglVertex3f(0, 0, 0)\nglEnd()"))
    assert.are.same({}, warnings_of(LIGHT .. "glutSolidSphere(1, 8, 8)\nglutSolidTeapot(1)"))
    assert.are.same({}, warnings_of("glEnable(GL_LIGHT0)\nglBegin(GL_QUADS)\nglVertex3f(0, 0, 0)\nglEnd()"))
  end)

  it("is quiet for a list compiled with lighting on and no light: it is drawn later, under other state", function()
    assert.are.same({}, warnings_of("glEnable(GL_LIGHTING)\nlocal l = glGenLists(1)\nglNewList(l, GL_COMPILE)\n"
      .. "glBegin(GL_QUADS)\nglVertex3f(0, 0, 0)\nglEnd()\nglEndList()\nglDisable(GL_LIGHTING)\nglCallList(l)"))
  end)
end)

describe("a material GL_COLOR_MATERIAL overrides", function()
  it("warns, naming what glColor sets", function()
    assert.are.same({"inline.lua:4: warning: glMaterialfv(GL_FRONT, GL_DIFFUSE) has no effect: GL_COLOR_MATERIAL is "
      .. "enabled, so GL_AMBIENT_AND_DIFFUSE of GL_FRONT_AND_BACK follows the current glColor; "
      .. "glDisable(GL_COLOR_MATERIAL) before setting materials, or give the colour with glColor",
      "inline.lua:6: warning: glMaterialfv(GL_BACK, GL_SPECULAR) has no effect: GL_COLOR_MATERIAL is enabled, so "
      .. "GL_SPECULAR of GL_FRONT_AND_BACK follows the current glColor; glDisable(GL_COLOR_MATERIAL) before setting "
      .. "materials, or give the colour with glColor"},
      warnings_of("glEnable(GL_COLOR_MATERIAL)\nglMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1})\n"
        .. "glColorMaterial(GL_FRONT_AND_BACK, GL_SPECULAR)\nglMaterialfv(GL_BACK, GL_SPECULAR, {1, 1, 1, 1})"))
  end)

  it("is quiet for what GL_COLOR_MATERIAL leaves alone, and with it off", function()
    assert.are.same({}, warnings_of("glEnable(GL_COLOR_MATERIAL)\nglMaterialfv(GL_FRONT, GL_SPECULAR, {1, 1, 1, 1})\n"
      .. "glMaterialf(GL_FRONT, GL_SHININESS, 20)\nglColorMaterial(GL_BACK, GL_DIFFUSE)\n"
      .. "glMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1})\nglDisable(GL_COLOR_MATERIAL)\n"
      .. "glMaterialfv(GL_BACK, GL_DIFFUSE, {1, 0, 0, 1})"))
  end)
end)

-- A mistake inside a helper says which call reached it, as the lab's two
-- drawFloor() calls need telling apart.
describe("a silent mistake in a helper function", function()
  local function rendered(src)
    local frame, err, extras = scene.render(src)
    assert.is_truthy(frame, err and err.message)
    return extras.warnings
  end

  it("carries the call chain: the helper's name and the lines that called it", function()
    local src = scene.ALL_BUFFERS .. table.concat({
      "function quad()",                                  -- +1
      "  glBegin(GL_QUADS)",                              -- +2
      "  glVertex3f(0, 0, 0) glVertex3f(1, 0, 0) glVertex3f(1, 1, 0) glVertex3f(0, 1, 0)",
      "  glEnd()",
      "end",
      "function tint()",                                  -- +6
      "  glColor3f(0, 0, 200)",                           -- +7
      "  glMaterialfv(GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1})",  -- +8
      "end",
      "function floor() quad() end",                      -- +10
      "function display()",
      "  glEnable(GL_LIGHTING)",
      "  quad()",                                         -- +13: no light yet
      "  glEnable(GL_LIGHT0)",
      "  floor()",                                        -- +15: lit, no normal
      "  glEnable(GL_COLOR_MATERIAL)",
      "  tint()",                                         -- +17
      "end",
    }, "\n") .. "\n"
    local base = select(2, scene.ALL_BUFFERS:gsub("\n", ""))
    local function at(k) return base + k end
    assert.are.same({
      ("inline.lua:%d: warning: glBegin draws with GL_LIGHTING on but no light enabled, so lit faces get only the "
        .. "ambient light and come out almost black: glEnable(GL_LIGHT0) (and place it with glLightfv), or "
        .. "glDisable(GL_LIGHTING) (in quad(), called from line %d)"):format(at(2), at(13)),
      ("inline.lua:%d: warning: this draw is lit (GL_LIGHTING and GL_LIGHT0 are on) but the script has given no "
        .. "normal, so every vertex has the default normal (0, 0, 1) and every face is shaded as if it faced +z: give "
        .. "each face its normal with glNormal3f before its vertices (in quad(), called from line %d, from line %d)")
        :format(at(2), at(10), at(15)),
      ("inline.lua:%d: warning: glColor3f(0, 0, 200): the float colour calls take components in [0, 1] and GL "
        .. "clamps the rest, so this colour is (0, 0, 1); did you mean glColor3ub(0, 0, 200), which takes 0 to 255? "
        .. "(in tint(), called from line %d)"):format(at(7), at(17)),
      ("inline.lua:%d: warning: glMaterialfv(GL_FRONT, GL_DIFFUSE) has no effect: GL_COLOR_MATERIAL is enabled, so "
        .. "GL_AMBIENT_AND_DIFFUSE of GL_FRONT_AND_BACK follows the current glColor; glDisable(GL_COLOR_MATERIAL) "
        .. "before setting materials, or give the colour with glColor (in tint(), called from line %d)")
        :format(at(8), at(17)),
    }, rendered(src))
  end)
end)

describe("the grader", function()
  it("turns each silent mistake into a hint in the sandbox's words", function()
    local frame, err, extras = scene.render("function display()\n  glColor3f(255, 0, 0)\n"
      .. "  if glIsEnabled(GL_BLEND) == 1 then end\n  glEnable(GL_LIGHTING)\n  glutSolidCube(1)\nend\n")
    assert.is_truthy(frame, err and err.message)
    local ids = {}
    for _, h in ipairs(grade_hints.from_warnings(extras.warnings)) do ids[#ids + 1] = h.id end
    assert.are.same({"boolean_compared_with_number", "color_out_of_range", "lighting_without_light"}, ids)
  end)

  it("shows the hint in a graded submission's results", function()
    local root = scene.ROOT:sub(1, 1) == "/" and scene.ROOT or (io.popen("pwd"):read("l") .. "/" .. scene.ROOT)
    local solution = assert(scene.read(root .. "/examples/reflection/solution.lua"))
    local dir = temp.dir()
    local student = solution:gsub("glColor4f%(1%.0, 0%.0, 0%.0, 0%.6%)", "glColor4f(255, 0, 0, 0.6)", 1)
    assert.are_not.equal(solution, student)
    local f = assert(io.open(dir .. "/student.lua", "wb"))
    f:write(student)
    f:close()
    local ok = os.execute(("'%s/build/glsandbox' grade --reference '%s/examples/reflection/solution.lua' '%s/student.lua'"
      .. " --out '%s/out' >'%s/log' 2>&1"):format(root, root, dir, dir, dir))
    local log = scene.read(dir .. "/log") or ""
    local results = assert(scene.read(dir .. "/out/student/results.json"), log)
    os.execute("rm -rf '" .. dir .. "'")
    assert.is_truthy(ok, log)
    local r = json.decode(results)
    local found
    for _, h in ipairs(r.hints) do
      if h.id == "color_out_of_range" then found = h.message end
    end
    assert.is_truthy(found, results)
    assert.is_truthy(found:find("student.lua:%d+: glColor4f%(255, 0, 0, 0%.6%): the float colour calls"), found)
  end)
end)

-- Every script of the tree that draws what it means to: no silent-mistake
-- warning. tests/data/state_dirty.lua is left out: it sets every state it
-- can on purpose, a material under GL_COLOR_MATERIAL among them.
describe("no false warnings", function()
  it("on the examples, the corpus, the test data scenes, the bench's scenes and the C twins' Lua scripts", function()
    local ls = assert(io.popen("find '" .. scene.ROOT .. "/examples' '" .. scene.TESTS .. "/corpus' '"
      .. scene.TESTS .. "/data' '" .. scene.TESTS .. "/twins' '" .. scene.ROOT .. "/bench/scenes' "
      .. "-name '*.lua' -not -name '*_spec.lua' "
      .. "-not -name 'state_dirty.lua' | sort"))
    local rendered = 0
    for path in ls:lines() do
      local frame, _, extras = gs.render(path, {size = 16, frames = 2, max_instructions = 2000000, max_seconds = 2})
      if frame then
        rendered = rendered + 1
        for _, w in ipairs(extras.warnings) do
          for _, kind in ipairs(grade_hints.SILENT) do
            assert.is_nil(w:find(kind.text, 1, true), path .. ": " .. w)
          end
        end
      end
    end
    ls:close()
    assert.is_true(rendered >= 30, "rendered " .. rendered)
  end)
end)
