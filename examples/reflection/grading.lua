-- The reflection lab's grading spec: one group of tests per step of the lab
-- text. Use it with
--
--   glsandbox grade --reference examples/reflection/solution.lua \
--     --spec examples/reflection/grading.lua SUBMISSION... --out DIR
--
-- Trace rules judge what the code asks GL to do, so a correct variant gets
-- full marks however it is written (another stencil value, GL_ALWAYS in the
-- marking pass, glMultMatrixf for the mirror, the state reset in another
-- order). Image tests compare with the solution rendered in the same run,
-- from views placed around its draws (elevation and azimuth in degrees
-- around the floor), each on its second frame (the first from the view
-- before it), so buffers left uncleared show.
--
-- One mistake costs one step: each image test draws only its own step's
-- draws (`draws`, found in each script's own trace), with the state the
-- other steps own forced to the solution's (`force`), and compares only
-- where that step decides the picture (`within` the reference's marked
-- floor, or off it). A colour mask left off in step 3 then costs step 3
-- only, not the reflection of step 1 that it hides.

local grade = ...
local hints = grade.hints

-- Step 1's cube drawn as geometry alone: the stencil, blending and masks
-- are other steps' business.
local GEOMETRY = {GL_STENCIL_TEST = false, GL_DEPTH_TEST = true, GL_BLEND = false, GL_CULL_FACE = false,
                  GL_COLOR_WRITEMASK = true, GL_DEPTH_WRITEMASK = true}

return {
  title = "Reflection lab",
  size = 256,
  words = {reflection = "reflected cube", floor = "floor"},
  views = {
    {name = "above", elevation = 35, azimuth = 30, label = "from above"},
    {name = "above-back", elevation = 55, azimuth = 150, label = "from above, behind the cube"},
    {name = "grazing", elevation = 4, azimuth = 270, label = "from just above the floor"},
    {name = "below", elevation = -35, azimuth = 90, label = "from below the floor"},
  },
  trace_view = "above",
  hints = "default",
  groups = {
    {name = "Step 1: the reflected cube", tests = {
      {name = "A mirrored copy of the cube is drawn", rule = hints.has_reflection, points = 1},
      {name = "The copy is mirrored through the floor", rule = hints.reflection_placed, points = 1},
      {name = "The depth buffer is cleared every frame", rule = hints.depth_cleared, points = 1},
      {name = "The reflected cube seen from above", view = "above", compare = "color", points = 1,
       draws = "mirrored", force = GEOMETRY,
       message = "Drawn alone, the mirrored cube hangs upside down under the floor, as far below it as the cube " ..
                 "is above."},
    }},
    {name = "Step 2: the floor blended over the reflection", tests = {
      {name = "The floor is blended over the reflection", rule = hints.blend_over_reflection, points = 1},
      {name = "The blended floor", view = "above-back", compare = "color", points = 1,
       draws = "blended", force = {GL_STENCIL_TEST = false, GL_DEPTH_TEST = false, GL_COLOR_WRITEMASK = true},
       message = "The floor is see-through: drawn alone over the white background, it is pink, not red."},
    }},
    {name = "Step 3: the stencil buffer keeps the reflection on the floor", tests = {
      {name = "The stencil buffer is cleared every frame", rule = hints.stencil_cleared, points = 1},
      {name = "The stencil pass draws no colour", rule = hints.marking_writes_no_color, points = 1},
      {name = "The stencil pass culls the floor's underside", rule = hints.marking_culls, points = 1},
      {name = "The reflected cube is drawn only on the marked floor", rule = hints.reflection_confined, points = 2},
      {name = "The colour mask is restored after the stencil pass", rule = hints.color_mask_restored, points = 1},
      {name = "The depth test is back on after the stencil pass", rule = hints.depth_test_restored, points = 1},
      {name = "The stencil marks the floor's top", view = "above", compare = "stencil", points = 1,
       draws = "stencil_pass", force = {GL_DEPTH_TEST = false},
       message = "Seen from above, the stencil buffer is marked exactly where the floor is."},
      {name = "Nothing is marked from below", view = "below", compare = "stencil", points = 1,
       draws = "stencil_pass", force = {GL_DEPTH_TEST = false},
       message = "Seen from below, the floor's underside is culled, so nothing is marked."},
      {name = "No reflection from below", view = "below", compare = "color", points = 1,
       draws = {"stencil_pass", "mirrored"}, force = {GL_DEPTH_TEST = false},
       message = "From below the floor there is no reflection: nothing is marked, so the reflected cube is not drawn."},
      {name = "The reflection stays on the floor", view = "grazing", compare = "color", points = 1,
       draws = {"stencil_pass", "mirrored"}, force = {GL_DEPTH_TEST = false}, within = "unmarked",
       message = "Off the floor nothing of the reflected cube shows: the stencil test keeps it to the marked pixels."},
    }},
    {name = "Step 4: the stencil test off after the reflected cube", tests = {
      {name = "The stencil test is off for the rest of the scene", rule = hints.stencil_off_after_reflection,
       points = 1},
      {name = "The whole cube shows above the floor", view = "grazing", compare = "color", points = 1,
       draws = "after_reflection", force = {GL_DEPTH_TEST = false, GL_COLOR_WRITEMASK = true}, within = "unmarked",
       message = "From just above the floor the cube stands over the floor's far edge, outside the marked pixels."},
    }},
  },
}
