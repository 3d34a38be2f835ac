-- The transformations lab's grading spec: one group of tests per step of
-- the lab text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/transforms/solution.lua \
--     --spec examples/transforms/grading.lua SUBMISSION... --out DIR
--
-- The rules judge where each body ends up in the world and how it is
-- turned, read from the modelview of its draw, not how the calls are
-- spelled: glMultMatrixf instead of glRotatef and glTranslatef, a rotation
-- undone instead of popped, or the bodies drawn in another order all get
-- full marks. Each body is judged against the one it moves with (the moon
-- against the Earth), so a mistake costs the points of its own step only;
-- the picture group compares the whole scene with the solution's.

local W = require "glsandbox.grade_world"

-- The lab's bodies, told apart by their size (drawBall's radius).
local BODIES = {sun = 0.6, earth = 0.3, moon = 0.18, mars = 0.22}
local ORBIT = {earth = 2, moon = 0.7, mars = 3.2}
local NAMES = {sun = "the sun", earth = "the Earth", moon = "the moon", mars = "Mars"}
local CALLS = {sun = "drawSun()", earth = "drawEarth()", moon = "drawMoon()", mars = "drawMars()"}
local NEAR = 0.02   -- world units: a body this close to its place is there

local function body(t, name)
  local want = BODIES[name] * math.sqrt(3)
  for _, d in ipairs(t.draws) do
    if d.primitive == "GL_QUADS" and math.abs(W.radius(d) - want) < 0.01 then return d end
  end
  return nil
end

local function centre(t, name)
  local d = body(t, name)
  return d and W.centre(t, d), d
end

local function missing(name)
  return false, ("%s is not drawn: call %s where the lab text says"):format(NAMES[name], CALLS[name])
end

-- What a body's misplacement looks like, in the student's terms.
local function misplaced(name, mine, want, parent_mine, orbit)
  local from = parent_mine or {0, 0, 0}
  local r = W.distance(mine, from)
  if math.abs(r) < NEAR then
    return ("%s is drawn on top of %s: glTranslatef(%g, 0, 0) is missing before %s"):format(
      NAMES[name], parent_mine and "the body it goes round" or "the sun", orbit, CALLS[name])
  end
  if math.abs(r - orbit) < NEAR then
    return ("%s is on its orbit but at %s instead of %s: the rotation does not move it round. " ..
      "glTranslatef comes before glRotatef, so the rotation turns it in place; rotate first, then " ..
      "translate (the calls act on the body from the last one up)"):format(NAMES[name], W.format(mine), W.format(want))
  end
  return ("%s is at %s; it belongs at %s"):format(NAMES[name], W.format(mine), W.format(want))
end

local earth_orbits = {id = "earth_orbits", check = function(s, r)
  local mine, want = centre(s, "earth"), centre(r, "earth")
  if not mine then return missing("earth") end
  if W.distance(mine, want) < NEAR then return true end
  return false, misplaced("earth", mine, want, nil, ORBIT.earth)
end}

local earth_spins = {id = "earth_spins", check = function(s, r)
  local mine, want = body(s, "earth"), body(r, "earth")
  if not mine then return missing("earth") end
  local turn = W.turn_difference(W.model(s, mine), W.model(r, want))
  if turn < 1e-3 then return true end
  return false, "the Earth is not turned by its day: inside its own glPushMatrix/glPopMatrix, after " ..
    "glTranslatef(2, 0, 0), call glRotatef(a.day, 0, 1, 0) just before drawEarth() (its dark half shows the turn)"
end}

local moon_orbits_earth = {id = "moon_orbits_earth", check = function(s, r)
  local moon, earth = centre(s, "moon"), centre(s, "earth")
  if not moon then return missing("moon") end
  if not earth then return missing("earth") end
  local want = W.sub(centre(r, "moon"), centre(r, "earth"))
  local offset = W.sub(moon, earth)
  if W.distance(offset, want) < NEAR then return true end
  local from_earth = W.length(offset)
  if math.abs(from_earth - ORBIT.moon) < NEAR then
    return false, "the moon is 0.7 from the Earth but on the wrong side: it turns with the Earth's day as well " ..
      "as its month. Close the Earth's spin with glPopMatrix() right after drawEarth(), before the moon's glRotatef"
  end
  if math.abs(W.length(moon) - (ORBIT.earth + ORBIT.moon)) < NEAR then
    return false, "the moon goes round the sun, not the Earth: it is turned about the wrong point. Place it " ..
      "inside the Earth's glPushMatrix, after glTranslatef(2, 0, 0), with glRotatef(a.month, 0, 1, 0) then " ..
      "glTranslatef(0.7, 0, 0)"
  end
  return false, ("the moon is %s from the Earth; it belongs %s from it"):format(W.format(offset), W.format(want))
end}

local mars_orbits = {id = "mars_orbits", check = function(s, r)
  local mine, want = centre(s, "mars"), centre(r, "mars")
  if not mine then return missing("mars") end
  if W.distance(mine, want) < NEAR then return true end
  if math.abs(W.length(mine) - ORBIT.mars) >= NEAR then
    for _, other in ipairs({"earth", "moon"}) do
      local c = centre(s, other)
      if c and math.abs(W.distance(mine, c) - ORBIT.mars) < NEAR then
        return false, ("Mars goes round %s, not the sun: the transforms that place %s still apply. Close the " ..
          "Earth and its moon with glPopMatrix() before Mars's glPushMatrix()"):format(NAMES[other], NAMES[other])
      end
    end
  end
  return false, misplaced("mars", mine, want, nil, ORBIT.mars)
end}

return {
  title = "Transformations lab",
  size = 128,
  views = {
    {name = "above", eye = {0, 5, 6}, target = {0, 0, 0}, label = "from the lab's camera"},
    {name = "side", eye = {6.5, 1.5, -2}, target = {0, 0, 0}, label = "from the side, near the orbits' plane"},
  },
  trace_view = "above",
  hints = false,
  groups = {
    {name = "Step 1: the Earth on its orbit", tests = {
      {name = "The Earth is turned round the sun by its year, 2 from it", rule = earth_orbits, points = 2},
    }},
    {name = "Step 2: the Earth's day and the moon", tests = {
      {name = "The Earth turns about its own axis by its day", rule = earth_spins, points = 1},
      {name = "The moon goes round the Earth, 0.7 from it", rule = moon_orbits_earth, points = 2},
    }},
    {name = "Step 3: Mars", tests = {
      {name = "Mars goes round the sun, 3.2 from it", rule = mars_orbits, points = 2},
    }},
    {name = "The picture", tests = {
      {name = "The system from the lab's camera", view = "above", compare = "color", points = 1,
       message = "Each body where the solution has it, turned the same way."},
      {name = "The system from the side", view = "side", compare = "color", points = 1,
       message = "From the side the bodies line up along their orbits' plane."},
    }},
  },
}
