-- The picking lab graded as an instructor grades it: its steps and its
-- corpus of student variants (corpus/README.md lists them), with the lab's
-- grading.lua and with the default views, which click on the reference's
-- objects by themselves.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/picking"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_select.lua", "step2_nearest.lua", "solution.lua"},
  ok = {"ok_color_id", "ok_push_pop_names", "ok_pick_3px", "ok_projection_copy", "ok_sorted_hits", "ok_draw_order"},
  bugs = {
    bug_y_not_flipped = {step = 1, hint = "GLUT counts y from the top of the window and GL from the bottom"},
    bug_identity_after_pick = {step = 1, hint = "glLoadIdentity() after gluPickMatrix throws the pick matrix away"},
    bug_pick_after_projection = {step = 1, hint = "gluPickMatrix comes after the projection"},
    bug_no_names = {step = 1, hint = "not name the objects apart"},
    bug_first_record = {step = 2, hint = "highlight the object of the first hit record"},
    bug_zmax = {step = 2, hint = "choose the hit by its zmax"},
    bug_keeps_pick = {step = 3, hint = "click on nothing leaves the last pick highlighted"},
  },
  errors = {err_no_render_mode = "glSelectBuffer: GL is in GL_SELECT mode"},
}
