-- gs.render's clicks: the script's mouse callback gets each click, a
-- press then a release, before the last frame, as the window's callback
-- gets a click between two frames; and extras.selections: what each
-- glRenderMode leaving GL_SELECT returned, for a test or a grading spec
-- to judge a pick by its hit records.

local gs = require "glsandbox"

local function render(source, opts)
  opts = opts or {}
  opts.source, opts.size = source, opts.size or 32
  return gs.render("clicks.lua", opts)
end

local LOG_CLICKS = [[
frames = 0
function display() frames = frames + 1 end
glutMouseFunc(function(button, state, x, y)
  print(("%d %d %d %d after %d frames, modifiers %d"):format(button, state, x, y, frames, glutGetModifiers()))
end)
]]

-- One name per quad, the right one nearer.
local PICK = [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)
function display() glClear(GL_COLOR_BUFFER_BIT) end
local function quads()
  glLoadName(1) glRectf(-1, -1, 0.2, 1)
  glLoadName(2)
  glBegin(GL_QUADS) glVertex3f(-0.2, -1, -0.5) glVertex3f(1, -1, -0.5) glVertex3f(1, 1, -0.5) glVertex3f(-0.2, 1, -0.5) glEnd()
end
glutMouseFunc(function(button, state, x, y)
  if state ~= GLUT_DOWN then return end
  local viewport = glGetIntegerv(GL_VIEWPORT)
  glSelectBuffer(SIZE or 64)
  glRenderMode(GL_SELECT)
  glInitNames()
  glPushName(0)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluPickMatrix(x, viewport[4] - y, 2, 2, viewport)
  quads()
  glLoadIdentity()
  print((glRenderMode(GL_RENDER)))
end)
]]

describe("gs.render's clicks", function()
  it("call the mouse callback with a press and a release at each click, in order, before the last frame", function()
    local f, err, extras = render(LOG_CLICKS, {frames = 3, clicks = {{x = 3, y = 4}, {x = 31, y = 0, button = "right"},
                                                                    {x = 0, y = 31, button = "middle"}}})
    assert(f, tostring(err))
    assert.are.equal(table.concat({
      "0 0 3 4 after 2 frames, modifiers 0", "0 1 3 4 after 2 frames, modifiers 0",
      "2 0 31 0 after 2 frames, modifiers 0", "2 1 31 0 after 2 frames, modifiers 0",
      "1 0 0 31 after 2 frames, modifiers 0", "1 1 0 31 after 2 frames, modifiers 0", ""}, "\n"), extras.output)
    -- glutGetModifiers answers inside the callback, with no warning.
    assert.are.same({}, extras.warnings)
  end)

  it("come before the only frame of a one-frame render, and land mid-pixel in a supersampled one", function()
    local _, _, extras = render(LOG_CLICKS, {clicks = {{x = 3, y = 4}}, supersample = 4})
    assert.are.equal("0 0 14 18 after 0 frames, modifiers 0\n0 1 14 18 after 0 frames, modifiers 0\n", extras.output)
  end)

  it("do nothing for a script without a mouse callback, as GLUT calls nothing unregistered", function()
    local f, err = render("function display() glClear(GL_COLOR_BUFFER_BIT) end", {clicks = {{x = 1, y = 1}}})
    assert.is_not_nil(f, tostring(err))
  end)

  it("refuse a click outside the window, a button GLUT has not, and coordinates that are not whole pixels", function()
    local f, err = render(LOG_CLICKS, {clicks = {{x = 1, y = 1}, {x = 32, y = 0}}})
    assert.is_nil(f)
    assert.are.equal("usage", err.kind)
    assert.are.equal("clicks.lua: click 2 at (32, 0) is outside the 32x32 window: a click is in window coordinates, " ..
      "x in 0..31 and y in 0..31 from the top, as GLUT gives them", err.message)
    assert.has_error(function() render(LOG_CLICKS, {clicks = {{x = 1, y = 1, button = "wheel"}}}) end,
      'render: clicks[1].button must be "left", "middle" or "right"')
    assert.has_error(function() render(LOG_CLICKS, {clicks = {{x = 1.5, y = 1}}}) end,
      "render: clicks[1].x must be a whole number of pixels >= 0 (window coordinates, y from the top)")
    assert.has_error(function() render(LOG_CLICKS, {clicks = {{x = 1}}}) end,
      "render: clicks[1].y must be a whole number of pixels >= 0 (window coordinates, y from the top)")
    assert.has_error(function() render(LOG_CLICKS, {clicks = "1,2"}) end,
      'render: clicks must be a list of {x = X, y = Y, button = "left"}')
    local many = {}
    for i = 1, 17 do many[i] = {x = 1, y = 1} end
    assert.has_error(function() render(LOG_CLICKS, {clicks = many}) end, "render: clicks has 17 clicks, at most 16")
  end)
end)

describe("extras.selections", function()
  it("holds each pick's hits and records as glRenderMode returned them, with the line that left GL_SELECT", function()
    -- x = 16 of 32 is NDC 0: both quads; y from the top.
    local f, err, extras = render(PICK, {clicks = {{x = 16, y = 10}, {x = 2, y = 2}, {x = 30, y = 30}}})
    assert(f, tostring(err))
    local s = extras.selections
    assert.are.equal(3, #s)
    assert.are.equal(2, s[1].hits)
    assert.are.same({1}, s[1].records[1].names)
    assert.are.same({2}, s[1].records[2].names)
    -- Depth (z + 1) / 2 with no projection, as GLuint: the rectangle at z = 0 is at 0.5, the quad at
    -- z = -0.5 at 0.25.
    assert.is_true(math.abs(s[1].records[1].zmin / 0xFFFFFFFF - 0.5) < 1e-6)
    assert.is_true(math.abs(s[1].records[2].zmax / 0xFFFFFFFF - 0.25) < 1e-6)
    assert.are.same({1}, s[2].records[1].names)
    assert.are.same({2}, s[3].records[1].names)
    assert.are.equal(1, s[2].hits)
    assert.is_false(s[1].cut)
    assert.are.equal("clicks.lua", s[1].source)
    assert.are.equal(20, s[1].line)
    -- The first draw's projection: the pick matrix alone (over the identity), 2x2 pixels around
    -- (16, 32 - 10) of the 32x32 viewport: scale 32 / 2, translation (32 - 2 * 16) / 2 and (32 - 2 * 22) / 2.
    assert.are.same({0, 0, 32, 32}, s[1].viewport)
    assert.are.same({16, 0, 0, 0, 0, 16, 0, 0, 0, 0, 1, 0, 0, -6, 0, 1}, s[1].projection)
    assert.are.equal(0, extras.selections_dropped)
    -- What the script itself got back.
    assert.are.equal("2\n1\n1\n", extras.output)
  end)

  it("keep an overflow's -1 and what fitted, and count the picks past the first 16", function()
    local _, _, extras = render("SIZE = 5\n" .. PICK, {clicks = {{x = 16, y = 10}}})
    local s = extras.selections[1]
    assert.are.equal(-1, s.hits)
    assert.are.same({}, s.records)
    local clicks = {}
    for i = 1, 16 do clicks[i] = {x = 2, y = 2} end
    local _, _, more = render(PICK .. "\nfunction idle() glutPostRedisplay() end\n" ..
      "glutTimerFunc(0, function() for _ = 1, 3 do glRenderMode(GL_SELECT) glRenderMode(GL_RENDER) end end, 0)",
      {clicks = clicks})
    assert.are.equal(16, #more.selections)
    assert.are.equal(3, more.selections_dropped)
  end)
end)
