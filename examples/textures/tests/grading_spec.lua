-- The texture mapping lab graded as an instructor grades it: its steps and
-- its corpus of student variants (corpus/README.md lists them), with the
-- lab's grading.lua and with the default views.

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/textures"
-- Loaded into this file's environment, which holds busted's describe and it.
local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()

checks.describe_lab {
  dir = LAB,
  steps = {"lab.lua", "step1_checker.lua", "step2_mipmaps.lua", "solution.lua"},
  ok = {"ok_default_wrap", "ok_table_data", "ok_texparameterf", "ok_enable_per_draw", "ok_rgba_checker"},
  bugs = {
    bug_no_enable = {step = 1, hint = "The floor is drawn with GL_TEXTURE_2D off"},
    bug_clamp = {step = 1, hint = "a clamped texture repeats only its edge texels"},
    bug_no_generate_mipmap = {step = 2, hint = "so GL treats it as incomplete and the floor is drawn untextured"},
    bug_linear_only = {step = 2, hint = "the squares shimmer into moire"},
    bug_ball_checker = {step = 3, hint = "not brick.png (128 x 128)"},
    bug_ball_untextured = {step = 3, hint = "The ball is drawn with GL_TEXTURE_2D off"},
  },
}
