-- The clip-plane reflection lab graded as an instructor grades it: its
-- steps and its corpus of student variants (corpus/README.md lists them),
-- with the lab's grading.lua and with the default views.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/clipplane"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_clip_plane.lua", "step2_clip_off.lua", "solution.lua"},
  ok = {"ok_flipped_after_mirror", "ok_plane_3", "ok_scaled_equation", "ok_push_attrib", "ok_plane_first"},
  bugs = {
    bug_plane_after_mirror = {step = 1, hint = "keeps the wrong half: in the world it keeps y >= 0"},
    bug_plane_sign = {step = 1, hint = "keeps the wrong half: in the world it keeps y >= 0"},
    bug_plane_in_init = {step = 1, hint = "it turns with the camera. It was given where the modelview is the identity"},
    bug_no_enable = {step = 1, hint = "is drawn with no clip plane enabled"},
    bug_stencil_only = {step = 1, hint = "is drawn with no clip plane enabled"},
    bug_clip_left_on = {step = 2, hint = "clip plane is still enabled when drawFloor() at line"},
    bug_no_cull = {step = 3, hint = "draws the floor with culling off"},
    bug_stencil_always = {step = 3, hint = "also passes where the floor is not marked"},
    bug_stencil_left_on = {step = 3, hint = "stencil test is still on when drawFloor() at line"},
  },
  -- The clip-plane rules are among the default hints: the default views
  -- name each mistake as the spec does.
  default_hints = true,
}
