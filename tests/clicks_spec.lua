-- gs.render's clicks: the script's mouse callback gets each click, a
-- press then a release, before the last frame, as the window's callback
-- gets a click between two frames; and extras.selections: what each
-- glRenderMode leaving GL_SELECT returned, for a test or a grading spec
-- to judge a pick by its hit records.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local temp = require "helpers.temp"
local EXE = here .. "/../build/glsandbox"
local PICKING = here .. "/../examples/picking/solution.lua"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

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

  it("run the mouse callback's draws as the script set them up, not with the grader's only and force", function()
    -- The pick's quad is clockwise: culled only if GL_CULL_FACE were forced
    -- on inside the callback. display()'s own (clockwise) draw is forced.
    local source = [[
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glColor3f(0, 1, 0)
  glBegin(GL_QUADS) glVertex2f(-1, -1) glVertex2f(-1, 1) glVertex2f(1, 1) glVertex2f(1, -1) glEnd()
end
glutMouseFunc(function(button, state, x, y)
  if state ~= GLUT_DOWN then return end
  glClear(GL_COLOR_BUFFER_BIT)
  glColor3f(1, 0, 0)
  glBegin(GL_QUADS) glVertex2f(-1, -1) glVertex2f(-1, 1) glVertex2f(1, 1) glVertex2f(1, -1) glEnd()
  glBegin(GL_QUADS) glVertex2f(-1, -1) glVertex2f(-1, 1) glVertex2f(1, 1) glVertex2f(1, -1) glEnd()
  local r = glReadPixels(x, 31 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE):byte(1)
  print(("pick drawn: %s, culling %s"):format(tostring(r == 255), tostring(glIsEnabled(GL_CULL_FACE))))
end)
]]
    local plain = assert(render(source, {clicks = {{x = 16, y = 16}}}))
    local forced, err, extras = render(source, {clicks = {{x = 16, y = 16}}, only = {1},
                                                force = {GL_CULL_FACE = true}})
    assert(forced, tostring(err))
    assert.are.equal("pick drawn: true, culling false\n", extras.output)
    assert.are.same({0, 255, 0, 255}, {plain:pixel(16, 16)})
    -- After the clicks, display()'s one draw is drawn with culling forced on.
    assert.are.same({0, 0, 0, 255}, {forced:pixel(16, 16)})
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

  it("give each selection the projection of its own first draw, GL_SELECT entered again or not", function()
    local f, err, extras = render([[
glutMouseFunc(function(button, state)
  if state ~= GLUT_DOWN then return end
  glSelectBuffer(16)
  glRenderMode(GL_SELECT)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  glScalef(2, 2, 1)
  glRectf(-0.1, -0.1, 0.1, 0.1)
  glRenderMode(GL_SELECT)             -- again: the records so far, and a new selection
  glLoadIdentity()
  glScalef(3, 3, 1)
  glRectf(-0.1, -0.1, 0.1, 0.1)
  glRenderMode(GL_FEEDBACK)
  glRenderMode(GL_SELECT)             -- no draw in this one
  glRenderMode(GL_RENDER)
  glLoadIdentity()
end)
function init() glFeedbackBuffer(16, GL_2D) end
function display() end
]], {clicks = {{x = 1, y = 1}}})
    assert(f, tostring(err))
    local s = extras.selections
    assert.are.equal(3, #s)
    assert.are.equal(2, s[1].projection[1])
    assert.are.equal(3, s[2].projection[1])
    assert.is_nil(s[3].projection)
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

describe("glsandbox render --click", function()
  it("renders the frame after the clicks given, in order", function()
    local png = temp.path("picked.png")
    local log = temp.path("log.txt")
    local ok = os.execute(("%s render %s --size 128 --click 35,25 --click 5,120 --click 107,23,left -o %s 2>%s")
      :format(q(EXE), q(PICKING), q(png), q(log)))
    assert.is_true(ok == true)
    -- The last click picked the purple tile: it is yellow, top right.
    local f = assert(gs.load_png(png))
    local n, box = f:count{color = {255, 230, 26}}
    assert.is_true(n > 50, n .. " yellow pixels")
    assert.is_true(box[1] > 90 and box[2] > 90)
  end)

  it("stops with status 2 and why for a click it can't make", function()
    local log = temp.path("log.txt")
    for _, c in ipairs({
      {"35", "glsandbox --click: expected X,Y or X,Y,BUTTON such as 35,25 or 35,25,right (window pixels, y from " ..
        "the top), got '35'"},
      {"3,25,wheel", "glsandbox --click: the button is left, middle or right, not 'wheel'"},
      {"99999999999999999999,5", "glsandbox --click: '99999999999999999999,5' is not a pixel of any window"},
      {"335,25", PICKING .. ": click 1 at (335, 25) is outside the 128x128 window: a click is in window " ..
        "coordinates, x in 0..127 and y in 0..127 from the top, as GLUT gives them"},
    }) do
      local _, _, code = os.execute(("%s render %s --size 128 --click %s -o %s 2>%s"):format(q(EXE), q(PICKING),
        q(c[1]), q(temp.path("x.png")), q(log)))
      assert.are.equal(2, code, c[1])
      local f = assert(io.open(log, "rb"))
      local text = f:read("a")
      f:close()
      assert.are.equal(c[2] .. "\n", text)
    end
  end)
end)
