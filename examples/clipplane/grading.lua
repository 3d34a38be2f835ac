-- The clip-plane reflection lab's grading spec: one group of tests per step
-- of the lab text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/clipplane/solution.lua \
--     --spec examples/clipplane/grading.lua SUBMISSION... --out DIR
--
-- GL keeps a clip plane in eye coordinates: glClipPlane's {a, b, c, d} is
-- transformed by the modelview in force at the call. The trace holds each
-- draw's planes as GL keeps them, and knows the view it was rendered from,
-- so the rules turn them back into world planes and compare with the
-- solution's: the plane given after the mirror with its sign flipped, on
-- another plane number, scaled, or kept by glPushAttrib gets full marks;
-- the plane given after the mirror as it is, with the wrong sign, or in
-- init() (before the camera's view is loaded, so it turns with the camera)
-- is named for what it does. Step 3 is the reflection lab's stencil pass,
-- judged by the same rules (grade.hints).

local grade = ...
local hints = grade.hints
local T = grade.trace

-- A plane {a, b, c, d} kept in eye coordinates, in world coordinates with
-- a unit normal: n_world = R n_eye, d_world = d_eye - n_world . t, where R
-- and t are the rotation and the eye's position of the trace's inverse view.
local function world_plane(t, eq)
  local m = t.to_world
  local n = {eq[1], eq[2], eq[3]}
  local w = n
  if m then
    w = {m[1] * n[1] + m[5] * n[2] + m[9] * n[3],
         m[2] * n[1] + m[6] * n[2] + m[10] * n[3],
         m[3] * n[1] + m[7] * n[2] + m[11] * n[3]}
  end
  local len = math.sqrt(w[1] ^ 2 + w[2] ^ 2 + w[3] ^ 2)
  if len == 0 then return nil end
  local d = eq[4] - (m and (w[1] * m[13] + w[2] * m[14] + w[3] * m[15]) or 0)
  return {w[1] / len, w[2] / len, w[3] / len, d / len}
end

local function enabled_planes(t, d)
  local out = {}
  for i, p in ipairs(d.state.clip_planes or {}) do
    if p.enabled and p.equation then
      local w = world_plane(t, p.equation)
      if w then out[#out + 1] = {number = i - 1, world = w} end
    end
  end
  return out
end

local function same(a, b, sign)
  for k = 1, 4 do
    if math.abs(a[k] - sign * b[k]) > 0.01 then return false end
  end
  return true
end

-- "-0.58 x - 0.66 y + 0.48 z >= 0", "y >= 0"
local function describe(p)
  local terms = {}
  for k, name in ipairs({"x", "y", "z", ""}) do
    local v = p[k]
    if math.abs(v) >= 0.005 then
      local size = math.abs(v)
      local text = (math.abs(size - 1) < 0.005 and name ~= "") and name or ("%.2f%s%s"):format(size,
        name ~= "" and " " or "", name)
      terms[#terms + 1] = {v < 0, text}
    end
  end
  if #terms == 0 then return "0 >= 0" end
  local out = (terms[1][1] and "-" or "") .. terms[1][2]
  for i = 2, #terms do out = out .. (terms[i][1] and " - " or " + ") .. terms[i][2] end
  return out .. " >= 0"
end

-- The solution's plane, in world coordinates: the one enabled for its
-- reflection.
local function wanted_plane(r)
  for _, d in ipairs(r:mirrored()) do
    local planes = enabled_planes(r, d)
    if planes[1] then return planes[1].world end
  end
end

local function colour_draws(list)
  local out = {}
  for _, d in ipairs(list) do
    if T.writes_color(d) then out[#out + 1] = d end
  end
  return out
end

local reflection_cut = {id = "reflection_cut", check = function(s, r)
  local want = assert(wanted_plane(r), "the reference enables no clip plane for its reflection")
  local mirrored = colour_draws(s:mirrored())
  if #mirrored == 0 then
    return false, "there is no mirrored draw, so there is no reflection to cut: draw the objects a second " ..
      "time between glPushMatrix() and glPopMatrix(), after glScalef(1, -1, 1)"
  end
  for _, d in ipairs(mirrored) do
    local planes = enabled_planes(s, d)
    local kept
    for _, p in ipairs(planes) do
      if same(p.world, want, 1) then kept = true end
    end
    if not kept then
      if #planes == 0 then
        return false, ("your reflection (%s) is drawn with no clip plane enabled, so the mirror image of the " ..
          "crate under the floor floats above the floor (the stencil cannot stop it: it stands over the " ..
          "floor's pixels). Give the plane with glClipPlane(GL_CLIP_PLANE0, {0, -1, 0, 0}) before " ..
          "glScalef(1, -1, 1), and turn it on with glEnable(GL_CLIP_PLANE0): glClipPlane alone only sets " ..
          "it"):format(s:where(d))
      end
      local p = planes[1]
      if same(p.world, want, -1) then
        return false, ("the clip plane of your reflection (%s) keeps the wrong half: in the world it keeps " ..
          "%s, the half above the floor, so the crate's mirror image stays and the reflection under the " ..
          "floor is cut away. GL transforms glClipPlane's equation by the modelview in force when you call " ..
          "it: given before glScalef(1, -1, 1) the plane below the floor is {0, -1, 0, 0}; given after the " ..
          "mirror, the same numbers mean the half above"):format(s:where(d), describe(p.world))
      end
      return false, ("the clip plane of your reflection (%s) is not the floor's plane: in the world it " ..
        "keeps %s, and it turns with the camera when the view moves. GL transforms glClipPlane's equation " ..
        "by the modelview in force when you call it, and before display() the camera's view is not loaded " ..
        "yet (in init() the modelview is the identity): call glClipPlane(GL_CLIP_PLANE0, {0, -1, 0, 0}) " ..
        "in display(), before glScalef(1, -1, 1)"):format(s:where(d), describe(p.world))
    end
  end
  return true
end}

local clip_only_reflection = {id = "clip_only_reflection", check = function(s)
  if #s:mirrored() == 0 then
    return false, "there is no mirrored draw, so there is no reflection to clip: draw the objects a second " ..
      "time between glPushMatrix() and glPopMatrix(), after glScalef(1, -1, 1)"
  end
  for _, d in ipairs(s.draws) do
    if d.vertices > 0 and not T.mirrored(d) and #enabled_planes(s, d) > 0 then
      return false, ("a clip plane is still enabled when %s is drawn, so it is cut at the floor's plane too: " ..
        "everything of it above the floor vanishes, and the floor itself, lying in the plane, comes and " ..
        "goes with rounding. Call glDisable(GL_CLIP_PLANE0) right after the reflection's glPopMatrix()")
        :format(s:where(d))
    end
  end
  return true
end}

return {
  title = "Clip-plane reflection lab",
  size = 128,
  views = {
    {name = "front", eye = {0, 2.5, 5}, target = {0, 0, 0}, label = "from the lab's camera"},
    {name = "high", eye = {-3, 4.5, 2.5}, target = {0, 0, 0}, label = "from high on the left"},
    {name = "grazing", eye = {0, 0.35, 5}, target = {0, -0.3, 0}, label = "from just above the floor"},
    {name = "below", eye = {0, -2, 5}, target = {0, 0, 0}, label = "from below the floor"},
  },
  trace_view = "high",
  hints = false,
  groups = {
    {name = "Step 1: the reflection cut at the floor's plane", tests = {
      {name = "The reflection is drawn with a clip plane that keeps the half below the floor",
       rule = reflection_cut, points = 2},
    }},
    {name = "Step 2: the clip plane only for the reflection", tests = {
      {name = "Nothing but the reflection is clipped", rule = clip_only_reflection, points = 1},
    }},
    {name = "Step 3: the stencil keeps the reflection on the floor", tests = {
      {name = "The stencil buffer is cleared every frame", rule = hints.stencil_cleared, points = 1},
      {name = "The stencil pass draws no colour", rule = hints.marking_writes_no_color, points = 1},
      {name = "The stencil pass culls the floor's underside", rule = hints.marking_culls, points = 1},
      {name = "The reflection is drawn only on the marked floor", rule = hints.reflection_confined, points = 1},
      {name = "The colour mask is restored after the stencil pass", rule = hints.color_mask_restored,
       points = 1},
      {name = "The depth test is back on after the stencil pass", rule = hints.depth_test_restored, points = 1},
      {name = "The stencil test is off for the rest of the scene", rule = hints.stencil_off_after_reflection,
       points = 1},
    }},
    {name = "The picture", tests = {
      {name = "The scene from the lab's camera", view = "front", compare = "color", points = 1,
       message = "No crate above the floor: its mirror image is cut away by the clip plane."},
      {name = "The scene from high on the left", view = "high", compare = "color", points = 1,
       message = "The reflection shows the cube alone, and the cube and crate are whole."},
      {name = "The scene from just above the floor", view = "grazing", compare = "color", points = 1,
       message = "Nothing of the reflection shows past the floor's edge: the stencil keeps it to the floor."},
      {name = "The scene from below the floor", view = "below", compare = "color", points = 1,
       message = "From below there is no reflection, only the crate under the floor."},
    }},
  },
}
