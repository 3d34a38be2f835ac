-- The lighting lab graded as an instructor grades it: its steps and its
-- corpus of student variants (corpus/README.md lists them), with the lab's
-- grading.lua and with the default views.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/lighting"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_light.lua", "step2_flat.lua", "step3_lamp.lua", "solution.lua"},
  ok = {"ok_rescale_normal", "ok_normalize_always", "ok_unscaled", "ok_lamp_translated", "ok_sun_longer",
        "ok_color_material"},
  bugs = {
    bug_light_in_init = {step = 1, hint = "The sun (GL_LIGHT0)'s GL_POSITION is set before the view transform"},
    bug_no_light0 = {step = 1, hint = "The sun (GL_LIGHT0) is off: call glEnable(GL_LIGHT0)"},
    bug_flat_everywhere = {step = 2, hint = "the shade model stays in force until it is changed"},
    bug_lamp_directional = {step = 3, hint = "The lamp (GL_LIGHT1) is a direction: its GL_POSITION has w = 0"},
    bug_lamp_in_init = {step = 3, hint = "The lamp (GL_LIGHT1)'s GL_POSITION is set before the view transform"},
    bug_no_normalize = {step = 4, hint = "which scales its normals too, so it is lit too dark"},
  },
}
