-- The picking lab's solution picked headless, through gs.render's clicks:
-- the hit records glRenderMode returned on leaving GL_SELECT, and the
-- highlight they lead to in the next frame.

local gs = require "glsandbox"

local LAB = debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/picking"
local SOLUTION = LAB .. "/solution.lua"
local YELLOW = {255, 230, 26}
-- At 128x128, y from the top as GLUT gives it.
local CUBE, BOX, TILE, NOTHING = {x = 35, y = 25}, {x = 66, y = 52}, {x = 107, y = 23}, {x = 5, y = 120}

local function render(clicks)
  local f, err, extras = gs.render(SOLUTION, {size = 128, frames = 2, clicks = clicks})
  assert(f, tostring(err))
  return f, extras
end

-- The name of each record, nearest first.
local function names_by_depth(sel)
  local recs = {table.unpack(sel.records)}
  table.sort(recs, function(a, b) return a.zmin < b.zmin end)
  local out = {}
  for i, r in ipairs(recs) do out[i] = r.names[1] end
  return out
end

describe("picking lab: the solution", function()
  it("hits the cube and the wall behind it, nearest first the cube, and draws the cube yellow", function()
    local f, extras = render({CUBE})
    assert.are.equal(1, #extras.selections)
    local sel = extras.selections[1]
    assert.are.equal(2, sel.hits)
    assert.are.same({2, 1}, names_by_depth(sel))          -- CUBE, WALL
    assert.are.equal(1, sel.records[1].names[1])           -- drawn first, so listed first
    assert.is_true(sel.records[2].zmin < sel.records[1].zmin and sel.records[2].zmax > sel.records[1].zmax,
      "the cube, pushed through the wall, starts in front of it and ends behind it")
    assert.are.equal(SOLUTION, sel.source)
    local n, box = f:count{color = YELLOW}
    assert.is_true(n > 100, n .. " yellow pixels")
    assert.is_true(box[1] <= CUBE.x and CUBE.x <= box[3] and box[2] <= 127 - CUBE.y and 127 - CUBE.y <= box[4])
  end)

  it("picks the box in front of the wall, and the lone tile", function()
    local _, extras = render({BOX})
    assert.are.same({3, 1}, names_by_depth(extras.selections[1]))
    local f, tile = render({TILE})
    assert.are.same({4}, names_by_depth(tile.selections[1]))
    local _, box = f:count{color = YELLOW}
    assert.is_true(box[1] <= TILE.x and TILE.x <= box[3])
  end)

  it("lets go of the pick on a click on nothing: no hit, nothing yellow", function()
    local f, extras = render({CUBE, NOTHING})
    assert.are.equal(2, #extras.selections)
    assert.are.equal(0, extras.selections[2].hits)
    assert.are.same({}, extras.selections[2].records)
    assert.are.equal(0, (f:count{color = YELLOW}))
  end)

  it("shows nothing picked before any click", function()
    local f, extras = render(nil)
    assert.is_nil(extras.selections)
    assert.are.equal(0, (f:count{color = YELLOW}))
  end)
end)
