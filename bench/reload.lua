-- Hot-reload latency: from a save being complete to the new frame's PNG
-- being written, through a real `glsandbox watch` process, for each of the
-- editors' save patterns in tests/helpers/saves.lua, with inotify and with
-- the polling fallback. The goal is p95 <= 20 ms for every pattern (the window: bench/reload_window.lua).
--
--   build/glsandbox exec bench/reload.lua [N] [--patterns a,b,...] [--modes inotify,polling] [--size WxH]
--                                          [--renderers process,in-process] [--baseline OTHER/build/glsandbox]
--
-- N saves of each pattern (default 100). Each save changes the clear colour
-- and is timed from the moment the save is complete (the last write or
-- rename returned) to the moment the watch's log shows the reload, which it
-- prints after the PNG is renamed into place. Beside each latency stand its
-- accuracy figures: the log is read every POLL seconds (the resolution),
-- the PNG is read back after every reload and must show the saved colour
-- (right frames), and no save may reload more or less often than the
-- pattern should (extra / missed). The watch's own figure, from the file's
-- mtime, is printed too: it includes the time the save itself took.
--
-- Each mode runs with both renderers, side by side in one run: "process",
-- the default, where watch renders in a renderer process of its own (a
-- crash inside Mesa can't end it), and "in-process" (watch --in-process),
-- what it did before: the difference is the cost of the isolation.
--
-- --baseline runs another build's watch beside this one's, each save going
-- to one and then the other in turn, so both see the same machine (the
-- machine is shared: a run before and a run after would measure the load
-- as much as the change). Each row then shows the baseline's p50/p95 and
-- this build's over the baseline's (the ratio of the medians, and of the
-- p95s). Last, what each mode's idle watch costs: the CPU it used over a few
-- seconds with nothing saved, as a share of one core.
--
-- From another Lua program: local reload = dofile("bench/reload.lua")
--   local results = reload.run{n = 20, modes = {"inotify"}}; reload.print(results)

local gs = require "glsandbox"
local system = require "system"

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local saves = dofile(here .. "../tests/helpers/saves.lua")
-- Its folders go where the tests' do, and go when the run ends.
local temp = dofile(here .. "../tests/helpers/temp.lua")
local W = dofile(here .. "../tests/helpers/watch_process.lua")

local M = {}

M.POLL = 0.0005             -- seconds between reads of the log
M.GOAL_P95_MS = 20
M.DELETE_PAUSE = 0.05       -- delete_recreate: seconds without the file
M.WARMUP = 5                -- saves before the measured ones
M.PATTERNS = saves.patterns
M.MODES = {"inotify", "polling"}
M.RENDERERS = {"process", "in-process"}

local function shell(cmd)
  local p = assert(io.popen(cmd, "r"))
  local out = p:read("a")
  p:close()
  return (out:gsub("\n$", ""))
end

local ROOT = shell("cd " .. W.quote(here .. "..") .. " && pwd")
local SOLUTION = saves.read(ROOT .. "/examples/reflection/solution.lua")
local CLEAR_LINE = "glClearColor(1.0, 1.0, 1.0, 1.0)"
assert(SOLUTION:find(CLEAR_LINE, 1, true), "solution.lua no longer clears with " .. CLEAR_LINE)

-- Save i gets its own clear colour: 8-bit exact steps, never repeating
-- within 4096 saves, so every save is a change and its frame is checkable.
local function colour(i)
  local k = i % 4096
  return {(k % 16) * 17, (k // 16 % 16) * 17, 255 - (k // 256) * 17}
end

local function scene(c)
  local at = SOLUTION:find(CLEAR_LINE, 1, true)
  return SOLUTION:sub(1, at - 1) .. ("glClearColor(%.4f, %.4f, %.4f, 1.0)"):format(c[1] / 255, c[2] / 255, c[3] / 255) ..
         SOLUTION:sub(at + #CLEAR_LINE)
end

local function percentile(sorted, p)
  if #sorted == 0 then return nil end
  return sorted[math.max(1, math.ceil(p * #sorted))]
end

local function summary(values)
  local s = {}
  for i, v in ipairs(values) do s[i] = v end
  table.sort(s)
  return {n = #s, p50 = percentile(s, 0.5), p95 = percentile(s, 0.95), max = s[#s]}
end

-- The log read as it grows, with a count of reload and unchanged lines.
local Log = {}
Log.__index = Log

local function open_log(path)
  return setmetatable({path = path, text = "", reloads = 0, unchanged = 0, last_reload = nil}, Log)
end

function Log:update()
  if not self.f then self.f = io.open(self.path, "rb") end
  if not self.f then return end
  local more = self.f:read("a")
  if not more or more == "" then return end
  local text = self.text .. more
  local complete = text:match("^(.*\n)") or ""
  self.text = text:sub(#complete + 1)
  for line in complete:gmatch("([^\n]*)\n") do
    if line:match("^reload %d+:") then
      self.reloads = self.reloads + 1
      self.last_reload = line
    elseif line:match("^unchanged: ") then
      self.unchanged = self.unchanged + 1
    end
  end
end

function Log:wait(pred, timeout)
  local deadline = gs.clock() + (timeout or 10)
  while true do
    self:update()
    if pred(self) then return gs.clock() end
    if gs.clock() > deadline then return nil end
    system.sleep(M.POLL)
  end
end

local function corner_matches(png, want)
  local ok, frame = pcall(gs.load_png, png)
  if not ok or not frame then return false end
  local r, g, b = frame:pixel(0, frame.height - 1)
  return math.abs(r - want[1]) <= 3 and math.abs(g - want[2]) <= 3 and math.abs(b - want[3]) <= 3
end

-- One save of pattern through the running watch of ctx (its log, script
-- and PNG), added to r, the pattern's results for that watch.
local function measure_one(ctx, pattern, r, counter)
  local log, png = ctx.log, ctx.png
  local expect = saves.expected[pattern]
  counter.i = counter.i + 1
  local want = colour(counter.i)
  local text = scene(want)
  local before = log.reloads
  local before_unchanged = log.unchanged
  local opts = {pause = M.DELETE_PAUSE}
  if pattern == "truncated" then
    -- Cut inside the clear-colour call; complete the write once the watch
    -- has reported the half-file.
    opts.cut = text:find("glClearColor(", 1, true) + #"glClearColor("
    opts.during = function() log:wait(function(l) return l.reloads > before end) end
  end
  saves.save(pattern, ctx.script, text, opts)
  local done = gs.clock()
  r.saves = r.saves + 1
  if expect.reloads == 0 then
    -- No frame to wait for: the watch says it saw a save of the same text.
    local seen = log:wait(function(l) return l.unchanged > before_unchanged end)
    if seen then r.latency[#r.latency + 1] = seen - done else r.missed = r.missed + 1 end
  else
    local seen = log:wait(function(l) return l.reloads >= before + expect.reloads end)
    if not seen then
      r.missed = r.missed + 1
    else
      r.latency[#r.latency + 1] = seen - done
      local a, b = log.last_reload:match("written ([%d.]+) ms after the change was seen, ([%d.]+) ms after the save")
      if a then
        -- The rest of the latency is the watcher's: the save seen, waited out, looked at.
        r.detect[#r.detect + 1] = math.max(0, seen - done - tonumber(a) / 1000)
        r.reported_seen[#r.reported_seen + 1] = tonumber(a) / 1000
        r.reported_save[#r.reported_save + 1] = tonumber(b) / 1000
      end
      if corner_matches(png, want) then r.right = r.right + 1 end
    end
  end
  -- A reload the pattern should not have caused shows before the next
  -- save's: give it the watch's quiet time to appear.
  system.sleep(0.02)
  log:update()
  r.extra = r.extra + math.max(0, log.reloads - before - expect.reloads)
end

-- One pattern, n saves, through each running watch in turn (ctxs: this
-- build's and the baseline's): a result per watch.
local function measure(ctxs, pattern, n, counter)
  local rs = {}
  for k in ipairs(ctxs) do
    rs[k] = {pattern = pattern, latency = {}, detect = {}, reported_seen = {}, reported_save = {}, right = 0, extra = 0, missed = 0,
             saves = 0}
  end
  for i = 1, n do
    -- A, B, then B, A: a save that follows another's is not always the same
    -- build's (the file system is still busy with the one before).
    for j = 1, #ctxs do
      local k = i % 2 == 1 and j or #ctxs + 1 - j
      if rs[k].missed < 3 then measure_one(ctxs[k], pattern, rs[k], counter) end
    end
  end
  for _, r in ipairs(rs) do
    r.summary = summary(r.latency)
    r.reported_seen_summary = summary(r.reported_seen)
    r.reported_save_summary = summary(r.reported_save)
    r.detect_summary = summary(r.detect)
  end
  return rs
end

-- The CPU time (user + system, seconds) a process and its children still
-- running have used, from /proc.
local function cpu_seconds(pid)
  local total = 0
  local function add(p)
    local stat = W.read(("/proc/%d/stat"):format(p))
    if not stat then return end
    local fields = {}
    for f in stat:match("%) (.*)$"):gmatch("%S+") do fields[#fields + 1] = f end
    -- After the command: state is field 3, utime 14 and stime 15 of the whole line.
    total = total + (tonumber(fields[12]) + tonumber(fields[13])) / M.CLK_TCK
    for child in (W.read(("/proc/%d/task/%d/children"):format(p, p)) or ""):gmatch("%d+") do add(tonumber(child)) end
  end
  add(pid)
  return total
end

M.CLK_TCK = tonumber(shell("getconf CLK_TCK")) or 100
M.IDLE_SECONDS = 5

-- opts: n (saves per pattern), patterns, modes, renderers, size ("WxH";
-- default the lab's own 512x512), baseline (another build's glsandbox).
-- Returns {modes = {per mode and renderer: {pattern results...}}} in order,
-- with .baseline beside each pattern's result when there is one.
function M.run(opts)
  opts = opts or {}
  local n = opts.n or 100
  local dir = temp.dir()
  local results = {n = n, size = opts.size or "512x512", modes = {}, baseline = opts.baseline, idle = {}}
  local builds = {{name = "this", exe = ROOT .. "/build/glsandbox"}}
  if opts.baseline then builds[2] = {name = "baseline", exe = opts.baseline} end
  local ok, err = pcall(function()
    for _, mode in ipairs(opts.modes or M.MODES) do
     for _, renderer in ipairs(opts.renderers or M.RENDERERS) do
      local ctxs = {}
      local fine, why = pcall(function()
        for k, build in ipairs(builds) do
          local name = mode .. "-" .. renderer .. "-" .. build.name
          local ctx = {script = dir .. "/lab-" .. name .. ".lua", png = dir .. "/lab-" .. name .. ".png"}
          saves.write(ctx.script, scene(colour(0)))
          local args = {"--size", results.size, "--quiet", "--exit-after", "3600"}
          if mode == "polling" then args[#args + 1] = "--polling" end
          if renderer == "in-process" then args[#args + 1] = "--in-process" end
          ctx.w = W.start{exe = build.exe, script = ctx.script, output = ctx.png, dir = dir, args = args,
                          name = "watch-" .. name}
          ctxs[k] = ctx
          ctx.w:wait_ready()
          ctx.log = open_log(ctx.w.log_path)
          ctx.log:update()
        end
        local counter = {i = 0}
        -- Warm-up, not counted: the first frames after start compile
        -- llvmpipe's shaders for the scene's state.
        measure(ctxs, "inplace", M.WARMUP, counter)
        -- What the idle watch costs: nothing saved for a few seconds.
        if renderer == "process" then
          local idle = {mode = mode}
          local t0 = gs.clock()
          local before = {}
          for k, ctx in ipairs(ctxs) do before[k] = cpu_seconds(ctx.w.pid) end
          system.sleep(opts.idle_seconds or M.IDLE_SECONDS)
          local wall = gs.clock() - t0
          for k, ctx in ipairs(ctxs) do idle[builds[k].name] = (cpu_seconds(ctx.w.pid) - before[k]) / wall end
          results.idle[#results.idle + 1] = idle
        end
        local per = {mode = mode, renderer = renderer}
        for _, pattern in ipairs(opts.patterns or M.PATTERNS) do
          local rs = measure(ctxs, pattern, n, counter)
          rs[1].baseline = rs[2]
          per[#per + 1] = rs[1]
        end
        results.modes[#results.modes + 1] = per
      end)
      for _, ctx in ipairs(ctxs) do ctx.w:stop() end
      if not fine then error(why, 0) end
     end
    end
  end)
  pcall(temp.remove_tree, dir)  -- what is left goes when the run ends
  if not ok then error(err, 0) end
  return results
end

-- What the renderer process costs per reload, without the watcher and the
-- file system: the lab rendered and its PNG written n times through
-- glsandbox.renderer (watch's own code), in a renderer process and in this
-- process, alternately, so both see the same machine. The renderer process
-- is started (forked) before this process makes a GL context of its own:
-- fork after one hangs (core/isolate.h).
function M.isolation_cost(opts)
  opts = opts or {}
  local n = opts.n or 100
  local renderer = require "glsandbox.renderer"
  local dir = temp.dir()
  local script = dir .. "/lab.lua"
  saves.write(script, SOLUTION)
  local size = opts.size or 512
  local function make(isolated, png)
    return renderer.new(script, {size = size, reuse_context = true}, {isolated = isolated, outputs = function(frame)
      frame:save(png)
      return {}
    end})
  end
  local remote, here_ = make(true, dir .. "/remote.png"), make(false, dir .. "/here.png")
  local times = {process = {}, ["in-process"] = {}}
  local ok, err = pcall(function()
    for _ = 1, M.WARMUP do local r = remote:render(); assert(not r.err, r.err and r.err.message) end
    for _ = 1, M.WARMUP do local r = here_:render(); assert(not r.err, r.err and r.err.message) end
    for _ = 1, n do
      local t0 = gs.clock()
      local a = remote:render()
      local t1 = gs.clock()
      local b = here_:render()
      local t2 = gs.clock()
      assert(not a.err and not b.err, "the lab failed to render")
      times.process[#times.process + 1] = t1 - t0
      times["in-process"][#times["in-process"] + 1] = t2 - t1
    end
  end)
  remote:close()
  pcall(temp.remove_tree, dir)  -- what is left goes when the run ends
  if not ok then error(err, 0) end
  local r = {n = n, size = size, process = summary(times.process), ["in-process"] = summary(times["in-process"])}
  r.added_p50 = r.process.p50 - r["in-process"].p50
  return r
end

local function fmt(s)
  return s and ("%6.1f"):format(s * 1000) or "     -"
end

local function ratio(a, b)
  return a and b and b > 0 and ("%5.2f"):format(a / b) or "    -"
end

function M.print(results)
  io.write(("reload latency: save complete -> new PNG written, %d saves per pattern, %s, examples/reflection/solution.lua\n")
    :format(results.n, results.size))
  io.write(("(log read every %.1f ms: latencies are +-%.1f ms; 'right' = PNG shows the saved colour; goal p95 <= %d ms)\n")
    :format(M.POLL * 1000, M.POLL * 1000, M.GOAL_P95_MS))
  if results.baseline then
    io.write(("baseline: %s, its saves alternating with this build's; x base = this build's p50 and p95 over the "
              .. "baseline's\n"):format(results.baseline))
  end
  io.write(("%-8s %-10s %-16s %5s %7s %7s %7s %-6s %-17s %-17s %6s %5s %6s"):format("mode", "renderer", "pattern", "n",
    "p50 ms", "p95 ms", "max ms", "goal", "watch:seen p50/95", "watch:mtime p50/95", "right", "extra", "missed"))
  io.write(("  %-13s"):format("watcher p50/95"))
  io.write(results.baseline and ("  %-13s %-13s %-11s\n"):format("base p50/p95", "base watcher", "x base p50/p95") or "\n")
  for _, per in ipairs(results.modes) do
    for _, r in ipairs(per) do
      local s, a, b = r.summary, r.reported_seen_summary, r.reported_save_summary
      local unchanged = saves.expected[r.pattern].reloads == 0
      local goal = unchanged and "-" or not s.p95 and "?" or s.p95 * 1000 <= M.GOAL_P95_MS and "met" or "MISSED"
      io.write(("%-8s %-10s %-16s %5d %7s %7s %7s %-6s %-17s %-17s %6s %5d %6d"):format(per.mode, per.renderer, r.pattern,
        s.n, fmt(s.p50), fmt(s.p95), fmt(s.max), goal,
        unchanged and "(no reload)" or (fmt(a.p50) .. "/" .. fmt(a.p95)),
        unchanged and "" or (fmt(b.p50) .. "/" .. fmt(b.p95)),
        unchanged and "-" or (r.right .. "/" .. s.n), r.extra, r.missed))
      local d = r.detect_summary
      io.write(("  %s"):format(unchanged and "             " or (fmt(d.p50) .. "/" .. fmt(d.p95))))
      local base = r.baseline
      if base then
        local bs, bd = base.summary, base.detect_summary
        io.write(("  %s/%s %s  %s/%s  (base n %d, extra %d, missed %d)\n"):format(fmt(bs.p50), fmt(bs.p95),
          unchanged and "             " or (fmt(bd.p50) .. "/" .. fmt(bd.p95)), ratio(s.p50, bs.p50),
          ratio(s.p95, bs.p95), bs.n, base.extra, base.missed))
      else
        io.write("\n")
      end
    end
  end
  for _, idle in ipairs(results.idle or {}) do
    io.write(("idle watch (%s, nothing saved for %g s): %.2f %% of a core%s\n"):format(idle.mode, M.IDLE_SECONDS,
      idle.this * 100, idle.baseline and (", baseline %.2f %%"):format(idle.baseline * 100) or ""))
  end
  io.write("renderer: process = watch's default, each save rendered in a renderer process of its own; in-process = --in-process\n")
  io.write("watcher: the latency less the watch's own 'seen' figure: the save noticed, waited out and looked at\n")
  io.write("unchanged: time to the watch's 'unchanged' line; the save must not reload (extra = 0)\n")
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
        io.stderr:write("bench/reload.lua: ", why, "\n")
        return 2
      end
      opts.patterns = list
    elseif a == "--modes" then
      i = i + 1
      opts.modes = {}
      for m in (argv[i] or ""):gmatch("[^,]+") do opts.modes[#opts.modes + 1] = m end
    elseif a == "--renderers" then
      i = i + 1
      opts.renderers = {}
      for m in (argv[i] or ""):gmatch("[^,]+") do
        if m ~= "process" and m ~= "in-process" then
          io.stderr:write("bench/reload.lua: the renderers are process and in-process, not '", m, "'\n")
          return 2
        end
        opts.renderers[#opts.renderers + 1] = m
      end
    elseif a == "--size" then
      i = i + 1
      opts.size = argv[i]
    elseif a == "--baseline" then
      i = i + 1
      opts.baseline = argv[i]
      if not opts.baseline or not io.open(opts.baseline, "r") then
        io.stderr:write("bench/reload.lua: --baseline needs another build's glsandbox, not '", tostring(opts.baseline), "'\n")
        return 2
      end
    elseif math.tointeger(tonumber(a)) and tonumber(a) >= 1 then
      opts.n = math.tointeger(tonumber(a))
    else
      io.stderr:write("usage: glsandbox exec bench/reload.lua [N] [--patterns a,b] [--modes inotify,polling] [--size WxH] [--renderers process,in-process] [--baseline EXE]\n")
      return 2
    end
    i = i + 1
  end
  M.print(M.run(opts))
  local c = M.isolation_cost{n = opts.n}
  io.write(("isolation cost, the lab rendered and written %d times at %dx%d, alternately: renderer process p50 %.1f / "
            .. "p95 %.1f ms, in-process p50 %.1f / p95 %.1f ms: %+.1f ms a reload at the median\n"):format(c.n, c.size,
            c.size, c.process.p50 * 1000, c.process.p95 * 1000, c["in-process"].p50 * 1000, c["in-process"].p95 * 1000,
            c.added_p50 * 1000))
  return 0
end

-- Run as a program (glsandbox exec bench/reload.lua), or loaded for M.
if arg and arg[0] and arg[0]:match("reload%.lua$") then
  return main({...})
end
return M
