-- The texture mapping lab's grading spec: one group of tests per step of
-- the lab text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/textures/solution.lua \
--     --spec examples/textures/grading.lua SUBMISSION... --out DIR
--
-- A submission is a folder holding the script and brick.png (or a script
-- beside a copy of it). The rules read, for the floor and the ball, the
-- texturing state the trace keeps: GL_TEXTURE_2D, the bound texture's size,
-- its filters and wraps, whether it has mipmaps. The texels may be given as
-- a byte string or a table, RGB or RGBA, the wraps left at their default,
-- texturing enabled once or around each draw: all get full marks.

local function floor_draw(t)
  for _, d in ipairs(t.draws) do
    local b = d.bounds
    if d.primitive == "GL_QUADS" and b and b[2] == b[5] then return d end
  end
end

local function ball_draw(t)
  for _, d in ipairs(t.draws) do
    if d.call == "gluSphere" then return d end
  end
end

local function size(st) return ("%d x %d"):format(st.GL_TEXTURE_WIDTH, st.GL_TEXTURE_HEIGHT) end

local floor_textured = {id = "floor_textured", check = function(s, r)
  local d, want = floor_draw(s), floor_draw(r)
  if not d then return false, "the floor is not drawn: keep drawFloor() in display()" end
  local st = d.state
  if not st.GL_TEXTURE_2D then
    return false, "the floor is drawn with GL_TEXTURE_2D off, so it shows its plain colour: call " ..
      "glEnable(GL_TEXTURE_2D) before drawing it"
  end
  if st.GL_TEXTURE_WIDTH ~= want.state.GL_TEXTURE_WIDTH or st.GL_TEXTURE_HEIGHT ~= want.state.GL_TEXTURE_HEIGHT then
    return false, ("the floor is drawn with a %s texture bound, not the 64 x 64 checkerboard: " ..
      "glBindTexture(GL_TEXTURE_2D, checker) before drawFloor()"):format(size(st))
  end
  if st.GL_TEXTURE_WRAP_S ~= "GL_REPEAT" or st.GL_TEXTURE_WRAP_T ~= "GL_REPEAT" then
    return false, ("the checkerboard wraps with %s and %s: the floor's texture coordinates run to 4 and 14, " ..
      "and past 1 a clamped texture repeats only its edge texels (long stripes). Use GL_REPEAT (GL's " ..
      "default) for GL_TEXTURE_WRAP_S and GL_TEXTURE_WRAP_T"):format(st.GL_TEXTURE_WRAP_S, st.GL_TEXTURE_WRAP_T)
  end
  return true
end}

local MIPMAP_FILTERS = {GL_NEAREST_MIPMAP_NEAREST = true, GL_LINEAR_MIPMAP_NEAREST = true,
                        GL_NEAREST_MIPMAP_LINEAR = true, GL_LINEAR_MIPMAP_LINEAR = true}

local floor_mipmapped = {id = "floor_mipmapped", check = function(s)
  local d = floor_draw(s)
  if not d then return false, "the floor is not drawn: keep drawFloor() in display()" end
  local st = d.state
  if MIPMAP_FILTERS[st.GL_TEXTURE_MIN_FILTER] and not st.mipmapped then
    return false, ("the checkerboard's GL_TEXTURE_MIN_FILTER is %s, which reads mipmaps the texture does not " ..
      "have, so GL treats it as incomplete and the floor is drawn untextured: call glTexParameteri(" ..
      "GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE) before glTexImage2D"):format(st.GL_TEXTURE_MIN_FILTER)
  end
  if st.GL_TEXTURE_MIN_FILTER ~= "GL_LINEAR_MIPMAP_LINEAR" then
    return false, ("the checkerboard's GL_TEXTURE_MIN_FILTER is %s: far away, where many texels fall in one " ..
      "pixel, that samples only some of them and the squares shimmer into moire. Use GL_LINEAR_MIPMAP_LINEAR " ..
      "with mipmaps (GL_GENERATE_MIPMAP)"):format(tostring(st.GL_TEXTURE_MIN_FILTER))
  end
  if st.GL_TEXTURE_MAG_FILTER ~= "GL_LINEAR" then
    return false, ("the checkerboard's GL_TEXTURE_MAG_FILTER is %s: use GL_LINEAR, so the near squares' " ..
      "edges are smoothed"):format(tostring(st.GL_TEXTURE_MAG_FILTER))
  end
  return true
end}

local ball_brick = {id = "ball_brick", check = function(s, r)
  local d, want = ball_draw(s), ball_draw(r)
  if not d then return false, "the ball is not drawn: keep the gluSphere call in display()" end
  local st = d.state
  if not st.GL_TEXTURE_2D then
    return false, "the ball is drawn with GL_TEXTURE_2D off, so it is plain white: keep texturing on for it"
  end
  if st.GL_TEXTURE_WIDTH ~= want.state.GL_TEXTURE_WIDTH or st.GL_TEXTURE_HEIGHT ~= want.state.GL_TEXTURE_HEIGHT then
    return false, ("the ball is drawn with a %s texture bound, not brick.png (%s): call " ..
      "glBindTexture(GL_TEXTURE_2D, brick) before gluSphere"):format(size(st), size(want.state))
  end
  return true
end}

return {
  title = "Texture mapping lab",
  size = 128,
  views = {
    {name = "low", eye = {0, 1.2, 3}, target = {0, 0.4, -3}, label = "from the lab's camera"},
    {name = "high", eye = {2.5, 3, 2}, target = {0, 0.3, -2}, label = "from above on the right"},
  },
  trace_view = "low",
  hints = false,
  groups = {
    {name = "Step 1: the checkerboard on the floor", tests = {
      {name = "The floor is textured with the checkerboard, repeated", rule = floor_textured, points = 2},
    }},
    {name = "Step 2: mipmaps for the far floor", tests = {
      {name = "The checkerboard is mipmapped and filtered trilinearly", rule = floor_mipmapped, points = 2},
    }},
    {name = "Step 3: brick.png on the ball", tests = {
      {name = "The ball is wrapped in brick.png", rule = ball_brick, points = 2},
    }},
    {name = "The picture", tests = {
      {name = "The scene from the lab's camera", view = "low", compare = "color", points = 1,
       message = "The checkerboard runs smoothly into the distance, grey where its squares are smaller than a pixel."},
      {name = "The scene from above", view = "high", compare = "color", points = 1,
       message = "The ball shows its bricks, the floor its squares."},
    }},
  },
}
