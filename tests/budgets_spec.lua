-- No script gets past its budgets or into the host: every escape found by
-- trying (#12) has its case here, matched against its whole message. Each
-- inline scene is named inline.lua, its lines numbered as written below.
-- Budgets are small so the suite stays fast; a stop "within its budget"
-- is asserted with generous slack for a loaded machine, never as a speed.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local gs = require "glsandbox"

local EXE = scene.ROOT .. "/build/glsandbox"

local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function write(path, text)
  local f = assert(io.open(path, "wb"))
  f:write(text)
  f:close()
end

-- Runs a shell command line; returns how it ended ("exit" or "signal"),
-- its code, stdout and stderr.
local function sh(cmd)
  local dir = temp.dir()
  local _, how, code = os.execute(cmd .. " >" .. q(dir .. "/out") .. " 2>" .. q(dir .. "/err"))
  return how, code, scene.read(dir .. "/out"), scene.read(dir .. "/err")
end

-- `glsandbox render` of a script's text, from a file of that name in a
-- fresh folder; returns how it ended, its code, the file's path and stderr.
local function render_cli(name, text, args)
  local dir = temp.dir()
  local script = dir .. "/" .. name
  write(script, text)
  local parts = {"LP_NUM_THREADS=0", "timeout", "60", q(EXE), "render", q(script), "-o", q(dir .. "/out.png"),
                 "--size", "16"}
  for _, a in ipairs(args or {}) do parts[#parts + 1] = q(a) end
  local how, code, _, err = sh(table.concat(parts, " "))
  return how, code, script, err
end

-- gs.render of inline source that must fail: the error, the extras and the
-- seconds the call took.
local function fails(source, opts)
  local t0 = gs.clock()
  local err, extras = scene.fail(source, opts)
  return err, extras, gs.clock() - t0
end

local function instructions_message(line, n)
  return ("inline.lua:%d: instruction budget exceeded: display() ran more than %d Lua instructions (an endless "
          .. "loop?); raise it with --max-instructions"):format(line, n)
end

local function time_message(line, seconds)
  return ("inline.lua:%d: time budget exceeded: display() ran longer than %g s; raise it with --max-seconds")
    :format(line, seconds)
end

-- Instructions without end, so only the time budget can stop them.
local ON_THE_CLOCK = {max_seconds = 0.5, max_instructions = 1 << 50}
-- The time budget plus the C call in flight, with room for a loaded machine
-- (and for a sanitizer build, where a 512x512 sphere takes about 0.6 s).
local SLACK = 3

describe("the host reads the script's callbacks raw", function()
  it("getmetatable(_G) gives the script nothing to change", function()
    local err = scene.fail("getmetatable(_G).__index = function() error('boom') end\nfunction display() end\n")
    assert.are.equal("inline.lua:1: attempt to index a boolean value", err.message)
  end)

  it("setmetatable(_G, ...) is refused: the globals' metatable is the host's", function()
    local err = scene.fail("setmetatable(_G, {__index = function() error('boom') end})\nfunction display() end\n")
    assert.are.equal("inline.lua:1: cannot change a protected metatable", err.message)
  end)

  it("a trusted script that makes _G's __index raise still renders: no metamethod runs when the host looks up "
     .. "init, display or reshape", function()
    local frame, err = scene.render("debug.getmetatable(_G).__index = function(_, k) error('read ' .. k) end\n"
      .. "function display() glClearColor(1, 0, 0, 1) glClear(GL_COLOR_BUFFER_BIT) end\n", {trusted = true})
    assert.is_nil(err)
    assert.are.same({255, 0, 0, 255}, {frame:pixel(0, 0)})
  end)

  it("the same script through glsandbox render exits 0, where Lua used to panic (exit 134)", function()
    local how, code, _, err = render_cli("meta.lua", "debug.getmetatable(_G).__index = function() error('boom') end\n"
      .. "function display() end\n", {"--trusted"})
    assert.are.same({"exit", 0, ""}, {how, code, err})
  end)
end)

describe("a spent budget stops every thread and every handler", function()
  local XPCALL = "local function spin() while true do end end\nfunction display()\n  xpcall(spin, spin)\nend\n"

  it("xpcall(spin, spin): the message handler is not run once the instruction budget is spent", function()
    local err = fails(XPCALL, {max_instructions = 100000})
    assert.are.equal(instructions_message(1, 100000), err.message)
    assert.are.equal("budget", err.kind)
  end)

  it("xpcall(spin, spin) stops at the time budget, within it", function()
    local err, _, took = fails(XPCALL, ON_THE_CLOCK)
    assert.are.equal(time_message(1, 0.5), err.message)
    assert.is_true(took < 0.5 + SLACK, ("took %.2f s"):format(took))
  end)

  it("a handler that catches the stop and loops on is stopped again at its next instruction", function()
    local err = fails("function display()\n  xpcall(function() while true do end end, function() while true do end end)\n"
      .. "  while true do pcall(function() while true do end end) end\nend\n", {max_instructions = 100000})
    assert.are.equal(instructions_message(2, 100000), err.message)
  end)

  local REARM = "local function long() for i = 1, 1e7 do end end\nfunction display()\n"
    .. "  local co = coroutine.create(function() while true do end end)\n"
    .. "  pcall(coroutine.resume, co)\n  while true do pcall(long) end\nend\n"

  it("a stop inside a coroutine holds in the main thread: while true do pcall(long) end can't swallow it", function()
    local err = fails(REARM, {max_instructions = 100000})
    assert.are.equal(instructions_message(3, 100000), err.message)
  end)

  it("the same on the clock, within the time budget", function()
    local err, _, took = fails(REARM, ON_THE_CLOCK)
    assert.are.equal(time_message(3, 0.5), err.message)
    assert.is_true(took < 0.5 + SLACK, ("took %.2f s"):format(took))
  end)

  it("coroutine.resume raises a stop in the resumer instead of returning false", function()
    local err, extras = fails("function display()\n  local co = coroutine.create(function() while true do end end)\n"
      .. "  print(coroutine.resume(co))\n  print('after')\nend\n", {max_instructions = 100000})
    assert.are.equal(instructions_message(2, 100000), err.message)
    assert.are.equal("", extras.output)
  end)

  it("coroutine.wrap raises the stop as it was, without adding its own position", function()
    local err = fails("function display()\n  local f = coroutine.wrap(function() while true do end end)\n"
      .. "  print(pcall(f))\n  print('after')\nend\n", ON_THE_CLOCK)
    assert.are.equal(time_message(2, 0.5), err.message)
  end)

  it("a stop in a coroutine ends glsandbox render with status 1", function()
    local how, code, script, err = render_cli("resume.lua", "function display()\n"
      .. "  local co = coroutine.create(function() while true do end end)\n  print(coroutine.resume(co))\nend\n",
      {"--max-instructions", "100000"})
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ":2: instruction budget exceeded: display() ran more than 100000 Lua instructions "
      .. "(an endless loop?); raise it with --max-instructions", err:match("^[^\n]*"))
  end)

  it("work in fresh coroutines counts against the one budget", function()
    -- Each coroutine runs about 200 instructions, fewer than the hook's
    -- interval, and used to go uncounted: about 100000 of them ran.
    local err, extras = fails("function display()\n  for i = 1, 1e9 do\n"
      .. "    coroutine.wrap(function() for j = 1, 200 do end end)()\n"
      .. "    if i % 100 == 0 then print(i) end\n  end\nend\n", {max_instructions = 1000000})
    assert.are.equal("budget", err.kind)
    assert.matches("^inline%.lua:%d: instruction budget exceeded: display%(%) ran more than 1000000 Lua", err.message)
    local ran = tonumber(extras.output:match("(%d+)\n$") or "0")
    assert.is_true(ran <= 5000, ("%d coroutines of 200 instructions ran on a budget of 10^6"):format(ran))
  end)
end)

describe("the time budget holds whatever the instruction count", function()
  -- About 50 ms a sphere: the hook, every 1000 instructions, used to look
  -- at the clock once every 200 of them, 10 s apart.
  local SPHERES = "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)\nfunction display()\n"
    .. "  for i = 1, 1e6 do glutSolidSphere(1, 512, 512) end\nend\n"

  it("a loop of costly C calls stops at the time budget plus the call in flight", function()
    local err, _, took = fails(SPHERES, {max_seconds = 0.5})
    assert.are.equal(time_message(3, 0.5), err.message)
    assert.are.equal("budget", err.kind)
    assert.is_true(took < 0.5 + SLACK, ("took %.2f s"):format(took))
  end)

  it("the same loop inside a coroutine stops the same way", function()
    local err, _, took = fails("function display()\n"
      .. "  coroutine.wrap(function() for i = 1, 1e6 do glutSolidSphere(1, 512, 512) end end)()\nend\n",
      {max_seconds = 0.5})
    assert.are.equal(time_message(2, 0.5), err.message)
    assert.is_true(took < 0.5 + SLACK, ("took %.2f s"):format(took))
  end)

  it("glsandbox render ends it with the budget's own message, not the watchdog's", function()
    local how, code, script, err = render_cli("spheres.lua", SPHERES, {"--max-seconds", "0.5"})
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ":3: time budget exceeded: display() ran longer than 0.5 s; raise it with "
      .. "--max-seconds", err:match("^[^\n]*"))
  end)

  it("glsandbox watch shows the budget's message and goes on watching for a fix", function()
    local dir = temp.dir()
    local script = dir .. "/spheres.lua"
    write(script, SPHERES)
    local how, code, out, err = sh(("LP_NUM_THREADS=0 timeout 60 %s watch %s -o %s --size 16 --max-seconds 0.5 "
      .. "--exit-after 2"):format(q(EXE), q(script), q(dir .. "/out.png")))
    assert.are.same({"exit", 0}, {how, code}, err)
    assert.are.equal(script .. ":3: time budget exceeded: display() ran longer than 0.5 s; raise it with "
      .. "--max-seconds", err:match("^[^\n]*"))
    assert.is_truthy(out:find("watching " .. script, 1, true), out)
  end)

  it("with no instruction budget at all (count_instructions = false) an endless loop stops on the clock", function()
    local err = fails("function display()\n  while true do end\nend\n",
                      {max_seconds = 0.3, count_instructions = false})
    assert.are.equal(time_message(2, 0.3), err.message)
  end)

  it("each callback has the whole instruction budget: three frames of 400000 instructions run on 10^6", function()
    local frame, err = scene.render("function display()\n  local x = 0\n  for i = 1, 200000 do x = x + i end\nend\n",
      {frames = 3, max_instructions = 1000000})
    assert.is_nil(err)
    assert.is_truthy(frame)
  end)
end)

describe("messages", function()
  it("an expression nested 250 deep is refused at its line", function()
    local source = "function display()\n  local x = 1\n  return " .. ("("):rep(250) .. "x" .. (")"):rep(250)
      .. "\nend\n"
    local err = scene.fail(source)
    assert.are.equal("inline.lua:3: C stack overflow: the code nests more than about 200 levels deep "
      .. "(parentheses, tables, calls or blocks); split it into smaller parts", err.message)
    assert.are.equal("syntax", err.kind)
    assert.are.equal(3, err.line)
  end)

  it("the watchdog's message on a backtracking pattern names the line of the call", function()
    local how, code, script, err = render_cli("pattern.lua", "function display()\n  local x = 0\n"
      .. "  string.find(string.rep('a', 100000), '.-.-.-.-b')\nend\n", {"--max-seconds", "0.3"})
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ":3: time budget exceeded: display() spent its time inside one C call (a glCallList "
      .. "of nested lists, or a string pattern that backtracks?); glsandbox stopped it. Raise the budget with "
      .. "--max-seconds, or make the call cheaper", err:match("^[^\n]*"))
  end)

  it("a chunk name given to load is marked, so it can't pose as the script's file:line", function()
    local err = scene.fail("function display()\n  local f = load(\"error('x')\", '@lab.lua')\n  f()\nend\n")
    assert.are.equal('[load "lab.lua"]:1: x', err.message)
    local _, _, extras = scene.render("function display()\n  print(select(2, load('x = ', '=lab.lua')))\n"
      .. "  print(select(2, load('=lab.lua:5: fake')))\n  print(select(2, load('x = ', 'lab.lua')))\nend\n")
    assert.are.equal('[load "lab.lua"]:1: unexpected symbol near <eof>\n'
      .. '[load "lab.lua:5: fake"]:1: unexpected symbol near \'=\'\n'
      .. '[load "lab.lua"]:1: unexpected symbol near <eof>\n', extras.output)
  end)

  it("a UTF-8 byte-order mark (Notepad's save) is skipped, the lines keep their numbers", function()
    local dir = temp.dir()
    write(dir .. "/bom.lua", "\239\187\191print('read')\nfunction display()\n  error('here')\nend\n")
    local frame, err, extras = gs.render(dir .. "/bom.lua", {size = 8})
    assert.is_nil(frame)
    assert.are.equal(dir .. "/bom.lua:3: here", err.message)
    assert.are.equal("read\n", extras.output)
  end)

  it("a first line starting with # (#!/usr/bin/env lua5.4) is left out, and counted", function()
    local err, extras = scene.fail("#!/usr/bin/env lua5.4\nprint('read')\nfunction display()\n  error('here')\nend\n")
    assert.are.equal("inline.lua:4: here", err.message)
    assert.are.equal("read\n", extras.output)
    err = scene.fail("\239\187\191# a comment line\nfunction display()\n  error('here')\nend\n")
    assert.are.equal("inline.lua:3: here", err.message)
  end)

  it("a # anywhere but the first line is still a syntax error", function()
    local err = scene.fail("function display() end\n#!/usr/bin/env lua5.4\n")
    assert.are.equal("inline.lua:2: unexpected symbol near '#'", err.message)
  end)
end)

describe("the GL surface is charged to its own budget", function()
  it("glutInitWindowSize(16384, 16384) with depth and stencil is refused at its line, before GL allocates it", function()
    local frame, err = gs.render("inline.lua", {source = "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)\n"
      .. "glutInitWindowSize(16384, 16384)\nfunction display() end\n"})
    assert.is_nil(frame)
    assert.are.equal("inline.lua:2: surface budget exceeded: a 16384x16384 GL surface with colour and depth/stencil "
      .. "(8 bytes a pixel) takes 2048 MiB, more than the 512 MiB allowed; ask for a smaller window, or raise the "
      .. "budget with --max-surface", err.message)
    assert.are.equal("budget", err.kind)
  end)

  it("a supersampled size is charged at the size it renders", function()
    local err = scene.fail("function display() end\n", {size = 1024, supersample = 8, max_surface = 1})
    assert.are.equal("inline.lua: surface budget exceeded: a 8192x8192 GL surface (1024x1024 supersampled 8 times) "
      .. "with colour only (4 bytes a pixel) takes 256 MiB, more than the 1 MiB allowed; ask for a smaller window, "
      .. "or raise the budget with --max-surface", err.message)
  end)

  it("max_surface raises or lowers the limit", function()
    local source = "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)\nfunction display() end\n"
    assert.is_truthy(scene.render(source, {size = 256, max_surface = 1}))
    local err = scene.fail(source, {size = 512, max_surface = 1})
    assert.are.equal("inline.lua: surface budget exceeded: a 512x512 GL surface with colour and depth/stencil "
      .. "(8 bytes a pixel) takes 2 MiB, more than the 1 MiB allowed; ask for a smaller window, or raise the budget "
      .. "with --max-surface", err.message)
  end)

  it("glsandbox render takes --max-surface", function()
    local how, code, script, err = render_cli("big.lua", "glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)\n"
      .. "function display() end\n", {"--size", "512", "--max-surface", "1"})
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ": surface budget exceeded: a 512x512 GL surface with colour and depth/stencil "
      .. "(8 bytes a pixel) takes 2 MiB, more than the 1 MiB allowed; ask for a smaller window, or raise the budget "
      .. "with --max-surface\n", err)
  end)
end)
