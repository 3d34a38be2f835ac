-- The reflection lab's checks, one function each: check(path) renders the
-- student's script and returns true, or false and a message that says what
-- is wrong in the lab's own terms. The *_spec.lua files run them on the
-- lab's step files and the solution; variants_spec.lua runs them on scripts
-- with one step left out and asserts each fails with its message. A grader
-- can call them the same way.
--
-- Each check is {id, step, text, run}: step is the lab step that makes it
-- true (1 reflected cube, 2 blend, 3 stencil, 4 the last step: the stencil
-- test off for the real cube), text is what the lab says, run(path) the
-- check.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
local H = dofile(here .. "/helpers.lua")
local gs = require "glsandbox"

local M = {helpers = H}
M.list = {}
M.by_id = {}

local function check(id, step, text, run)
  local c = {id = id, step = step, text = text, run = run}
  M.list[#M.list + 1] = c
  M.by_id[id] = c
end

local function fail(fmt, ...)
  return false, fmt:format(...)
end

-- Renders and names the draws, or returns the script's own error.
local function look(path, view, frames)
  local frame, trace = H.render(path, view, frames)
  if not frame then return nil, trace end
  return frame, H.roles(trace), trace
end

-- {====== step 1: the reflected cube

check("mirrored", 1, "the reflected cube is drawn mirrored (a cube drawn with a negative modelview determinant)",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    local d = roles.reflected[1]
    if not d then
      return fail("no cube is drawn mirrored: draw a second cube with glScalef(1, -1, 1) in force, " ..
                  "so that it is reflected through the floor (its modelview determinant is then negative)")
    end
    return true
  end)

check("push_pop", 1, "the real cube is not mirrored (glPushMatrix and glPopMatrix around the reflection)",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    local first = roles.reflected[1]
    if not first then return fail("no cube is drawn mirrored, so there is no reflection to push and pop around") end
    for _, d in ipairs(roles.real) do
      if d.index > first.index then return true end
    end
    local last = roles.reflected[#roles.reflected]
    if #roles.reflected > 1 then
      return fail("the real cube is drawn mirrored too (line %d): the scale (1, -1, 1) is still in force; " ..
                  "put glPushMatrix() before glScalef(1, -1, 1) and glPopMatrix() after the reflected cube",
                  H.line(last))
    end
    return fail("no real cube is drawn after the reflected cube (%s): draw the reflection first, " ..
                "then the real cube with the scale popped", H.describe(first, roles))
  end)

-- }======

-- {====== step 2: the floor blended over the reflection

check("blended", 2, "the floor is blended over the reflected cube",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    local first = roles.reflected[1]
    if not first then return fail("no cube is drawn mirrored, so there is no reflection to blend the floor over") end
    local last = roles.reflected[#roles.reflected]
    local floor
    for _, d in ipairs(roles.floors) do
      if d.index > last.index then floor = d end
    end
    if not floor then
      return fail("no floor is drawn after the reflected cube (line %d): draw the reflected cube first, " ..
                  "then the floor blended over it", H.line(last))
    end
    local s = floor.state
    if not s.GL_BLEND then
      return fail("the floor drawn over the reflected cube (line %d) has GL_BLEND off, so it hides the " ..
                  "reflection: call glEnable(GL_BLEND) before drawing it", H.line(floor))
    end
    if s.GL_BLEND_SRC ~= "GL_SRC_ALPHA" or s.GL_BLEND_DST ~= "GL_ONE_MINUS_SRC_ALPHA" then
      return fail("the floor (line %d) blends with glBlendFunc(%s, %s): use glBlendFunc(GL_SRC_ALPHA, " ..
                  "GL_ONE_MINUS_SRC_ALPHA), so the floor's alpha of 0.6 lets the reflection show through",
                  H.line(floor), tostring(s.GL_BLEND_SRC), tostring(s.GL_BLEND_DST))
    end
    return true
  end)

check("shows_through", 2, "from above, the reflected cube shows through the floor",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    local n = frame:count{where = function(r, g, b) return H.is_floor_over_cube(r, g, b) end}
    if n < 50 then
      local hint = "draw the reflected cube, then the floor blended over it"
      for _, d in ipairs(roles.reflected) do
        if not H.color_writes_on(d) then
          hint = ("the reflected cube (line %d) is drawn with colour writes off (glColorMask)"):format(H.line(d))
        elseif d.changed_color == 0 then
          hint = ("the reflected cube (line %d) changes no pixel: is the floor's depth, or the stencil " ..
                  "test, hiding it?"):format(H.line(d))
        end
      end
      return fail("seen from above, only %d pixels show the reflected cube's blue through the floor's red " ..
                  "(expected hundreds): %s", n, hint)
    end
    return true
  end)

-- }======

-- {====== step 3: the stencil buffer tags the floor's top

-- The floor draws of the stencil pass, or false and a message.
local function stencil_pass(roles)
  local pass = H.stencil_pass(roles)
  if #pass == 0 then
    return nil, "no floor is drawn before the reflected cube: first draw the floor into the stencil buffer " ..
                "(colour writes off, stencil test on) to tag its pixels"
  end
  return pass
end

check("stencil_is_floor", 3, "the stencil buffer is 1 exactly where the floor's top is",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    if frame.stencil_bits == 0 then
      return fail("the scene has no stencil buffer: add GLUT_STENCIL to glutInitDisplayMode")
    end
    local footprint = H.floor_footprint()
    local want = footprint:count{stencil = 1}
    local c = gs.compare(frame, footprint, {buffer = "stencil", slack = 0, allowed = 0})
    if c.mismatched == 0 then return true end
    local ones = frame:count{stencil = 1}
    local other = frame:count{nonzero_stencil = true} - ones
    return fail("the stencil buffer differs from the floor's top in %d pixels (%d pixels are 1, %d hold " ..
                "another value; the floor's top covers %d): draw the floor with the stencil test on, " ..
                "glStencilFunc(GL_GREATER, 1, 3) and glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)",
                c.mismatched, ones, other, want)
  end)

check("stencil_top_only", 3, "seen from below, nothing is tagged in the stencil buffer (only the floor's top is)",
  function(path)
    local frame, roles = look(path, H.BELOW)
    if not frame then return false, roles end
    if frame.stencil_bits == 0 then
      return fail("the scene has no stencil buffer: add GLUT_STENCIL to glutInitDisplayMode")
    end
    local n = frame:count{nonzero_stencil = true}
    if n > 0 then
      return fail("seen from below the floor, %d pixels of the stencil buffer are tagged: only the floor's " ..
                  "top may be; cull back faces (glEnable(GL_CULL_FACE); glCullFace(GL_BACK)) while drawing " ..
                  "the floor into the stencil buffer", n)
    end
    return true
  end)

check("stencil_pass_no_color", 3, "the stencil pass writes no colour (glColorMask all GL_FALSE)",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    local pass, why = stencil_pass(roles)
    if not pass then return false, why end
    for _, d in ipairs(pass) do
      if not H.color_writes_off(d) or d.changed_color > 0 then
        return fail("the floor's stencil pass (line %d) writes colour (%d pixels changed): turn colour " ..
                    "writes off with glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE) before it",
                    H.line(d), d.changed_color)
      end
    end
    return true
  end)

check("stencil_pass_no_depth", 3, "the stencil pass writes no depth (GL_DEPTH_TEST off)",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    local pass, why = stencil_pass(roles)
    if not pass then return false, why end
    for _, d in ipairs(pass) do
      if d.state.GL_DEPTH_TEST and d.state.GL_DEPTH_WRITEMASK then
        return fail("the floor's stencil pass (line %d) writes depth (GL_DEPTH_TEST is on): the floor's " ..
                    "depth then hides the reflected cube below it; call glDisable(GL_DEPTH_TEST) before it",
                    H.line(d))
      end
    end
    return true
  end)

check("color_mask_restored", 3, "the colour mask is turned back on after the stencil pass",
  function(path)
    local frame, roles, trace = look(path)
    if not frame then return false, roles end
    local pass, why = stencil_pass(roles)
    if not pass then return false, why end
    local after = pass[#pass].index
    for _, d in ipairs(trace.draws) do
      if d.index > after and not H.color_writes_on(d) then
        return fail("%s is drawn with colour writes off, so it never shows: call " ..
                    "glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE) after the stencil pass",
                    H.describe(d, roles))
      end
    end
    return true
  end)

check("stencil_cleared", 3, "the stencil buffer is cleared every frame (glClear with GL_STENCIL_BUFFER_BIT)",
  function(path)
    -- The stencil pass writes 1 over the floor. In a second frame it only
    -- changes stencil pixels if the first frame's 1s were cleared.
    local frame, roles = look(path, H.ABOVE, 2)
    if not frame then return false, roles end
    local pass, why = stencil_pass(roles)
    if not pass then return false, why end
    local changed = 0
    for _, d in ipairs(pass) do changed = changed + d.changed_stencil end
    if changed > 0 then return true end
    local first = look(path, H.ABOVE, 1)
    local first_changed = 0
    for _, d in ipairs(stencil_pass(H.roles(first:trace())) or {}) do first_changed = first_changed + d.changed_stencil end
    if first_changed == 0 then
      return fail("the floor's stencil pass (line %d) tags no pixel of the stencil buffer, in any frame: " ..
                  "turn the stencil test on for it (glEnable(GL_STENCIL_TEST))", H.line(pass[1]))
    end
    return fail("in the second frame the floor's stencil pass (line %d) changes no stencil pixel: the 1s of " ..
                "the first frame are still there. Add GL_STENCIL_BUFFER_BIT to the glClear at the start " ..
                "of display()", H.line(pass[1]))
  end)


check("reflection_stencil_equal", 3, "the reflected cube is drawn with the stencil test on, GL_STENCIL_FUNC GL_EQUAL, reference 1",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    if not roles.reflected[1] then return fail("no cube is drawn mirrored: there is no reflected cube to check") end
    for _, d in ipairs(roles.reflected) do
      local s = d.state
      if not s.GL_STENCIL_TEST then
        return fail("the reflected cube (line %d) is drawn with the stencil test off, so it shows outside the " ..
                    "floor too: before it, glEnable(GL_STENCIL_TEST); glStencilFunc(GL_EQUAL, 1, 3)", H.line(d))
      end
      if s.GL_STENCIL_FUNC ~= "GL_EQUAL" or s.GL_STENCIL_REF ~= 1 then
        return fail("the reflected cube (line %d) is drawn with glStencilFunc(%s, %d, ...): use " ..
                    "glStencilFunc(GL_EQUAL, 1, 3), so it shows only where the stencil buffer is 1",
                    H.line(d), tostring(s.GL_STENCIL_FUNC), s.GL_STENCIL_REF)
      end
    end
    return true
  end)

check("below_hidden", 3, "from below the floor, no pixel of the reflected cube shows",
  function(path)
    local frame, roles = look(path, H.BELOW)
    if not frame then return false, roles end
    local shown, where = 0, nil
    for _, d in ipairs(roles.reflected) do
      if d.changed_color > 0 then shown, where = shown + d.changed_color, where or d end
    end
    if shown == 0 then return true end
    local hint
    if not where.state.GL_STENCIL_TEST then
      hint = "draw it with the stencil test on, glStencilFunc(GL_EQUAL, 1, 3), so it shows only on the floor's top"
    elseif frame.stencil_bits > 0 and frame:count{nonzero_stencil = true} > 0 then
      hint = "the floor's underside was tagged in the stencil buffer: cull back faces while drawing the floor into it"
    else
      hint = "it must be drawn only where the stencil buffer is 1 (the floor's top), which is nowhere from below"
    end
    return fail("seen from below the floor, the reflected cube (line %d) covers %d pixels: %s",
                H.line(where), shown, hint)
  end)

-- }======

-- {====== the last step: the stencil test off again

check("real_cube_no_stencil", 4, "the stencil test is off for the real cube",
  function(path)
    local frame, roles = look(path)
    if not frame then return false, roles end
    -- The real cube is the one drawn after the reflection (or the last
    -- cube, when nothing is mirrored).
    local last = roles.reflected[#roles.reflected]
    local real = {}
    for _, d in ipairs(roles.real) do
      if not last or d.index > last.index then real[#real + 1] = d end
    end
    if not last and #real > 1 then real = {real[#real]} end
    if not real[1] then return fail("no real (unmirrored) cube is drawn after the reflected cube") end
    for _, d in ipairs(real) do
      if d.state.GL_STENCIL_TEST then
        return fail("the real cube (line %d) is drawn with the stencil test still on, so it only shows where " ..
                    "the floor is: call glDisable(GL_STENCIL_TEST) after the reflected cube", H.line(d))
      end
    end
    return true
  end)

-- }======

-- The checks of a step and of the steps before it: what a script that
-- has done that step must pass.
function M.up_to(step)
  local out = {}
  for _, c in ipairs(M.list) do
    if c.step <= step then out[#out + 1] = c end
  end
  return out
end

function M.of_step(step)
  local out = {}
  for _, c in ipairs(M.list) do
    if c.step == step then out[#out + 1] = c end
  end
  return out
end

-- The lab's scripts, by the step they complete.
M.scripts = {
  [1] = H.LAB .. "/step1_reflected_cube.lua",
  [2] = H.LAB .. "/step2_blend.lua",
  [3] = H.LAB .. "/step3_stencil.lua",
  [4] = H.LAB .. "/solution.lua",
}

-- Runs check `id` on path: ok, message.
function M.run(id, path)
  local c = assert(M.by_id[id], "no check named " .. tostring(id))
  return c.run(path)
end

return M
