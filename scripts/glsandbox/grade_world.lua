-- Where a traced draw is in the world, for grading rules that judge
-- transforms rather than pixels: an object's centre, its axes, its depth
-- from the eye, and where a light is.
--
-- A draw's GL_MODELVIEW_MATRIX is view × model. The trace knows the view it
-- was rendered from (grade_trace.wrap keeps its inverse as to_world), so
-- to_world × modelview is the model matrix the student's calls built, the
-- same whichever view the grader rendered from.

local M = {}

-- Column-major 4x4 product a × b.
function M.mul(a, b)
  local out = {}
  for c = 0, 3 do
    for r = 1, 4 do
      local s = 0
      for k = 0, 3 do s = s + a[k * 4 + r] * b[c * 4 + k + 1] end
      out[c * 4 + r] = s
    end
  end
  return out
end

function M.apply(m, x, y, z, w)
  w = w or 1
  return m[1] * x + m[5] * y + m[9] * z + m[13] * w,
         m[2] * x + m[6] * y + m[10] * z + m[14] * w,
         m[3] * x + m[7] * y + m[11] * z + m[15] * w,
         m[4] * x + m[8] * y + m[12] * z + m[16] * w
end

-- The model matrix of draw d in trace t (world from object coordinates).
function M.model(t, d)
  local mv = d.state.GL_MODELVIEW_MATRIX
  if not t.to_world then return mv end
  return M.mul(t.to_world, mv)
end

-- The centre of a draw's object-space box, in world coordinates (the
-- object origin for a draw the trace saw no vertices of).
function M.centre(t, d)
  local b = d.bounds or {0, 0, 0, 0, 0, 0}
  local x, y, z = M.apply(M.model(t, d), (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, (b[3] + b[6]) / 2)
  return {x, y, z}
end

-- The centre's distance in front of the eye (positive in front): what a
-- back-to-front sort orders by.
function M.eye_depth(d)
  local b = d.bounds or {0, 0, 0, 0, 0, 0}
  local _, _, z = M.apply(d.state.GL_MODELVIEW_MATRIX, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2, (b[3] + b[6]) / 2)
  return -z
end

-- Half the diagonal of a draw's object-space box: its size, unchanged by
-- how it is placed.
function M.radius(d)
  local b = d.bounds
  if not b then return 0 end
  return math.sqrt((b[4] - b[1]) ^ 2 + (b[5] - b[2]) ^ 2 + (b[6] - b[3]) ^ 2) / 2
end

-- The lengths of the model matrix's three axes: 1, 1, 1 unless it scales.
function M.scales(m)
  local out = {}
  for c = 0, 2 do
    out[c + 1] = math.sqrt(m[c * 4 + 1] ^ 2 + m[c * 4 + 2] ^ 2 + m[c * 4 + 3] ^ 2)
  end
  return out
end

-- The largest difference between the unit axes of two model matrices
-- (0 when they are turned the same way, whatever their scale and place).
function M.turn_difference(a, b)
  local sa, sb = M.scales(a), M.scales(b)
  local d = 0
  for c = 0, 2 do
    for r = 1, 3 do
      local x = sa[c + 1] > 0 and a[c * 4 + r] / sa[c + 1] or 0
      local y = sb[c + 1] > 0 and b[c * 4 + r] / sb[c + 1] or 0
      d = math.max(d, math.abs(x - y))
    end
  end
  return d
end

-- The inverse of a column-major 4x4 matrix, or nil when it is singular.
function M.inverse(m)
  local a = {}
  for r = 1, 4 do
    a[r] = {}
    for c = 1, 4 do a[r][c] = m[(c - 1) * 4 + r] end
    for c = 1, 4 do a[r][4 + c] = r == c and 1 or 0 end
  end
  for c = 1, 4 do
    local p = c
    for r = c + 1, 4 do
      if math.abs(a[r][c]) > math.abs(a[p][c]) then p = r end
    end
    if math.abs(a[p][c]) < 1e-12 then return nil end
    a[c], a[p] = a[p], a[c]
    local d = a[c][c]
    for k = 1, 8 do a[c][k] = a[c][k] / d end
    for r = 1, 4 do
      if r ~= c and a[r][c] ~= 0 then
        local f = a[r][c]
        for k = 1, 8 do a[r][k] = a[r][k] - f * a[c][k] end
      end
    end
  end
  local out = {}
  for r = 1, 4 do
    for c = 1, 4 do out[(c - 1) * 4 + r] = a[r][4 + c] end
  end
  return out
end

-- The determinant of a whole 4x4 matrix: 0 for a projection onto a plane
-- (a shadow matrix), which the 3x3 part of view x shadow does not show.
function M.det4(m)
  local function minor(c1, c2, c3, r1, r2, r3)
    local function e(c, r) return m[(c - 1) * 4 + r] end
    return e(c1, r1) * (e(c2, r2) * e(c3, r3) - e(c3, r2) * e(c2, r3))
         - e(c2, r1) * (e(c1, r2) * e(c3, r3) - e(c3, r2) * e(c1, r3))
         + e(c3, r1) * (e(c1, r2) * e(c2, r3) - e(c2, r2) * e(c1, r3))
  end
  return m[1] * minor(2, 3, 4, 2, 3, 4) - m[5] * minor(1, 3, 4, 2, 3, 4)
       + m[9] * minor(1, 2, 4, 2, 3, 4) - m[13] * minor(1, 2, 3, 2, 3, 4)
end

function M.sub(a, b) return {a[1] - b[1], a[2] - b[2], a[3] - b[3]} end
function M.length(a) return math.sqrt(a[1] ^ 2 + a[2] ^ 2 + a[3] ^ 2) end
function M.distance(a, b) return M.length(M.sub(a, b)) end

-- A light's position in world coordinates: GL keeps it in eye coordinates
-- (transformed by the modelview at the glLightfv call). w = 0 is a
-- direction, w = 1 (or any other w) a point.
function M.light_world(t, d, i)
  local light = d.state.lights and d.state.lights[i + 1]
  if not light then return nil end
  local p = light.position
  if not t.to_world then return {p[1], p[2], p[3], p[4]} end
  local x, y, z, w = M.apply(t.to_world, p[1], p[2], p[3], p[4])
  return {x, y, z, w}
end

-- "(1.00, 2.00, 0.50)"
function M.format(v)
  return ("(%.2f, %.2f, %.2f)"):format(v[1], v[2], v[3])
end

return M
