-- Client-side vertex arrays: gl*Pointer takes a Lua table, read at the draw.
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

local function same_frames(a, b)
  for y = 0, 15 do
    for x = 0, 15 do
      local r1, g1, b1 = a:pixel(x, y)
      local r2, g2, b2 = b:pixel(x, y)
      if r1 ~= r2 or g1 ~= g2 or b1 ~= b2 then return false, ("pixel %d,%d differs"):format(x, y) end
    end
  end
  return true
end

local function render(body)
  local frame, err = scene.render(scene.source("  glClear(GL_COLOR_BUFFER_BIT)\n" .. body))
  if not frame then error(err.message, 2) end
  return frame
end

-- Two coloured triangles, as immediate mode draws them.
local IMMEDIATE = [[
  glBegin(GL_TRIANGLES)
  glColor3ub(255, 0, 0) glVertex2f(-1, -1) glColor3ub(0, 255, 0) glVertex2f(1, -1)
  glColor3ub(0, 0, 255) glVertex2f(0, 1)
  glColor3ub(255, 255, 0) glVertex2f(-1, 1) glColor3ub(0, 255, 255) glVertex2f(-0.5, 1)
  glColor3ub(255, 0, 255) glVertex2f(-1, 0.5)
  glEnd()
]]
local SET = [[
  glEnableClientState(GL_VERTEX_ARRAY)
  glEnableClientState(GL_COLOR_ARRAY)
  glVertexPointer(2, GL_FLOAT, 0, {-1, -1, 1, -1, 0, 1, -1, 1, -0.5, 1, -1, 0.5})
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 0, 255, 255, 255, 0, 255})
]]

describe("vertex arrays", function()
  local reference
  setup(function() reference = render(IMMEDIATE) end)

  for name, draw in pairs{
    glDrawArrays = "glDrawArrays(GL_TRIANGLES, 0, 6)",
    glDrawElements = "glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, {0, 1, 2, 3, 4, 5})",
    glDrawRangeElements = "glDrawRangeElements(GL_TRIANGLES, 0, 5, 6, GL_UNSIGNED_INT, {0, 1, 2, 3, 4, 5})",
    glMultiDrawArrays = "glMultiDrawArrays(GL_TRIANGLES, {0, 3}, {3, 3})",
    glArrayElement = "glBegin(GL_TRIANGLES) for i = 0, 5 do glArrayElement(i) end glEnd()",
    list = "glNewList(1, GL_COMPILE) glDrawArrays(GL_TRIANGLES, 0, 6) glEndList() glCallList(1)",
  } do
    it(name .. " draws what immediate mode draws", function()
      local frame = render(SET .. draw)
      assert(same_frames(reference, frame))
      assert.is_true(select(1, frame:pixel(8, 3)) > 0)  -- something was drawn
    end)
  end

  it("nested {x, y} tables per vertex and a stride in bytes read as C would", function()
    local nested = render(SET .. "glVertexPointer(2, GL_DOUBLE, 0, {{-1, -1}, {1, -1}, {0, 1}, {-1, 1}, {-0.5, 1}, {-1, 0.5}})\n"
      .. "glDrawArrays(GL_TRIANGLES, 0, 6)")
    assert(same_frames(reference, nested))
    -- stride 12 bytes of GL_FLOAT: x, y and one unused float per vertex
    local strided = render(SET .. "glVertexPointer(2, GL_FLOAT, 12, {-1, -1, 9, 1, -1, 9, 0, 1, 9, -1, 1, 9, -0.5, 1, 9, -1, 0.5})\n"
      .. "glDrawArrays(GL_TRIANGLES, 0, 6)")
    assert(same_frames(reference, strided))
  end)

  it("glInterleavedArrays: each vertex's numbers in the format's order, as C's struct holds them", function()
    local frame = render([[
  glInterleavedArrays(GL_C4UB_V2F, 0, {
    255, 0, 0, 255, -1, -1,   0, 255, 0, 255, 1, -1,   0, 0, 255, 255, 0, 1,
    255, 255, 0, 255, -1, 1,  0, 255, 255, 255, -0.5, 1,  255, 0, 255, 255, -1, 0.5})
  glDrawArrays(GL_TRIANGLES, 0, 6)
]])
    assert(same_frames(reference, frame))
    local R = scene.state([[
  glEnableClientState(GL_EDGE_FLAG_ARRAY)
  glInterleavedArrays(GL_T2F_C4UB_V3F, 0, {0, 0, 1, 2, 3, 4, 0, 0, 0})
  emit("state", {glGetIntegerv(GL_COLOR_ARRAY_STRIDE), glGetIntegerv(GL_COLOR_ARRAY_TYPE) == GL_UNSIGNED_BYTE,
                 glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE), glGetBooleanv(GL_NORMAL_ARRAY), glGetBooleanv(GL_EDGE_FLAG_ARRAY)})
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
  glInterleavedArrays(GL_V2F, 0, {0, 0})
  glPopClientAttrib()
  glBegin(GL_POINTS) glArrayElement(0) glEnd()
  emit("color", glGetIntegerv(GL_CURRENT_COLOR))
  emit("tex", glGetDoublev(GL_CURRENT_TEXTURE_COORDS))
]])
    assert.same({24, true, 2, false, false}, R.state)
    assert.same({0, 0, 0, 0}, {R.tex[1], R.tex[2], R.tex[3], R.tex[4] - 1})
  end)

  it("the table is read at the draw: a change between draws is seen", function()
    local R = scene.state([[
  local v = {-1, -1, 1, -1, 0, 1}
  glEnableClientState(GL_VERTEX_ARRAY)
  glVertexPointer(2, GL_FLOAT, 0, v)
  glClear(GL_COLOR_BUFFER_BIT)
  glDrawArrays(GL_TRIANGLES, 0, 3)
  emit("first", glReadPixels(8, 3, 1, 1, GL_RGB, GL_UNSIGNED_BYTE):byte(1))
  for i = 1, 6 do v[i] = v[i] * 0.01 + 0.9 end   -- moved into the top-right corner
  glClear(GL_COLOR_BUFFER_BIT)
  glDrawArrays(GL_TRIANGLES, 0, 3)
  emit("second", glReadPixels(8, 3, 1, 1, GL_RGB, GL_UNSIGNED_BYTE):byte(1))
]])
    assert.equal(255, R.first)
    assert.equal(0, R.second)
  end)

  it("glGet answers the array state, and glPopClientAttrib puts it back", function()
    local R = scene.state([[
  glEnableClientState(GL_VERTEX_ARRAY)
  glVertexPointer(3, GL_DOUBLE, 48, {0, 0, 0, 0, 0, 0})
  emit("set", {glGetBooleanv(GL_VERTEX_ARRAY), glGetIntegerv(GL_VERTEX_ARRAY_SIZE),
               glGetIntegerv(GL_VERTEX_ARRAY_TYPE) == GL_DOUBLE, glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)})
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
  glVertexPointer(2, GL_SHORT, 0, {-1, -1, 1, -1, 0, 1})
  glDisableClientState(GL_VERTEX_ARRAY)
  emit("pushed", {glGetBooleanv(GL_VERTEX_ARRAY), glGetIntegerv(GL_VERTEX_ARRAY_SIZE)})
  glPopClientAttrib()
  emit("popped", {glGetBooleanv(GL_VERTEX_ARRAY), glGetIntegerv(GL_VERTEX_ARRAY_SIZE),
                  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)})
  glDrawArrays(GL_POINTS, 0, 1)   -- the popped table (48-byte stride: 1 vertex)
  emit("after_draw", glGetIntegerv(GL_VERTEX_ARRAY_STRIDE))
]])
    assert.same({true, 3, true, 48}, R.set)
    assert.same({false, 2}, R.pushed)
    assert.same({true, 3, 48}, R.popped)
    assert.equal(48, R.after_draw)
  end)

  it("each array draw is one draw in the trace, and a GLUT shape between them leaves the arrays alone", function()
    local frame = assert(scene.render(scene.source("  glClear(GL_COLOR_BUFFER_BIT)\n" .. SET .. [[
  glEnableClientState(GL_NORMAL_ARRAY)   -- no glNormalPointer: disabled again before the draw
  glDisableClientState(GL_NORMAL_ARRAY)
  glDrawArrays(GL_TRIANGLES, 0, 3)
  glutSolidCube(0.1)
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, {3, 4, 5})
]]), {trace = true}))
    local draws = frame:trace().draws
    assert.same({"glDrawArrays", "glutSolidCube", "glDrawElements"}, {draws[1].call, draws[2].call, draws[3].call})
    assert.same({10, 12}, {draws[1].line, draws[3].line})
    assert.equal("GL_TRIANGLES", draws[3].primitive)
  end)

  it("a GLUT shape never reads a script's texture coordinate array on another unit", function()
    -- Unit 1 samples a red|green texture at the current coordinate (0.25: red). A
    -- coordinate array left enabled on unit 1 must not reach the shape: if GL read
    -- that table's place in memory as coordinates, the cube's colours would change.
    local TEXTURED = [[
  glActiveTexture(GL_TEXTURE1)
  glBindTexture(GL_TEXTURE_2D, 1)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, {255, 0, 0, 0, 255, 0})
  glEnable(GL_TEXTURE_2D)
  glActiveTexture(GL_TEXTURE0)
  glMultiTexCoord2f(GL_TEXTURE1, 0.25, 0.5)
]]
    local ARRAY_ON_UNIT_1 = [[
  local coords = {}
  for i = 1, 4096 do coords[i] = 0.75 end
  glClientActiveTexture(GL_TEXTURE1)
  glTexCoordPointer(2, GL_FLOAT, 0, coords)
  glEnableClientState(GL_TEXTURE_COORD_ARRAY)
  glClientActiveTexture(GL_TEXTURE0)
]]
    local plain = render(TEXTURED .. "  glutSolidCube(1.2)\n")
    local with_array = render(TEXTURED .. ARRAY_ON_UNIT_1 .. "  glutSolidCube(1.2)\n")
    local r, g = plain:pixel(8, 8)
    assert.same({255, 0}, {r, g})
    assert.is_true(same_frames(plain, with_array))
  end)

  it("a list compiled from arrays keeps the vertices of its compile, as GL copies them", function()
    local R = scene.state([[
  local v = {-1, -1, 1, -1, 0, 1}
  glEnableClientState(GL_VERTEX_ARRAY)
  glVertexPointer(2, GL_FLOAT, 0, v)
  glNewList(1, GL_COMPILE)
  glDrawArrays(GL_TRIANGLES, 0, 3)
  glEndList()
  for i = 1, 6 do v[i] = 0.95 end   -- changed after the compile: the list does not see it
  glClear(GL_COLOR_BUFFER_BIT)
  glCallList(1)
  emit("centre", glReadPixels(8, 3, 1, 1, GL_RGB, GL_UNSIGNED_BYTE):byte(1))
]])
    assert.equal(255, R.centre)
  end)

  for _, case in ipairs{
    {"glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, {0, 1, 2, 3, 12, 5})",
     "glDrawElements: index 12 (indices[5]) is past the end of the vertex array (6 vertices in the table given to glVertexPointer)"},
    {"glDrawArrays(GL_TRIANGLES, 4, 3)",
     "glDrawArrays: index 6 (first + count - 1) is past the end of the vertex array (6 vertices in the table given to glVertexPointer)"},
    {"glDrawArrays(GL_TRIANGLES, 0, -1)", "bad argument #3 to 'glDrawArrays' (count -1 is negative (GL_INVALID_VALUE))"},
    {"glVertexPointer(5, GL_FLOAT, 0, {})", "bad argument #1 to 'glVertexPointer' (size 5 must be 2 to 4 (GL_INVALID_VALUE))"},
    {"glVertexPointer(2, GL_UNSIGNED_BYTE, 0, {})", "bad argument #2 to 'glVertexPointer' (type must be GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE (GL_INVALID_ENUM))"},
    {"glColorPointer(3, GL_FLOAT, -4, {})", "bad argument #3 to 'glColorPointer' (stride -4 is negative (GL_INVALID_VALUE))"},
    {"glVertexPointer(2, GL_FLOAT, 6, {})", "stride 6 bytes is not a multiple of the GL_FLOAT size (4 bytes)"},
    {"glEnableClientState(GL_LIGHTING)", "bad argument #1 to 'glEnableClientState' (array must be GL_VERTEX_ARRAY"},
    {"glDrawElements(GL_TRIANGLES, 3, GL_INT, {0, 1, 2})", "type must be GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT (GL_INVALID_ENUM)"},
    {"glVertexPointer(2, GL_FLOAT, 0, {0, 0/0, 1, 1, 2, 2}) glDrawArrays(GL_POINTS, 0, 3)",
     "glDrawArrays: element 2 of vertex 0 in the table given to glVertexPointer is NaN; pass finite numbers"},
    {"glColorPointer(3, GL_UNSIGNED_BYTE, 0, {0, 256, 0}) glDrawArrays(GL_POINTS, 0, 1)",
     "element 2 of vertex 0 in the table given to glColorPointer is 256, not a GL_UNSIGNED_BYTE"},
    {"glEnableClientState(GL_NORMAL_ARRAY) glDrawArrays(GL_POINTS, 0, 1)",
     "glDrawArrays: GL_NORMAL_ARRAY is enabled but no table was given to glNormalPointer; call glNormalPointer first (in C, GL would read a NULL pointer), or glDisableClientState(GL_NORMAL_ARRAY)"},
    {"glArrayElement(0)", "glArrayElement: call it between glBegin and glEnd"},
    {"glInterleavedArrays(GL_FLOAT, 0, {})", "bad argument #1 to 'glInterleavedArrays' (format must be one of GL_V2F .. GL_T4F_C4F_N3F_V4F (GL_INVALID_ENUM))"},
    {"glInterleavedArrays(GL_V3F, 16, {})", "stride 16: a Lua table holds no padding, so the stride is 0 or the format's size (12 bytes)"},
    {"glInterleavedArrays(GL_C4UB_V2F, 0, {255, 0, 0, 300, 0, 0}) glDrawArrays(GL_POINTS, 0, 1)",
     "glDrawArrays: element 4 of vertex 0 in the table given to glColorPointer is 300, not a GL_UNSIGNED_BYTE"},
    {"glDrawRangeElements(GL_POINTS, 0, 1, 1, GL_UNSIGNED_INT, {3})", "index 3 (indices[1]) is outside start..end = 0..1"},
  } do
    it("refuses " .. case[1] .. " at its line", function()
      local err = scene.fail(scene.source(SET .. "  " .. case[2] and SET .. "  " .. case[1]))
      assert.matches(scene.CHUNK .. ":7:", err.message, 1, true)
      assert.matches(case[2], err.message, 1, true)
    end)
  end
end)
