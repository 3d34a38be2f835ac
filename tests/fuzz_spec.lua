-- A student's script is untrusted: no input may crash the host, hang it,
-- leave GL broken for the next script, or end in a message without the
-- script's file:line. A random-call fuzzer runs every function of the
-- sandbox with hostile arguments in every phase; each crash or hang it (or
-- a review) found has its case here, matched against its whole message.
-- Cases that could crash or hang run as a subprocess.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local gs = require "glsandbox"
local temp = require "helpers.temp"

local EXE = scene.ROOT .. "/build/glsandbox"
local HEADER = scene.ALL_BUFFERS           -- line 1
local function in_display(lines)           -- the body starts at line 3
  return HEADER .. "function display()\n" .. lines .. "\nend\n"
end

local function fails_with(source, message, opts)
  local err = scene.fail(source, opts)
  assert.are.equal(message, err.message)
  return err
end

local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function write(path, text)
  local f = assert(io.open(path, "w"))
  f:write(text)
  f:close()
end

local temp_dir = temp.dir

-- Runs a shell command line; returns how it ended ("exit" or "signal"),
-- its code, stdout and stderr.
local function sh(cmd)
  local out, errf = temp.path("stdout"), temp.path("stderr")
  local _, how, code = os.execute(cmd .. " >" .. q(out) .. " 2>" .. q(errf))
  local o, e = scene.read(out), scene.read(errf)
  os.remove(out)
  os.remove(errf)
  return how, code, o, e
end

-- `glsandbox render` of a script file under a wall-clock limit, single-threaded.
local function render_cmd(script, args, limit)
  local parts = {"LP_NUM_THREADS=0", "timeout", tostring(limit or 60), q(EXE), "render", q(script),
                 "-o", q(script .. ".png"), "--size", "16"}
  for _, a in ipairs(args or {}) do parts[#parts + 1] = q(a) end
  local how, code, out, err = sh(table.concat(parts, " "))
  os.remove(script .. ".png")
  return how, code, out, err
end

-- {====== the random-call fuzzer

-- Every function reachable from the sandbox's globals (the GL and GLUT
-- bindings, camera, require and the allow-listed libraries), called with
-- random arguments: nil, booleans, huge and tiny numbers, NaN, infinities,
-- -0.0, strings, tables with metamethods that raise, yield or call GL,
-- functions, coroutines and GL enums. It runs at the top level, in init(),
-- in display(), between glBegin and glEnd, while a list compiles and in a
-- coroutine. Each call goes through a Lua function, so an error a binding
-- raises carries a position; those without one, and error objects that
-- are not strings, are printed for the spec.
local FUZZ = [==[
local R = math.random
math.randomseed(SEED)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)

local calls, report = 0, {}
local fns = {}
for k, v in pairs(_G) do
  if type(v) == "function" and k ~= "error" then fns[#fns + 1] = {k, v} end
  if type(v) == "table" and k ~= "_G" and k ~= "keep" then
    for k2, v2 in pairs(v) do
      if type(v2) == "function" then fns[#fns + 1] = {k .. "." .. k2, v2} end
    end
  end
end
table.sort(fns, function(a, b) return a[1] < b[1] end)
local enums = {}
for k, v in pairs(_G) do
  if type(k) == "string" and k:match("^GLU?T?_") and math.type(v) == "integer" then enums[#enums + 1] = v end
end
table.sort(enums)

local deep = {} do local t = deep for i = 1, 200 do t[1] = {} t = t[1] end end
local m16 = {} for i = 1, 16 do m16[i] = (i % 5 == 0) and 1 or 0 end
local sparse = {} -- #sparse is 2^55
for _, k in ipairs{1, 2, 4, 5, 8, 9} do sparse[k] = true end
for k = 4, 55 do sparse[1 << k] = true end
local function badmeta()
  local which = R(6)
  if which == 1 then return setmetatable({}, {__index = function() error("index err") end, __len = function() return 16 end}) end
  if which == 2 then return setmetatable({}, {__len = function() error({}) end}) end
  if which == 3 then return setmetatable({}, {__len = function() return coroutine.yield(1) end}) end
  if which == 4 then return setmetatable({}, {__index = function() glBegin(GL_POINTS) return 1 end, __len = function() return 4 end}) end
  if which == 5 then return {__gc = function() end} end
  return setmetatable({}, {__len = function() return R(-3, 20) end, __index = function() return ({0/0, 1/0, 1, "2", true})[R(5)] end})
end
local chaos = {
  function() return nil end, function() return true end, function() return false end, function() return 0 end,
  function() return 1 end, function() return -1 end, function() return 3 end, function() return 16 end,
  function() return 255 end, function() return 1024 end, function() return 65536 end, function() return 65537 end,
  function() return 0x7fffffff end, function() return 0xffffffff end, function() return 2^53 end,
  function() return math.maxinteger end, function() return math.mininteger end, function() return -0.0 end,
  function() return 0/0 end, function() return 1/0 end, function() return -1/0 end, function() return 1e308 end,
  function() return 1e-320 end, function() return 3.5e38 end, function() return "" end, function() return "1" end,
  function() return "m." end, function() return "..%" end, function() return ("ab"):rep(1000) end,
  function() return {} end, function() return {1, 2, 3, 4} end, function() return m16 end, function() return deep end,
  function() return sparse end, function() return setmetatable({}, {__index = rawlen, __newindex = rawequal,
    __len = function() return 2^31 - 2 end}) end,
  function() return {eye = {0, 0/0, 1}} end, function() return {eye = {1, 2, 3}, target = {1, 2, 3}} end,
  function() return {fovy = 1/0, near = -1} end, badmeta, badmeta,
  function() return function() end end, function() return function(...) glEnd() return ... end end,
  function() return function() error(setmetatable({}, {__tostring = function() error("ts") end})) end end,
  function() return coroutine.create(function() end) end, function() return enums[R(#enums)] end,
  function() return R(-5, 70000) end, function() return R() * 2 - 1 end,
}
local numeric = {
  function() return enums[R(#enums)] end, function() return enums[R(#enums)] end, function() return R(0, 8) end,
  function() return R() * 4 - 2 end, function() return true end, function() return {R(), R(), R(), R()} end,
  function() return m16 end, function() return R(-2, 300) end,
}
local pool
local function via(f, ...) return f(...) end

local function fuzz(n, where)
  for _ = 1, n do
    local e = fns[R(#fns)]
    pool = R(3) == 1 and chaos or numeric
    local args, nargs = {}, R(0, 9)
    for i = 1, nargs do args[i] = pool[R(#pool)]() end
    calls = calls + 1
    local ok, msg = pcall(via, e[2], table.unpack(args, 1, nargs))
    if not ok and e[1] ~= "coroutine.yield" and e[1] ~= "assert" then
      if type(msg) ~= "string" then
        -- tables are the pool's own error objects; nothing else throws values
        if type(msg) ~= "table" then report[#report + 1] = ("NONSTRING %s in %s: a %s"):format(e[1], where, type(msg)) end
      elseif e[1]:match("^gl") and not msg:match("^[^\n]-:%d+: ") and not msg:match("^attempt to yield") then
        report[#report + 1] = ("NOPOS %s in %s: %s"):format(e[1], where, msg:sub(1, 160))
      end
    end
  end
end

local function restore()
  for _ = 1, 3 do pcall(glEnd) end
  for _ = 1, 3 do pcall(glEndList) end
  for _, m in ipairs({GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) do
    pcall(glMatrixMode, m)
    for _ = 1, 40 do if not pcall(glPopMatrix) then break end end
  end
  pcall(glMatrixMode, GL_MODELVIEW)
  for _ = 1, 20 do if not pcall(glPopAttrib) then break end end
end

fuzz(NCALLS // 10, "the top level")
restore()  -- after a random glutCreateWindow, the top level may hold pushes too
function init()
  fuzz(NCALLS // 10, "init()")
  restore()
end
local prims = {GL_POINTS, GL_LINES, GL_TRIANGLES, GL_QUADS, GL_POLYGON}
function display()
  fuzz(NCALLS // 10, "display()")
  restore()
  pcall(glBegin, prims[R(#prims)])
  fuzz(NCALLS // 20, "glBegin")
  restore()
  pcall(glNewList, R(1, 4), R(2) == 1 and GL_COMPILE or GL_COMPILE_AND_EXECUTE)
  fuzz(NCALLS // 20, "glNewList")
  restore()
  pcall(glCallList, R(1, 4))
  pcall(coroutine.wrap(function() fuzz(NCALLS // 20, "a coroutine") restore() end))
  restore()
  print("calls " .. calls)
  for _, r in ipairs(report) do print(r) end
  report = {}
end
]==]

describe("random calls to every function of the sandbox", function()
  it("end in a rendered frame or a positioned error, never a signal, a hang or an unplaced message", function()
    local dir = temp_dir()
    local total = 0
    -- Each mode of the render runs: plain, traced, in step mode, supersampled.
    local modes = {{}, {"--trace", dir .. "/t.json"}, {"--draws", "2"}, {"--supersample", "2"}}
    for seed = 1, 8 do
      local script = dir .. "/fuzz" .. seed .. ".lua"
      write(script, ("local SEED, NCALLS = %d, 6000\n"):format(seed) .. FUZZ)
      local args = {"--frames", "2", "--max-instructions", "1000000000", "--max-seconds", "30"}
      for _, a in ipairs(modes[seed % #modes + 1]) do args[#args + 1] = a end
      local how, code, out, err = render_cmd(script, args, 120)
      assert.are.equal("exit", how, "seed " .. seed .. " died of a signal: " .. tostring(err))
      assert.is_true(code == 0 or code == 1, ("seed %d exited %s: %s"):format(seed, tostring(code), err))
      local first = err:match("^[^\n]*") or ""
      if code == 1 then
        -- the error line is the first that is not a warning
        for line in err:gmatch("[^\n]+") do
          if not line:match(": warning: ") then first = line break end
        end
        assert.is_truthy(first:find(script:gsub("%p", "%%%0") .. ":%d+: "), ("seed %d: %s"):format(seed, first))
      end
      for n in out:gmatch("calls (%d+)") do total = total + tonumber(n) end
      assert.are.same({}, (function()
        local bad = {}
        for line in out:gmatch("[^\n]+") do
          if line:match("^NOPOS") or line:match("^NONSTRING") then bad[#bad + 1] = line end
        end
        return bad
      end)(), "seed " .. seed)
    end
    os.execute("rm -rf " .. q(dir))
    assert.is_true(total > 8 * 6000 * 0.3, "the fuzzer made " .. total .. " calls")
  end)
end)

-- }======

describe("memory safety", function()
  it("print joins long values with tabs (its buffer grew over a freed block)", function()
    for _, n in ipairs({10, 1000, 1024, 2000, 8192, 20000}) do
      local frame, err, extras = scene.render(
        ("function display() print(string.rep('a', %d), 'bc', 12, string.rep('z', %d)) end"):format(n, n))
      assert.is_nil(err)
      assert.are.equal(("a"):rep(n) .. "\tbc\t12\t" .. ("z"):rep(n) .. "\n", extras.output)
    end
  end)

  it("a long error message naming a misspelled global keeps all of it and the suggestion", function()
    local long = ("x"):rep(1000)
    fails_with("function display()\n  error('" .. long .. "(global \\'drawFlor\\')', 0)\nend\nfunction drawFloor() end\n",
      "inline.lua:2: " .. long .. "(global 'drawFlor'); did you mean drawFloor?")
  end)

  it("an unclosed glBegin made in a load()ed chunk names the chunk after it is collected", function()
    fails_with("function display()\n  load('glBegin(GL_TRIANGLES)')()\n  collectgarbage()\nend\n",
      '[string "glBegin(GL_TRIANGLES)"]:1: glBegin without glEnd: display() returned with this glBegin still open; '
      .. "add glEnd() after its last vertex")
  end)

  it("frame:count's callback freeing the frame through its metatable is an error, not a use after free", function()
    local frame = assert(scene.render("function display() end", {size = 4}))
    local ok, err = pcall(frame.count, frame, {where = function() getmetatable(frame).__gc(frame) return true end})
    assert.is_false(ok)
    assert.is_truthy(err:find("the frame was freed", 1, true), err)
  end)

  it("gs.watch refuses a path that is not a string (a converted number died with the stack slot)", function()
    local ok, err = pcall(gs.watch, {123})
    assert.is_false(ok)
    assert.are.equal("bad argument #1 to 'glsandbox.watch' (paths must be strings)", err)
  end)
end)

describe("messages carry the script's file:line", function()
  it("error() with nil or a table says so at the line", function()
    fails_with(in_display("error()"), "inline.lua:3: the error object is a nil value, not a message: give error() a string")
    fails_with(in_display("error({code = 1})"),
      "inline.lua:3: the error object is a table value, not a message: give error() a string")
  end)

  it("errors raised inside a C function get the line of the Lua code that called it", function()
    fails_with(in_display("math.max(1, {})"), "inline.lua:3: attempt to compare number with table")
    fails_with(in_display("local m = setmetatable({}, {__len = function() return coroutine.yield() end})\n"
      .. "glLoadMatrixf(m)"), "inline.lua:3: attempt to yield from outside a coroutine")
  end)

  it("load's argument errors name load and the line", function()
    fails_with(in_display("load(nil)"), "inline.lua:3: bad argument #1 to 'load' (string or function expected, got nil)")
    fails_with(in_display("load('x = 1', {})"), "inline.lua:3: bad argument #2 to 'load' (string expected, got table)")
  end)

  it("a push left open inside a display list is reported at the glCallList", function()
    fails_with(HEADER .. "function init()\n  glNewList(1, GL_COMPILE)\n  glPushMatrix()\n  glEndList()\n"
      .. "  glCallList(1)\nend\nfunction display() end\n",
      "inline.lua:6: glPushMatrix without glPopMatrix: the GL_MODELVIEW stack is 2 deep when init() returns; "
      .. "add glPopMatrix() after the draws this push was for")
  end)

  it("a list left open is reported at its glNewList", function()
    fails_with(in_display("glNewList(1, GL_COMPILE)"), "inline.lua:3: glNewList without glEndList: display() "
      .. "returned with this display list still open; add glEndList() after its last call")
  end)

  it("a push left open in a required module names the module's file", function()
    local dir = temp_dir()
    write(dir .. "/helper.lua", "return function()\n  glPushMatrix()\nend\n")
    write(dir .. "/main.lua", "local push = require 'helper'\nfunction display()\n  push()\nend\n")
    local frame, err = gs.render(dir .. "/main.lua", {size = 8})
    os.execute("rm -rf " .. q(dir))
    assert.is_nil(frame)
    assert.are.equal(dir .. "/helper.lua:2: glPushMatrix without glPopMatrix: the GL_MODELVIEW stack is 2 deep when "
      .. "display() returns; add glPopMatrix() after the draws this push was for", err.message)
  end)

  it("the watchdog forgets the budget of a scene that failed to load and was freed", function()
    local dir = temp_dir()
    local program = dir .. "/watchdog.lua"
    -- Zeros over the freed scene make its budget's deadline 0: long past.
    write(program, "local gs = require 'glsandbox'\ngs.watchdog(true)\n"
      .. "local f, err = gs.render('broken.lua', {source = 'function display(\\n'})\n"
      .. "local keep = {}\nfor i = 1, 3000 do keep[i] = string.rep('\\0', 4000 + i * 40) end\n"
      .. "local t0 = gs.clock()\nwhile gs.clock() - t0 < 2.6 do end\nprint(err.message)\n")
    local how, code, out, err = sh("timeout 30 " .. q(EXE) .. " exec " .. q(program))
    os.execute("rm -rf " .. q(dir))
    assert.are.same({"exit", 0, "broken.lua:2: <name> or '...' expected near <eof>\n"}, {how, code, out}, err)
  end)

  it("the watchdog's message names the line of the C call that ran past the budget", function()
    local dir = temp_dir()
    local script = dir .. "/nested.lua"
    write(script, "function init()\n  glNewList(1, GL_COMPILE) glRectf(-1, -1, 1, 1) glEndList()\n"
      .. "  glNewList(2, GL_COMPILE) for i = 1, 1000 do glCallList(1) end glEndList()\n"
      .. "  glNewList(3, GL_COMPILE) for i = 1, 1000 do glCallList(2) end glEndList()\nend\n"
      .. "function display()\n  local x = 0\n  for i = 1, 5000 do x = x + i end\n  glCallList(3)\nend\n")
    local how, code, _, err = render_cmd(script, {"--size", "256", "--max-seconds", "0.3"}, 60)
    os.execute("rm -rf " .. q(dir))
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(script .. ":9: time budget exceeded: display() spent its time inside one C call (a glCallList "
      .. "of nested lists, or a string pattern that backtracks?); glsandbox stopped it. Raise the budget with "
      .. "--max-seconds, or make the call cheaper", err:match("^[^\n]*"))
  end)
end)

describe("hangs", function()
  it("a metatable with __gc is refused: finalizers run with the budget's hook off", function()
    fails_with(in_display("setmetatable({}, {__gc = function() while true do end end})"),
      "inline.lua:3: bad argument #2 to 'setmetatable' (a metatable with __gc: finalizers run outside the time "
      .. "and instruction budgets, so the sandbox has none)")
    -- the loop would have run at lua_close, after display(), where nothing stops it
    local dir = temp_dir()
    local script = dir .. "/gc.lua"
    write(script, "local ok = pcall(setmetatable, {}, {__gc = function() while true do end end})\n"
      .. "function display() collectgarbage() end\n")
    local how, code = render_cmd(script, {}, 20)
    os.execute("rm -rf " .. q(dir))
    assert.are.same({"exit", 0}, {how, code})
  end)

  it("require of a FIFO, or of a link out of the folder, is refused instead of read", function()
    local dir, other = temp_dir(), temp_dir()
    assert(os.execute("mkfifo " .. q(dir .. "/pipe.lua")))
    write(other .. "/solution.lua", "return 'the reference'\n")
    assert(os.execute("ln -s " .. q(other .. "/solution.lua") .. " " .. q(dir .. "/secret.lua")))
    assert(os.execute("mkdir " .. q(dir .. "/sub")))
    write(dir .. "/sub/real.lua", "return 'inside'\n")
    assert(os.execute("ln -s sub/real.lua " .. q(dir .. "/alias.lua")))
    local script = dir .. "/main.lua"
    write(script, "function display()\n  print(require(NAME))\nend\n")
    local function run(name)
      local text = ("NAME = %q\n"):format(name) .. scene.read(script)
      write(dir .. "/run.lua", text)
      local how, code, out, err = render_cmd(dir .. "/run.lua", {}, 20)
      return how, code, out, err:match("^[^\n]*")
    end
    local how, code, _, err = run("pipe")
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(dir .. "/run.lua:3: require 'pipe': " .. dir .. "/pipe.lua is not a regular file; modules are "
      .. ".lua files in the script's folder", err)
    how, code, _, err = run("secret")
    assert.are.same({"exit", 1}, {how, code})
    assert.are.equal(dir .. "/run.lua:3: require 'secret': " .. dir .. "/secret.lua is a link to a file outside "
      .. "the script's folder; modules are .lua files in the script's folder", err)
    local out
    how, code, out = run("alias")
    assert.are.same({"exit", 0, "inside\n"}, {how, code, out})
    os.execute("rm -rf " .. q(dir) .. " " .. q(other))
  end)

  it("table.move, insert, remove and sort refuse ranges their C loops would take hours over", function()
    local WORDS = "more than 16777216 elements to shift at once (a loop in C that the time budget can't interrupt))"
    fails_with(in_display("table.move({}, 16, 4294967295, 0)"), "inline.lua:3: bad argument #3 to 'move' (" .. WORDS)
    -- #t of this table is 2^55: insert and remove would shift that many
    local SPARSE = "local t = {}\nfor _, k in ipairs{1, 2, 4, 5, 8, 9} do t[k] = true end\n"
      .. "for k = 4, 55 do t[1 << k] = true end\n"
    fails_with(in_display(SPARSE .. "table.insert(t, 1, 0)"), "inline.lua:6: bad argument #2 to 'insert' (" .. WORDS)
    fails_with(in_display(SPARSE .. "table.remove(t, 1)"), "inline.lua:6: bad argument #2 to 'remove' (" .. WORDS)
    -- a proxy whose __index and __newindex are C functions: sort would run in C only
    fails_with(in_display("local p = setmetatable({}, {__index = rawlen, __newindex = rawequal, "
      .. "__len = function() return 2^31 - 2 end})\ntable.sort(p)"),
      "inline.lua:4: bad argument #1 to 'sort' (a table with __len: the sandbox sorts tables by their own length)")
    fails_with(in_display(SPARSE .. "table.sort(t, rawequal)"), "inline.lua:6: bad argument #1 to 'sort' (more than "
      .. "16777216 elements to sort at once (a loop in C that the time budget can't interrupt))")
    local I = scene.state("local a = {1, 2, 3}\ntable.insert(a, 4)\ntable.insert(a, 1, 0)\nemit('inserted', a)\n"
      .. "emit('removed', {table.remove(a, 1), table.remove(a)})\nemit('left', a)\n"
      .. "table.sort(a, function(x, y) return x > y end)\nemit('sorted', a)")
    assert.are.same({inserted = {0, 1, 2, 3, 4}, removed = {0, 4}, left = {1, 2, 3}, sorted = {3, 2, 1}}, I)
    local R = scene.state("emit('moved', table.move({1, 2, 3, 4, 5}, 2, 4, 1))\n"
      .. "emit('into', table.move(setmetatable({}, {__index = function(_, k) return k * 10 end}), 1, 3, 2, {}))")
    assert.are.same({moved = {2, 3, 4, 4, 5}, into = {[2] = 10, [3] = 20, [4] = 30}}, R)
  end)

  it("a module name ending in a dot is refused like the other malformed names", function()
    fails_with(in_display("require 'm.'"), "inline.lua:3: bad argument #1 to 'require' (a module name is letters, "
      .. "digits, '_' and '.', naming a .lua file beside the script)")
  end)

  it("a script read from a pipe is read whole (a pipe's size is 0)", function()
    local png = temp.path("out.png")
    local how, code, _, err = sh("LP_NUM_THREADS=0 bash -c " .. q(q(EXE) .. " render <(printf 'function display()\\n"
      .. "  glClearColor(1, 0, 0, 1)\\n  glClear(GL_COLOR_BUFFER_BIT)\\nend\\n') -o " .. q(png) .. " --size 4"))
    os.remove(png)
    assert.are.same({"exit", 0}, {how, code}, err)
  end)
end)

describe("GL state a failed scene leaves behind", function()
  local RED = "function display()\n  glClearColor(1, 0, 0, 1)\n  glClear(GL_COLOR_BUFFER_BIT)\nend\n"

  it("a kept context is usable after a scene failed inside glBegin or a list", function()
    for _, broken in ipairs({
      "function init()\n  glNewList(1, GL_COMPILE)\n  error('boom')\nend\nfunction display() end\n",
      "function display()\n  glNewList(1, GL_COMPILE)\n  glBegin(GL_TRIANGLES)\n  error('boom')\nend\n",
      "function init()\n  glBegin(GL_TRIANGLES)\n  error('boom')\nend\nfunction display() end\n",
    }) do
      assert.is_nil((scene.render(broken, {reuse_context = true})))
      local frame, err = scene.render(RED, {reuse_context = true})
      assert.is_nil(err)
      assert.are.same({255, 0, 0, 255}, {frame:pixel(8, 8)}, broken)
    end
  end)

  it("a kept context forgets the last scene's lists and gives the names a fresh one gives", function()
    local source = scene.with_emit("function display()\n  glNewList(100, GL_COMPILE)\n  glEndList()\n"
      .. "  emit('first', glGenLists(1))\n  glDeleteLists(1, 200)\n  emit('second', glGenLists(2))\nend\n")
    local fresh = scene.parse(select(3, scene.render(source)).output)
    assert.are.same({first = 101, second = 102}, fresh)
    for _ = 1, 2 do
      assert.are.same(fresh, scene.parse(select(3, scene.render(source, {reuse_context = true})).output))
    end
    local R = scene.state("emit('leaked', glIsList(100))", {render = {reuse_context = true}})
    assert.is_false(R.leaked)
  end)

  it("a call refused inside a glBegin that step mode skipped is not carried out by GL", function()
    for _, draws in ipairs({0, -1}) do
      local R = scene.state("glBegin(GL_POINTS)\nemit('refused', select(2, pcall(glPushMatrix)))\nglEnd()\n"
        .. "emit('depth', glGetIntegerv(GL_MODELVIEW_STACK_DEPTH))", {render = {draws = draws}})
      assert.are.same({refused = "inline.lua:3: glBegin without glEnd: this glBegin(GL_POINTS) is still open at line 4, "
        .. "where glPushMatrix found it (only glVertex, glColor, glNormal, glTexCoord and glMaterial go between glBegin and "
        .. "glEnd); add glEnd() after its last vertex, before the glPushMatrix", depth = 1}, R)
    end
  end)

  it("glPopAttrib's restored matrix mode is the one the bindings track", function()
    fails_with(in_display("glPushAttrib(GL_TRANSFORM_BIT)\nglMatrixMode(GL_PROJECTION)\nglPopAttrib()\nglPushMatrix()"),
      "inline.lua:6: glPushMatrix without glPopMatrix: the GL_MODELVIEW stack is 2 deep when display() returns; "
      .. "add glPopMatrix() after the draws this push was for")
  end)

  it("a colour mask that glPopAttrib turned back on is not reported as left off", function()
    local frame, err, extras = scene.render(in_display(
      "glPushAttrib(GL_COLOR_BUFFER_BIT)\nglColorMask(false, false, false, false)\nglPopAttrib()"))
    assert.is_nil(err)
    assert.are.same({}, extras.warnings)
  end)
end)

describe("display lists live outside the memory budget, so they are bounded", function()
  it("list names are 1..65536", function()
    fails_with(in_display("glNewList(65537, GL_COMPILE)"),
      "inline.lua:3: bad argument #1 to 'glNewList' (65537 is out of range [1, 65536])")
    fails_with(in_display("glGenLists(65537)"), "inline.lua:3: bad argument #1 to 'glGenLists' (65537 is out of range [1, 65536])")
    fails_with(in_display("glGenLists(65536)\nglGenLists(1)"),
      "inline.lua:4: glGenLists: no 1 consecutive list names are free in 1..65536, the names glsandbox allows; "
      .. "delete lists no longer needed with glDeleteLists")
  end)

  local FULL = "inline.lua:%d: display list %d is full: the scene's lists hold 4194304 calls and vertices, the most "
    .. "glsandbox keeps (GL stores them outside the script's memory budget). Compile geometry once, in init(), and "
    .. "free lists no longer called with glDeleteLists"

  -- Millions of vertices: the time budget is raised so a slow machine (or a
  -- sanitized build) meets the cap, which is what these check, first.
  local SLOW = {max_seconds = 120}

  it("the calls and vertices all lists hold stop at 4194304, at the line that passes it", function()
    fails_with(in_display("glNewList(1, GL_COMPILE)\nglutSolidSphere(1, 1024, 1024)\nglutSolidSphere(1, 1024, 1024)"),
      FULL:format(5, 1), SLOW)
    fails_with(in_display("glNewList(2, GL_COMPILE)\nglBegin(GL_POINTS)\nfor i = 1, 5000000 do glVertex2f(i, 0) end"),
      FULL:format(5, 2), SLOW)
  end)

  it("glDeleteLists gives the room back", function()
    local frame, err = scene.render(in_display("for i = 1, 8 do\n  glNewList(1, GL_COMPILE)\n"
      .. "  glutSolidSphere(1, 512, 512)\n  glEndList()\n  glDeleteLists(1, 1)\nend"), SLOW)
    assert.is_nil(err)
    fails_with(in_display("for i = 1, 8 do\n  glNewList(i, GL_COMPILE)\n  glutSolidSphere(1, 512, 512)\n  glEndList()\nend"),
      FULL:format(5, 8), SLOW)
  end)
end)

describe("the trusted host's own calls", function()
  it("gs.parallel ends its children when on_done raises", function()
    local t0 = gs.clock()
    local ok, err = pcall(gs.parallel, 3, 3, function(i)
      if i > 1 then gs.watch({}, {polling = true}):wait(20) end  -- blocks without a subprocess
      return "done"
    end, {on_done = function(i) error("stop at " .. i, 0) end})
    assert.are.same({false, "stop at 1"}, {ok, err})
    assert.is_true(gs.clock() - t0 < 10, "the parent waited for the sleeping children")
    -- none is left, running or as a zombie
    local pid = scene.read("/proc/self/stat"):match("^(%d+)")
    local p = io.popen("ps -o stat=,comm= --ppid " .. pid)
    local left = {}
    for line in p:lines() do
      if not line:match("ps$") and not line:match("sh$") then left[#left + 1] = line end
    end
    p:close()
    assert.are.same({}, left)
  end)

  it("camera{} and gluLookAt take directions beyond float and double squares", function()
    local R = scene.state("camera{eye = {0, 0, 1e200}, up = {0, 1e300, 0}}\nglLoadIdentity()\n"
      .. "gluLookAt(0, 0, 1e-300, 0, 0, 0, 0, 1e300, 0)\nemit('m', glGetFloatv(GL_MODELVIEW_MATRIX))")
    assert.are.same({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, R.m)
  end)
end)
