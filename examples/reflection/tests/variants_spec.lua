-- The lab's checks can fail: each script in examples/variants is the
-- solution with one step left out (step3_stencil.lua leaves out the last),
-- and the check for that step must fail on it with a message that names
-- the mistake and its line. Messages are matched whole; pixel counts that
-- depend on coverage are matched as numbers.

local checks = dofile((debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or ".") .. "/checks.lua")

local VARIANTS = checks.helpers.LAB .. "/../variants/"
local N = "%d+"

-- A whole message as a pattern: the text is literal except each "{N}".
local function whole(text)
  local pattern = text:gsub("[%^%$%(%)%%%.%[%]%*%+%-%?]", "%%%0"):gsub("{N}", function() return N end)
  return "^" .. pattern .. "$"
end

local cases = {
  {"no_mirror.lua", "mirrored",
   "no cube is drawn mirrored: draw a second cube with glScalef(1, -1, 1) in force, so that it is reflected " ..
   "through the floor (its modelview determinant is then negative)"},
  {"no_push_pop.lua", "push_pop",
   "the real cube is drawn mirrored too (line 102): the scale (1, -1, 1) is still in force; put glPushMatrix() " ..
   "before glScalef(1, -1, 1) and glPopMatrix() after the reflected cube"},
  {"no_blend.lua", "blended",
   "the floor drawn over the reflected cube (line 100) has GL_BLEND off, so it hides the reflection: call " ..
   "glEnable(GL_BLEND) before drawing it"},
  {"no_blend.lua", "shows_through",
   "seen from above, only {N} pixels show the reflected cube's blue through the floor's red (expected " ..
   "hundreds): draw the reflected cube, then the floor blended over it"},
  {"floor_before_reflection.lua", "blended",
   "no floor is drawn after the reflected cube (line 100): draw the reflected cube first, then the floor " ..
   "blended over it"},
  {"no_color_mask_off.lua", "stencil_pass_no_color",
   "the floor's stencil pass (line 82) writes colour ({N} pixels changed): turn colour writes off with " ..
   "glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE) before it"},
  {"no_depth_off.lua", "stencil_pass_no_depth",
   "the floor's stencil pass (line 82) writes depth (GL_DEPTH_TEST is on): the floor's depth then hides the " ..
   "reflected cube below it; call glDisable(GL_DEPTH_TEST) before it"},
  {"no_depth_off.lua", "shows_through",
   "seen from above, only {N} pixels show the reflected cube's blue through the floor's red (expected " ..
   "hundreds): the reflected cube (line 95) changes no pixel: is the floor's depth, or the stencil test, hiding it?"},
  {"no_color_mask_restore.lua", "color_mask_restored",
   "the reflected cube (line 95) is drawn with colour writes off, so it never shows: call " ..
   "glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE) after the stencil pass"},
  {"no_stencil_cull.lua", "stencil_top_only",
   "seen from below the floor, {N} pixels of the stencil buffer are tagged: only the floor's top may be; cull " ..
   "back faces (glEnable(GL_CULL_FACE); glCullFace(GL_BACK)) while drawing the floor into the stencil buffer"},
  {"no_stencil_cull.lua", "below_hidden",
   "seen from below the floor, the reflected cube (line 95) covers {N} pixels: the floor's underside was " ..
   "tagged in the stencil buffer: cull back faces while drawing the floor into it"},
  {"no_stencil_pass_test.lua", "stencil_is_floor",
   "the stencil buffer differs from the floor's top in {N} pixels (0 pixels are 1, 0 hold another value; the " ..
   "floor's top covers {N}): draw the floor with the stencil test on, glStencilFunc(GL_GREATER, 1, 3) and " ..
   "glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)"},
  {"no_stencil_pass_test.lua", "stencil_cleared",
   "the floor's stencil pass (line 82) tags no pixel of the stencil buffer, in any frame: turn the stencil " ..
   "test on for it (glEnable(GL_STENCIL_TEST))"},
  {"no_stencil_clear.lua", "stencil_cleared",
   "in the second frame the floor's stencil pass (line 82) changes no stencil pixel: the 1s of the first frame " ..
   "are still there. Add GL_STENCIL_BUFFER_BIT to the glClear at the start of display()"},
  {"no_reflection_stencil.lua", "reflection_stencil_equal",
   "the reflected cube (line 95) is drawn with the stencil test off, so it shows outside the floor too: before " ..
   "it, glEnable(GL_STENCIL_TEST); glStencilFunc(GL_EQUAL, 1, 3)"},
  {"no_reflection_stencil.lua", "below_hidden",
   "seen from below the floor, the reflected cube (line 95) covers {N} pixels: draw it with the stencil test " ..
   "on, glStencilFunc(GL_EQUAL, 1, 3), so it shows only on the floor's top"},
  {"no_equal_func.lua", "reflection_stencil_equal",
   "the reflected cube (line 95) is drawn with glStencilFunc(GL_GREATER, 1, ...): use glStencilFunc(GL_EQUAL, " ..
   "1, 3), so it shows only where the stencil buffer is 1"},
  {"no_equal_func.lua", "below_hidden",
   "seen from below the floor, the reflected cube (line 95) covers {N} pixels: it must be drawn only where the " ..
   "stencil buffer is 1 (the floor's top), which is nowhere from below"},
  {"../reflection/step3_stencil.lua", "real_cube_no_stencil",
   "the real cube (line 103) is drawn with the stencil test still on, so it only shows where the floor is: " ..
   "call glDisable(GL_STENCIL_TEST) after the reflected cube"},
}

describe("the lab's checks on a script with one step left out", function()
  for _, case in ipairs(cases) do
    local file, id, message = case[1], case[2], case[3]
    it(("%s fails '%s'"):format(file:match("[^/]*$"), checks.by_id[id].text), function()
      local ok, got = checks.run(id, VARIANTS .. file)
      assert.is_false(ok, "the check passed on a script that leaves its step out")
      assert.matches(whole(message), got)
    end)
  end

  it("covers every check of the lab, each failing on some variant", function()
    local covered = {}
    for _, case in ipairs(cases) do covered[case[2]] = true end
    local missing = {}
    for _, c in ipairs(checks.list) do
      if not covered[c.id] then missing[#missing + 1] = c.id end
    end
    assert(#missing == 0, "checks never shown to fail: " .. table.concat(missing, ", "))
  end)

  it("passes the solution on the same checks, so each failure comes from the step left out", function()
    for _, case in ipairs(cases) do
      local ok, message = checks.run(case[2], checks.scripts[4])
      assert(ok, case[2] .. " fails on the solution: " .. tostring(message))
    end
  end)
end)
