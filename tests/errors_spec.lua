-- Every mistake a student makes ends in one message with the script's
-- file:line and what to do, and nothing crashes the host. Each test runs an
-- inline scene named inline.lua whose line numbers are those of the text
-- below, and matches the whole message.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local HEADER = scene.ALL_BUFFERS           -- line 1
local function in_display(lines)           -- the body starts at line 3
  return HEADER .. "function display()\n" .. lines .. "\nend\n"
end

local function fails_with(source, message, opts)
  local err = scene.fail(source, opts)
  assert.are.equal(message, err.message)
  return err
end

local CAPS = "GL_ALPHA_TEST, GL_BLEND, GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_LIGHT0, "
  .. "GL_LIGHTING, GL_NORMALIZE, GL_POLYGON_OFFSET_FILL, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_TEXTURE_2D and 58 more"

describe("arguments", function()
  it("a wrong argument type names the call, the argument and what it takes", function()
    fails_with(in_display("glStencilFunc('GL_EQUAL', 1, 3)"),
      "inline.lua:3: bad argument #1 to 'glStencilFunc' (number expected, got string)")
    fails_with(in_display("glColorMask('yes', 1, 1, 1)"),
      "inline.lua:3: bad argument #1 to 'glColorMask' (boolean (GL_TRUE or GL_FALSE) expected, got string)")
    fails_with(in_display("glLoadMatrixf({1, 2, 3})"),
      "inline.lua:3: bad argument #1 to 'glLoadMatrixf' (table of 16 numbers expected, got 3)")
    fails_with(in_display("glLightfv(GL_LIGHT0, GL_DIFFUSE, {1, 1})"),
      "inline.lua:3: bad argument #3 to 'glLightfv' (table of 4 numbers expected, got 2)")
    fails_with(in_display("glMaterialf(GL_FRONT, GL_DIFFUSE, 1)"),
      "inline.lua:3: bad argument #2 to 'glMaterialf' (GL_DIFFUSE takes 4 values: use glMaterialfv with a table)")
  end)

  it("too few arguments name the first missing one; too many say how many the call takes", function()
    fails_with(in_display("glStencilFunc(GL_GREATER, 1)"),
      "inline.lua:3: bad argument #3 to 'glStencilFunc' (number expected, got no value)")
    fails_with(in_display("glBegin(GL_POINTS)\nglVertex3f(1, 2)\nglEnd()"),
      "inline.lua:4: bad argument #3 to 'glVertex3f' (number expected, got no value)")
    fails_with(in_display("glStencilFunc(GL_GREATER, 1, 3, 4)"),
      "inline.lua:3: glStencilFunc takes 3 arguments, got 4")
    fails_with(in_display("glPopMatrix(1)"),
      "inline.lua:3: glPopMatrix takes 0 arguments, got 1")
  end)

  it("an enum of the wrong kind names the call, the value's GL name and kind, and what is accepted", function()
    fails_with(in_display("glEnable(GL_GREATER)"),
      "inline.lua:3: bad argument #1 to 'glEnable' (GL_GREATER is a comparison function, not a capability for "
      .. "glEnable/glDisable/glIsEnabled; expected one of " .. CAPS .. ")")
    fails_with(in_display("glStencilOp(GL_LESS, GL_KEEP, GL_KEEP)"),
      "inline.lua:3: bad argument #1 to 'glStencilOp' (GL_LESS is a comparison function, not a stencil operation; "
      .. "expected one of GL_DECR, GL_DECR_WRAP, GL_INCR, GL_INCR_WRAP, GL_INVERT, GL_KEEP, GL_REPLACE, GL_ZERO)")
    fails_with(in_display("glClear(GL_DEPTH_TEST)"),
      "inline.lua:3: bad argument #1 to 'glClear' (GL_DEPTH_TEST is a capability for glEnable/glDisable/glIsEnabled, "
      .. "not a buffer bit for glClear; expected a combination of GL_ACCUM_BUFFER_BIT, GL_COLOR_BUFFER_BIT, "
      .. "GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT)")
  end)

  it("NaN and infinite numbers are refused, naming the argument", function()
    fails_with(in_display("glTranslatef(0/0, 0, 0)"),
      "inline.lua:3: bad argument #1 to 'glTranslatef' (number is NaN; pass a finite number)")
    fails_with(in_display("glClearColor(1, 0, 1/0, 1)"),
      "inline.lua:3: bad argument #3 to 'glClearColor' (number is infinite; pass a finite number)")
    fails_with(in_display("glBegin(GL_POINTS)\nglVertex3f(1, -math.huge, 0)\nglEnd()"),
      "inline.lua:4: bad argument #2 to 'glVertex3f' (number is infinite; pass a finite number)")
    fails_with(in_display("glLoadMatrixd({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0/0, 1})"),
      "inline.lua:3: bad argument #1 to 'glLoadMatrixd' (element 15 is NaN; pass finite numbers)")
    fails_with(in_display("glTranslatef(1e39, 0, 0)"),
      "inline.lua:3: bad argument #1 to 'glTranslatef' (1e+39 overflows a GLfloat; use the 'd' form of the call)")
  end)

  it("degenerate projections and cameras are refused instead of leaving a matrix of infinities", function()
    fails_with(in_display("glFrustum(-1, 1, -1, 1, 0, 10)"),
      "inline.lua:3: glFrustum: near and far must both be > 0 for a perspective frustum (GL would raise GL_INVALID_VALUE)")
    fails_with(in_display("glOrtho(0, 0, 0, 1, -1, 1)"),
      "inline.lua:3: glOrtho: left == right gives a box of zero width (GL would raise GL_INVALID_VALUE)")
    fails_with(in_display("gluLookAt(1, 2, 3, 1, 2, 3, 0, 1, 0)"),
      "inline.lua:3: gluLookAt: eye and target are the same point, so there is no view direction")
    fails_with(in_display("gluLookAt(0, 5, 0, 0, 0, 0, 0, 1, 0)"),
      "inline.lua:3: gluLookAt: the up vector is parallel to the view direction, so the camera's roll is undefined; pick another up")
    fails_with(in_display("gluPerspective(0, 1, 1, 10)"),
      "inline.lua:3: gluPerspective: fovy must be between 0 and 180 degrees, exclusive")
  end)
end)

describe("GL errors", function()
  it("a call GL rejects raises a Lua error naming the call and the GL error", function()
    -- the attribute stack: no argument check can see its depth, GL can
    fails_with(in_display("glPopAttrib()"),
      "inline.lua:3: glPopAttrib: GL_STACK_UNDERFLOW: the stack is empty; a pop without its push")
    fails_with(in_display("for i = 1, 100 do\n  glPushAttrib(GL_ALL_ATTRIB_BITS)\nend"),
      "inline.lua:4: glPushAttrib: GL_STACK_OVERFLOW: the stack is full; every push needs a pop")
  end)

  it("a call GL refuses between glBegin and glEnd is blamed on the open glBegin's line, naming the call that found it", function()
    local err = fails_with(in_display("glBegin(GL_QUADS)\nglEnable(GL_BLEND)\nglEnd()"),
      "inline.lua:3: glBegin without glEnd: this glBegin(GL_QUADS) is still open at line 4, where glEnable found it "
      .. "(only glVertex, glColor, glNormal, glTexCoord and glMaterial go between glBegin and glEnd); add glEnd() "
      .. "after its last vertex, before the glEnable")
    assert.are.equal(3, err.line)
  end)

  it("glBegin inside glBegin, glEnd or glEndList with nothing open are refused", function()
    fails_with(in_display("glBegin(GL_QUADS)\nglBegin(GL_QUADS)"),
      "inline.lua:3: glBegin without glEnd: this glBegin(GL_QUADS) is still open at line 4, where glBegin found it "
      .. "(only glVertex, glColor, glNormal, glTexCoord and glMaterial go between glBegin and glEnd); add glEnd() "
      .. "after its last vertex, before the glBegin")
    fails_with(in_display("glEnd()"), "inline.lua:3: glEnd: no glBegin is open; each glEnd closes one glBegin")
    fails_with(in_display("glEndList()"), "inline.lua:3: glEndList: no glNewList is open")
  end)
end)

describe("matrix stacks", function()
  it("pushing until a stack is full names the stack, its size and the newest open push", function()
    fails_with(in_display("for i = 1, 100 do\n  glPushMatrix()\nend"),
      "inline.lua:4: glPushMatrix: GL_STACK_OVERFLOW: the GL_MODELVIEW stack is full (32 matrices); "
      .. "every glPushMatrix needs a glPopMatrix (the newest open push is at line 4)")
    fails_with(in_display("glMatrixMode(GL_PROJECTION)\nfor i = 1, 100 do\n  glPushMatrix()\nend"),
      "inline.lua:5: glPushMatrix: GL_STACK_OVERFLOW: the GL_PROJECTION stack is full (32 matrices); "
      .. "every glPushMatrix needs a glPopMatrix (the newest open push is at line 5)")
  end)

  it("a pop with nothing pushed names the stack", function()
    fails_with(in_display("glPopMatrix()"),
      "inline.lua:3: glPopMatrix: GL_STACK_UNDERFLOW: nothing to pop on the GL_MODELVIEW stack; "
      .. "this glPopMatrix has no matching glPushMatrix")
    fails_with(in_display("glPushMatrix()\nglMatrixMode(GL_PROJECTION)\nglPopMatrix()"),
      "inline.lua:5: glPopMatrix: GL_STACK_UNDERFLOW: nothing to pop on the GL_PROJECTION stack; "
      .. "this glPopMatrix has no matching glPushMatrix")
  end)

  it("a push left open when display() or init() returns is reported at that push's line", function()
    fails_with(in_display("glPushMatrix()\nglPushMatrix()\nglPopMatrix()"),
      "inline.lua:3: glPushMatrix without glPopMatrix: the GL_MODELVIEW stack is 2 deep when display() returns; "
      .. "add glPopMatrix() after the draws this push was for")
    fails_with("function init()\n  glPushMatrix()\nend\nfunction display() end\n",
      "inline.lua:2: glPushMatrix without glPopMatrix: the GL_MODELVIEW stack is 2 deep when init() returns; "
      .. "add glPopMatrix() after the draws this push was for")
  end)

  it("a glBegin with no glEnd by the end of display() is reported at the glBegin's line", function()
    fails_with(in_display("glBegin(GL_QUADS)\nglVertex3f(0, 0, 0)"),
      "inline.lua:3: glBegin without glEnd: display() returned with this glBegin still open; add glEnd() after its last vertex")
    fails_with("local function strip()\n  glBegin(GL_LINES)\nend\nfunction init()\n  strip()\nend\nfunction display() end\n",
      "inline.lua:2: glBegin without glEnd: init() returned with this glBegin still open; add glEnd() after its last vertex")
  end)
end)

describe("names", function()
  it("a misspelled GL call fails at its line with the closest real name, also inside a helper function", function()
    fails_with(in_display("glStencilFuc(GL_GREATER, 1, 3)"),
      "inline.lua:3: glStencilFuc is not defined; did you mean glStencilFunc?")
    fails_with("local function helper()\n  glStencilFuc(GL_GREATER, 1, 3)\nend\nfunction display()\n  helper()\nend\n",
      "inline.lua:2: glStencilFuc is not defined; did you mean glStencilFunc?")
  end)

  it("a misspelled GL constant gets the same suggestion", function()
    fails_with(in_display("glEnable(GL_BLNED)"), "inline.lua:3: GL_BLNED is not defined; did you mean GL_BLEND?")
  end)

  it("a misspelled function of the script's own gets a suggestion too", function()
    fails_with("function drawFloor() end\nfunction display()\n  drawFlor()\nend\n",
      "inline.lua:3: attempt to call a nil value (global 'drawFlor'); did you mean drawFloor?")
  end)
end)

describe("runtime errors", function()
  it("carry Lua's message at the failing line and a traceback through display()", function()
    local err = fails_with("local function helper(t)\n  return t.x.y\nend\nfunction display()\n  helper({})\nend\n",
      "inline.lua:2: attempt to index a nil value (field 'x')")
    assert.are.equal("runtime", err.kind)
    assert.are.equal(2, err.line)
    assert.are.equal("stack traceback:\n\tinline.lua:2: in upvalue 'helper'\n\tinline.lua:5: in function 'display'",
      err.traceback)
  end)

  it("error() with the script's own message keeps it, at its line", function()
    fails_with("function display()\n  error('the floor is missing')\nend\n", "inline.lua:2: the floor is missing")
  end)
end)

describe("the script's shape", function()
  it("a GL call at the top level before glutCreateWindow says to make the window first", function()
    local err = fails_with("glEnable(GL_BLEND)\nfunction display() end\n",
      "inline.lua:1: glEnable called at the top level of the script before the window exists: OpenGL calls "
      .. "need the window's buffers. Call glutCreateWindow(title) first (as C's main() does before init()), "
      .. "or put the call in init() or display()")
    assert.are.equal(1, err.line)
  end)

  it("glutInitWindowSize inside a callback says it belongs at the top level", function()
    fails_with("function display()\n  glutInitWindowSize(10, 10)\nend\n",
      "inline.lua:2: glutInitWindowSize must be called at the top level of the script, before glutCreateWindow "
      .. "and init(): the buffers are made from it once, when the window is")
  end)

  it("syntax errors give Lua's message at the line, as kind 'syntax'", function()
    local err = fails_with("function display()\n  x = = 1\nend\n", "inline.lua:2: unexpected symbol near '='")
    assert.are.same({"syntax", 2}, {err.kind, err.line})
    err = fails_with("function display()\n  if x then\nend\n",
      "inline.lua:4: 'end' expected (to close 'function' at line 1) near <eof>")
    assert.are.equal("syntax", err.kind)
  end)

  it("a script without display() is told how to write one", function()
    fails_with("function init() end\n",
      "inline.lua: the script defines no display() function: a scene draws its frame in function display() ... end, "
      .. "or in the function it registers with glutDisplayFunc")
    fails_with("display = 5\n", "inline.lua: display is a number, not a function")
  end)
end)

describe("budgets", function()
  it("an endless loop stops at the instruction budget, naming it and the flag that raises it", function()
    local err = fails_with("function display()\n  while true do end\nend\n",
      "inline.lua:2: instruction budget exceeded: display() ran more than 100000 Lua instructions (an endless loop?); "
      .. "raise it with --max-instructions", {max_instructions = 100000})
    assert.are.equal("budget", err.kind)
  end)

  it("a loop that outlives the time budget stops, naming it and its flag", function()
    local err = fails_with("function display()\n  while true do end\nend\n",
      "inline.lua:2: time budget exceeded: display() ran longer than 0.05 s; raise it with --max-seconds",
      {max_seconds = 0.05, max_instructions = 1 << 40})
    assert.are.equal("budget", err.kind)
  end)

  it("a script that allocates past the memory cap stops, naming it and its flag", function()
    local err = fails_with("function display()\n  local t = {}\n  for i = 1, 1e8 do t[i] = i end\nend\n",
      "inline.lua:3: memory budget exceeded: the script asked for more than 16 MiB; raise it with --max-memory",
      {max_memory = 16})
    assert.are.equal("budget", err.kind)
  end)

  it("a recursion without a base case stops at Lua's call-depth limit, at the recursive line", function()
    local err = fails_with("local function f(n)\n  return 1 + f(n + 1)\nend\nfunction display()\n  f(1)\nend\n",
      "inline.lua:2: stack overflow (the call-depth budget: Lua allows about 200 nested C calls and 1,000,000 "
      .. "stack slots; is a recursion missing its base case?)")
    assert.are.equal("budget", err.kind)
  end)
end)

describe("warnings", function()
  it("enabling the stencil or depth test without its buffer warns at the line, naming the fix", function()
    local frame, err, extras = scene.render(
      "glutInitDisplayMode(GLUT_RGBA)\nfunction display()\n  glEnable(GL_STENCIL_TEST)\n  glEnable(GL_DEPTH_TEST)\nend\n")
    assert.is_nil(err)
    assert.is_truthy(frame)
    assert.are.same({
      "inline.lua:3: warning: glEnable(GL_STENCIL_TEST) in a scene with no stencil buffer: the test always passes "
        .. "and nothing is tagged. Add GLUT_STENCIL to glutInitDisplayMode at the top of the script",
      "inline.lua:4: warning: glEnable(GL_DEPTH_TEST) in a scene with no depth buffer: the test always passes. "
        .. "Add GLUT_DEPTH to glutInitDisplayMode at the top of the script",
    }, extras.warnings)
  end)
end)

describe("the command line", function()
  local exe = scene.ROOT .. "/build/glsandbox"
  local solution = scene.ROOT .. "/examples/reflection/solution.lua"

  local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

  -- Runs glsandbox with args; returns the exit code, stdout and stderr.
  local function run(args)
    local out, errf = temp.path("stdout"), temp.path("stderr")
    local parts = {q(exe)}
    for _, a in ipairs(args) do parts[#parts + 1] = q(a) end
    local _, _, code = os.execute(table.concat(parts, " ") .. " >" .. q(out) .. " 2>" .. q(errf))
    local o, e = scene.read(out), scene.read(errf)
    os.remove(out)
    os.remove(errf)
    return code, o, e
  end

  local function temp_script(text)
    local path = temp.path("script.lua")
    local f = assert(io.open(path, "w"))
    f:write(text)
    f:close()
    return path
  end

  local png
  before_each(function() png = temp.path("out.png") end)

  it("render exits 0 and writes the PNG", function()
    local code, _, err = run({"render", solution, "-o", png, "--size", "32x24"})
    assert.are.equal(0, code, err)
    local head = scene.read(png)
    assert.are.equal("\137PNG", head and head:sub(1, 4))
  end)

  it("a script error exits 1 with path:line: message as the first line on stderr", function()
    local script = temp_script("function display()\n  glEnable(GL_GREATER)\nend\n")
    local code, _, err = run({"render", script, "-o", png})
    os.remove(script)
    assert.are.equal(1, code)
    assert.are.equal(script .. ":2: bad argument #1 to 'glEnable' (GL_GREATER is a comparison function, not a "
      .. "capability for glEnable/glDisable/glIsEnabled; expected one of " .. CAPS .. ")", err:match("^[^\n]*"))
  end)

  it("a misspelling with several equally close names gets the same suggestion in every fresh process", function()
    -- Lua seeds its string hashes per process, so the order pairs() visits
    -- the globals in differs from run to run; the suggestion must not.
    local cases = {
      {"function display()\n  glEnable(GL_LIGHT8)\nend\n", ":2: GL_LIGHT8 is not defined; did you mean GL_LIGHT0?"},
      {"function drawWall1() end\nfunction drawWall2() end\nfunction drawWall3() end\n"
        .. "function display()\n  drawWall4()\nend\n",
       ":5: attempt to call a nil value (global 'drawWall4'); did you mean drawWall1?"},
    }
    for _, case in ipairs(cases) do
      local script = temp_script(case[1])
      local seen = {}
      for _ = 1, 6 do
        local code, _, err = run({"render", script, "-o", png})
        assert.are.equal(1, code)
        seen[#seen + 1] = err:match("^[^\n]*")
      end
      os.remove(script)
      local want = script .. case[2]
      assert.are.same({want, want, want, want, want, want}, seen)
    end
  end)

  it("bad usage exits 2 with a one-line hint: unknown option, bad --size, missing -o, missing script file", function()
    local cases = {
      {{"render", solution, "-o", png, "--sise", "5"},
       "glsandbox render: unknown option '--sise' (did you mean --size?); see 'glsandbox render --help'"},
      {{"render", solution, "-o", png, "--size", "0x5"}, "glsandbox --size: 0x5 is outside 1x1..16384x16384"},
      {{"render", solution, "-o", png, "--size", "big"}, "glsandbox --size: expected WIDTHxHEIGHT such as 512x512, got 'big'"},
      {{"render", solution}, "glsandbox render: give the output file with -o OUT.png"},
      {{"render", "no-such-script.lua", "-o", png}, "no-such-script.lua: cannot read the script: No such file or directory"},
      {{"frobnicate"}, "glsandbox: unknown command 'frobnicate'; see 'glsandbox --help'"},
    }
    for _, c in ipairs(cases) do
      local code, _, err = run(c[1])
      assert.are.equal(2, code, table.concat(c[1], " ") .. ": " .. tostring(err))
      assert.are.equal(c[2] .. "\n", err)
    end
  end)

  it("glsandbox --help and glsandbox render --help print their usage and exit 0", function()
    local code, out = run({"--help"})
    assert.are.equal(0, code)
    assert.is_truthy(out:match("^usage: glsandbox COMMAND %[options%]\n"))
    assert.is_truthy(out:find("render SCRIPT -o OUT.png", 1, true))
    code, out = run({"render", "--help"})
    assert.are.equal(0, code)
    assert.is_truthy(out:match("^usage: glsandbox render SCRIPT %-o OUT.png %[options%]\n"))
    for _, flag in ipairs({"--size", "--eye", "--target", "--frames", "--buffer"}) do
      assert.is_truthy(out:find(flag, 1, true), flag .. " is described")
    end
  end)
end)
