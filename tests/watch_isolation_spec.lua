-- glsandbox watch renders every save in a renderer process of its own, so a
-- save that takes the renderer down (a SIGSEGV inside Mesa, an abort, a C
-- call stuck past its budget) costs that save only: the watch prints where
-- the script was, keeps the last good PNG, and renders the next save in a
-- new renderer. Budget stops are ordinary script errors: the watch waits
-- for a fix. Each test runs a real `build/glsandbox watch` on a small scene
-- in a temporary folder and reads its log and PNG, as tests/watch_spec.lua
-- does.
--
-- Two kinds of crash are used. The real one: Mesa 22.3.6 segfaults in
-- glEndList on a list that calls a list which doesn't exist and has a
-- glColor after its first vertex. Once the bindings refuse that list, it
-- becomes an ordinary error at the glCallList line, and the first test
-- checks that instead (it says which). The lasting one: the test sends
-- SIGSEGV (or SIGABRT) to the renderer while the script is inside a loop
-- of GL calls, which is what a crash inside Mesa looks like from outside;
-- no test-only code path in glsandbox is involved.

local gs = require "glsandbox"

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local saves = dofile(here .. "helpers/saves.lua")
local W = dofile(here .. "helpers/watch_process.lua")

local function shell_output(cmd)
  local p = assert(io.popen(cmd, "r"))
  local out = p:read("a")
  p:close()
  return out
end

local ROOT = shell_output("cd " .. W.quote(here .. "..") .. " && pwd"):gsub("\n$", "")
local EXE = ROOT .. "/build/glsandbox"
local SAFETY_SECONDS = "90"
local TOLERANCE = 3

local function escape(s)
  return (s:gsub("[%^%$%(%)%%%.%[%]%*%+%-%?]", "%%%0"))
end

-- A scene that clears to a colour; extra lines go into display().
local function scene(c, body)
  return ("glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)\n" ..
          "function display()\n" ..
          "  glClearColor(%.4f, %.4f, %.4f, 1.0)\n" ..
          "  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)\n" ..
          "%s" ..
          "end\n"):format(c[1] / 255, c[2] / 255, c[3] / 255, body or "")
end

local WHITE = {255, 255, 255}
local BLUEISH = {51, 102, 153}
local SENTINEL = {204, 153, 102}

-- Line 11 is glEndList, line 4 the glCallList of the missing list.
local MESA_CRASH = [[
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glNewList(1, GL_COMPILE)
  glCallList(99)
  glBegin(GL_TRIANGLES)
  glVertex2f(0, 0)
  glColor3f(1, 0, 0)
  glVertex2f(1, 0)
  glVertex2f(0, 1)
  glEnd()
  glEndList()
  glCallList(1)
end
]]

-- Prints a marker, then stays in GL calls on line 6 until stopped.
local BUSY = scene(WHITE, "  print('rendering')\n  while true do glFlush() end\n")
local BUSY_LINE = 6

-- One glCallList (line 14) that draws 10^10 triangles through nested
-- lists: a single C call the budget hook never sees into.
local STUCK = [[
function init()
  glNewList(1, GL_COMPILE)
  glBegin(GL_TRIANGLES) glVertex2f(0, 0) glVertex2f(0.1, 0) glVertex2f(0, 0.1) glEnd()
  glEndList()
  for k = 2, 6 do
    glNewList(k, GL_COMPILE)
    for _ = 1, 100 do glCallList(k - 1) end
    glEndList()
  end
end

function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glCallList(6)
end
]]

local NEXT_SAVE = "the last good frame stays, and the next save renders in a new renderer"

local function crash_message(script, line, signal)
  local what = signal == "SIGSEGV" and " inside Mesa" or ""
  return ("%s:%d: the renderer crashed (%s%s) in this line's call; %s. A display list that calls a list which was "
          .. "never compiled, or one that sets a colour after its first vertex, can crash Mesa: check the GL calls "
          .. "here"):format(script, line, signal, what, NEXT_SAVE)
end

local function assert_corner(png, want) W.assert_corner(png, want, TOLERANCE) end

local function wait_until(pred, what, timeout)
  local deadline = gs.clock() + (timeout or W.TIMEOUT)
  repeat
    local v = pred()
    if v then return v end
    saves.sleep(W.POLL)
  until gs.clock() > deadline
  error("waited for " .. what, 2)
end

describe("glsandbox watch, rendering in a renderer process", function()
  local dir, script, png

  before_each(function()
    dir = shell_output("mktemp -d /tmp/glsandbox-isolation.XXXXXX"):gsub("\n$", "")
    assert(dir:match("^/tmp/glsandbox%-isolation%."), "mktemp failed")
    script = dir .. "/lab.lua"
    png = dir .. "/lab.png"
    saves.write(script, scene(WHITE))
  end)

  after_each(function()
    os.execute("rm -rf " .. W.quote(dir))
  end)

  local function ready(more, size)
    local args = {"--size", tostring(size or 32), "--exit-after", SAFETY_SECONDS}
    for _, a in ipairs(more or {}) do args[#args + 1] = a end
    local w = W.start{exe = EXE, script = script, output = png, dir = dir, args = args}
    finally(function() w:stop() end)
    w:wait_ready()
    return w
  end

  local function wait_reloads(w, n, timeout)
    return w:wait_for(function(log) return W.count(log, "^reload %d+:") >= n and log end, n .. " reload(s)", timeout)
  end

  local function ok_line(n)
    return "^reload " .. n .. ": " .. escape(script) .. " changed; " .. escape(png) ..
           " written [%d.]+ ms after the change was seen, [%d.]+ ms after the save$"
  end

  local function error_line(n)
    return "^reload " .. n .. ": " .. escape(script) .. " changed; error %(above%), " .. escape(png) ..
           " keeps the last good frame$"
  end

  -- The save after a failure renders again, in a new renderer.
  local function recovers(w, n)
    saves.vim(script, scene(SENTINEL))
    local log = wait_reloads(w, n)
    assert.are.equal(1, W.count(log, ok_line(n)), log)
    assert_corner(png, SENTINEL)
    assert.is_nil(w:status(), "the watch ended:\n" .. log)
    return log
  end

  it("survives a display list that crashes Mesa in glEndList, names its line, keeps the PNG and renders the next save",
     function()
    local w = ready()
    local before = saves.read(png)
    saves.inplace(script, MESA_CRASH)
    local log = wait_reloads(w, 1)
    assert.are.equal(1, W.count(log, error_line(1)), log)
    assert.are.equal(before, saves.read(png))
    if W.count(log, "the renderer crashed") > 0 then
      -- Mesa crashed: the renderer died in glEndList, line 11.
      assert.are.equal(1, W.count(log, "^" .. escape(crash_message(script, 11, "SIGSEGV")) .. "$"), log)
    else
      -- The bindings refused the list before Mesa saw it: an ordinary
      -- error at the glCallList of the missing list, line 4.
      assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":4: "), log)
    end
    recovers(w, 2)
  end)

  for _, signal in ipairs({"SIGSEGV", "SIGABRT"}) do
    it("survives its renderer dying of " .. signal .. " mid-render, names the script's line, keeps the PNG and "
       .. "renders the next save", function()
      local w = ready()
      local before = saves.read(png)
      local first = w:renderer_pid()
      assert.is_number(first)
      saves.inplace(script, BUSY)
      w:wait_for(function(log) return log:match("\nrendering\n") end, "the marker printed by display()")
      assert.are.equal(first, w:renderer_pid(), "the renderer was not the one that rendered the first frame")
      assert(os.execute(("kill -%s %d"):format(signal:sub(4), first)))
      local log = wait_reloads(w, 1)
      assert.are.equal(1, W.count(log, "^" .. escape(crash_message(script, BUSY_LINE, signal)) .. "$"), log)
      assert.are.equal(1, W.count(log, error_line(1)), log)
      assert.are.equal(before, saves.read(png))
      recovers(w, 2)
      assert.are_not.equal(first, w:renderer_pid())
    end)
  end

  it("replaces a renderer killed while idle before the next save, which renders as usual", function()
    local w = ready()
    local first = w:renderer_pid()
    assert(os.execute(("kill -SEGV %d"):format(first)))
    wait_until(function() return W.rss_kib(first) == nil or w:renderer_pid() == nil end, "the renderer to end")
    saves.inplace(script, scene(BLUEISH))
    local log = wait_reloads(w, 1)
    assert.are.equal(1, W.count(log, ok_line(1)), log)
    assert.are.equal(0, W.count(log, "renderer"), log)
    assert_corner(png, BLUEISH)
  end)

  it("survives a C call stuck past its time budget (one glCallList of nested lists) and renders the next save",
     function()
    local w = ready({"--max-seconds", "1"})
    local before = saves.read(png)
    saves.inplace(script, STUCK)
    local log = wait_reloads(w, 1, 30)
    -- The renderer's watchdog says where the script was, and ends it.
    assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":14: time budget exceeded: display%(%) "), log)
    assert.are.equal(1, W.count(log, "^" .. escape(script .. ": the renderer stopped (it exited with status 1 " ..
                                                   "before answering; its message is above); " .. NEXT_SAVE) .. "$"), log)
    assert.are.equal(1, W.count(log, error_line(1)), log)
    assert.are.equal(before, saves.read(png))
    recovers(w, 2)
  end)

  it("waits for a fix after an instruction budget stop (an endless loop), keeping the PNG", function()
    local w = ready({"--max-instructions", "1000000"})
    local before = saves.read(png)
    saves.inplace(script, "function display()\n  while true do end\nend\n")
    local log = wait_reloads(w, 1)
    assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":2: instruction budget exceeded: display%(%) ran more " ..
                                     "than 1000000 Lua instructions %(an endless loop%?%); raise it with " ..
                                     "%-%-max%-instructions$"), log)
    assert.are.equal(1, W.count(log, error_line(1)), log)
    assert.are.equal(before, saves.read(png))
    recovers(w, 2)
  end)

  it("waits for a fix after a memory budget stop (a memory bomb), keeping the PNG", function()
    local w = ready({"--max-memory", "16"})
    local before = saves.read(png)
    saves.inplace(script, "function display()\n  local t = {}\n" ..
                          "  while true do t[#t + 1] = string.rep('x', 100000) .. #t end\nend\n")
    local log = wait_reloads(w, 1)
    assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":3: memory budget exceeded: the script asked for " ..
                                     "more than 16 MiB; raise it with %-%-max%-memory$"), log)
    assert.are.equal(1, W.count(log, error_line(1)), log)
    assert.are.equal(before, saves.read(png))
    recovers(w, 2)
  end)

  it("renders in its own process with --in-process (no renderer child)", function()
    local w = ready({"--in-process"})
    assert.is_nil(w:renderer_pid())
    saves.inplace(script, scene(BLUEISH))
    local log = wait_reloads(w, 1)
    assert.are.equal(1, W.count(log, ok_line(1)), log)
    assert_corner(png, BLUEISH)
  end)

  -- Memory: a frame at 2048x2048 with depth and stencil is 36 MiB of C
  -- memory; the watch (and its renderer) must give each back when done.
  describe("memory", function()
    local FRAME_KIB = 2048 * 2048 * (4 + 4 + 1) // 1024

    local function holds_steady(more, reloads)
      local w = ready(more, "2048x2048")
      local start = w:total_rss_kib()
      local peak = start
      for i = 1, reloads do
        saves.inplace(script, scene({i % 256, 255 - i % 256, 128}))
        wait_reloads(w, i, 60)
        local now = w:total_rss_kib()
        if now > peak then peak = now end
      end
      local log = w:log()
      assert.are.equal(reloads, W.count(log, "^reload %d+: .* written "), log)
      assert(peak - start <= 2 * FRAME_KIB,
        ("resident memory grew from %d KiB to a peak of %d KiB over %d reloads: more than 2 frames (%d KiB)"):format(
          start, peak, reloads, 2 * FRAME_KIB))
    end

    it("watch at 2048x2048 stays within 2 frames of its starting RSS over 100 reloads, renderer included", function()
      holds_steady({"--buffer", "stencil"}, 100)
    end)

    it("watch --in-process at 2048x2048 stays within 2 frames of its starting RSS over 30 reloads", function()
      holds_steady({"--buffer", "stencil", "--in-process"}, 30)
    end)
  end)
end)
