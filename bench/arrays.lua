-- 10^5 GL_POINTS a frame at 512², drawn three ways side by side in one run:
-- glDrawArrays from Lua tables (bench/scenes/points_arrays.lua), the same
-- points in immediate mode (bench/scenes/points_immediate.lua), and each
-- one's C twin (bench/twins/points_arrays.c, bench/twins/points.c), with
-- the pixel error of each Lua frame against its C twin's beside it.
--
--   build/glsandbox exec bench/arrays.lua [ROUNDS]
--
-- Each round runs the four programs once (16 frames, the first 2 left out:
-- llvmpipe compiles its shaders there) and takes each run's median frame;
-- the figures are the medians of the rounds, and each ratio the median of
-- the rounds' own ratios. Run from the top of the tree.
package.path = "bench/?.lua;" .. package.path
local gs = require "glsandbox"
local measure = require "lib.measure"
local image_error = require "lib.image_error"

local ROUNDS = tonumber(arg and arg[1]) or 5
local FRAMES, WARMUP = 16, 2
local TMP = "build/bench/tmp/arrays"

assert(os.execute("mkdir -p " .. TMP) == true)
for _, twin in ipairs{"build/bench/points", "build/bench/points_arrays"} do
  assert(os.execute("make -s -f bench/Makefile " .. twin) == true, "cannot build " .. twin)
end

local CASES = {
  {name = "glDrawArrays", lua = "bench/scenes/points_arrays.lua", twin = "build/bench/points_arrays"},
  {name = "immediate", lua = "bench/scenes/points_immediate.lua", twin = "build/bench/points"},
}

local lua_ms = {}
for _, c in ipairs(CASES) do c.cs, c.ls, c.ratios = {}, {}, {} end
local arrays_over_immediate = {}
for round = 1, ROUNDS do
  for _, c in ipairs(CASES) do
    local out = TMP .. "/c_" .. c.name .. ".png"
    local words = {c.twin, "--size", "512", "--frames", tostring(FRAMES), "--out", out}
    local c_ms = measure.steady(measure.parse_frames(measure.run(measure.line(nil, words))), WARMUP)
    local frame, err, extras = gs.render(c.lua, {frames = FRAMES, timing = true})
    assert(frame, err and err.message)
    local l_ms = measure.steady(extras.frame_ms, WARMUP)
    c.cs[round], c.ls[round], c.ratios[round] = c_ms, l_ms, l_ms / c_ms
    lua_ms[c.name] = l_ms
    if round == 1 then c.err = image_error.measure(frame, assert(gs.load_png(out))) end
  end
  arrays_over_immediate[round] = lua_ms.glDrawArrays / lua_ms.immediate
end

for _, c in ipairs(CASES) do
  print(("10^5 points, %-12s  C %.2f ms  glsandbox %.2f ms  ratio %.2f× (rounds %d)  pixel error: max %d, "
    .. "%d of %d pixels off by more than 3"):format(c.name, measure.median(c.cs), measure.median(c.ls),
    measure.median(c.ratios), ROUNDS, math.max(c.err.max[1], c.err.max[2], c.err.max[3]), c.err.off3, c.err.pixels))
end
print(("glsandbox glDrawArrays / immediate mode: %.2f× (median of %d rounds' ratios)"):format(
  measure.median(arrays_over_immediate), ROUNDS))
