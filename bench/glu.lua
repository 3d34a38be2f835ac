-- GLU through glsandbox against the same C program linking the same
-- static libGLU: the tessellated star (tests/twins/tess, its vertex and
-- combine callbacks in Lua) and the trimmed NURBS surface (tests/twins/nurbs,
-- GLU's C++ doing the work), each beside the pixel error of the last frame.
--
--   build/glsandbox exec bench/glu.lua   prints the table
--   dofile("bench/glu.lua")              prints it and returns its Markdown lines (bench/run.lua)
--
-- A frame's cost is (time for FRAMES frames - time for 1) / (FRAMES - 1),
-- so each process's start-up drops out. Runs interleave C and Lua, round by
-- round, and the figures are medians with their min-max.

package.path = "bench/?.lua;" .. package.path
local gs = require "glsandbox"
local measure = require "lib.measure"

local RUNS, FRAMES = 5, 300
local TMP = "build/bench/tmp"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}

local function timed(cmd)
  local t0 = gs.clock()
  measure.run(cmd)
  return gs.clock() - t0
end

local function c_cmd(name, frames, out)
  return ("TWIN_FRAMES=%d TWIN_OUT=%s build/twins/%s-headless"):format(frames, measure.quote(out), name)
end

local function lua_cmd(name, frames, out)
  return measure.command{"build/glsandbox", "render", "tests/twins/" .. name .. ".lua", "--frames", frames, "-o", out}
end

-- Per-frame milliseconds of the C and the Lua twin, measured round by round.
local function per_frame(name, c_out, lua_out)
  local c_ms, lua_ms = {}, {}
  for i = 1, RUNS do
    local c1, cn = timed(c_cmd(name, 1, c_out)), timed(c_cmd(name, FRAMES, c_out))
    local l1, ln = timed(lua_cmd(name, 1, lua_out)), timed(lua_cmd(name, FRAMES, lua_out))
    c_ms[i] = (cn - c1) / (FRAMES - 1) * 1000
    lua_ms[i] = (ln - l1) / (FRAMES - 1) * 1000
  end
  return c_ms, lua_ms
end

local function run()
  measure.run("make -s -f tests/twins/Makefile")
  measure.run("mkdir -p " .. TMP)
  local lines = {
    "| scene | C ms/frame | glsandbox ms/frame | ratio | pixels differing from C (max diff) |",
    "|---|---|---|---|---|",
  }
  for _, case in ipairs{{"tess", "tessellated star with a hole, Lua callbacks"},
                        {"nurbs", "trimmed NURBS surface"}} do
    local name = case[1]
    local c_png, lua_png = TMP .. "/glu-" .. name .. "-c.png", TMP .. "/glu-" .. name .. "-lua.png"
    local c_ms, lua_ms = per_frame(name, c_png, lua_png)
    local r = gs.compare(assert(gs.load_png(lua_png)), assert(gs.load_png(c_png)), EXACT)
    local c, l = measure.median(c_ms), measure.median(lua_ms)
    local function mm(list)
      local lo, hi = measure.range(list)
      return ("%.3f (%.3f-%.3f)"):format(measure.median(list), lo, hi)
    end
    lines[#lines + 1] = ("| %s | %s | %s | %.2f | %d (%d) |"):format(case[2], mm(c_ms), mm(lua_ms), l / c,
      r.mismatched, r.max_diff or 0)
  end
  return lines
end

local lines = run()
for _, l in ipairs(lines) do print(l) end
return lines
