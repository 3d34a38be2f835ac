-- --buffer, shared by render and watch: which picture of a frame is written.

local M = {}

M.CHOICES = {"color", "stencil", "depth", "all", "stencil-raw", "depth-raw"}

M.HELP = [[
  --buffer color|stencil|depth|all|stencil-raw|depth-raw
                           which picture to write (default color):
                           stencil: each value in the window's false colour,
                             with a legend of the values and their pixel counts
                           depth: grey over the drawn pixels' depth range
                             (nearest white, farthest dark grey, cleared
                             black), with the range in a legend
                           all: colour, stencil and depth side by side, labelled
                           stencil-raw: the 8-bit stencil values as grey
                           depth-raw: 16-bit grey (0 near, 65535 far)
]]

local NEEDS = {
  stencil = {"stencil_bits", "stencil", "GLUT_STENCIL"},
  ["stencil-raw"] = {"stencil_bits", "stencil", "GLUT_STENCIL"},
  depth = {"depth_bits", "depth", "GLUT_DEPTH"},
  ["depth-raw"] = {"depth_bits", "depth", "GLUT_DEPTH"},
}

-- Writes the picture; returns true, or nil, a message and whether the scene
-- ("scene") or the output ("output") is at fault.
function M.write(frame, path, buffer, script)
  buffer = buffer or "color"
  local need = NEEDS[buffer]
  if need and frame[need[1]] == 0 then
    return nil, ("%s: --buffer %s: the scene has no %s buffer; add %s to its glutInitDisplayMode"):format(
      script, buffer, need[2], need[3]), "scene"
  end
  local ok, why
  if buffer == "color" then
    ok, why = pcall(frame.save, frame, path, "color")
  elseif buffer == "stencil-raw" or buffer == "depth-raw" then
    ok, why = pcall(frame.save, frame, path, need[2])
  else
    ok, why = pcall(frame.save_view, frame, path, buffer)
  end
  if not ok then return nil, tostring(why), "output" end
  return true
end

return M
