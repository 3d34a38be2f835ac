-- The planar shadows lab's grading spec: one group of tests per step of
-- the lab text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/shadows/solution.lua \
--     --spec examples/shadows/grading.lua SUBMISSION... --out DIR
--
-- A shadow draw is one whose modelview is singular: the shadow matrix
-- squashes everything onto the floor's plane. The rules judge where the
-- shadow falls (corners of the cube projected through the student's matrix
-- and the solution's), that it is unlit, how it avoids z-fighting with the
-- floor (a polygon offset towards the eye on the shadow, one away from it
-- on the floor, or the depth test off), and that the stencil keeps it to
-- the floor and blends each pixel once. Another stencil value, GL_LESS
-- with GL_REPLACE instead of GL_EQUAL with GL_INCR, or the matrix written
-- out by hand get full marks.

local T = require "glsandbox.grade_trace"
local W = require "glsandbox.grade_world"

-- Singular next to the size of the matrix's entries (a view has entries
-- of about 1, a shadow matrix of about the light's height).
local function is_shadow(d)
  if d.vertices == 0 then return false end
  local m, size = d.state.GL_MODELVIEW_MATRIX, 0
  for i = 1, 16 do size = math.max(size, math.abs(m[i])) end
  return math.abs(W.det4(m)) < 1e-6 * size ^ 4
end

local function is_floor(d)
  local b = d.bounds
  return d.vertices > 0 and not is_shadow(d) and b and b[2] == b[5] and b[4] - b[1] > 2
end

local function shadows(t) return t:select(is_shadow) end
local function floors(t) return t:select(is_floor) end

local function need_shadow(t)
  if #shadows(t) == 0 then
    return false, "no draw is squashed onto the floor: draw the cube a second time with " ..
      "glMultMatrixf(shadowMatrix(FLOOR, LIGHT)) in force"
  end
  return true
end

-- Where a draw puts the corners of its object-space box, as world points.
local function corners(t, d)
  local b, m = d.bounds, W.model(t, d)
  local out = {}
  for i = 0, 7 do
    local x, y, z, w = W.apply(m, i & 1 == 0 and b[1] or b[4], i & 2 == 0 and b[2] or b[5], i & 4 == 0 and b[3] or b[6])
    out[#out + 1] = w ~= 0 and {x / w, y / w, z / w} or {math.huge, math.huge, math.huge}
  end
  return out
end

local shadow_cast = {id = "shadow_cast", check = function(s, r)
  local ok, why = need_shadow(s)
  if not ok then return ok, why end
  local want = corners(r, shadows(r)[1])
  for _, d in ipairs(shadows(s)) do
    if d.state.GL_LIGHTING then
      return false, "the shadow is drawn with lighting on, so it takes a lit colour instead of the dark one you " ..
        "gave: call glDisable(GL_LIGHTING) before drawing it (and glEnable after)"
    end
    local mine = corners(s, d)
    for i = 1, 8 do
      if W.distance(mine[i], want[i]) > 0.01 then
        return false, ("the shadow falls in the wrong place (a corner at %s instead of %s): build the shadow " ..
          "matrix from the lamp's own position, LIGHT = {1.5, 3.5, 1.0, 1}, a point (w = 1), and the floor's " ..
          "plane {0, 1, 0, 0}"):format(W.format(mine[i]), W.format(want[i]))
      end
    end
  end
  return true
end}

local function pulled(state)
  return state.GL_POLYGON_OFFSET_FILL and (state.GL_POLYGON_OFFSET_FACTOR < 0 or state.GL_POLYGON_OFFSET_UNITS < 0)
end

local function pushed(state)
  return state.GL_POLYGON_OFFSET_FILL and (state.GL_POLYGON_OFFSET_FACTOR > 0 or state.GL_POLYGON_OFFSET_UNITS > 0)
end

local no_z_fight = {id = "no_z_fight", check = function(s)
  local ok, why = need_shadow(s)
  if not ok then return ok, why end
  local floor_pushed = #floors(s) > 0
  for _, f in ipairs(floors(s)) do floor_pushed = floor_pushed and pushed(f.state) end
  for _, d in ipairs(shadows(s)) do
    local st = d.state
    if st.GL_DEPTH_TEST and not pulled(st) and not floor_pushed then
      if pushed(st) then
        return false, ("the shadow is drawn with glPolygonOffset(%g, %g), which pushes it away from the eye, " ..
          "behind the floor, so it never shows: pull it forward with negative values, " ..
          "glPolygonOffset(-1, -1)"):format(st.GL_POLYGON_OFFSET_FACTOR, st.GL_POLYGON_OFFSET_UNITS)
      end
      return false, "the shadow lies in the floor's plane, at the floor's depth, so the two fight over every " ..
        "pixel (z-fighting: a speckled shadow): call glEnable(GL_POLYGON_OFFSET_FILL) and " ..
        "glPolygonOffset(-1, -1) before drawing it"
    end
  end
  return true
end}

local blended_once = {id = "blended_once", check = function(s)
  local ok, why = need_shadow(s)
  if not ok then return ok, why end
  local marked = 0
  for _, f in ipairs(floors(s)) do marked = T.stencil_after(f.state, marked) end
  for _, d in ipairs(shadows(s)) do
    local st = d.state
    if not st.GL_BLEND or st.GL_BLEND_SRC ~= "GL_SRC_ALPHA" or st.GL_BLEND_DST ~= "GL_ONE_MINUS_SRC_ALPHA" then
      return false, "the shadow is not blended with glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), so it " ..
        "is black instead of darkening the floor: call glEnable(GL_BLEND) and glBlendFunc before it"
    end
    if not st.GL_STENCIL_TEST or marked == 0 or not T.stencil_passes(st, marked) or T.stencil_passes(st, 0) then
      return false, "the shadow is drawn without a stencil test that keeps it to the floor, so it blends twice " ..
        "where the cube's faces overlap (darker patches) and hangs over the floor's edge: mark the floor's " ..
        "pixels while drawing it (glStencilFunc(GL_ALWAYS, 1, 0xFF), glStencilOp(GL_KEEP, GL_KEEP, " ..
        "GL_REPLACE)) and draw the shadow with glStencilFunc(GL_EQUAL, 1, 0xFF)"
    end
    if T.stencil_passes(st, T.stencil_after(st, marked)) then
      return false, ("the shadow's stencil test passes a pixel again after the shadow has blended there (%s " ..
        "leaves the mark as it is), so each overlapping face darkens it once more: change the mark on the " ..
        "shadow's pass, glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)"):format(tostring(st.GL_STENCIL_PASS_DEPTH_PASS))
    end
  end
  return true
end}

return {
  title = "Planar shadows lab",
  size = 128,
  views = {
    {name = "front", eye = {0, 3, 5.5}, target = {0, 0.5, 0}, label = "from the lab's camera"},
    {name = "high", eye = {-3, 5, 3}, target = {0, 0.5, 0}, label = "from high on the left"},
  },
  trace_view = "front",
  hints = false,
  groups = {
    {name = "Step 1: the shadow matrix", tests = {
      {name = "The cube is squashed onto the floor from the lamp, unlit", rule = shadow_cast, points = 2},
    }},
    {name = "Step 2: polygon offset against z-fighting", tests = {
      {name = "The shadow wins the depth test against the floor", rule = no_z_fight, points = 2},
    }},
    {name = "Step 3: blended once, on the floor only", tests = {
      {name = "The shadow is blended through the stencil, once per pixel", rule = blended_once, points = 2},
    }},
    {name = "The picture", tests = {
      {name = "The shadow from the lab's camera", view = "front", compare = "color", points = 1,
       message = "An even, half-dark shadow on the floor, away from the lamp."},
      {name = "The shadow from high on the left", view = "high", compare = "color", points = 1,
       message = "The shadow ends at the floor's edge."},
    }},
  },
}
