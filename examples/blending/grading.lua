-- The blending lab's grading spec: one group of tests per step of the lab
-- text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/blending/solution.lua \
--     --spec examples/blending/grading.lua SUBMISSION... --out DIR
--
-- The rules read the draw order and each draw's blend and depth state
-- from the trace: opaque draws before blended ones, depth writes off (and
-- the depth test on) for the blended ones, and the blended ones farthest
-- from the eye first. The trace is taken from behind the panes, where
-- sorting by world z gives the wrong order, and the pictures from the
-- front and from behind. Any sort that orders by distance from the eye
-- gets full marks, however it is written.

local W = require "glsandbox.grade_world"

local function is_pane(d)
  return d.state.GL_CURRENT_COLOR[4] < 0.99
end

local PANE_NAMES = {"the red pane", "the green pane", "the blue pane"}

local function pane_name(d)
  local c = d.state.GL_CURRENT_COLOR
  if c[1] > c[2] and c[1] > c[3] then return PANE_NAMES[1] end
  if c[2] > c[3] then return PANE_NAMES[2] end
  return PANE_NAMES[3]
end

local function split(t)
  local panes, opaque = {}, {}
  for _, d in ipairs(t.draws) do
    if d.vertices > 0 then
      if is_pane(d) then panes[#panes + 1] = d else opaque[#opaque + 1] = d end
    end
  end
  return panes, opaque
end

local function need_panes(panes)
  if #panes < 3 then
    return false, "three panes of alpha 0.5 are not drawn: keep the loop that calls drawPane for each"
  end
  return true
end

local opaque_first = {id = "opaque_first", check = function(s)
  local panes, opaque = split(s)
  local ok, why = need_panes(panes)
  if not ok then return ok, why end
  for _, p in ipairs(panes) do
    if not p.state.GL_BLEND then
      return false, ("%s is drawn with blending off, so it hides what is behind it: call glEnable(GL_BLEND) " ..
        "before the panes"):format(pane_name(p))
    end
    if p.state.GL_BLEND_SRC ~= "GL_SRC_ALPHA" or p.state.GL_BLEND_DST ~= "GL_ONE_MINUS_SRC_ALPHA" then
      return false, ("%s blends with glBlendFunc(%s, %s): use glBlendFunc(GL_SRC_ALPHA, " ..
        "GL_ONE_MINUS_SRC_ALPHA), so its alpha of 0.5 is its share of the pixel"):format(pane_name(p),
        tostring(p.state.GL_BLEND_SRC), tostring(p.state.GL_BLEND_DST))
    end
  end
  local first_pane = panes[1].index
  for _, d in ipairs(opaque) do
    if d.index > first_pane then
      return false, ("%s comes after a pane: the pane's depth is already in the depth buffer, so whatever of " ..
        "it lies behind the pane fails the depth test and never shows through. Draw the opaque things first"):format(
        s:where(d))
    end
  end
  return true
end}

local depth_writes_off = {id = "depth_writes_off", check = function(s)
  local panes, opaque = split(s)
  local ok, why = need_panes(panes)
  if not ok then return ok, why end
  for _, p in ipairs(panes) do
    if not p.state.GL_DEPTH_TEST then
      return false, ("%s is drawn with the depth test off, so it shows even where the pillar is in front of " ..
        "it: keep the depth test on and turn only depth writes off, with glDepthMask(GL_FALSE)"):format(pane_name(p))
    end
    if p.state.GL_DEPTH_WRITEMASK then
      return false, ("%s writes its depth (glDepthMask is GL_TRUE), so a pane drawn after it and behind it " ..
        "fails the depth test and vanishes: call glDepthMask(GL_FALSE) before the panes"):format(pane_name(p))
    end
  end
  for _, d in ipairs(opaque) do
    if not d.state.GL_DEPTH_WRITEMASK then
      return false, ("%s is drawn with depth writes off: call glDepthMask(GL_TRUE) after the panes"):format(s:where(d))
    end
  end
  return true
end}

local sorted = {id = "sorted", check = function(s)
  local panes = split(s)
  local ok, why = need_panes(panes)
  if not ok then return ok, why end
  for i = 2, #panes do
    local a, b = panes[i - 1], panes[i]
    if W.eye_depth(a) < W.eye_depth(b) - 1e-6 then
      return false, ("%s is drawn before %s, which is farther from the eye (seen from behind the panes): " ..
        "blending is not symmetric, so the panes must be drawn farthest first. Sort them every frame by their " ..
        "distance from the eye (the camera moves), not by where they are in the world"):format(
        pane_name(a), pane_name(b))
    end
  end
  return true
end}

return {
  title = "Blending lab",
  size = 128,
  views = {
    {name = "front", eye = {0, 1.8, 5}, target = {0, 0.7, 0}, label = "from the lab's camera"},
    {name = "behind", eye = {3, 2, -5}, target = {0, 0.7, 0}, label = "from behind the pillar"},
  },
  trace_view = "behind",
  hints = false,
  groups = {
    {name = "Step 1: opaque first, then the panes blended", tests = {
      {name = "The panes are blended, after every opaque draw", rule = opaque_first, points = 2},
    }},
    {name = "Step 2: depth writes off for the panes", tests = {
      {name = "The panes are depth-tested but write no depth", rule = depth_writes_off, points = 2},
    }},
    {name = "Step 3: farthest first", tests = {
      {name = "The panes are drawn farthest from the eye first", rule = sorted, points = 2},
    }},
    {name = "The picture", tests = {
      {name = "The panes from the front", view = "front", compare = "color", points = 1,
       message = "Each pane tints what is behind it: the pillar, the other panes, the floor."},
      {name = "The panes from behind", view = "behind", compare = "color", points = 1,
       message = "From behind, the pillar hides part of the panes and the blue pane is the farthest."},
    }},
  },
}
