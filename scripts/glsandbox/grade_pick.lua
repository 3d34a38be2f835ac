-- Judging a pick, for grading specs of views with clicks: what the
-- student's GL_SELECT pass drew with, how its hit records compare with the
-- reference's, and which object the frame after the click highlights.
--
-- A view with clicks records, in trace.views[name] (grade_run.view_record),
-- each selection the click made (gs.render's extras.selections: hits,
-- records, and the projection and viewport of the first draw in GL_SELECT)
-- and the trace of the frame after it. A right pick's projection is
-- gluPickMatrix(x, height - y, w, h, viewport) times the scene's own
-- projection (the one its display() draws with), so dividing that out
-- tells a pick matrix thrown away, one around the wrong point or one
-- multiplied on the wrong side apart.

local W = require "glsandbox.grade_world"

local M = {}

-- GL's depth as hit records hold it: 0 .. 2^32 - 1.
M.DEPTH_MAX = 0xFFFFFFFF

-- A gluPickMatrix: a scale and a translation in x and y alone. Returns
-- sx, sy, tx, ty, or nil for any other matrix.
function M.pick_form(m)
  local size = 0
  for i = 1, 16 do size = math.max(size, math.abs(m[i])) end
  local eps = 1e-6 * math.max(size, 1)
  for _, i in ipairs({2, 3, 4, 5, 7, 8, 9, 10, 12, 15}) do
    if math.abs(m[i]) > eps then return nil end
  end
  if math.abs(m[11] - 1) > 1e-6 or math.abs(m[16] - 1) > 1e-6 or m[1] <= 0 or m[6] <= 0 then return nil end
  return m[1], m[6], m[13], m[14]
end

local function near_identity(m)
  for i = 1, 16 do
    local want = (i % 5 == 1) and 1 or 0
    if math.abs(m[i] - want) > 1e-6 then return false end
  end
  return true
end

-- Where a pick matrix is centred, in GL's window coordinates (y up), and
-- its width and height in pixels, for the viewport {x, y, w, h}.
function M.pick_region(sx, sy, tx, ty, viewport)
  local dx, dy = viewport[3] / sx, viewport[4] / sy
  return viewport[1] + (viewport[3] - tx * dx) / 2, viewport[2] + (viewport[4] - ty * dy) / 2, dx, dy
end

-- What the projection of a selection is, next to `scene`, the projection
-- the script's display() draws with:
--   {kind = "pick", x =, y =, w =, h =}  gluPickMatrix times the projection (x, y: GL's window coordinates)
--   {kind = "identity"}       the scene's projection alone: the pick matrix was thrown away
--   {kind = "reversed"}       the projection times the pick matrix: gluPickMatrix called after it
--   {kind = "pick_only"}      a pick matrix with no projection after it
--   {kind = "other"}          none of these
function M.pick_kind(sel, scene)
  local p, vp = sel.projection, sel.viewport
  if not (p and vp and scene) then return {kind = "other"} end
  local inv = W.inverse(scene)
  if inv then
    local left = W.mul(p, inv)
    if near_identity(left) then return {kind = "identity"} end
    local sx, sy, tx, ty = M.pick_form(left)
    if sx then
      local x, y, w, h = M.pick_region(sx, sy, tx, ty, vp)
      return {kind = "pick", x = x, y = y, w = w, h = h}
    end
    if M.pick_form(W.mul(inv, p)) then return {kind = "reversed"} end
  end
  if M.pick_form(p) then return {kind = "pick_only"} end
  return {kind = "other"}
end

-- The projection a trace's draws use (its first draw's), or nil.
function M.scene_projection(trace)
  local d = trace and trace.draws[1]
  return d and d.state.GL_PROJECTION_MATRIX
end

-- The records sorted nearest first (by zmin, then zmax).
function M.by_depth(sel)
  local recs = {table.unpack(sel and sel.records or {})}
  table.sort(recs, function(a, b)
    if a.zmin ~= b.zmin then return a.zmin < b.zmin end
    return a.zmax < b.zmax
  end)
  return recs
end

-- Two selections hit the same things: as many records, at the same depths
-- (within tolerance, a fraction of the depth range), whatever the names.
function M.same_hits(a, b, tolerance)
  if not (a and b) or a.hits ~= b.hits then return false end
  local tol = (tolerance or 2e-3) * M.DEPTH_MAX
  local ra, rb = M.by_depth(a), M.by_depth(b)
  if #ra ~= #rb then return false end
  for i = 1, #ra do
    if math.abs(ra[i].zmin - rb[i].zmin) > tol or math.abs(ra[i].zmax - rb[i].zmax) > tol then return false end
  end
  return true
end

-- Every record names its object: one name at least, and the last names of
-- the records all differ.
function M.named_apart(sel)
  local seen = {}
  for _, r in ipairs(sel.records) do
    local name = r.names[#r.names]
    if not name or seen[name] then return false end
    seen[name] = true
  end
  return true
end

-- The depths all of a selection's records span: the nearest zmin and the
-- farthest zmax, or nil with no record.
function M.span(sel)
  local lo, hi
  for _, r in ipairs(sel and sel.records or {}) do
    lo, hi = math.min(lo or r.zmin, r.zmin), math.max(hi or r.zmax, r.zmax)
  end
  return lo, hi
end

-- Fewer records than the reference's over the same depths: the objects
-- were hit, but under names that did not change between them.
function M.merged(sel, want, tolerance)
  if not (sel and want) or sel.hits < 1 or sel.hits >= want.hits then return false end
  local tol = (tolerance or 2e-3) * M.DEPTH_MAX
  local a, b = M.span(sel)
  local c, d = M.span(want)
  return a ~= nil and c ~= nil and math.abs(a - c) <= tol and math.abs(b - d) <= tol
end

-- The index of the record for which better(record, best so far) held
-- last, or nil for no record.
local function best_by(better)
  return function(recs)
    local best
    for i, r in ipairs(recs) do
      if not best or better(r, recs[best]) then best = i end
    end
    return best
  end
end

-- The index, in a list of records, of the record each way of choosing takes.
M.CHOICES = {
  nearest = best_by(function(a, b) return a.zmin < b.zmin end),
  first = function(recs) return #recs > 0 and 1 or nil end,
  last = function(recs) return #recs > 0 and #recs or nil end,
  zmax = best_by(function(a, b) return a.zmax < b.zmax end),
  farthest = best_by(function(a, b) return a.zmin > b.zmin end),
}

-- The draws of a trace in the highlight colour ({r, g, b}, 0..1).
function M.highlighted(trace, color, tolerance)
  local out, tol = {}, tolerance or 0.02
  for _, d in ipairs(trace and trace.draws or {}) do
    local c = d.state.GL_CURRENT_COLOR
    if c and d.vertices > 0 and math.abs(c[1] - color[1]) <= tol and math.abs(c[2] - color[2]) <= tol and
       math.abs(c[3] - color[3]) <= tol then
      out[#out + 1] = d
    end
  end
  return out
end

-- Where the centre of a draw's object-space box is in the window (x, y
-- from the top, as GLUT gives them), or nil behind the eye.
function M.screen_point(d, size)
  local b, st = d.bounds, d.state
  if not b then return nil end
  local x, y, _, w = W.apply(W.mul(st.GL_PROJECTION_MATRIX, st.GL_MODELVIEW_MATRIX), (b[1] + b[4]) / 2,
    (b[2] + b[5]) / 2, (b[3] + b[6]) / 2)
  if w <= 0 then return nil end
  return (x / w + 1) / 2 * size[1], (1 - y / w) / 2 * size[2]
end

-- The two traces highlight the same objects: as many draws in the colour,
-- each at the same place on screen (within px pixels).
function M.same_highlight(a, b, color, size, px)
  local ha, hb = M.highlighted(a, color), M.highlighted(b, color)
  if #ha ~= #hb then return false, ha end
  for i = 1, #ha do
    local xa, ya = M.screen_point(ha[i], size)
    local xb, yb = M.screen_point(hb[i], size)
    if not (xa and xb) or math.abs(xa - xb) > (px or 2) or math.abs(ya - yb) > (px or 2) then return false, ha end
  end
  return true, ha
end

return M
