-- build/glsandbox exec bench/frames.lua SCENE SIZE FRAMES [OUT.png [SUPERSAMPLE [uncounted]]]
--
-- Renders SCENE through gs.render with timing on and prints the line
--   frame_ms t1 t2 ... tF
-- as the C twins do (each frame from the camera load to glFinish), then
--   render_s S
-- (the whole gs.render call: context, script, frames, read-back) and writes
-- the last frame to OUT.png. One process per call, so LP_NUM_THREADS,
-- GALLIUM_DRIVER and GLIBC_TUNABLES apply as they would to glsandbox.
-- "uncounted" renders without the instruction budget's count hook (the
-- time budget still holds), to measure what the hook costs.

local gs = require "glsandbox"

local scene, size, frames, out, supersample, counting = ...
size, frames = math.tointeger(tonumber(size)), math.tointeger(tonumber(frames))
supersample = math.tointeger(tonumber(supersample or 1))
if not (scene and size and frames and supersample) then
  io.stderr:write("usage: glsandbox exec bench/frames.lua SCENE SIZE FRAMES [OUT.png [SUPERSAMPLE]]\n")
  return 2
end

local frame, err, extras = gs.render(scene, {size = size, frames = frames, timing = true,
                                             supersample = supersample, count_instructions = counting ~= "uncounted"})
if not frame then
  io.stderr:write(err.message, "\n")
  return 1
end
local parts = {}
for i, ms in ipairs(extras.frame_ms) do parts[i] = string.format("%.4f", ms) end
print("frame_ms " .. table.concat(parts, " "))
print(string.format("render_s %.6f", extras.seconds))
if out and out ~= "" then frame:save(out) end
return 0
