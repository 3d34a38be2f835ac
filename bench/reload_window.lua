-- Hot-reload latency in the window: from a save being complete to the new
-- frame being shown by a real `glsandbox run` window on a private Xvfb
-- server, for each of the editors' save patterns in tests/helpers/saves.lua
-- (bench/reload.lua measures the same for watch). Goal: p95 <= 20 ms.
--
--   build/glsandbox exec bench/reload_window.lua [N] [--patterns a,b,...] [--polling]
--
-- N saves of each pattern (default 100). Each save changes the clear colour;
-- the window, run with --timing, prints for each reload the monotonic time
-- at which its frame was shown (after glFinish and the swap), which is the
-- clock this program reads as the save completes, so the latency needs no
-- polling of the screen. Beside it stand the window's own split: from the
-- change being seen to the frame (the save's check render, load, frame).
-- The unchanged pattern does not reload in the window and is not measured.

local gs = require "glsandbox"
local system = require "system"

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local saves = dofile(here .. "../tests/helpers/saves.lua")
-- Its folders go where the tests' do, and go when the run ends.
local temp = dofile(here .. "../tests/helpers/temp.lua")

local M = {}

M.GOAL_P95_MS = 20
M.WARMUP = 5
M.DELETE_PAUSE = 0.05
M.POLL = 0.0005

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local function shell(cmd)
  local p = assert(io.popen(cmd, "r"))
  local out = p:read("a")
  p:close()
  return (out:gsub("\n$", ""))
end

local ROOT = shell("cd " .. q(here .. "..") .. " && pwd")
package.path = ROOT .. "/tests/?.lua;" .. package.path
local xvfb = require "helpers.xvfb"
local SOLUTION = saves.read(ROOT .. "/examples/reflection/solution.lua")
local CLEAR_LINE = "glClearColor(1.0, 1.0, 1.0, 1.0)"
assert(SOLUTION:find(CLEAR_LINE, 1, true), "solution.lua no longer clears with " .. CLEAR_LINE)

local function scene(i)
  local k = i % 4096
  local c = {(k % 16) * 17, (k // 16 % 16) * 17, 255 - (k // 256) * 17}
  local at = SOLUTION:find(CLEAR_LINE, 1, true)
  return SOLUTION:sub(1, at - 1) .. ("glClearColor(%.4f, %.4f, %.4f, 1.0)"):format(c[1] / 255, c[2] / 255, c[3] / 255) ..
         SOLUTION:sub(at + #CLEAR_LINE)
end

local function summary(values)
  local s = {}
  for i, v in ipairs(values) do s[i] = v end
  table.sort(s)
  local function pct(p) return s[math.max(1, math.ceil(p * #s))] end
  return {n = #s, p50 = #s > 0 and pct(0.5) or nil, p95 = #s > 0 and pct(0.95) or nil, max = s[#s]}
end

-- The window's stderr as it grows: the "reload shown" lines, parsed.
local function open_log(path)
  local log = {path = path, rest = "", shown = {}}
  function log.update()
    if not log.f then log.f = io.open(log.path, "rb") end
    if not log.f then return end
    local more = log.f:read("a")
    if not more or more == "" then return end
    local text = log.rest .. more
    local complete = text:match("^(.*\n)") or ""
    log.rest = text:sub(#complete + 1)
    for line in complete:gmatch("([^\n]*)\n") do
      local seen, at = line:match("^glsandbox: reload shown ([%d.]+) ms after the change was seen .* shown at monotonic "
        .. "([%d.]+) s%)$")
      if seen then log.shown[#log.shown + 1] = {seen = tonumber(seen) / 1000, at = tonumber(at)} end
    end
  end
  function log.wait(count, timeout)
    local deadline = gs.clock() + (timeout or 10)
    repeat
      log.update()
      if #log.shown >= count then return log.shown[count] end
      system.sleep(M.POLL)
    until gs.clock() > deadline
    return nil
  end
  return log
end

local function measure(log, script, pattern, n, counter)
  local expect = saves.expected[pattern].reloads
  local r = {pattern = pattern, latency = {}, seen = {}, detect = {}, missed = 0, extra = 0}
  for _ = 1, n do
    counter.i = counter.i + 1
    local before = #log.shown
    local opts = {pause = M.DELETE_PAUSE}
    local text = scene(counter.i)
    if pattern == "truncated" then
      opts.cut = text:find("glClearColor(", 1, true) + #"glClearColor("
      opts.during = function() log.wait(before + 1) end
    end
    saves.save(pattern, script, text, opts)
    local done = gs.clock()
    local shown = log.wait(before + expect)
    if not shown then
      r.missed = r.missed + 1
      if r.missed >= 3 then break end
    else
      r.latency[#r.latency + 1] = shown.at - done
      r.seen[#r.seen + 1] = shown.seen
      -- The rest is the watcher's: the save noticed, waited out, looked at.
      r.detect[#r.detect + 1] = math.max(0, shown.at - done - shown.seen)
    end
    system.sleep(0.03)
    log.update()
    r.extra = r.extra + math.max(0, #log.shown - before - expect)
  end
  r.summary, r.seen_summary, r.detect_summary = summary(r.latency), summary(r.seen), summary(r.detect)
  return r
end

function M.run(opts)
  opts = opts or {}
  local n = opts.n or 100
  local dir = temp.dir()
  local results = {n = n, mode = opts.polling and "polling" or "inotify", patterns = {}}
  local xpid, wpid
  local ok, err = pcall(function()
    local display
    display, xpid = xvfb.start(dir, "1024x768x24")
    local script = dir .. "/lab.lua"
    saves.write(script, scene(0))
    local errlog = dir .. "/window.err"
    assert(os.execute(("DISPLAY=:%s %s run %s --timing %s >%s 2>%s & echo $! >%s"):format(display,
      q(ROOT .. "/build/glsandbox"), q(script), opts.polling and "--polling" or "", q(dir .. "/window.out"),
      q(errlog), q(dir .. "/window.pid"))))
    wpid = saves.read(dir .. "/window.pid"):match("%d+")
    local log = open_log(errlog)
    local deadline = gs.clock() + 20
    repeat
      log.update()
      system.sleep(0.05)
    until saves.read(errlog):find("glsandbox: showing", 1, true) or gs.clock() > deadline
    local counter = {i = 0}
    measure(log, script, "inplace", M.WARMUP, counter)
    for _, pattern in ipairs(opts.patterns or saves.patterns) do
      if saves.expected[pattern].reloads > 0 then
        results.patterns[#results.patterns + 1] = measure(log, script, pattern, n, counter)
      end
    end
  end)
  -- kill's complaints (a process already gone) go to the run's own folder.
  if wpid then os.execute("kill " .. wpid .. " 2>>" .. q(dir .. "/kill.err")) end
  if xpid then os.execute("kill " .. xpid .. " 2>>" .. q(dir .. "/kill.err")) end
  pcall(temp.remove_tree, dir)  -- what is left goes when the run ends
  if not ok then error(err, 0) end
  return results
end

local function fmt(s) return s and ("%6.1f"):format(s * 1000) or "     -" end

function M.print(results)
  io.write(("window reload latency: save complete -> new frame shown, %d saves per pattern, %s, 512x512, "
    .. "examples/reflection/solution.lua under Xvfb (goal p95 <= %d ms)\n"):format(results.n, results.mode, M.GOAL_P95_MS))
  io.write(("%-16s %5s %7s %7s %7s %-6s  %-18s %-15s %5s %6s\n"):format("pattern", "n", "p50 ms", "p95 ms", "max ms",
    "goal", "seen->shown p50/95", "watcher p50/95", "extra", "missed"))
  for _, r in ipairs(results.patterns) do
    local s, a, d = r.summary, r.seen_summary, r.detect_summary
    local goal = not s.p95 and "?" or s.p95 * 1000 <= M.GOAL_P95_MS and "met" or "MISSED"
    io.write(("%-16s %5d %7s %7s %7s %-6s  %-18s %-15s %5d %6d\n"):format(r.pattern, s.n, fmt(s.p50), fmt(s.p95),
      fmt(s.max), goal, fmt(a.p50) .. "/" .. fmt(a.p95), fmt(d.p50) .. "/" .. fmt(d.p95), r.extra, r.missed))
  end
  io.write("watcher: the latency less the window's own 'seen' figure: the save noticed, waited out and looked at\n")
  io.write("truncated: from the write's completion (after the half-file's error) to the good frame\n")
end

local function main(argv)
  local opts = {}
  local i = 1
  while i <= #argv do
    local a = argv[i]
    if a == "--patterns" then
      i = i + 1
      local list, why = saves.pattern_list(argv[i])
      if not list then
        io.stderr:write("bench/reload_window.lua: ", why, "\n")
        return 2
      end
      opts.patterns = list
    elseif a == "--polling" then
      opts.polling = true
    elseif math.tointeger(tonumber(a)) and tonumber(a) >= 1 then
      opts.n = math.tointeger(tonumber(a))
    else
      io.stderr:write("usage: glsandbox exec bench/reload_window.lua [N] [--patterns a,b] [--polling]\n")
      return 2
    end
    i = i + 1
  end
  M.print(M.run(opts))
  return 0
end

if arg and arg[0] and arg[0]:match("reload_window%.lua$") then
  return main({...})
end
return M
