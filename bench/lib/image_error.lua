-- Image error of a frame against a reference of the same size: per RGB
-- channel the mean and the largest absolute difference in levels (0-255),
-- and the number of pixels where some channel is off by more than 3.

local M = {}

function M.measure(frame, ref)
  assert(frame.width == ref.width and frame.height == ref.height, "image_error: sizes differ")
  local sum, max = {0, 0, 0}, {0, 0, 0}
  local off = 0
  local w, h = frame.width, frame.height
  local abs = math.abs
  for y = 0, h - 1 do
    for x = 0, w - 1 do
      local r, g, b = frame:pixel(x, y)
      local R, G, B = ref:pixel(x, y)
      local dr, dg, db = abs(r - R), abs(g - G), abs(b - B)
      sum[1], sum[2], sum[3] = sum[1] + dr, sum[2] + dg, sum[3] + db
      if dr > max[1] then max[1] = dr end
      if dg > max[2] then max[2] = dg end
      if db > max[3] then max[3] = db end
      if dr > 3 or dg > 3 or db > 3 then off = off + 1 end
    end
  end
  local n = w * h
  return {mean = {sum[1] / n, sum[2] / n, sum[3] / n}, max = max, off3 = off, pixels = n}
end

return M
