-- GLU's copy of a polygon's vertices is charged to the memory budget, and
-- given back when the polygon ends or its tessellator goes. gluDeleteTess
-- on a polygon left open raises GLU's error; the charge used to stay behind
-- (the collector skips a deleted tessellator), so each such delete caught
-- by pcall ate 512 bytes a vertex of the budget for good.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

describe("a tessellator deleted with its polygon open", function()
  it("raises GLU's error at the line and gives the vertices' charge back", function()
    -- 20 polygons of 1000 vertices, about 10 MiB charged in all, under a 4 MiB budget.
    local R = scene.state([[
  local p = {0, 0, 0}
  local errors, first = 0, nil
  for round = 1, 20 do
    local t = gluNewTess()
    gluTessBeginPolygon(t, nil) gluTessBeginContour(t)
    for i = 1, 1000 do p[1] = i gluTessVertex(t, p, nil) end
    local ok, err = pcall(function() gluDeleteTess(t) end)
    if not ok then errors = errors + 1 first = first or err end
  end
  emit("errors", errors)
  emit("first", first)
]], {render = {max_memory = 4}})
    assert.equal(20, R.errors)
    assert.equal("inline.lua:9: gluDeleteTess: GLU reports gluTessEndContour() must follow a gluTessBeginContour() "
      .. "(GLU_TESS_MISSING_END_CONTOUR)", R.first)
  end)
end)
