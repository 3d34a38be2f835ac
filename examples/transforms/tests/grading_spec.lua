-- The transformations lab graded as an instructor grades it: its steps and
-- its corpus of student variants (corpus/README.md lists them), with the
-- lab's grading.lua and with the default views.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/transforms"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_orbit.lua", "step2_day_and_moon.lua", "solution.lua"},
  ok = {"ok_multmatrix", "ok_undo", "ok_axis", "ok_split", "ok_mars_first"},
  bugs = {
    bug_translate_first = {step = 1, hint = "glTranslatef comes before glRotatef, so the rotation turns it in place"},
    bug_spin_not_popped = {step = 2, hint = "it turns with the Earth's day as well as its month"},
    bug_moon_about_sun = {step = 2, hint = "goes round the sun, not the Earth: it is turned about the wrong point"},
    bug_mars_in_earth_frame = {step = 3, hint = "Mars goes round the moon, not the sun"},
  },
  errors = {err_missing_pop = "err_missing_pop.lua:76: glPushMatrix without glPopMatrix"},
}
