-- Display lists that would crash Mesa, and GL_COMPILE_AND_EXECUTE.
--
-- Mesa 22.3.6 faults in glEndList when the list being compiled reaches a
-- name that is not a list and holds a glBegin/glEnd in which a colour,
-- normal or texture coordinate first comes after a vertex
-- (tests/repro/mesa_list_crash.c does it in plain C). The sandbox refuses
-- the call that reaches the missing list. Each variant runs in a process
-- of its own, since a regression would take the test runner down with it:
-- once as it is (the refusal ends the script at its line) and once with the
-- refused call in a pcall, so the script goes on to the glEndList that used
-- to crash and must render.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local gs = require "glsandbox"

local EXE = scene.ROOT .. "/build/glsandbox"

local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local DIR

-- `glsandbox render` of text as DIR/name.lua: exit code and the stderr lines.
local function render(name, text)
  local script, png, err = DIR .. "/" .. name .. ".lua", DIR .. "/" .. name .. ".png", DIR .. "/" .. name .. ".err"
  local f = assert(io.open(script, "w"))
  f:write(text)
  f:close()
  local _, how, code = os.execute(("LP_NUM_THREADS=0 timeout 60 %s render %s -o %s --size 16 2>%s"):format(
    q(EXE), q(script), q(png), q(err)))
  local lines = {}
  for line in scene.read(err):gmatch("[^\n]+") do lines[#lines + 1] = line end
  os.remove(png)
  os.remove(err)
  return how, code, lines, script
end

-- The glBegin/glEnd that makes Mesa fault: glColor3f first after a vertex.
local LATE_COLOUR = "glBegin(GL_TRIANGLES) glVertex3f(0, 0, 0) glColor3f(1, 0, 0) glVertex3f(1, 0, 0) "
  .. "glVertex3f(0, 1, 0) glEnd()"

-- init() runs setup (line 2), then the list whose glCallList (line 4) is refused.
local function crash_script(setup, call, guard)
  local refused = guard and ("pcall(glCallList, %d)"):format(call) or ("glCallList(%d)"):format(call)
  return "function init()\n" .. setup .. "\n  glNewList(1, GL_COMPILE)\n  " .. refused .. "\n  " .. LATE_COLOUR
    .. "\n  glEndList()\nend\nfunction display()\n  glClear(GL_COLOR_BUFFER_BIT)\n  glCallList(1)\nend\n"
end

local VARIANTS = {
  {name = "missing", setup = "", call = 99,
   message = "glCallList(99) inside glNewList(1): list 99 doesn't exist (it was never compiled with "
     .. "glNewList/glEndList, or it was deleted). A list may only call lists that exist when it is compiled: "
     .. "compile list 99 first"},
  {name = "itself", setup = "", call = 1,
   message = "glCallList(1) inside glNewList(1): a list can't call itself (it would call itself without end, "
     .. "and it isn't a list until its glEndList). Repeat the drawing with a Lua loop inside the list instead"},
  {name = "itself, compiled before", setup = "  glNewList(1, GL_COMPILE) glEndList()", call = 1,
   message = "glCallList(1) inside glNewList(1): a list can't call itself (it would call itself without end, "
     .. "and it isn't a list until its glEndList). Repeat the drawing with a Lua loop inside the list instead"},
  {name = "callee's callee deleted",
   setup = "  glNewList(2, GL_COMPILE) glEndList() glNewList(3, GL_COMPILE) glCallList(2) glEndList() "
     .. "glDeleteLists(2, 1)", call = 3,
   message = "glCallList(3) inside glNewList(1): list 3 calls list 2, which doesn't exist (never compiled, or "
     .. "deleted). A list may only call lists whose own calls exist: compile list 2 again before this list, "
     .. "or compile list 3 without it"},
  {name = "deleted ten levels down",
   setup = "  glNewList(2, GL_COMPILE) glEndList() for i = 3, 12 do glNewList(i, GL_COMPILE) glCallList(i - 1) "
     .. "glEndList() end glDeleteLists(2, 1)", call = 12,
   message = "glCallList(12) inside glNewList(1): list 12 calls list 11, which calls list 10, which calls list 9, "
     .. "which reaches (through 6 more) list 2, which doesn't exist (never compiled, or deleted). A list may only "
     .. "call lists whose own calls exist: compile list 2 again before this list, or compile list 3 without it"},
  {name = "a cycle through another list",
   setup = "  glNewList(1, GL_COMPILE) glEndList() glNewList(2, GL_COMPILE) glCallList(1) glEndList()", call = 2,
   message = "glCallList(2) inside glNewList(1): list 2 calls list 1, the list being compiled, so the lists would "
     .. "call each other without end. Put what both draw in a list of its own, and call that from each"},
}

describe("a glCallList inside glNewList that would make Mesa crash in glEndList", function()
  setup(function() DIR = temp.dir() end)

  for _, v in ipairs(VARIANTS) do
    it("is refused at its line: " .. v.name, function()
      local how, code, lines, script = render("refused", crash_script(v.setup, v.call, false))
      assert.are.same({"exit", 1}, {how, code})
      assert.are.equal(script .. ":4: " .. v.message, lines[1])
    end)
    it("renders once the refused call is caught, no crash in glEndList: " .. v.name, function()
      local how, code, lines = render("caught", crash_script(v.setup, v.call, true))
      assert.are.same({"exit", 0}, {how, code}, table.concat(lines, "\n"))
    end)
  end

  it("a list whose callee calls a list never compiled is refused, naming the missing list", function()
    local how, code, lines = render("inner", "function init()\n  glNewList(3, GL_COMPILE)\n"
      .. "  pcall(glCallList, 50)\n  glEndList()\n  glNewList(1, GL_COMPILE)\n  glCallList(3)\n  glEndList()\nend\n"
      .. "function display() end\n")
    -- list 3's own call of 50 was refused, so list 3 is empty and safe
    assert.are.same({"exit", 0, {}}, {how, code, lines})
    local script
    how, code, lines, script = render("inner2", "function init()\n  glNewList(2, GL_COMPILE)\n  glEndList()\n"
      .. "  glNewList(3, GL_COMPILE)\n  glCallList(2)\n  glEndList()\n  glDeleteLists(2, 1)\n"
      .. "  glNewList(4, GL_COMPILE)\n  glCallList(3)\n  glEndList()\nend\nfunction display() end\n")
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ":9: glCallList(3) inside glNewList(4): list 3 calls list 2, which doesn't exist "
      .. "(never compiled, or deleted). A list may only call lists whose own calls exist: compile list 2 again "
      .. "before this list, or compile list 3 without it", lines[1])
  end)

  it("a list that calls a deleted list is safe to call again once the deleted one is compiled again", function()
    local how, code, lines = render("recompiled", "function init()\n"
      .. "  glNewList(2, GL_COMPILE) glEndList() glNewList(3, GL_COMPILE) glCallList(2) glEndList()\n"
      .. "  glDeleteLists(2, 1)\n  glNewList(2, GL_COMPILE) glEndList()\n"
      .. "  glNewList(1, GL_COMPILE) glCallList(3) " .. LATE_COLOUR .. " glEndList()\nend\n"
      .. "function display() glCallList(1) end\n")
    assert.are.same({"exit", 0, {}}, {how, code, lines})
  end)

  it("deleting, while a list compiles, a list it calls is refused at the glDeleteLists", function()
    local setup = "function init()\n  glNewList(2, GL_COMPILE) glEndList() glNewList(3, GL_COMPILE) glCallList(2) "
      .. "glEndList()\n  glNewList(1, GL_COMPILE)\n  glCallList(3)\n  %s\n  " .. LATE_COLOUR
      .. "\n  glEndList()\nend\nfunction display() glCallList(1) end\n"
    local how, code, lines, script = render("delete", setup:format("glDeleteLists(1, 5)"))
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ":5: glDeleteLists(1, 5) inside glNewList(1): it deletes list 3, which the list "
      .. "being compiled calls (directly or through the lists it calls). Delete it after glEndList", lines[1])
    how, code, lines = render("delete_caught", setup:format("pcall(glDeleteLists, 2, 1)"))
    assert.are.same({"exit", 0, {}}, {how, code, lines})
  end)

  it("deleting lists the open list doesn't reach, and the open list itself, is allowed while it compiles", function()
    local how, code, lines = render("delete_others", "function init()\n"
      .. "  glNewList(2, GL_COMPILE) glEndList() glNewList(5, GL_COMPILE) glEndList()\n"
      .. "  glNewList(1, GL_COMPILE) glCallList(2) glDeleteLists(5, 1) glDeleteLists(1, 1) " .. LATE_COLOUR
      .. " glEndList()\nend\nfunction display() glCallList(1) end\n")
    assert.are.same({"exit", 0, {}}, {how, code, lines})
  end)

  it("a list calling a deleted list is still called from the top level, where Mesa skips the missing one", function()
    local how, code, lines = render("top_level", "function init()\n"
      .. "  glNewList(2, GL_COMPILE) glEndList() glNewList(1, GL_COMPILE) glCallList(2) " .. LATE_COLOUR
      .. " glEndList()\n  glDeleteLists(2, 1)\nend\nfunction display() glCallList(1) end\n")
    assert.are.same({"exit", 0, {}}, {how, code, lines})
  end)
end)

describe("GL_COMPILE_AND_EXECUTE", function()
  local HEADER = scene.ALL_BUFFERS .. "glutInitWindowSize(64, 64)\n"
  -- display() starts with identity matrices, so glRectf(-1, -1, 1, 1) is the whole frame.
  local START = "function display()\n  glClear(GL_COLOR_BUFFER_BIT)\n"
    .. "  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()\n"
  -- Two triangles whose colours first come after a vertex: Mesa sets a false
  -- GL_INVALID_OPERATION on such a list compiled and executed.
  local GEOMETRY = [[
  glBegin(GL_TRIANGLES)
  glVertex2f(-0.9, -0.9) glColor3f(1, 0, 0) glVertex2f(0.9, -0.9) glColor3f(0, 1, 0) glVertex2f(0, 0.9)
  glEnd()
  glShadeModel(GL_FLAT)
  glBegin(GL_QUADS)
  glVertex2f(-0.5, -0.2) glNormal3f(0, 0, 1) glColor4f(0, 0, 1, 1) glTexCoord2f(1, 1)
  glVertex2f(0.5, -0.2) glVertex2f(0.5, 0.2) glVertex2f(-0.5, 0.2)
  glEnd()
]]
  local function frame_of(body)
    local frame, err = scene.render(HEADER .. START .. body
      .. "end\n", {size = 64})
    assert.is_nil(err and err.message)
    return frame
  end

  it("with colours after vertices renders the pixels immediate mode renders, with no GL error", function()
    local immediate = frame_of("  glColor3f(1, 1, 1)\n" .. GEOMETRY)
    local executed = frame_of("  glColor3f(1, 1, 1)\n  glNewList(1, GL_COMPILE_AND_EXECUTE)\n" .. GEOMETRY
      .. "  glEndList()\n")
    local called = frame_of("  glColor3f(1, 1, 1)\n  glNewList(1, GL_COMPILE)\n" .. GEOMETRY
      .. "  glEndList()\n  glCallList(1)\n")
    assert.is_true(immediate:count{color = {0, 0, 0}, tolerance = 0} < 64 * 64 - 1000, "the triangle is drawn")
    assert.is_true(immediate:count{color = {0, 0, 255}, tolerance = 8} > 100, "the blue quad is drawn")
    for name, frame in pairs({["compile and execute"] = executed, ["compile, then call"] = called}) do
      local cmp = gs.compare(immediate, frame, {threshold = 0, slack = 0, allowed = 0})
      assert.is_true(cmp.passed, name .. ": " .. cmp.mismatched .. " pixels differ")
    end
  end)

  it("draws the list at its glEndList: later state doesn't reach it, the next draw sees its colour", function()
    local executed = frame_of("  glNewList(1, GL_COMPILE_AND_EXECUTE)\n  glColor3f(0, 1, 0)\n"
      .. "  glRectf(-1, -1, 0, 1)\n  glEndList()\n  glRectf(0, -1, 1, 1)\n  glColor3f(1, 0, 0)\n")
    assert.are.equal(64 * 64, executed:count{color = {0, 255, 0}, tolerance = 0})
  end)

  it("is one draw in the trace, at the glEndList's line", function()
    local frame, err = scene.render(HEADER .. START
      .. "  glNewList(1, GL_COMPILE_AND_EXECUTE)\n  glRectf(-1, -1, 0, 1)\n  glRectf(0, -1, 1, 1)\n"
      .. "  glEndList()\nend\n", {size = 16, trace = true})
    assert.is_nil(err and err.message)
    local draws = frame:trace().draws
    assert.are.same({1, "glEndList", 9, 256}, {#draws, draws[1].call, draws[1].line, draws[1].changed_color})
    -- line 9: the glEndList
  end)

  it("in step mode, a list past the draw limit is compiled but not drawn", function()
    local frame, err = scene.render(HEADER .. START
      .. "  glRectf(-1, -1, 0, 1)\n  glNewList(1, GL_COMPILE_AND_EXECUTE)\n  glRectf(0, -1, 1, 1)\n"
      .. "  glEndList()\nend\n", {size = 16, draws = 1})
    assert.is_nil(err and err.message)
    assert.are.equal(128, frame:count{color = {255, 255, 255}, tolerance = 0})
  end)
end)

describe("the scene's warnings", function()
  it("are capped at 100 distinct ones, with a closing count of the rest", function()
    local frame, err, extras = scene.render("local function calls() for i = 1, 250 do glCallList(1000 + i) end end\n"
      .. "function display()\n  calls()\n  calls()\nend\n", {frames = 3})
    assert.is_nil(err and err.message)
    assert.is_truthy(frame)
    assert.are.equal(101, #extras.warnings)
    assert.are.equal("inline.lua:1: warning: glCallList(1001): list 1001 was never compiled with "
      .. "glNewList/glEndList, so nothing is drawn", extras.warnings[1])
    assert.are.equal("inline.lua:1: warning: glCallList(1100): list 1100 was never compiled with "
      .. "glNewList/glEndList, so nothing is drawn", extras.warnings[100])
    assert.are.equal("inline.lua: warning: ... and 150 more warnings (only the first 100 are shown)",
      extras.warnings[101])
  end)

  it("past what the log remembers, the closing count says more than", function()
    local _, err, extras = scene.render("function display()\n  for i = 1, 20000 do glCallList(100000 + i) end\nend\n")
    assert.is_nil(err and err.message)
    assert.are.equal(101, #extras.warnings)
    assert.are.equal("inline.lua: warning: ... and more than 2972 more warnings (only the first 100 are shown)",
      extras.warnings[101])
  end)

  it("repeated at the same line with the same text are given once, with no closing count", function()
    local _, err, extras = scene.render("function display()\n  for i = 1, 5000 do glCallList(7) end\n"
      .. "  glCallList(7)\nend\n", {frames = 2})
    assert.is_nil(err and err.message)
    assert.are.same({
      "inline.lua:2: warning: glCallList(7): list 7 was never compiled with glNewList/glEndList, so nothing is drawn",
      "inline.lua:3: warning: glCallList(7): list 7 was never compiled with glNewList/glEndList, so nothing is drawn",
    }, extras.warnings)
  end)
end)

describe("the trace's sources", function()
  it("name the right file for every draw, past 32 of them", function()
    local frame, err = scene.render("function display()\n"
      .. "  for i = 1, 40 do load('glRectf(-1, -1, 1, 1)', '=chunk' .. i)() end\n  glRectf(-1, -1, 1, 1)\nend\n",
      {size = 8, trace = true})
    assert.is_nil(err and err.message)
    local draws = frame:trace().draws
    assert.are.equal(41, #draws)
    for i = 1, 40 do assert.are.same({'[load "chunk' .. i .. '"]', 1}, {draws[i].source, draws[i].line}) end
    assert.are.same({"inline.lua", 3}, {draws[41].source, draws[41].line})
  end)
end)
