-- The lifecycle twins in a real window: each C program of tests/twins
-- linked with freeglut, and glsandbox's window running its Lua
-- translation, on a private Xvfb server, seen through ImageMagick's import.
-- One window is open at a time (without a window manager they would
-- overlap, and import reads what is on screen). Both draw through the same
-- llvmpipe in the same run, so their pictures must be identical; every
-- check polls until it holds or its deadline passes.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local ROOT = scene.ROOT
local BIN = ROOT .. "/build/glsandbox"
local DEADLINE = 15
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = true}
-- callbacks.c's red (0.1 * 255 = 25.5, a rounding boundary) comes out one
-- level lower in glsandbox's window than in freeglut's on the pixels of
-- llvmpipe's second row of 64-pixel tiles, and only there (measured: 480
-- pixels at 100x80, 204,25,25 against 204,26,26); headless the two are
-- identical. The compare allows that one level and nothing more.
local ONE_LEVEL = {threshold = 1, slack = 0, allowed = 0, ignore_alpha = true}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
local function sh(cmd) return os.execute(cmd) == true end
local function have(cmd) return sh("command -v " .. cmd .. " >/dev/null 2>&1") end
local function read(path) return scene.read(path) or "" end

local function poll(fn, timeout)
  local deadline = gs.clock() + (timeout or DEADLINE)
  while true do
    local r = table.pack(fn())
    if r[1] or gs.clock() > deadline then return table.unpack(r, 1, r.n) end
    sh("sleep 0.05")
  end
end

local tmp, display, xvfb_pid

local function start_xvfb()
  tmp = temp.dir()
  assert(sh(("Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp -noreset 3>%s 2>%s & echo $! >%s")
    :format(q(tmp .. "/display"), q(tmp .. "/xvfb.log"), q(tmp .. "/xvfb.pid"))))
  xvfb_pid = read(tmp .. "/xvfb.pid"):match("%d+")
  display = poll(function() return read(tmp .. "/display"):match("^(%d+)\n") end, 10)
  assert(display, "Xvfb did not start: " .. read(tmp .. "/xvfb.log"))
end

local function x(cmd) return "DISPLAY=:" .. display .. " " .. cmd end

-- Starts cmd in the background; returns its pid and the id of the window
-- whose title matches pattern.
local function open(name, cmd, pattern)
  local log = tmp .. "/" .. name .. ".log"
  assert(sh(x(("%s >%s 2>&1 & echo $! >%s"):format(cmd, q(log), q(tmp .. "/pid")))))
  local w = {pid = read(tmp .. "/pid"):match("%d+"), log = log}
  w.id = poll(function()
    local p = io.popen(x("xdotool search --name " .. q(pattern) .. " 2>/dev/null"))
    local id = p:read("l")
    p:close()
    return id
  end)
  assert(w.id, name .. ": the window did not open: " .. read(log))
  return w
end

local function close(w)
  if not (w and w.pid) then return end
  sh("kill " .. w.pid .. " 2>/dev/null")
  -- Gone before the next window opens where it was.
  poll(function() return not sh("kill -0 " .. w.pid .. " 2>/dev/null") end, 5)
end

local function screenshot(w)
  local file = tmp .. "/shot.png"
  os.remove(file)
  if not sh(x(("import -window %s png:%s 2>/dev/null"):format(w.id, q(file)))) then return nil end
  return gs.load_png(file)
end

local function same(a, b, how)
  return a and b and a.width == b.width and a.height == b.height and gs.compare(a, b, how or EXACT).mismatched == 0
end

-- The window's picture once it stops changing: the same over three looks
-- 0.2 s apart (the timers twin settles within 0.6 s).
local function settled(w)
  local last, streak = nil, 0
  return poll(function()
    local s = screenshot(w)
    if same(s, last) then streak = streak + 1 else streak = 0 end
    last = s
    sh("sleep 0.2")
    return streak >= 2 and s
  end)
end

-- Polls the window until it shows exactly `want`; returns the last look.
local function shows(w, want, how)
  local last
  local ok = poll(function()
    last = screenshot(w)
    return same(last, want, how)
  end)
  return ok, last
end

-- A key, or "menu": the right button held at (20, 20), released 30 pixels
-- lower, on the menu's second entry.
local function act(w, k)
  if k == "menu" then
    assert(sh(x(("xdotool mousemove --window %s 20 20 mousedown 3"):format(w.id))))
    sh("sleep 0.5")
    assert(sh(x("xdotool mousemove_relative 10 30")))
    sh("sleep 0.3")
    assert(sh(x("xdotool mouseup 3")))
  else
    assert(sh(x(("xdotool mousemove --window %s 10 10 key %s"):format(w.id, k))))
  end
end

local function differing(a, b, how)
  if not (a and b) then return "no screenshot" end
  if a.width ~= b.width or a.height ~= b.height then
    return ("sizes differ: %dx%d and %dx%d"):format(a.width, a.height, b.width, b.height)
  end
  local r = gs.compare(a, b, how or EXACT)
  return ("%d of %d pixels differ (max difference %d)"):format(r.mismatched, r.compared, r.max_diff)
end

local CASES = {
  {"identity", "never sets a matrix"},
  {"reshape_projection", "sets its projection in reshape"},
  {"stencil_reshape", "draws a stencil mask in reshape"},
  {"timers_idle", "animates with timers and idle"},
  {"callbacks", "registers its callbacks and answers its keys", keys = {"c", "c"}, compare = ONE_LEVEL},
}

describe("the lifecycle twins under Xvfb", function()
  if not have("Xvfb") then
    pending("Xvfb is not installed, so the window can't be tested here: sudo apt-get install xvfb xdotool imagemagick")
    return
  end

  lazy_setup(function()
    for _, tool in ipairs{"xdotool", "import"} do
      assert(have(tool), tool .. " is missing: sudo apt-get install xdotool imagemagick")
    end
    local log = temp.path("build.log")
    local built = sh(("cd %s && make -s -f tests/twins/Makefile >%s 2>&1"):format(q(ROOT), q(log)))
    local text = read(log)
    assert(built, "the twins did not build: " .. text)
    start_xvfb()
  end)
  lazy_teardown(function()
    if xvfb_pid then sh("kill " .. xvfb_pid .. " 2>/dev/null") end
  end)

  it("a drag turns the host camera on for a script without camera{}, and F3 gives its own view back", function()
    local dir = tmp .. "/drag"
    assert(sh("mkdir -p " .. q(dir)))
    local path = dir .. "/identity.lua"
    assert(sh(("cp %s %s"):format(q(ROOT .. "/tests/twins/identity.lua"), q(path))))
    local own = assert(gs.render(path))
    local w = open("drag", q(BIN) .. " run " .. q(path), "^glsandbox: identity[.]lua")
    local ok, last = shows(w, own)
    local moved
    if ok then
      assert(sh(x(("xdotool mousemove --window %s 40 40 mousedown 1 mousemove --window %s 70 50 mouseup 1")
        :format(w.id, w.id))))
      moved = poll(function()
        local s = screenshot(w)
        return s and not same(s, own) and s
      end)
      assert(sh(x(("xdotool mousemove --window %s 10 10 key F3"):format(w.id))))
      ok, last = shows(w, own)
    end
    close(w)
    assert.is_truthy(moved, "the drag did not move a camera")
    assert.is_true(ok, "F3 did not give the script's own view back: " .. differing(last, own))
  end)

  -- freeglut's own menu, driven by xdotool in callbacks.c, closes without
  -- calling back (and leaves its area unpainted) under Xvfb, so the menu is
  -- checked against the key that picks the same colour: 'c' once is green,
  -- the menu's second entry.
  it("callbacks.lua's menu is real in glsandbox's window: its second entry shows what callbacks.c shows after 'c'", function()
    local c = open("menu-c", q(ROOT .. "/build/twins/callbacks-window"), "^twin callbacks$")
    local first = settled(c)
    act(c, "c")
    local changed = poll(function() return not same(screenshot(c), first) end)
    local green = settled(c)
    close(c)
    assert.is_truthy(changed, "callbacks.c did not answer the key")
    local dir = tmp .. "/menu"
    assert(sh("mkdir -p " .. q(dir)))
    assert(sh(("cp %s %s"):format(q(ROOT .. "/tests/twins/callbacks.lua"), q(dir .. "/callbacks.lua"))))
    local lua = open("menu-lua", q(BIN) .. " run " .. q(dir .. "/callbacks.lua"), "^glsandbox: callbacks[.]lua")
    local ok, last = shows(lua, first, ONE_LEVEL)
    if ok then
      act(lua, "menu")
      ok, last = shows(lua, green, ONE_LEVEL)
    end
    close(lua)
    assert.is_true(ok, "the menu's second entry did not show green: " .. differing(last, green, ONE_LEVEL))
  end)

  for _, case in ipairs(CASES) do
    local name, what = case[1], case[2]
    local how = case.compare or EXACT
    local exactly = how == EXACT and "exactly" or "within one level"
    it(name .. ".lua " .. what .. " in glsandbox's window, " .. exactly .. " as " .. name .. ".c does under freeglut", function()
      -- The C program's pictures: as it starts, then after each key.
      local c = open(name .. "-c", q(ROOT .. "/build/twins/" .. name .. "-window"), "^twin " .. name .. "$")
      local want = {settled(c)}
      for i, k in ipairs(case.keys or {}) do
        act(c, k)
        local changed = poll(function() return not same(screenshot(c), want[i]) end)
        assert.is_truthy(changed, name .. ".c did not change after " .. k)
        want[i + 1] = settled(c)  -- not a look with the menu still open
      end
      close(c)
      assert.is_truthy(want[1], name .. ".c never settled")

      local dir = tmp .. "/" .. name
      assert(sh("mkdir -p " .. q(dir)))
      assert(sh(("cp %s %s"):format(q(ROOT .. "/tests/twins/" .. name .. ".lua"), q(dir .. "/" .. name .. ".lua"))))
      local lua = open(name .. "-lua", q(BIN) .. " run " .. q(dir .. "/" .. name .. ".lua"),
                       "^glsandbox: " .. name .. "[.]lua")
      local ok, last = shows(lua, want[1], how)
      local step = 1
      for i, k in ipairs(case.keys or {}) do
        if not ok then break end
        act(lua, k)
        step = i + 1
        ok, last = shows(lua, want[step], how)
      end
      local log = read(lua.log)
      close(lua)
      assert.is_true(ok, ("%s: the window never showed what the C program shows%s: %s\n%s"):format(name,
        step > 1 and (" after " .. case.keys[step - 1]) or "", differing(last, want[step], how), log))
      assert.is_falsy(log:find("warning"), log)
    end)
  end
end)
