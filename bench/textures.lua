-- glTexImage2D of a 512x512 RGBA image every frame, from a Lua table and
-- from a picture loaded with load_image, against the same calls from C
-- (bench/twins/teximage.c), with the pixel error of each frame beside it.
--
--   build/glsandbox exec bench/textures.lua [ROUNDS]
--
-- Each round runs the C twin and the Lua scene once (60 frames, the first
-- 5 left out: llvmpipe compiles its shaders there) and takes each run's
-- median frame; the figures are the medians of the rounds and the ratio of
-- each round's pair. Run from the top of the tree; make bench builds the
-- twin (bench/Makefile).
package.path = "bench/?.lua;" .. package.path
local gs = require "glsandbox"
local measure = require "lib.measure"
local image_error = require "lib.image_error"

local ROUNDS = tonumber(arg and arg[1]) or 5
local FRAMES, WARMUP = 60, 5
local TMP = "build/bench/tmp/textures"
local TWIN = "build/bench/teximage"

assert(os.execute("mkdir -p " .. TMP) == true)
assert(os.execute("make -s -f bench/Makefile " .. TWIN) == true, "cannot build " .. TWIN)

-- The picture: the table scene's image as a PNG (its frame is the texture
-- texel for texel), beside a copy of the picture scene.
local first, err = gs.render("bench/scenes/teximage_table.lua", {frames = 1})
assert(first, err and err.message)
first:save(TMP .. "/teximage.png")
do
  local src = assert(io.open("bench/picture/teximage_picture.lua", "rb"))
  local dst = assert(io.open(TMP .. "/teximage_picture.lua", "wb"))
  dst:write(src:read("a"))
  src:close()
  dst:close()
end

local CASES = {
  {name = "table", lua = "bench/scenes/teximage_table.lua", twin = {TWIN}},
  {name = "picture", lua = TMP .. "/teximage_picture.lua", twin = {TWIN, "--picture"},
   env = {TEXIMAGE_PNG = TMP .. "/teximage.png"}},
}

for _, c in ipairs(CASES) do
  local cs, ls, ratios = {}, {}, {}
  local err_px
  for round = 1, ROUNDS do
    local words = {}
    for i, w in ipairs(c.twin) do words[i] = w end
    for _, w in ipairs{"--size", "512", "--frames", tostring(FRAMES), "--out", TMP .. "/c_" .. c.name .. ".png"} do
      words[#words + 1] = w
    end
    local c_ms = measure.steady(measure.parse_frames(measure.run(measure.line(c.env, words))), WARMUP)
    local frame, ferr, extras = gs.render(c.lua, {frames = FRAMES, timing = true})
    assert(frame, ferr and ferr.message)
    local l_ms = measure.steady(extras.frame_ms, WARMUP)
    cs[round], ls[round], ratios[round] = c_ms, l_ms, l_ms / c_ms
    if round == 1 then
      local ref = assert(gs.load_png(TMP .. "/c_" .. c.name .. ".png"))
      err_px = image_error.measure(frame, ref)
    end
  end
  print(("teximage 512² from a %-7s  C %.2f ms  glsandbox %.2f ms  ratio %.2f× (rounds %d)  pixel error: max %d, "
    .. "%d of %d pixels off by more than 3"):format(c.name, measure.median(cs), measure.median(ls),
    measure.median(ratios), ROUNDS, math.max(err_px.max[1], err_px.max[2], err_px.max[3]), err_px.off3, err_px.pixels))
end
