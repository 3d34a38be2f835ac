-- What gs.render reads back: on_frame's frames limited to `handed`, the
-- handed frame that carries the trace (traced), and frames without their
-- depth buffer (read_depth = false), as the grader asks for them.

local gs = require "glsandbox"

local SCENE = [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)
function display()
  glClearColor(0.25, 0.5, 0.75, 1)
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_DEPTH_TEST)
  glRectf(-0.5, -0.5, 0.5, 0.5)
end
]]

describe("gs.render's read back", function()
  it("hands on_frame only the frames numbered first..last of handed", function()
    local seen = {}
    local frame = assert(gs.render("handed.lua", {source = SCENE, size = 8, frames = 5, handed = {1, 3},
      on_frame = function(f, index) seen[#seen + 1] = {index, f.width} end}))
    assert.same({{1, 8}, {2, 8}, {3, 8}}, seen)
    assert.equal(8, frame.width)
  end)

  it("refuses a handed that is not two frame numbers", function()
    local ok, err = pcall(gs.render, "handed.lua", {source = SCENE, size = 8, handed = {1, "last"}})
    assert.is_false(ok)
    assert.matches("render: handed must be {first, last}", err, 1, true)
  end)

  it("traces the handed frame traced names, which carries the trace, and not the last", function()
    -- Frame i (counting 0) draws i + 1 rectangles.
    local counting = "frame = 0\nfunction display()\n  frame = frame + 1\n" ..
                     "  for _ = 1, frame do glRectf(-0.5, -0.5, 0.5, 0.5) end\nend\n"
    local traces = {}
    local last = assert(gs.render("traced.lua", {source = counting, size = 8, frames = 4, handed = {1, 2}, traced = 1,
      trace = true, on_frame = function(f, index) traces[index] = pcall(f.trace, f) and f:trace() end}))
    assert.equal(2, #traces[1].draws)
    assert.is_false(traces[2])
    assert.is_false((pcall(last.trace, last)))  -- the last frame was not traced
    local plain = assert(gs.render("traced.lua", {source = counting, size = 8, frames = 4, trace = true}))
    assert.equal(4, #plain:trace().draws)
  end)

  it("refuses a traced frame that is not handed to on_frame", function()
    for _, o in ipairs({{handed = {1, 2}, traced = 3}, {handed = {1, 2}, traced = 0}, {traced = 1}}) do
      o.source, o.size, o.frames, o.trace = SCENE, 8, 4, true
      if o.handed then o.on_frame = function() end end
      local ok, err = pcall(gs.render, "traced.lua", o)
      assert.is_false(ok)
      local want = o.handed and "render: traced must be the number of a frame handed to on_frame (1..2 here)"
        or "render: traced needs an on_frame to hand the frame to"
      assert.is_truthy(tostring(err):find(want, 1, true), tostring(err))
    end
  end)

  it("reads a frame back without depth when asked, the rest unchanged", function()
    local full = assert(gs.render("depth.lua", {source = SCENE, size = 8}))
    local bare = assert(gs.render("depth.lua", {source = SCENE, size = 8, read_depth = false}))
    assert.equal(24, bare.depth_bits)
    assert.is_true(gs.compare(full, bare, {threshold = 0, slack = 0, allowed = 0}).passed)
    assert.is_true(gs.compare(full, bare, {buffer = "stencil", slack = 0, allowed = 0}).passed)
    assert.equal(1, full:depth(0, 0))
    local ok, err = pcall(bare.depth, bare, 0, 0)
    assert.is_false(ok)
    assert.matches("this frame was read back without its depth buffer: render it with read_depth = true", err, 1,
      true)
  end)
end)
