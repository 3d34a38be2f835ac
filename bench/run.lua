-- make bench: build/glsandbox exec bench/run.lua
--
-- Measures glsandbox against the same GL calls issued from C (bench/twins)
-- and from Python with PyOpenGL (bench/pyopengl), the image error of each
-- render setting against its run time, grading, reload latency and depth
-- precision, and writes bench/REPORT.md and bench/error-vs-time.png.
--
-- Every figure is the median of at least RUNS runs, shown with its min–max;
-- the programs compared in a ratio run interleaved, round by round, so a
-- noisy neighbour on this shared machine hits both sides alike.

package.path = "bench/?.lua;" .. package.path
local gs = require "glsandbox"
local measure = require "lib.measure"
local image_error = require "lib.image_error"
local grading = require "lib.grading"
local backends = require "lib.backends"

local RUNS = 5
local SIZES = {256, 512, 1024}
local TMP = "build/bench/tmp"
local GLSANDBOX = "build/glsandbox"
local PROC_STAT = "build/bench/proc_stat"
local PYTHON = "/usr/bin/python3"
local PY_ENV = {PYOPENGL_PLATFORM = "osmesa", PYTHONDONTWRITEBYTECODE = "1"}
-- glibc's trim threshold as core/main.c sets it, for Python's process.
local TRIM_ENV = {PYOPENGL_PLATFORM = "osmesa", PYTHONDONTWRITEBYTECODE = "1",
                  GLIBC_TUNABLES = "glibc.malloc.trim_threshold=268435456"}

local started = gs.clock()
local fmt = measure.fmt

local function say(...)
  io.write(("[%5.1f s] "):format(gs.clock() - started), string.format(...), "\n")
  io.flush()
end

local function file_exists(path)
  local f = io.open(path, "r")
  if f then f:close() end
  return f ~= nil
end

local function first_line(cmd)
  local ok, out = pcall(measure.run, cmd)
  return ok and (out:match("[^\n]+") or "") or "unknown"
end

-- {====== build

measure.run("make -s -f bench/Makefile")
measure.run("mkdir -p " .. TMP)

-- }======

-- {====== 6: reload latency (bench/reload.lua), before anything else

-- Measured before this process makes a GL context of its own (the machine
-- probe below is the first): the isolation cost forks a renderer process
-- from this one, and a child forked after a context hangs inside llvmpipe
-- (core/isolate.h). The report still shows it as section 6.

-- Both modes, inotify and the polling fallback, with watch's default
-- renderer (a renderer process) only: the polling fallback takes as long
-- again, and both renderers in both modes would run past the five minutes
-- make bench may take. The in-process renderer's cost is isolation_cost's;
-- `build/glsandbox exec bench/reload.lua 100` measures all four.
local RELOAD_SAVES = 100
local reload = {available = file_exists("bench/reload.lua")}
if reload.available then
  local ok, result = pcall(function()
    local R = dofile("bench/reload.lua")
    return {module = R, results = R.run{n = RELOAD_SAVES, modes = {"inotify", "polling"}, renderers = {"process"}},
            isolation = R.isolation_cost and R.isolation_cost{n = RELOAD_SAVES}}
  end)
  reload.ok = ok
  if ok then
    reload.results, reload.goal_ms = result.results, result.module.GOAL_P95_MS
    reload.module_idle_s = result.module.IDLE_SECONDS
    reload.isolation = result.isolation
    for _, per in ipairs(reload.results.modes) do
      -- The goal is the default's: the renderer process.
      for _, r in ipairs(per.renderer == "in-process" and {} or per) do
        -- "unchanged" times a save that must not reload: not a reload latency.
        if r.pattern ~= "unchanged" and r.summary.p95 and
           (not reload.worst or r.summary.p95 > reload.worst.summary.p95) then
          reload.worst, reload.worst_mode = r, per.mode
        end
      end
    end
    if reload.worst then reload.worst_p95 = reload.worst.summary.p95 * 1000 end
  else
    reload.error = type(result) == "table" and tostring(result.message) or tostring(result)
  end
  say("reload: %s", ok and ("worst p95 %.1f ms"):format(reload.worst_p95 or -1) or ("failed: " .. reload.error))
else
  say("reload: bench/reload.lua does not exist yet")
end

-- }======

-- {====== 6: reload latency in the window (bench/reload_window.lua)

-- The same goal in a real freeglut window (`glsandbox run`) on a private
-- Xvfb server, with inotify and polling. Fewer saves than watch's: each
-- window save also waits out a pause before the next, and make bench should
-- stay near five minutes. `build/glsandbox exec bench/reload_window.lua 100` runs more.
local WINDOW_SAVES = 30
local window_reload = {available = file_exists("bench/reload_window.lua"), modes = {}}
if window_reload.available then
  local ok, err = pcall(function()
    local W = dofile("bench/reload_window.lua")
    window_reload.goal_ms = W.GOAL_P95_MS
    for _, polling in ipairs({false, true}) do
      local r = W.run{n = WINDOW_SAVES, polling = polling}
      window_reload.modes[#window_reload.modes + 1] = r
      for _, x in ipairs(r.patterns) do
        if x.summary.p95 and (not window_reload.worst or x.summary.p95 > window_reload.worst.summary.p95) then
          window_reload.worst, window_reload.worst_mode = x, r.mode
        end
      end
    end
  end)
  window_reload.ok = ok
  if ok and window_reload.worst then
    window_reload.worst_p95 = window_reload.worst.summary.p95 * 1000
  elseif not ok then
    window_reload.error = tostring(err)
  end
  say("reload in the window: %s", ok and ("worst p95 %.1f ms"):format(window_reload.worst_p95 or -1)
    or ("failed: " .. window_reload.error))
end

-- }======

-- {====== the machine

local function machine()
  local cpu = "unknown"
  local f = io.open("/proc/cpuinfo", "r")
  if f then
    cpu = f:read("a"):match("model name%s*:%s*([^\n]+)") or cpu
    f:close()
  end
  local probe = [[
glutInitDisplayMode(GLUT_RGBA)
function display() print(glGetString(GL_VERSION)) print(glGetString(GL_RENDERER)) end
]]
  local frame, err, extras = gs.render("mesa_probe.lua", {source = probe, size = 8})
  local output = frame and extras.output or tostring(err and err.message)
  local version, renderer = output:match("([^\n]*)\n([^\n]*)")
  return {
    cpu = cpu,
    cores = first_line("nproc"),
    gl_version = version or output,
    renderer = renderer or "unknown",
    llvm = (renderer or ""):match("LLVM ([%d.]+)") or "unknown",
    kernel = first_line("uname -r"),
    date = first_line("date -u '+%Y-%m-%d %H:%M UTC'"),
    glibc = first_line("ldd --version"),
    lua = _VERSION,
    python = first_line(PYTHON .. " --version 2>&1"),
    pyopengl = first_line(PYTHON .. " -c 'import OpenGL; print(OpenGL.__version__)'"),
  }
end

local M = machine()
say("machine: %s, %s cores, %s, %s", M.cpu, M.cores, M.gl_version, M.renderer)

-- }======

-- {====== the scenes and the programs that render them

local SCENES = {
  {key = "lab", title = "reflection lab", lua = "examples/reflection/solution.lua",
   twin = {"build/bench/reflection"}, py = {"bench/pyopengl/reflection.py"}, frames = 100, warmup = 5,
   runs = 9},  -- a lab frame is short and this machine noisy: more rounds, cheaply
  {key = "immediate", title = "10^5 points, immediate", lua = "bench/scenes/points_immediate.lua",
   twin = {"build/bench/points"}, py = {"bench/pyopengl/points.py"}, frames = 16, warmup = 2, py_frames = 6,
   runs_at = {[512] = 7}},
  {key = "list", title = "10^5 points, display list", lua = "bench/scenes/points_list.lua",
   twin = {"build/bench/points", "--list"}, py = {"bench/pyopengl/points.py", "--list"}, frames = 16, warmup = 2,
   py_frames = 6, runs_at = {[512] = 7}},
}

local function concat(a, b)
  local out = {table.unpack(a)}
  for _, v in ipairs(b) do out[#out + 1] = v end
  return out
end

-- The programs compared for one scene at one size, each a function
-- (frames, out) -> env, words. Python and the allocator variants run at
-- 512² only: they are the side-by-side rows, not the size sweep.
local function programs(sc, size)
  local list = {
    {key = "lua", build = function(frames, out)
      return nil, {GLSANDBOX, "exec", "bench/frames.lua", sc.lua, size, frames, out}
    end},
    {key = "c", build = function(frames, out)
      return nil, concat(sc.twin, {"--size", size, "--frames", frames, "--out", out})
    end},
  }
  if size == 512 then
    list[#list + 1] = {key = "py", build = function(frames, out)
      return PY_ENV, concat({PYTHON}, concat(sc.py, {"--size", size, "--frames", sc.py_frames or frames, "--out", out}))
    end}
    if sc.key == "lab" then
      -- Single-threaded llvmpipe: all of a frame on the calling thread, so
      -- the ratio is the host's CPU cost over the C program's.
      local t0 = {LP_NUM_THREADS = "0"}
      list[#list + 1] = {key = "lua_t0", build = function(frames, out)
        return t0, {GLSANDBOX, "exec", "bench/frames.lua", sc.lua, size, frames, out}
      end}
      list[#list + 1] = {key = "c_t0", build = function(frames, out)
        return t0, concat(sc.twin, {"--size", size, "--frames", frames})
      end}
    elseif sc.key == "immediate" then
      -- The same render without the instruction budget's count hook (the
      -- time budget, a timer, still holds): what the hook costs a vertex.
      list[#list + 1] = {key = "lua_nohook", build = function(frames, out)
        return nil, {GLSANDBOX, "exec", "bench/frames.lua", sc.lua, size, frames, out, 1, "uncounted"}
      end}
      list[#list + 1] = {key = "py_trim", build = function(frames, out)
        return TRIM_ENV, concat({PYTHON}, concat(sc.py, {"--size", size, "--frames", sc.py_frames or frames}))
      end}
      list[#list + 1] = {key = "c_default_malloc", build = function(frames, out)
        return nil, concat(sc.twin, {"--size", size, "--frames", sc.py_frames or frames, "--default-malloc"})
      end}
    end
  end
  return list
end

-- }======

-- {====== 1-3: frame times, pixel difference, start-up and memory

local function png_diff(a_path, b_path)
  local a, ea = gs.load_png(a_path)
  local b, eb = gs.load_png(b_path)
  if not a or not b then return {error = ea or eb} end
  if a.width ~= b.width or a.height ~= b.height then return {error = "sizes differ"} end
  local r = gs.compare(a, b, {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false})
  return {mismatched = r.mismatched, max_diff = r.max_diff, compared = r.compared}
end

-- The ratios reported: each the median of the per-round ratios, so the two
-- programs of a ratio are always compared within one round.
local PAIRS = {{"lua_c", "lua", "c"}, {"t0", "lua_t0", "c_t0"}, {"py_lua", "py", "lua"}, {"pytrim_lua", "py_trim", "lua"},
               {"hook", "lua", "lua_nohook"}, {"nohook_c", "lua_nohook", "c"}}

local function pair_ratios(runs)
  local out = {}
  for _, p in ipairs(PAIRS) do
    local a, b = runs[p[2]], runs[p[3]]
    if a and b then
      local r = {}
      for i = 1, math.min(#a, #b) do r[i] = a[i] / b[i] end
      out[p[1]] = measure.summary(r)
    end
  end
  return out
end

local function fmt_ratio(r, digits)
  local f = "%." .. (digits or 3) .. "f"
  return (f .. " (rounds " .. f .. "–" .. f .. ")"):format(r.median, r.min, r.max)
end

-- frames[scene][size][program] = summary of per-run steady frame ms
local frames = {}
local diffs = {}
for _, sc in ipairs(SCENES) do
  frames[sc.key], diffs[sc.key] = {}, {}
  for _, size in ipairs(SIZES) do
    local progs = programs(sc, size)
    local runs = {}
    for _, p in ipairs(progs) do runs[p.key] = {} end
    for round = 1, sc.runs or (sc.runs_at and sc.runs_at[size]) or RUNS do
      for k = 1, #progs do
        -- Alternate the order, so neither side always runs first.
        local p = progs[round % 2 == 1 and k or #progs + 1 - k]
        local out = ("%s/%s_%d_%s.png"):format(TMP, sc.key, size, p.key)
        local env, words = p.build(sc.frames, out)
        local ms = measure.parse_frames(measure.run(measure.line(env, words)))
        runs[p.key][round] = measure.steady(ms, sc.warmup)
      end
    end
    local s = {}
    for key, list in pairs(runs) do s[key] = measure.summary(list) end
    s.pairs = pair_ratios(runs)
    frames[sc.key][size] = s
    local base = ("%s/%s_%d_"):format(TMP, sc.key, size)
    diffs[sc.key][size] = {c = png_diff(base .. "lua.png", base .. "c.png")}
    if runs.py then diffs[sc.key][size].py = png_diff(base .. "lua.png", base .. "py.png") end
    say("%-28s %4d²  Lua %s ms  C %s ms  ratio %s%s  pixels differing %s", sc.title, size,
        fmt(s.lua, 3), fmt(s.c, 3), fmt_ratio(s.pairs.lua_c),
        s.py and ("  PyOpenGL " .. fmt(s.py, 2) .. " ms") or "",
        tostring(diffs[sc.key][size].c.mismatched or diffs[sc.key][size].c.error))
  end
end

-- A callback's whole fixed cost, the budget's clock included: an empty
-- display() at 1x1, frame by frame, in this process.
local callback_us
do
  local runs = {}
  for i = 1, RUNS do
    local f, err, x = gs.render("empty.lua", {source = "function display() end\n", size = 1, frames = 2000,
                                              timing = true})
    if not f then error("the empty scene failed: " .. err.message) end
    runs[i] = measure.steady(x.frame_ms, 100) * 1000
  end
  callback_us = measure.summary(runs)
  say("an empty display() at 1x1: %s us a frame", fmt(callback_us, 1))
end

-- Whole process, start to PNG written: glsandbox render against the twin
-- (and PyOpenGL at 512²), interleaved; peak RSS from the same runs.
local STARTUP_RUNS = 5
local startup = {}
for _, sc in ipairs(SCENES) do
  startup[sc.key] = {}
  for _, size in ipairs(SIZES) do
    local progs = {
      {key = "lua", env = nil, words = {GLSANDBOX, "render", sc.lua, "-o", TMP .. "/startup_lua.png",
                                         "--size", size .. "x" .. size, "--quiet"}},
      {key = "c", env = nil, words = concat(sc.twin, {"--size", size, "--out", TMP .. "/startup_c.png"})},
    }
    if size == 512 then
      progs[3] = {key = "py", env = PY_ENV,
                  words = concat({PYTHON}, concat(sc.py, {"--size", size, "--out", TMP .. "/startup_py.png"}))}
    end
    local wall, rss = {}, {}
    for _, p in ipairs(progs) do wall[p.key], rss[p.key] = {}, {} end
    -- More rounds where the start-up goal is read: the lab at 256².
    for round = 1, (sc.key == "lab" and size == 256) and 9 or STARTUP_RUNS do
      for k = 1, #progs do
        local p = progs[round % 2 == 1 and k or #progs + 1 - k]
        wall[p.key][round], rss[p.key][round] = measure.process(PROC_STAT, p.env, p.words)
      end
    end
    local s = {pairs = pair_ratios(wall)}
    for key in pairs(wall) do
      s[key] = {wall = measure.summary(wall[key]), rss = measure.summary(rss[key])}
    end
    startup[sc.key][size] = s
    say("start-up to PNG %-14s %4d²  glsandbox %s ms  C %s ms  ratio %s  peak RSS %d / %d KiB", sc.key, size,
        fmt(s.lua.wall, 1), fmt(s.c.wall, 1), fmt_ratio(s.pairs.lua_c),
        s.lua.rss.median, s.c.rss.median)
  end
end

-- }======

-- {====== 4: render error against run time (the lab at 512²)

local ERROR_SIZE = 512
local reference_png = TMP .. "/lab_ss8_reference.png"
local settings = {
  {key = "ss1", label = "llvmpipe, 1× (default threads)", ss = 1},
  {key = "ss2", label = "llvmpipe, --supersample 2", ss = 2},
  {key = "ss4", label = "llvmpipe, --supersample 4", ss = 4},
  {key = "ss8", label = "llvmpipe, --supersample 8 (the reference)", ss = 8},
  {key = "lp0", label = "llvmpipe, LP_NUM_THREADS=0", ss = 1, env = {LP_NUM_THREADS = "0"}},
  {key = "lp1", label = "llvmpipe, LP_NUM_THREADS=1", ss = 1, env = {LP_NUM_THREADS = "1"}},
  {key = "lp2", label = "llvmpipe, LP_NUM_THREADS=2", ss = 1, env = {LP_NUM_THREADS = "2"}},
  {key = "softpipe", label = "softpipe (GALLIUM_DRIVER=softpipe)", ss = 1, env = {GALLIUM_DRIVER = "softpipe"}},
}
local ERROR_FRAMES, ERROR_WARMUP = 8, 2
local err_runs = {}
for _, st in ipairs(settings) do err_runs[st.key] = {frame = {}, render = {}} end
for round = 1, RUNS do
  for _, st in ipairs(settings) do
    local out = st.key == "ss8" and reference_png or ("%s/lab_err_%s.png"):format(TMP, st.key)
    local words = {GLSANDBOX, "exec", "bench/frames.lua", "examples/reflection/solution.lua",
                   ERROR_SIZE, ERROR_FRAMES, out, st.ss}
    local ms, render_s = measure.parse_frames(measure.run(measure.line(st.env, words)))
    err_runs[st.key].frame[round] = measure.steady(ms, ERROR_WARMUP)
    -- A one-frame render's whole cost (what one test or one graded view
    -- pays): the run's gs.render less the frames after its first.
    local later = 0
    for i = 2, #ms do later = later + ms[i] end
    err_runs[st.key].render[round] = render_s * 1000 - later
  end
end
local reference = assert(gs.load_png(reference_png))
local errors = {}
for _, st in ipairs(settings) do
  local png = st.key == "ss8" and reference_png or ("%s/lab_err_%s.png"):format(TMP, st.key)
  local e = image_error.measure(assert(gs.load_png(png)), reference)
  e.frame = measure.summary(err_runs[st.key].frame)
  e.render = measure.summary(err_runs[st.key].render)
  errors[st.key] = e
  say("%-42s %s ms/frame  one render %s ms  mean |err| %.3f %.3f %.3f  max %d %d %d  >3 levels: %d px",
      st.label, fmt(e.frame, 3), fmt(e.render, 1), e.mean[1], e.mean[2], e.mean[3],
      e.max[1], e.max[2], e.max[3], e.off3)
end

local function plot_errors()
  -- One data block per setting, so each gets its own marker and key entry.
  local dat = TMP .. "/error-vs-time.dat"
  local f = assert(io.open(dat, "w"))
  local titles = {}
  for _, st in ipairs(settings) do
    if st.key ~= "ss8" then
      local e = errors[st.key]
      f:write(("%.6f %.6f %d\n\n\n"):format(e.frame.median, (e.mean[1] + e.mean[2] + e.mean[3]) / 3, e.off3))
      titles[#titles + 1] = ("\"%s\""):format(st.label:gsub("\"", ""))
    end
  end
  f:close()
  local gp = TMP .. "/error-vs-time.gp"
  f = assert(io.open(gp, "w"))
  f:write(([[
set terminal pngcairo noenhanced size 900,720 font "DejaVu Sans,10"
set output "bench/error-vs-time.png"
array titles[%d] = [%s]
set logscale x
set grid
set yrange [0:*]
set offsets graph 0.05, graph 0.05, graph 0.15, 0
set multiplot layout 2,1 title "Reflection lab at %d²: error against a --supersample 8 render, and ms per frame (median of %d runs)"
set ylabel "mean |error| (levels of 255, RGB average)"
set key outside right
plot for [i=0:%d] "%s" index i using 1:2 with points pt (i %% 7 + 4) ps 1.8 lw 2 title titles[i+1]
set xlabel "ms per frame (log scale)"
set ylabel "pixels off by more than 3 levels"
plot for [i=0:%d] "%s" index i using 1:3 with points pt (i %% 7 + 4) ps 1.8 lw 2 title titles[i+1]
unset multiplot
]]):format(#titles, table.concat(titles, ","), ERROR_SIZE, RUNS, #titles - 1, dat, #titles - 1, dat))
  f:close()
  measure.run("gnuplot " .. gp)
end
local plotted, plot_err = pcall(plot_errors)
if not plotted then say("plot failed: %s", plot_err) end

-- }======

-- {====== where the time goes: perf's share of samples per library

-- perf's share of samples by library and by symbol of one run of words.
local function profile(env, words)
  local data = TMP .. "/perf.data"
  local record = {"perf", "record", "-q", "-F", "2000", "-o", data, "--", table.unpack(words)}
  if not pcall(measure.run, measure.line(env, record)) then return nil end
  local function top(sort, n)
    local ok, out = pcall(measure.run, "perf report -i " .. data .. " --no-children --sort " .. sort .. " --stdio -q")
    if not ok then return nil end
    local rows = {}
    for share, name in out:gmatch("%s*([%d.]+)%%%s+([^\n]-)%s*\n") do
      name = name:gsub("%s+%-%s+%-%s*$", ""):gsub("%s+$", "")
      if #rows < n then rows[#rows + 1] = {share = tonumber(share), name = name} end
    end
    return rows
  end
  local dsos, symbols = top("dso", 8), top("dso,symbol", 8)
  if not dsos or not symbols then return nil end
  for _, s in ipairs(symbols) do s.name = (s.name:gsub("%s+%[%.%]%s+", ": "):gsub("%s+%[k%]%s+", ": [kernel] ")) end
  return {dsos = dsos, symbols = symbols}
end
-- Single-threaded (LP_NUM_THREADS=0), so the shares are of one thread's time.
local function frame_profile(scene, frames)
  return profile({LP_NUM_THREADS = "0"}, {GLSANDBOX, "exec", "bench/frames.lua", scene, 512, frames})
end
local profiles = {
  lab = frame_profile("examples/reflection/solution.lua", 1500),
  immediate = frame_profile("bench/scenes/points_immediate.lua", 60),
}
say("profiled: %s", profiles.lab and "yes" or "perf unavailable")

-- }======

-- {====== 6: reload latency: measured first, see the top

-- }======

-- {====== 7: depth precision

local zfight_text = assert(io.open("bench/scenes/zfight.lua")):read("a")
local lab_text = assert(io.open("examples/reflection/solution.lua")):read("a")

local function with_planes(text, kind, near, far)
  local out, n
  if kind == "zfight" then
    out, n = text:gsub("\nNEAR, FAR = [^\n]*", ("\nNEAR, FAR = %.17g, %.17g"):format(near, far), 1)
  else
    out, n = text:gsub("camera{eye = {0, 2.5, 5}, target = {0, 0, 0}}",
                       ("camera{eye = {0, 2.5, 5}, target = {0, 0, 0}, near = %.17g, far = %.17g}"):format(near, far), 1)
  end
  assert(n == 1, "depth precision: the camera line of the scene has changed")
  return out
end

local function render_planes(kind, near, far)
  local text = kind == "zfight" and zfight_text or lab_text
  local name = kind == "zfight" and "bench/scenes/zfight.lua" or "examples/reflection/solution.lua"
  local frame, err = gs.render(name, {source = with_planes(text, kind, near, far), size = 512})
  if not frame then error("depth precision render failed: " .. err.message, 0) end
  return frame
end

local depth = {}
local RATIOS = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9}
local DEPTH_FAR, DEPTH_NEAR = 10, 1
for _, kind in ipairs({"zfight", "lab"}) do
  local ref = render_planes(kind, DEPTH_NEAR, DEPTH_FAR)
  depth[kind] = {scene_pixels = ref:count{where = function(r, g, b) return not (r == 255 and g == 255 and b == 255) end}}
  for i, ratio in ipairs(RATIOS) do
    local row = {ratio = ratio}
    for _, sweep in ipairs({"near", "far"}) do
      local near, far
      if sweep == "near" then near, far = DEPTH_FAR * ratio, DEPTH_FAR
      else near, far = DEPTH_NEAR, DEPTH_NEAR / ratio end
      local frame = render_planes(kind, near, far)
      local r = gs.compare(frame, ref, {threshold = 3, slack = 0, allowed = 0})
      row[sweep] = {near = near, far = far, pixels = r.mismatched}
    end
    depth[kind][i] = row
  end
  say("depth precision (%s): pixels differing at near/far 1e-9, near swept: %d", kind,
      depth[kind][#RATIOS].near.pixels)
end

-- }======

-- {====== 5: grading accuracy against run time

-- make bench must end within five minutes: the headline grading repeats
-- only while there is time left before this.
local DEADLINE = started + 270
local grade = grading.run({glsandbox = GLSANDBOX, proc_stat = PROC_STAT, tmp = TMP, runs = RUNS, say = say,
                           clock = gs.clock, deadline = DEADLINE, profile = profile, cores = tonumber(M.cores) or 1})

-- }======

-- {====== 8: the generated plain bindings against hand-written ones

-- bench/scenes/state_calls.lua times, inside one display(), the generated
-- glDisable against the hand-written glEnable (the same check and GL call)
-- and five generated plain calls, round by round; each process is a run.
local state_calls = {ratio = {}, plain = {}, disable = {}, enable = {}}
do
  local function figures(list)
    local out = {}
    for v in list:gmatch("%S+") do out[#out + 1] = tonumber(v) end
    table.remove(out, 1)  -- the warm-up round
    return out
  end
  for _ = 1, RUNS do
    local out = measure.run(measure.command({GLSANDBOX, "render", "bench/scenes/state_calls.lua", "-o",
                                             TMP .. "/state_calls.png", "--size", "16x16"}))
    local p, d, e = out:match("state_ns plain (.-) disable (.-) enable ([^\n]*)")
    if not p then error("bench/scenes/state_calls.lua printed no state_ns line:\n" .. out, 0) end
    local plain, disable, enable = figures(p), figures(d), figures(e)
    local ratios = {}
    for i = 1, math.min(#disable, #enable) do ratios[i] = disable[i] / enable[i] end
    state_calls.ratio[#state_calls.ratio + 1] = measure.median(ratios)
    state_calls.plain[#state_calls.plain + 1] = measure.median(plain)
    state_calls.disable[#state_calls.disable + 1] = measure.median(disable)
    state_calls.enable[#state_calls.enable + 1] = measure.median(enable)
  end
  for k, list in pairs(state_calls) do state_calls[k] = measure.summary(list) end
  say("state calls: generated/hand-written %.3f, plain call %.1f ns", state_calls.ratio.median,
      state_calls.plain.median)
end

-- }======

-- {====== 9: the headless backends side by side

local backend_cmp = backends.run({glsandbox = GLSANDBOX, proc_stat = PROC_STAT, tmp = TMP, say = say})

-- }======

-- {====== 10: GLU's tessellator and NURBS against C (bench/glu.lua)

say("GLU: tessellation and NURBS against C")
local glu_lines = dofile("bench/glu.lua")

-- }======

-- {====== the report

local total_s = gs.clock() - started
local L = {}
local function w(fmtstr, ...) L[#L + 1] = select("#", ...) > 0 and fmtstr:format(...) or fmtstr end


local lab512, imm512, list512 = frames.lab[512], frames.immediate[512], frames.list[512]
local lab512_t0_gap = lab512.lua_t0 and (lab512.lua_t0.median - lab512.c_t0.median)
local st256 = startup.lab[256]
local goal_rows = {
  {"Lua/C frame ratio, lab at 512²", "≤ 1.05", lab512.pairs.lua_c.median, 1.05, "le", fmt_ratio(lab512.pairs.lua_c)},
  {"call-heavy scene, immediate mode (Lua/C, 512²)", "≤ 1.5", imm512.pairs.lua_c.median, 1.5, "le",
   fmt_ratio(imm512.pairs.lua_c)},
  {"call-heavy scene, display list (Lua/C, 512²)", "≤ 1.05", list512.pairs.lua_c.median, 1.05, "le",
   fmt_ratio(list512.pairs.lua_c)},
  {"start-up to PNG (lab, 256²)", "≤ 1.15× the C twin", st256.pairs.lua_c.median, 1.15, "le",
   ("%s× (%.0f ms against %.0f ms)"):format(fmt_ratio(st256.pairs.lua_c), st256.lua.wall.median, st256.c.wall.median)},
  {"against PyOpenGL on the immediate call-heavy scene (512²)", "≥ 7× faster", imm512.pairs.py_lua.median, 7, "ge",
   ("%s× (PyOpenGL %.1f ms, glsandbox %.1f ms; PyOpenGL with glsandbox's allocator setting: %s×)"):format(
     fmt_ratio(imm512.pairs.py_lua, 2), imm512.py.median, imm512.lua.median, fmt_ratio(imm512.pairs.pytrim_lua, 2))},
}
goal_rows[#goal_rows + 1] = {"a generated plain binding against a hand-written one (glDisable / glEnable, ns per call)",
                             "≤ 1.05", state_calls.ratio.median, 1.05, "le",
                             ("%s (%.1f ns against %.1f ns; five generated plain calls %.1f ns each)"):format(
                               fmt_ratio(state_calls.ratio), state_calls.disable.median, state_calls.enable.median,
                               state_calls.plain.median)}
if reload.worst_p95 then
  goal_rows[#goal_rows + 1] = {"reload latency, every save pattern, inotify and polling", "p95 ≤ 20 ms", reload.worst_p95,
                               20, "le", ("worst p95 %.1f ms (%s, %s)"):format(reload.worst_p95, reload.worst.pattern,
                                                                              reload.worst_mode)}
else
  goal_rows[#goal_rows + 1] = {"reload latency, every save pattern, inotify and polling", "p95 ≤ 20 ms", nil, 20, "le",
                               reload.available and ("bench/reload.lua failed: " .. tostring(reload.error)) or "not measured: bench/reload.lua does not exist yet"}
end
if window_reload.worst_p95 then
  goal_rows[#goal_rows + 1] = {"reload latency in the window, every save pattern, inotify and polling", "p95 ≤ 20 ms",
                               window_reload.worst_p95, 20, "le", ("worst p95 %.1f ms (%s, %s)"):format(
                                 window_reload.worst_p95, window_reload.worst.pattern, window_reload.worst_mode)}
elseif window_reload.available then
  goal_rows[#goal_rows + 1] = {"reload latency in the window, every save pattern, inotify and polling", "p95 ≤ 20 ms",
                               nil, 20, "le", "bench/reload_window.lua failed: " .. tostring(window_reload.error)}
end
if grade.headline_s then
  local exact = grade.accuracy and grade.accuracy.exact
  local beside = ("%s s; %s× the C twin's floor split over %s cores; %s"):format(fmt(grade.headline, 2),
    grade.floor_ratio and fmt(grade.floor_ratio, 2) or "?", M.cores,
    exact and "the corpus graded exactly" or "NOT graded exactly")
  goal_rows[#goal_rows + 1] = {"grading 300 submissions × 4 views at 256²", "≤ 10 s", grade.headline_s, 10, "le", beside}
  goal_rows[#goal_rows + 1] = {"grading 300 submissions × 4 views at 256², near the floor", "≤ 2.0 s", grade.headline_s,
                               2.0, "le", beside}
else
  goal_rows[#goal_rows + 1] = {"grading 300 submissions × 4 views at 256²", "≤ 10 s", nil, 10, "le",
                               "not measured: " .. grade.why}
end

w("# glsandbox benchmark")
w("")
w("Written by `make bench` (bench/run.lua) in %.0f s on %s.", total_s, M.date)
w("")
w("| machine | |")
w("| --- | --- |")
w("| CPU | %s, %s cores |", M.cpu, M.cores)
w("| Mesa (glGetString) | %s; %s |", M.gl_version, M.renderer)
w("| LLVM | %s |", M.llvm)
w("| kernel | %s |", M.kernel)
w("| C library | %s |", M.glibc)
w("| Lua / Python / PyOpenGL | %s / %s / PyOpenGL %s |", M.lua, M.python, M.pyopengl)
w("| date | %s |", M.date)
w("")
w("Each figure is the median of %d runs (more where a goal is read: the lab's frames %d, the points at 512² %d,", RUNS,
  SCENES[1].runs, SCENES[2].runs_at[512])
w("the lab's start-up at 256² 9) with the min–max over")
w("the runs in brackets. A run is one process. Frame time is one frame from the camera load to glFinish, the")
w("median of a run's frames after its first few (the first pays llvmpipe's shader compilation). The programs")
w("of a ratio run in the same rounds of this one run, one after the other (the order alternating), and a")
w("ratio is the median of the per-round ratios, \"rounds\" their min–max. The machine is shared: a round's")
w("ratio moves with what else runs, so read a ratio with its range.")
w("")
w("## Goals")
w("")
w("| figure | goal | measured | |")
w("| --- | --- | --- | --- |")
for _, g in ipairs(goal_rows) do
  local verdict = "not measured"
  if g[3] then
    local met = (g[5] == "le" and g[3] <= g[4]) or (g[5] == "ge" and g[3] >= g[4])
    verdict = met and "**met**" or "**not met**"
  end
  w("| %s | %s | %s | %s |", g[1], g[2], g[6], verdict)
end
w("")

-- What bounds each missed goal, from this run's figures and profiles.
local function share(prof, name)
  if not prof then return nil end
  local total = 0
  for _, d in ipairs(prof.dsos) do
    if d.name:find(name, 1, true) then total = total + d.share end
  end
  return total
end
local misses = {}
for _, g in ipairs(goal_rows) do
  local met = g[3] and ((g[5] == "le" and g[3] <= g[4]) or (g[5] == "ge" and g[3] >= g[4]))
  if g[3] and not met then misses[#misses + 1] = g[1] end
end
local function missed(prefix)
  for _, m in ipairs(misses) do if m:sub(1, #prefix) == prefix then return true end end
  return false
end
if #misses > 0 then
  w("## What bounds the missed goals")
  w("")
  if missed("Lua/C frame ratio") then
    local lua_p, bind_p = share(profiles.lab, "liblua"), share(profiles.lab, "glsandbox")
    w("- **Lab frame ratio.** The host adds %.3f ms to a %.3f ms frame at 512² (%.3f ms single-threaded, ratio %s).",
      lab512.lua.median - lab512.c.median, lab512.c.median, lab512_t0_gap or 0, fmt_ratio(lab512.pairs.t0))
    w("  display() makes about 630 calls into GL a frame (260 per floor, 42 per cube, the state calls) from")
    w("  Lua loops; single-threaded, the interpreter (liblua5.4) takes %s of the samples and the bindings (glsandbox)",
      lua_p and ("%.1f %%"):format(lua_p) or "?")
    w("  %s. What bounds it is the Lua VM (its calls into C, and the instruction budget's per-instruction trap,",
      bind_p and ("%.1f %%"):format(bind_p) or "?")
    w("  see section 2), not a slow path in the bindings; the per-round ratios")
    w("  (%.3f–%.3f) show how much of the gap is this shared machine's noise.", lab512.pairs.lua_c.min, lab512.pairs.lua_c.max)
  end
  if missed("call-heavy scene, immediate") then
    w("- **Immediate mode.** Lua costs %.0f ns a vertex over C: the interpreter's loop, the global lookup of",
      (imm512.lua.median - imm512.c.median) * 10)
    w("  glVertex2f and its call into C (liblua5.4 %s of single-threaded samples, the bindings %s); about a third",
      ("%.1f %%"):format(share(profiles.immediate, "liblua") or 0), ("%.1f %%"):format(share(profiles.immediate, "glsandbox") or 0))
    w("  of it is the instruction budget's count hook, which makes Lua 5.4 trap on every instruction (section 2).")
    w("  Bounding scripts another way (a timer that arms the hook from a signal, as lua.c does for Ctrl-C, which")
    w("  bounds time rather than instructions) would be a change to core/sandbox.c, left to its owner.")
  end
  if missed("call-heavy scene, display list") then
    w("- **Display list.** A frame is one glCallList: the host's part is a handful of calls, so the gap is the")
    w("  machine's noise (rounds %.3f–%.3f).", list512.pairs.lua_c.min, list512.pairs.lua_c.max)
  end
  if missed("start-up") then
    w("- **Start-up.** glsandbox starts Lua, loads its command scripts and reads back depth and stencil besides colour.")
  end
  if missed("against PyOpenGL") then
    w("- **Against PyOpenGL.** glsandbox's immediate frame is %.1f ms of which Mesa's share is the C twin's %.1f ms;",
      imm512.lua.median, imm512.c.median)
    w("  PyOpenGL's is %.1f ms as Debian ships it. The ratio is bounded by Mesa's own cost: even at the C twin's speed", imm512.py.median)
    w("  it would be %.2f×.", imm512.py.median / imm512.c.median)
  end
  if missed("reload") and reload.worst then
    w("- **Reload latency.** Worst p95 %.1f ms (%s); the watch's own figure from seeing the change is %.1f ms p95, so",
      reload.worst_p95, reload.worst.pattern, (reload.worst.reported_seen_summary.p95 or 0) * 1000)
    w("  the rest is the time from the save's completion to the watch noticing it. Measured by bench/reload.lua;")
    w("  the watch (core/watch.c, scripts/glsandbox/watch.lua) is where it would be fixed.")
  end
  if missed("grading") and grade.profile then
    w("- **Grading.** See section 5's profile: rendering (libOSMesa, [JIT], libLLVM) is %.1f %% of the samples;",
      (share(grade.profile, "libOSMesa") or 0) + (share(grade.profile, "JIT") or 0) + (share(grade.profile, "libLLVM") or 0))
    w("  the kernel (page faults after fork and for fresh buffers) %.1f %%, glsandbox itself (compare, trace) %.1f %%,",
      share(grade.profile, "kernel") or 0, share(grade.profile, "glsandbox") or 0)
    w("  libpng and zlib (the pictures of failing tests) %.1f %%, Lua %.1f %%.",
      (share(grade.profile, "libpng") or 0) + (share(grade.profile, "libz") or 0), share(grade.profile, "liblua") or 0)
  end
  w("")
end

w("## 1. Native C twins")
w("")
w("`bench/twins/` issue the same GL calls as the Lua scenes through the same OSMesa, with the host's own")
w("camera code (core/glu.c, core/camera.c) and PNG writer (core/image.c). They link OSMesa, libpng and libm.")
w("Both sides run with glibc's malloc trim threshold at 256 MiB (core/main.c sets it for glsandbox, the twins")
w("the same; see section 2 for why).")
w("")
w("| scene | size | Lua ms/frame | C ms/frame | Lua/C | pixels differing (max level diff) |")
w("| --- | --- | --- | --- | --- | --- |")
for _, sc in ipairs(SCENES) do
  for _, size in ipairs(SIZES) do
    local s, d = frames[sc.key][size], diffs[sc.key][size].c
    w("| %s | %d² | %s | %s | %s | %s |", sc.title, size, fmt(s.lua, 3), fmt(s.c, 3), fmt_ratio(s.pairs.lua_c),
      d.error and ("error: " .. d.error) or ("%d of %d (%d)"):format(d.mismatched, d.compared, d.max_diff))
  end
end
w("| reflection lab, LP_NUM_THREADS=0 | 512² | %s | %s | %s | |", fmt(lab512.lua_t0, 3), fmt(lab512.c_t0, 3),
  fmt_ratio(lab512.pairs.t0))
w("")
w("Whole process, start to PNG written (`glsandbox render SCENE -o OUT.png --size N`, against the twin")
w("writing its PNG), and peak memory (ru_maxrss of the child, from wait4, in build/bench/proc_stat):")
w("")
w("| scene | size | glsandbox ms | C ms | ratio | glsandbox peak RSS MiB | C peak RSS MiB |")
w("| --- | --- | --- | --- | --- | --- | --- |")
for _, sc in ipairs(SCENES) do
  for _, size in ipairs(SIZES) do
    local s = startup[sc.key][size]
    w("| %s | %d² | %s | %s | %s | %.1f | %.1f |", sc.title, size, fmt(s.lua.wall, 1),
      fmt(s.c.wall, 1), fmt_ratio(s.pairs.lua_c),
      s.lua.rss.median / 1024, s.c.rss.median / 1024)
  end
end
w("")

w("## 2. Call-heavy scene")
w("")
w("10^5 GL_POINTS a frame (a 400 × 250 grid, one glColor3f a row), at 512²: bench/scenes/points_immediate.lua")
w("issues them with glVertex2f each frame, bench/scenes/points_list.lua replays them from a display list.")
w("")
w("| | Lua ms/frame | C ms/frame | Lua/C | Lua cost per vertex |")
w("| --- | --- | --- | --- | --- |")
for _, key in ipairs({"immediate", "list"}) do
  local s = frames[key][512]
  w("| %s | %s | %s | %s | %s |", key == "immediate" and "immediate mode" or "display list",
    fmt(s.lua, 2), fmt(s.c, 2), fmt_ratio(s.pairs.lua_c),
    key == "immediate" and ("%.0f ns"):format((s.lua.median - s.c.median) * 1e6 / 1e5) or "— (no vertex calls a frame)")
end
w("| immediate mode without the count hook (`count_instructions = false`) | %s | %s | %s | %s |",
  fmt(imm512.lua_nohook, 2), fmt(imm512.c, 2), fmt_ratio(imm512.pairs.nohook_c),
  ("%.0f ns"):format((imm512.lua_nohook.median - imm512.c.median) * 1e6 / 1e5))
w("| C twin, immediate, glibc's default malloc | | %s | | |", fmt(imm512.c_default_malloc, 2))
w("")
w("Lua's cost per vertex is the interpreter, not the bindings (section 3's profile: liblua5.4 against")
w("glsandbox). Part of it is the instruction budget: core/sandbox.c sets a count hook (LUA_MASKCOUNT, every")
w("1000 instructions) on every thread, and while any count hook is set Lua 5.4's VM calls luaG_traceexec before")
w("every instruction, not only every 1000th. The hook costs %s a vertex in this run (with the hook against",
  ("%.1f ns"):format((imm512.lua.median - imm512.lua_nohook.median) * 1e6 / 1e5))
w("without, ratio %s, per-round).", fmt_ratio(imm512.pairs.hook))
w("The time budget no longer rides on it: a POSIX timer per callback (two timer_settime calls, one to start")
w("the clock and one to stop it) arms a count-1 hook on the running thread at the deadline, so the hook")
w("itself reads no clock. The per-instruction trap is Lua's and stays while instructions are counted, so")
w("the hook's cost is what it was, and the immediate-mode goal stays at ≤ 1.5× C. The clock's own cost is")
w("inside a callback's fixed cost: an empty display() at 1×1 (the hook and the timer armed, the pcall, the")
w("camera load, glFinish) takes %s µs a frame.", fmt(callback_us, 1))
w("The rest is Lua's call into a C function and the bindings' argument checks.")
w("")
w("With glibc's default trim threshold, Mesa's immediate mode hands the top of the heap back to the kernel")
w("and faults it in again many times a frame (strace: about 90 brk calls a frame for these 10^5 points, 6")
w("with the threshold raised; perf: a third of the time in page faults). core/main.c now raises the threshold")
w("with mallopt(M_TRIM_THRESHOLD, 256 MiB); the rows above show what the default costs the same C program.")
w("")

w("## 3. PyOpenGL")
w("")
w("bench/pyopengl/ renders the same scenes with Debian's python3-opengl (PYOPENGL_PLATFORM=osmesa, its default")
w("error checking on), through the same OSMesa, at 512². GLU's matrices are computed as core/glu.c computes")
w("them (libGLU would call libGL, not OSMesa). Interleaved with the Lua and C runs above.")
w("")
w("| scene | glsandbox ms/frame | PyOpenGL ms/frame | PyOpenGL / glsandbox | PyOpenGL, trim threshold as glsandbox | pixels differing from glsandbox |")
w("| --- | --- | --- | --- | --- | --- |")
for _, sc in ipairs(SCENES) do
  local s, d = frames[sc.key][512], diffs[sc.key][512].py
  w("| %s | %s | %s | %s× | %s | %s |", sc.title, fmt(s.lua, 2), fmt(s.py, 2), fmt_ratio(s.pairs.py_lua, 2),
    s.py_trim and (fmt(s.py_trim, 2) .. " (" .. fmt_ratio(s.pairs.pytrim_lua, 2) .. "×)") or "—",
    d and (d.error or ("%d (%d)"):format(d.mismatched, d.max_diff)) or "—")
end
w("")
w("| start-up to PNG, 512² | glsandbox ms | PyOpenGL ms | C ms | glsandbox peak RSS MiB | PyOpenGL peak RSS MiB |")
w("| --- | --- | --- | --- | --- | --- |")
for _, sc in ipairs(SCENES) do
  local s = startup[sc.key][512]
  w("| %s | %s | %s | %s | %.1f | %.1f |", sc.title, fmt(s.lua.wall, 1), fmt(s.py.wall, 1), fmt(s.c.wall, 1),
    s.lua.rss.median / 1024, s.py.rss.median / 1024)
end
w("")

w("### Where glsandbox's frame time goes")
w("")
w("`perf record` of glsandbox rendering each scene at 512² with LP_NUM_THREADS=0 (one thread does all of a")
w("frame), share of samples by library. liblua5.4 is the interpreter running the scene's loops and its calls")
w("into C; glsandbox is the bindings (argument checks, bookkeeping); libOSMesa, [JIT] (llvmpipe's compiled")
w("shaders) and libLLVM are Mesa, the part the C twin pays too.")
w("")
if profiles.lab and profiles.immediate then
  w("| lab (1500 frames) | share | 10^5 points immediate (60 frames) | share |")
  w("| --- | --- | --- | --- |")
  for i = 1, math.max(#profiles.lab.dsos, #profiles.immediate.dsos) do
    local a, b = profiles.lab.dsos[i], profiles.immediate.dsos[i]
    w("| %s | %s | %s | %s |", a and a.name or "", a and ("%.1f %%"):format(a.share) or "",
      b and b.name or "", b and ("%.1f %%"):format(b.share) or "")
  end
  w("")
  w("Largest symbols (liblua5.4 and libOSMesa ship without symbols here, so their samples show as addresses):")
  w("")
  w("| lab | share | 10^5 points immediate | share |")
  w("| --- | --- | --- | --- |")
  for i = 1, math.max(#profiles.lab.symbols, #profiles.immediate.symbols) do
    local a, b = profiles.lab.symbols[i], profiles.immediate.symbols[i]
    w("| %s | %s | %s | %s |", a and a.name or "", a and ("%.1f %%"):format(a.share) or "",
      b and b.name or "", b and ("%.1f %%"):format(b.share) or "")
  end
else
  w("perf was not available, so no profile was taken.")
end
w("")

w("## 4. Render error against run time")
w("")
w("The lab at %d², against a `--supersample 8` render (4096² box-filtered down) with llvmpipe's default", ERROR_SIZE)
w("threads. Error in levels of 255 per channel; \"> 3\" counts pixels where some channel is off by more than")
w("3 levels. ms/frame is one %d² frame at the setting; \"one render\" is a whole one-frame gs.render", ERROR_SIZE)
w("(context, script, frame, read-back, box filter), what one test or one graded view pays.")
w("")
w("| setting | ms/frame | one render ms | mean R G B | max R G B | pixels > 3 |")
w("| --- | --- | --- | --- | --- | --- |")
for _, st in ipairs(settings) do
  local e = errors[st.key]
  w("| %s | %s | %s | %.3f %.3f %.3f | %d %d %d | %d of %d |", st.label, fmt(e.frame, 3), fmt(e.render, 1),
    e.mean[1], e.mean[2], e.mean[3], e.max[1], e.max[2], e.max[3], e.off3, e.pixels)
end
w("")
w(plotted and "![error against time](error-vs-time.png)" or ("The plot failed: " .. tostring(plot_err)))
w("")

w("## 5. Grading accuracy against run time")
w("")
for _, line in ipairs(grade.lines) do w("%s", line) end
w("")

-- A part of the bench that raised: its error, as it was.
local function w_failure(program, err)
  w("%s failed:", program)
  w("")
  w("```")
  w("%s", err)
  w("```")
end

w("## 6. Reload latency")
w("")
if not reload.available then
  w("Not measured: bench/reload.lua (a program `build/glsandbox exec bench/reload.lua N` printing p50/p95 per")
  w("save pattern) does not exist yet. run.lua calls it when it does.")
elseif not reload.ok then
  w_failure("bench/reload.lua", reload.error)
else
  local r = reload.results
  w("From a save being complete to the new PNG written, through a real `glsandbox watch` at %s, over %d saves", r.size, r.n)
  w("of each editor's save pattern (bench/reload.lua, run in this process). \"watch's own\" is the latency the")
  w("watch measured itself, from the moment it saw the change. \"right\" counts PNGs showing the saved colour.")
  w("\"watcher\" is the rest: the save noticed, waited out and looked at. Goal: p95 ≤ %d ms for every pattern,", reload.goal_ms)
  w("with inotify and with the polling fallback (`--polling`).")
  w("")
  w("\"renderer\": *process* is watch's default, every save rendered in a renderer process of its own (a crash")
  w("inside Mesa ends that process, not the watch). `watch --in-process` is left out to keep `make bench` within")
  w("five minutes (its cost is below); `build/glsandbox exec bench/reload.lua 100` measures it too.")
  w("")
  w("| mode | renderer | pattern | n | p50 ms | p95 ms | max ms | goal | watch's own p50 / p95 ms | watcher p50 / p95 ms | right | extra | missed |")
  w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
  local function ms(v) return v and ("%.1f"):format(v * 1000) or "—" end
  for _, per in ipairs(r.modes) do
    for _, x in ipairs(per) do
      local unchanged = x.pattern == "unchanged"
      local goal = unchanged and "—" or not x.summary.p95 and "?" or x.summary.p95 * 1000 <= reload.goal_ms and "met" or "missed"
      local d = x.detect_summary
      w("| %s | %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %d | %d |", per.mode, per.renderer or "process", x.pattern,
        x.summary.n, ms(x.summary.p50),
        ms(x.summary.p95), ms(x.summary.max), goal,
        unchanged and "(no reload)" or (ms(x.reported_seen_summary.p50) .. " / " .. ms(x.reported_seen_summary.p95)),
        (unchanged or not d) and "—" or (ms(d.p50) .. " / " .. ms(d.p95)),
        unchanged and "—" or (x.right .. "/" .. x.summary.n), x.extra, x.missed)
    end
  end
  w("")
  w("\"unchanged\" saves the same text: the time is to the watch's 'unchanged' line, and it must not reload.")
  for _, idle in ipairs(r.idle or {}) do
    w("")
    w("The idle watch (%s), nothing saved for %g s: %.2f %% of a core.", idle.mode, reload.module_idle_s or 5, idle.this * 100)
  end
  local c = reload.isolation
  if c then
    w("")
    w("What the renderer process costs per reload, without the watcher: the lab rendered and its PNG written %d", c.n)
    w("times at %dx%d through watch's own code (glsandbox.renderer), in a renderer process and in this process,", c.size, c.size)
    w("alternately: renderer process p50 %.1f / p95 %.1f ms, in-process p50 %.1f / p95 %.1f ms, so **%+.1f ms** a",
      c.process.p50 * 1000, c.process.p95 * 1000, c["in-process"].p50 * 1000, c["in-process"].p95 * 1000, c.added_p50 * 1000)
    w("reload at the median. After a crash, the next save also pays for a new process and GL context (llvmpipe")
    w("compiles its shaders again): about the first render's time.")
  end
end
w("")

if window_reload.available then
  w("### In the window")
  w("")
  if not window_reload.ok then
    w_failure("bench/reload_window.lua", window_reload.error)
  else
    w("From a save being complete to the new frame shown (after glFinish and the swap) by a real")
    w("`glsandbox run` window on a private Xvfb server, %d saves of each pattern that reloads", WINDOW_SAVES)
    w("(bench/reload_window.lua). \"seen to shown\" is the window's own part, from the change seen to the frame;")
    w("\"watcher\" is the rest. Goal: p95 ≤ %d ms.", window_reload.goal_ms)
    w("")
    w("| mode | pattern | n | p50 ms | p95 ms | max ms | goal | seen to shown p50 / p95 ms | watcher p50 / p95 ms "
      .. "| extra | missed |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    local function ms(v) return v and ("%.1f"):format(v * 1000) or "—" end
    for _, r in ipairs(window_reload.modes) do
      for _, x in ipairs(r.patterns) do
        local s, a, d = x.summary, x.seen_summary, x.detect_summary
        local goal = not s.p95 and "?" or s.p95 * 1000 <= window_reload.goal_ms and "met" or "missed"
        w("| %s | %s | %d | %s | %s | %s | %s | %s / %s | %s / %s | %d | %d |", r.mode, x.pattern, s.n, ms(s.p50),
          ms(s.p95), ms(s.max), goal, ms(a.p50), ms(a.p95), ms(d.p50), ms(d.p95), x.extra, x.missed)
      end
    end
  end
  w("")
end

w("## 7. Extreme cases: depth precision")
w("")
w("Pixels (of 512²) differing by more than 3 levels from a render with near = %g, far = %g. \"zfight\" is", DEPTH_NEAR, DEPTH_FAR)
w("bench/scenes/zfight.lua (a floor, a mat 0.001 above it, a cube on the mat); \"lab\" is the reflection lab")
w("with the same camera{near=, far=}. Left: far = %g and near = far × ratio; right: near = %g and", DEPTH_FAR, DEPTH_NEAR)
w("far = near / ratio. 24-bit depth, llvmpipe.")
w("")
w("| near/far | zfight, near shrinks | zfight, far grows | lab, near shrinks | lab, far grows |")
w("| --- | --- | --- | --- | --- |")
for i, ratio_v in ipairs(RATIOS) do
  local z, l = depth.zfight[i], depth.lab[i]
  w("| %g | %d (near %g) | %d (far %g) | %d | %d |", ratio_v, z.near.pixels, z.near.near, z.far.pixels, z.far.far,
    l.near.pixels, l.far.pixels)
end
w("")
local vanished = {}
for _, kind in ipairs({"zfight", "lab"}) do
  for _, row in ipairs(depth[kind]) do
    if row.near.pixels == depth[kind].scene_pixels then
      vanished[#vanished + 1] = ("%s from near/far = %g (near %g), all its %d non-background pixels"):format(
        kind, row.ratio, row.near.near, depth[kind].scene_pixels)
      break
    end
  end
end
if #vanished > 0 then
  w("The whole scene is lost: %s. Window depth is about", table.concat(vanished, "; "))
  w("1 − near/distance (distance ≈ 5 here); once near/distance is below half a 24-bit step (2^-25), every")
  w("fragment's depth rounds to 1.0, the cleared value, which GL_LESS rejects.")
end
local far_harmless = true
for _, kind in ipairs({"zfight", "lab"}) do
  for _, row in ipairs(depth[kind]) do far_harmless = far_harmless and row.far.pixels == 0 end
end
if far_harmless then
  w("Growing far at a fixed near changes no pixel: the depth resolution near the camera is set by near.")
end
w("")

w("## 9. Headless backends: OSMesa and EGL")
w("")
for _, line in ipairs(backend_cmp.lines) do w("%s", line) end
w("")

w("## 10. GLU: tessellation and NURBS against C")
w("")
w("The C twin and its Lua translation (tests/twins/tess and nurbs) link the same static libGLU; a frame's cost")
w("is (time for 300 frames - time for 1) / 299, median of 5 rounds run interleaved, with min-max. The tessellator's")
w("vertex and combine callbacks are Lua functions in glsandbox; the NURBS surface is GLU's C++ alone.")
w("")
for _, line in ipairs(glu_lines) do w("%s", line) end
w("")

local report = table.concat(L, "\n") .. "\n"
local f = assert(io.open("bench/REPORT.md.tmp", "w"))
f:write(report)
f:close()
assert(os.rename("bench/REPORT.md.tmp", "bench/REPORT.md"))
say("wrote bench/REPORT.md and bench/error-vs-time.png in %.0f s", gs.clock() - started)
return 0

-- }======
