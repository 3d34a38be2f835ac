-- The planar shadows lab graded as an instructor grades it: its steps and
-- its corpus of student variants (corpus/README.md lists them), with the
-- lab's grading.lua and with the default views.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/shadows"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_shadow_matrix.lua", "step2_polygon_offset.lua", "solution.lua"},
  ok = {"ok_floor_offset", "ok_depth_off", "ok_matrix_by_hand", "ok_stencil_less", "ok_stencil_ref_2"},
  bugs = {
    bug_wrong_light = {step = 1, hint = "The shadow falls in the wrong place"},
    bug_shadow_lit = {step = 1, hint = "The shadow is drawn with lighting on"},
    bug_no_offset = {step = 2, hint = "so the two fight over every pixel (z-fighting"},
    bug_offset_sign = {step = 2, hint = "which pushes it away from the eye, behind the floor"},
    bug_no_stencil = {step = 3, hint = "so it blends twice where the cube's faces overlap"},
    bug_stencil_keep = {step = 3, hint = "passes a pixel again after the shadow has blended there"},
  },
}
