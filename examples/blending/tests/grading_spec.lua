-- The blending lab graded as an instructor grades it: its steps and its
-- corpus of student variants (corpus/README.md lists them), with the lab's
-- grading.lua and with the default views.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/blending"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_opaque_first.lua", "step2_depth_mask.lua", "solution.lua"},
  ok = {"ok_reverse_loop", "ok_insertion_sort", "ok_blend_separate", "ok_pillar_first", "ok_mask_in_loop"},
  bugs = {
    bug_panes_first = {step = 1, hint = "comes after a pane: the pane's depth is already in the depth buffer"},
    bug_no_blend = {step = 1, hint = "is drawn with blending off, so it hides what is behind it"},
    bug_depth_mask_on = {step = 2, hint = "writes its depth (glDepthMask is GL_TRUE)"},
    bug_depth_test_off = {step = 2, hint = "is drawn with the depth test off, so it shows even where the pillar is"},
    bug_front_to_back = {step = 3, hint = "which is farther from the eye (seen from behind the panes)"},
    bug_world_z = {step = 3, hint = "not by where they are in the world"},
  },
  -- Panes sorted farthest first never fail the depth test against each
  -- other, so depth writes left on change no pixel: only the rule sees it.
  unseen = {bug_depth_mask_on = true},
}
