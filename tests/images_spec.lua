-- Textures and pixel operations from Lua: image data as byte strings and
-- tables (flat or nested as C declares them), read with the pixel-store
-- state in force as C's array is; the errors for data that is short or
-- does not fit its type; glReadPixels' bytes taken back unchanged; GL's
-- texture memory charged to the budget; and the host's own readbacks
-- unaffected by the script's pack and transfer state.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

local function rgb(frame, x, y)
  local r, g, b = frame:pixel(x, y)
  return r, g, b
end

local CHECKER = [[
local function checker(n)
  local img = {}
  for y = 0, n - 1 do
    local row = {}
    for x = 0, n - 1 do
      local c = (x + y) % 2 == 0 and 255 or 0
      row[#row + 1] = {c, 0, 255 - c}
    end
    img[#img + 1] = row
  end
  return img
end
local function quad()
  glBegin(GL_QUADS)
  glTexCoord2f(0, 0) glVertex2f(-1, -1) glTexCoord2f(1, 0) glVertex2f(1, -1)
  glTexCoord2f(1, 1) glVertex2f(1, 1) glTexCoord2f(0, 1) glVertex2f(-1, 1)
  glEnd()
end
]]

describe("textures", function()
  it("a nested table texture, NEAREST, maps texel for texel onto a quad, and reads back as bytes", function()
    local R, frame = scene.state(CHECKER .. [[
  local tex = glGenTextures(1)
  glBindTexture(GL_TEXTURE_2D, tex)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker(4))
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
  glEnable(GL_TEXTURE_2D)
  quad()
  emit("w", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH))
  emit("min", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER))
  emit("is", glIsTexture(tex))
  emit("img", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE))
]], {render = {size = 8}})
    assert.equal(4, R.w)
    assert.equal(0x2600, R.min)  -- GL_NEAREST
    assert.is_true(R.is)
    assert.equal(48, #R.img)
    assert.same({255, 0, 0, 0, 0, 255}, {R.img:byte(1, 6)})
    -- 8x8 pixels, 2x2 per texel: the corners alternate red and blue.
    assert.same({255, 0, 0}, {rgb(frame, 0, 0)})
    assert.same({0, 0, 255}, {rgb(frame, 2, 0)})
    assert.equal(32, frame:count{color = {255, 0, 0}})
  end)

  it("glTexSubImage2D replaces a rectangle, read with GL_UNPACK_ROW_LENGTH and skips as C reads its array", function()
    local R = scene.state([[
  glBindTexture(GL_TEXTURE_2D, 1)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, string.rep("\0", 16))
  -- a 3x3 source, of which the 2x2 at column 1, row 1 goes to (2, 2)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3)
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1)
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1)
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, {1, 2, 3, 4, 5, 6, 7, 8, 9})
  glPixelStorei(GL_PACK_ALIGNMENT, 1)
  emit("img", glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE))
]])
    assert.same({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 5, 6, 0, 0, 8, 9}, {R.img:byte(1, -1)})
  end)

  it("a table shorter than the image is refused with the counts, and so is one a byte can't hold, by index", function()
    local err = scene.fail(scene.source("glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, {1, 2, 3})"))
    assert.equal("inline.lua:3: bad argument #9 to 'glTexImage2D' (the table holds 3 values, but a 2x2 GL_RGB "
      .. "GL_UNSIGNED_BYTE image needs 14 with the pixel-store state in force)", err.message)
    err = scene.fail(scene.source("glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, {{1, 256, 3}})"))
    assert.equal("inline.lua:3: bad argument #9 to 'glTexImage2D' (data[1][2] is 256, which a GL_UNSIGNED_BYTE "
      .. "element can't hold (0 to 255))", err.message)
    err = scene.fail(scene.source("glDrawPixels(1, 1, GL_RGB, GL_FLOAT, {0, 0/0, 1})"))
    assert.equal("inline.lua:3: bad argument #5 to 'glDrawPixels' (data[2] is NaN; pass finite numbers)", err.message)
  end)

  it("a texture larger than the memory budget has left is refused before GL allocates it", function()
    local err = scene.fail(scene.source("glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)"),
      {max_memory = 32})
    assert.matches("^inline.lua:3: glTexImage2D: this texture level takes 64 MiB of GL memory, more than the script's "
      .. "memory budget has left", err.message)
  end)
end)

describe("pixel operations", function()
  it("glReadPixels' string goes back through glDrawPixels unchanged, with any pack and unpack alignment", function()
    local R = scene.state([[
  glClearColor(0, 0, 0, 1) glClear(GL_COLOR_BUFFER_BIT)
  glColor3f(1, 0.5, 0) glRectf(-1, -1, 0, 0)
  glPixelStorei(GL_PACK_ALIGNMENT, 8)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8)
  local s = glReadPixels(0, 0, 5, 3, GL_RGB, GL_UNSIGNED_BYTE)
  emit("len", #s)
  glClear(GL_COLOR_BUFFER_BIT)
  glWindowPos2i(0, 0)
  glDrawPixels(5, 3, GL_RGB, GL_UNSIGNED_BYTE, s)
  emit("same", glReadPixels(0, 0, 5, 3, GL_RGB, GL_UNSIGNED_BYTE) == s)
  emit("px", glReadPixels(4, 2, 1, 1, GL_RGB, GL_UNSIGNED_BYTE))
]], {render = {size = 16}})
    assert.equal(2 * 16 + 15, R.len)  -- two rows padded to 16 bytes, the last one not
    assert.is_true(R.same)
    assert.same({255, 128, 0}, {R.px:byte(1, 3)})
  end)

  it("glPixelZoom doubles a glDrawPixels image; glBitmap draws its bits in the raster colour", function()
    local _, frame = scene.state([[
  glClear(GL_COLOR_BUFFER_BIT)
  glPixelZoom(2, 2)
  glWindowPos2i(0, 0)
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, {255, 0, 0, 255, 0, 255, 0, 255})
  glColor3f(0, 0, 1)
  glWindowPos2i(8, 8)
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
  glBitmap(8, 2, 0, 0, 0, 0, {0xF0, 0x0F})
]], {render = {size = 16}})
    assert.equal(4, frame:count{color = {255, 0, 0}})
    assert.equal(4, frame:count{color = {0, 255, 0}})
    assert.equal(8, frame:count{color = {0, 0, 255}})
    assert.same({0, 0, 255}, {rgb(frame, 8, 8)})    -- bottom row 0xF0: the left four
    assert.same({0, 0, 255}, {rgb(frame, 12, 9)})   -- second row 0x0F: the right four
  end)

  it("the frame the host reads back ignores the script's pack state and pixel transfer", function()
    local _, frame = scene.state([[
  glClearColor(0, 1, 0, 1) glClear(GL_COLOR_BUFFER_BIT)
  glPixelStorei(GL_PACK_ROW_LENGTH, 100)
  glPixelStorei(GL_PACK_SKIP_PIXELS, 3)
  glPixelTransferf(GL_GREEN_SCALE, 0.5)
]], {render = {size = 8}})
    assert.equal(64, frame:count{color = {0, 255, 0}})
  end)
end)
