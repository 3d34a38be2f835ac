-- GLUT's lifecycle, headless: GL's initial matrices, the opt-in camera,
-- glutCreateWindow/glutXxxFunc/glutMainLoop, the order top level ->
-- init -> reshape -> display, timers and idle in simulated time, and the C
-- twins of tests/twins, each rendered by the C program itself (linked with
-- tests/twins/glut_headless.c on OSMesa) and by glsandbox from its Lua
-- translation: the frames must be identical, bit for bit.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local ROOT = scene.ROOT
local TWINS = ROOT .. "/tests/twins"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- Inline source at 16x16, or with size = false at the size it asks for.
local function must(source, opts)
  local frame, err, extras
  if opts and opts.size == false then
    local o = {source = source}
    for k, v in pairs(opts) do if k ~= "size" then o[k] = v end end
    frame, err, extras = gs.render(scene.CHUNK, o)
  else
    frame, err, extras = scene.render(source, opts)
  end
  if not frame then error(err.message, 2) end
  return frame, extras
end

local function printed(source, opts)
  local _, extras = must(source, opts)
  return extras.output
end

describe("GL's initial state", function()
  it("a script that sets no matrix and asks for no camera draws in GL's identity: a unit rect fills the frame", function()
    local frame = must("function display() glColor3f(1, 0, 0) glRectf(-1, -1, 1, 1) end", {size = 8})
    assert.equal(64, frame:count{color = {255, 0, 0}})
  end)

  it("camera{} asks for the host camera: the same rect is seen in perspective from the default eye", function()
    local frame = must("camera{}\nfunction display() glColor3f(1, 0, 0) glRectf(-1, -1, 1, 1) end", {size = 16})
    local red = frame:count{color = {255, 0, 0}}
    assert(red > 0 and red < 256, "red pixels: " .. red)
  end)

  it("--eye turns the camera on for a script without camera{}, and extras.camera says whose camera applied", function()
    local src = "function display() glColor3f(1, 0, 0) glRectf(-1, -1, 1, 1) end"
    local frame, extras = must(src, {size = 16, eye = {0, 0, 6}})
    assert.equal("options", extras.camera)
    assert(frame:count{color = {255, 0, 0}} < 256)
    assert.equal("none", select(2, must(src)).camera)
    assert.equal("script", select(2, must("camera{}\n" .. src)).camera)
  end)

  it("--eye on a script whose display() loads its own modelview is refused with why, at the load", function()
    local err = scene.fail("function display()\n  glMatrixMode(GL_MODELVIEW)\n  glLoadIdentity()\n  glRectf(0, 0, 1, 1)\nend\n",
      {eye = {1, 2, 3}})
    assert.equal("usage", err.kind)
    assert.equal("inline.lua:3: --eye and --target move the host's camera, but display() loads its own modelview here, "
      .. "which replaces the camera every frame: render without --eye/--target to see the script's own view, or "
      .. "leave the view to camera{...}", err.message)
  end)

  it("--eye still applies to a script that sets only its projection, in reshape", function()
    local src = [[
function reshape(w, h)
  glMatrixMode(GL_PROJECTION) glLoadIdentity() gluPerspective(40, w / h, 1, 50) glMatrixMode(GL_MODELVIEW)
end
function display() glClear(GL_COLOR_BUFFER_BIT) glColor3f(1, 0, 0) glRectf(-1, -1, 1, 1) end
]]
    local near = must(src, {size = 32, eye = {0, 0, 4}})
    local far = must(src, {size = 32, eye = {0, 0, 12}})
    assert(near:count{color = {255, 0, 0}} > far:count{color = {255, 0, 0}})
  end)
end)

describe("GLUT's calls from C's main()", function()
  it("run in GLUT's order: the top level, init(), reshape(w, h), visibility, then display()", function()
    local out = printed([[
print("top level")
function init() print("init") end
function reshape(w, h) print("reshape", w, h) end
glutVisibilityFunc(function(state) print("visibility", state) end)
function display() print("display") end
]], {size = {20, 10}, frames = 2})
    assert.equal("top level\ninit\nreshape\t20\t10\nvisibility\t1\ndisplay\ndisplay\n", out)
  end)

  it("glutCreateWindow makes the surface there: GL calls after it run at the top level, and the host calls no init()", function()
    local frame, extras = must([[
glutInitDisplayMode(GLUT_RGB | GLUT_STENCIL)
glutInitWindowSize(12, 6)
print("window", glutCreateWindow("lab"), glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_STENCIL_SIZE))
function init() print("init") glClearColor(0, 0, 1, 1) end
init()
glutDisplayFunc(function() glClear(GL_COLOR_BUFFER_BIT) end)
glutMainLoop()
]], {size = false})
    assert.equal("window\t1\t12\t8\ninit\n", extras.output)
    assert.same({12, 6}, {frame.width, frame.height})
    assert.equal(72, frame:count{color = {0, 0, 255}})
    assert.same({}, extras.warnings)
  end)

  it("an init() that main() never calls after glutCreateWindow is pointed out", function()
    local _, extras = must("glutCreateWindow('lab')\nfunction init() end\nfunction display() end\n")
    assert.same({"inline.lua:1: warning: the top level calls glutCreateWindow, so it is C's main() and the host calls "
      .. "no init(); init() is defined but never called: call init() after glutCreateWindow, as main() does in C"},
      extras.warnings)
  end)

  it("a GL call after glutMainLoop() is refused: in C it would never run", function()
    local err = scene.fail("glutCreateWindow('lab')\nglutDisplayFunc(function() end)\nglutMainLoop()\nglEnable(GL_BLEND)\n")
    assert.equal("inline.lua:4: glEnable after glutMainLoop(): in C glutMainLoop never returns, so nothing after it "
      .. "runs; move this call above glutMainLoop()", err.message)
  end)

  it("glutInitDisplayMode after glutCreateWindow is refused: the buffers are already made", function()
    local err = scene.fail("glutCreateWindow('lab')\nglutInitDisplayMode(GLUT_DEPTH)\nfunction display() end\n")
    assert.equal("inline.lua:2: glutInitDisplayMode must be called at the top level of the script, before "
      .. "glutCreateWindow and init(): the buffers are made from it once, when the window is", err.message)
  end)

  it("a second glutCreateWindow is refused: one window per script", function()
    local err = scene.fail("glutCreateWindow('a')\nglutCreateWindow('b')\nfunction display() end\n")
    assert.equal("inline.lua:2: glutCreateWindow: the scene already has its window; glsandbox shows one window per script",
      err.message)
  end)

  it("glutDisplayFunc(nil) is refused as GLUT refuses a NULL display callback", function()
    local err = scene.fail("glutDisplayFunc(nil)\n")
    assert.equal("inline.lua:1: bad argument #1 to 'glutDisplayFunc' (function expected, got nil)", err.message)
  end)

  it("the registered callback wins over a global of the same name, and the script is told so", function()
    local out, extras
    local frame
    frame, extras = must([[
function display() print("global") end
glutDisplayFunc(function() print("registered") end)
]])
    out = extras.output
    assert(frame)
    assert.equal("registered\n", out)
    assert.same({"inline.lua: warning: display() is a global function and glutDisplayFunc registered another one: "
      .. "the registered function runs, as GLUT calls only what was registered; remove one of them"}, extras.warnings)
  end)

  it("registering the global itself, as a C translation does, gives no warning", function()
    local _, extras = must("function display() end\nglutDisplayFunc(display)\n")
    assert.same({}, extras.warnings)
  end)

  it("menus are accepted headless and numbered as GLUT numbers them", function()
    local out = printed([[
local m = glutCreateMenu(function(v) end)
glutAddMenuEntry("one", 1)
glutAttachMenu(GLUT_RIGHT_BUTTON)
print(m, glutGetMenu(), glutCreateMenu(function(v) end))
function display() end
]])
    assert.equal("1\t1\t2\n", out)
  end)

  it("glutAddMenuEntry without a menu says to create one", function()
    local err = scene.fail("glutAddMenuEntry('x', 1)\n")
    assert.equal("inline.lua:1: glutAddMenuEntry: there is no current menu; call glutCreateMenu(fn) first", err.message)
  end)

  it("glutGetModifiers outside an input callback answers 0 with a warning, as freeglut does", function()
    local _, extras = must("function display() print(glutGetModifiers()) end")
    assert.equal("0\n", extras.output)
    assert.same({"inline.lua:1: warning: glutGetModifiers called outside keyboard, special or mouse: GLUT answers 0 there"},
      extras.warnings)
  end)
end)

describe("timers and idle", function()
  it("run as GLUT's loop runs them over the frames, at 60 Hz in simulated time: timers due, display, idle", function()
    local out = printed([[
local function t(v) print("timer", v, glutGet(GLUT_ELAPSED_TIME)) if v < 3 then glutTimerFunc(20, t, v + 1) end end
glutTimerFunc(0, t, 1)
glutTimerFunc(40, function(v) print("late", v, glutGet(GLUT_ELAPSED_TIME)) end, 9)
glutIdleFunc(function() print("idle", glutGet(GLUT_ELAPSED_TIME)) end)
function display() print("display", glutGet(GLUT_ELAPSED_TIME)) end
]], {frames = 4})
    assert.equal(table.concat({
      "timer\t1\t0", "display\t0", "idle\t0",
      "display\t16", "idle\t16",
      "timer\t2\t33", "display\t33", "idle\t33",
      "late\t9\t50", "display\t50", ""}, "\n"), out)
  end)

  it("a timer that re-arms itself at 0 ms waits for the next frame, so it can't hold the loop", function()
    local out = printed([[
local n = 0
local function again() n = n + 1 glutTimerFunc(0, again, 0) end
glutTimerFunc(0, again, 0)
function display() print(n) end
]], {frames = 3})
    assert.equal("1\n2\n3\n", out)
  end)

  it("glutIdleFunc(nil) stops idle, as in GLUT", function()
    local out = printed([[
local n = 0
glutIdleFunc(function() n = n + 1 if n == 2 then glutIdleFunc(nil) end end)
function display() print(n) end
]], {frames = 5})
    assert.equal("0\n1\n2\n2\n2\n", out)
  end)

  it("glutTimerFunc checks its arguments", function()
    local err = scene.fail("glutTimerFunc(-1, function() end, 0)\n")
    assert.equal("inline.lua:1: bad argument #1 to 'glutTimerFunc' (-1 is out of range [0, 1099511627776])", err.message)
    err = scene.fail("glutTimerFunc(10, 'f', 0)\n")
    assert.equal("inline.lua:1: bad argument #2 to 'glutTimerFunc' (function expected, got string)", err.message)
    err = scene.fail("glutTimerFunc(0/0, function() end, 0)\n")
    assert.equal("inline.lua:1: bad argument #1 to 'glutTimerFunc' (number has no integer representation)", err.message)
  end)
end)

describe("the stencil warning", function()
  it("stays quiet on a mask drawn once in reshape and read in every frame", function()
    local _, extras = must(scene.read(TWINS .. "/stencil_reshape.lua"), {frames = 3, size = false})
    assert.same({}, extras.warnings)
  end)

  it("stays quiet on a mask drawn once in init()", function()
    local _, extras = must([[
glutInitDisplayMode(GLUT_STENCIL)
function init()
  glEnable(GL_STENCIL_TEST) glStencilFunc(GL_ALWAYS, 1, 255) glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
  glRectf(-0.5, -0.5, 0.5, 0.5) glDisable(GL_STENCIL_TEST)
end
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST) glStencilFunc(GL_EQUAL, 1, 255) glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
  glRectf(-1, -1, 1, 1) glDisable(GL_STENCIL_TEST)
end
]], {frames = 2})
    assert.same({}, extras.warnings)
  end)

  it("still warns when display() writes the stencil without clearing it", function()
    local _, extras = must([[
glutInitDisplayMode(GLUT_STENCIL)
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST) glStencilFunc(GL_ALWAYS, 1, 255) glStencilOp(GL_INCR, GL_INCR, GL_INCR)
  glRectf(-1, -1, 1, 1)
end
]])
    assert.same({"inline.lua:3: warning: this glClear does not clear the stencil buffer, but the draw at line 5 uses "
      .. "the stencil test: it reads the values the last frame left. Add GL_STENCIL_BUFFER_BIT to this glClear"},
      extras.warnings)
  end)
end)

-- {====== the C twins

local built, build_log
local function build_twins()
  if built ~= nil then return built end
  local log = temp.path("build.log")
  built = os.execute(("cd %s && make -s -f tests/twins/Makefile >%s 2>&1"):format(q(ROOT), q(log))) == true
  build_log = scene.read(log) or ""
  return built
end

-- The C program's last frame, headless; nil and why on failure.
local function c_frame(name, frames, out)
  local ok = os.execute(("TWIN_FRAMES=%d TWIN_OUT=%s %s/build/twins/%s-headless"):format(frames, q(out), q(ROOT), name))
  if ok ~= true then return nil end
  return gs.load_png(out)
end

local TWIN_CASES = {
  {"identity", "never sets a matrix", 1},
  {"reshape_projection", "sets its projection in reshape and calls init() from main()", 1},
  {"stencil_reshape", "draws a stencil mask in reshape", 3},
  {"timers_idle", "animates with timers and idle", 60},
  {"callbacks", "registers every callback under names of its own, with a menu", 1},
}

describe("the C twins, headless", function()
  local tmp
  setup(function() tmp = temp.dir() end)

  it("build from tests/twins with the headless GLUT", function()
    assert(build_twins(), build_log)
  end)

  for _, case in ipairs(TWIN_CASES) do
    local name, what, frames = case[1], case[2], case[3]
    it(name .. ".lua " .. what .. ", and renders bit for bit what " .. name .. ".c renders", function()
      assert(build_twins(), build_log)
      local png = tmp .. "/" .. name .. ".png"
      local want = assert(c_frame(name, frames, png), name .. "-headless failed")
      local got, err, extras = gs.render(TWINS .. "/" .. name .. ".lua", {frames = frames})
      assert(got, err and err.message)
      assert.same({}, extras.warnings)
      assert.same({want.width, want.height}, {got.width, got.height})
      local r = gs.compare(got, want, EXACT)
      assert.equal(0, r.mismatched, name .. ": max difference " .. tostring(r.max_diff))
      -- A frame of one colour would match anything drawn wrongly the same way.
      local first = {got:pixel(0, 0)}
      local other = false
      for y = 0, got.height - 1, 4 do
        for x = 0, got.width - 1, 4 do
          local p = {got:pixel(x, y)}
          if p[1] ~= first[1] or p[2] ~= first[2] or p[3] ~= first[3] then other = true end
        end
      end
      assert.is_true(other, name .. " draws more than its clear colour")
      if got.stencil_bits > 0 then
        local mask = assert(gs.load_png(png .. ".stencil.png"))
        local diff = 0
        for y = 0, got.height - 1 do
          for x = 0, got.width - 1 do
            if got:stencil(x, y) ~= (mask:pixel(x, y)) then diff = diff + 1 end
          end
        end
        assert.equal(0, diff, name .. ": stencil pixels that differ")
        assert(got:count{stencil = 1} > 0, "the mask is drawn")
      end
    end)
  end
end)

-- }======

describe("the grader and a reference without a camera", function()
  local json = require "dkjson"

  it("grades the script's own view, one colour compare, and says why the default views don't apply", function()
    local dir = temp.dir()
    local ref = temp.file("ref.lua", [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)
function display() glClear(GL_COLOR_BUFFER_BIT) glColor3f(1, 0, 0) glRectf(-0.5, -0.5, 0.5, 0.5) end
]])
    local good = temp.file("good.lua", scene.read(ref))
    local bad = temp.file("bad.lua", (scene.read(ref):gsub("glColor3f%(1, 0, 0%)", "glColor3f(0, 1, 0)")))
    local errf = temp.path("stderr")
    local cmd = ("%s grade --reference %s %s %s --out %s >/dev/null 2>%s"):format(q(ROOT .. "/build/glsandbox"), q(ref),
      q(good), q(bad), q(dir), q(errf))
    assert.is_true(os.execute(cmd) == true, scene.read(errf))
    assert.matches(ref .. ": the reference asks for no camera{}, so it draws with its own matrices (GL's identity "
      .. "where it sets none, as in C); views placed around the scene move that camera, so the grader grades the "
      .. "script's own view instead. Add camera{} to the reference for the default views, or give views with an "
      .. "eye in a spec", scene.read(errf), 1, true)
    local function result(name) return json.decode(scene.read(dir .. "/" .. name .. "/results.json")) end
    local g, b = result("good"), result("bad")
    assert.same({1, 1, true}, {#g.tests, g.score, g.passed})
    assert.equal("Colour the script's own view", g.tests[1].name)
    assert.same({0, false}, {b.score, b.passed})
  end)
end)
