-- The lighting lab's grading spec: one group of tests per step of the lab
-- text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/lighting/solution.lua \
--     --spec examples/lighting/grading.lua SUBMISSION... --out DIR
--
-- The rules read the lighting state of each draw from the trace: whether
-- lighting and each light are on, where each light is in the world (GL
-- keeps positions in eye coordinates; the trace's view turns them back),
-- the shade model, and GL_NORMALIZE for a scaled draw. A draw is matched
-- with the solution's by where it is in the world, so another draw order,
-- GL_RESCALE_NORMAL for a uniform scale, a ball drawn small instead of
-- scaled, a light placed with glTranslatef, or glColorMaterial instead of
-- glMaterialfv all get full marks.

local W = require "glsandbox.grade_world"

local NAMES = {"the floor", "the left ball", "the middle ball", "the small ball"}
local LIGHTS = {[0] = "the sun (GL_LIGHT0)", [1] = "the lamp (GL_LIGHT1)"}
local NEAR = 0.05

-- The student's draw for each of the solution's, by world centre.
local function matched(s, r)
  local pairs_ = {}
  for i, rd in ipairs(r.draws) do
    if rd.vertices > 0 then
      local want = W.centre(r, rd)
      for _, sd in ipairs(s.draws) do
        if sd.vertices > 0 and sd.primitive == rd.primitive and W.distance(W.centre(s, sd), want) < NEAR then
          pairs_[#pairs_ + 1] = {name = NAMES[i] or ("draw " .. i), s = sd, r = rd}
          break
        end
      end
    end
  end
  return pairs_
end

local function missing(s, r)
  local m = matched(s, r)
  if #m < 4 then
    return false, "the scene does not draw the floor and the three balls where the lab has them: keep " ..
      "drawFloor() and the three drawBall() calls with their glTranslatef"
  end
  return true, m
end

local function unit(v)
  local n = W.length(v)
  return n > 0 and {v[1] / n, v[2] / n, v[3] / n} or v
end

-- Is light i where the solution has it? true, or false and why.
local function light_placed(s, r, pair, i, what)
  local ss, rs = pair.s.state, pair.r.state
  if not ss.GL_LIGHTING then
    return false, ("%s is drawn with lighting off: call glEnable(GL_LIGHTING) in init()"):format(pair.name)
  end
  if not ss["GL_LIGHT" .. i] then
    return false, ("%s is off: call glEnable(GL_LIGHT%d) in init()"):format(LIGHTS[i], i)
  end
  local mine, want = W.light_world(s, pair.s, i), W.light_world(r, pair.r, i)
  local eye = ss.lights[i + 1].position
  local same
  if want[4] == 0 then
    same = mine[4] == 0 and W.distance(unit(mine), unit(want)) < 1e-3
  else
    same = mine[4] ~= 0 and W.distance({mine[1] / mine[4], mine[2] / mine[4], mine[3] / mine[4]}, want) < 1e-3
  end
  if same then return true end
  if want[4] ~= 0 and mine[4] == 0 then
    return false, ("%s is a direction: its GL_POSITION has w = 0, so it shines from infinitely far away " ..
      "and lights every place alike. Give w = 1 to make it a point, as %s is"):format(LIGHTS[i], what)
  end
  if want[4] == 0 and mine[4] ~= 0 then
    return false, ("%s is a point (w = %g in its GL_POSITION): give w = 0 for a direction"):format(LIGHTS[i], mine[4])
  end
  local as_world = want[4] == 0 and W.distance(unit(eye), unit(want)) < 1e-3
    or want[4] ~= 0 and eye[4] ~= 0 and W.distance({eye[1] / eye[4], eye[2] / eye[4], eye[3] / eye[4]}, want) < 1e-3
  if as_world then
    return false, ("%s's GL_POSITION is set before the view transform (in init(), where the modelview is " ..
      "still the identity), so it is fixed to the camera and moves when the camera does: set it in " ..
      "display(), after the view and before drawing"):format(LIGHTS[i])
  end
  return false, ("%s is at %s (w = %g) in the world; it belongs at %s (w = %g)"):format(LIGHTS[i], W.format(mine),
    mine[4], W.format(want), want[4])
end

local function light_rule(id, i, what)
  return {id = id, check = function(s, r)
    local ok, m = missing(s, r)
    if not ok then return ok, m end
    for _, pair in ipairs(m) do
      local placed, why = light_placed(s, r, pair, i, what)
      if not placed then return false, why end
    end
    return true
  end}
end

local sun = light_rule("sun_placed", 0, "the sun")
local lamp = light_rule("lamp_placed", 1, "a lamp")

local shading = {id = "shading", check = function(s, r)
  local ok, m = missing(s, r)
  if not ok then return ok, m end
  for _, pair in ipairs(m) do
    local mine, want = pair.s.state.GL_SHADE_MODEL, pair.r.state.GL_SHADE_MODEL
    if mine ~= want then
      if want == "GL_FLAT" then
        return false, ("%s is shaded smoothly: call glShadeModel(GL_FLAT) before drawing it"):format(pair.name)
      end
      return false, ("%s is shaded flat: the shade model stays in force until it is changed, so call " ..
        "glShadeModel(GL_SMOOTH) after the left ball"):format(pair.name)
    end
  end
  return true
end}

local normals = {id = "normals", check = function(s, r)
  local ok, m = missing(s, r)
  if not ok then return ok, m end
  for _, pair in ipairs(m) do
    local st = pair.s.state
    local k = W.scales(W.model(s, pair.s))
    local scaled = math.abs(k[1] - 1) > 1e-3 or math.abs(k[2] - 1) > 1e-3 or math.abs(k[3] - 1) > 1e-3
    local uniform = math.abs(k[1] - k[2]) < 1e-3 and math.abs(k[2] - k[3]) < 1e-3
    if scaled and st.GL_LIGHTING and not st.GL_NORMALIZE then
      if st.GL_RESCALE_NORMAL and not uniform then
        return false, ("%s is scaled unevenly (%.2f, %.2f, %.2f): GL_RESCALE_NORMAL only undoes an even scale; " ..
          "use glEnable(GL_NORMALIZE)"):format(pair.name, k[1], k[2], k[3])
      end
      if not st.GL_RESCALE_NORMAL then
        return false, ("%s is drawn under glScalef(%.2f, %.2f, %.2f), which scales its normals too, so it is " ..
          "lit too %s: call glEnable(GL_NORMALIZE) before drawing it"):format(pair.name, k[1], k[2], k[3],
          k[1] < 1 and "dark" or "bright")
      end
    end
  end
  return true
end}

return {
  title = "Lighting lab",
  size = 128,
  views = {
    {name = "front", eye = {0, 3, 6}, target = {0, 0.4, 0}, label = "from the lab's camera"},
    {name = "side", eye = {4.5, 2.5, 3.5}, target = {0, 0.4, 0}, label = "from the right, in front"},
  },
  trace_view = "front",
  hints = false,
  groups = {
    {name = "Step 1: lighting on, the sun after the view", tests = {
      {name = "Lighting and the sun are on, the sun shining from where the lab puts it", rule = sun, points = 2},
    }},
    {name = "Step 2: flat and smooth shading", tests = {
      {name = "The left ball is shaded flat, everything else smoothly", rule = shading, points = 2},
    }},
    {name = "Step 3: the lamp, a positional light", tests = {
      {name = "The lamp is on, a point where the lab puts it", rule = lamp, points = 2},
    }},
    {name = "Step 4: normals under a scale", tests = {
      {name = "The scaled ball's normals are made unit length again", rule = normals, points = 2},
    }},
    {name = "The picture", tests = {
      {name = "The scene from the lab's camera", view = "front", compare = "color", points = 1,
       message = "The balls and the floor lit and shaded as in the solution: the lamp's warm spot on the floor."},
      {name = "The scene from the side", view = "side", compare = "color", points = 1,
       message = "From another place the light still comes from the same side: it is fixed to the world."},
    }},
  },
}
