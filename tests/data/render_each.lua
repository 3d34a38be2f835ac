-- glsandbox exec [--backend NAME] tests/data/render_each.lua OUTDIR SIZE SCENE...
--
-- Renders each SCENE (in this one process, so on one backend) and writes
-- OUTDIR/N.color.png, and N.stencil.png and N.depth.png where the scene
-- has those buffers, N being the scene's place in the list. Prints
-- "N depth_bits stencil_bits" per scene, or "N error MESSAGE".
local gs = require "glsandbox"

local out, size = ...
size = math.tointeger(tonumber(size))
for i = 3, select("#", ...) do
  local scene = select(i, ...)
  local n = i - 2
  local frame, err = gs.render(scene, {size = size})
  if not frame then
    print(n .. " error " .. err.message)
  else
    assert(frame:save(("%s/%d.color.png"):format(out, n)))
    if frame.stencil_bits > 0 then assert(frame:save(("%s/%d.stencil.png"):format(out, n), "stencil")) end
    if frame.depth_bits > 0 then assert(frame:save(("%s/%d.depth.png"):format(out, n), "depth")) end
    print(("%d %d %d"):format(n, frame.depth_bits, frame.stencil_bits))
  end
end
return 0
