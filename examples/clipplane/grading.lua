-- The clip-plane reflection lab's grading spec: one group of tests per step
-- of the lab text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/clipplane/solution.lua \
--     --spec examples/clipplane/grading.lua SUBMISSION... --out DIR
--
-- GL keeps a clip plane in eye coordinates: glClipPlane's {a, b, c, d} is
-- transformed by the modelview in force at the call. The trace holds each
-- draw's planes as GL keeps them, and knows the view it was rendered from,
-- so the rules (grade.hints.reflection_clipped, clip_only_reflection) turn
-- them back into world planes and compare with the solution's: the plane
-- given after the mirror with its sign flipped, on another plane number,
-- scaled, or turned off by glPopAttrib gets full marks; the plane given
-- after the mirror as it is, with the wrong sign, or in init() (where the
-- modelview is the identity, so it turns with the camera) is named for
-- what it does. The trace is read from high on the left, where a plane
-- fixed to the eye is far from the floor's. Step 3 is the reflection lab's
-- stencil pass, judged by the same rules as there.

local grade = ...
local hints = grade.hints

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
       rule = hints.reflection_clipped, points = 2},
    }},
    {name = "Step 2: the clip plane only for the reflection", tests = {
      {name = "Nothing but the reflection is clipped", rule = hints.clip_only_reflection, points = 1},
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
