-- An origin and a size GL adds in a 32-bit GLint (glReadPixels' x + width,
-- glTexSubImage2D's xoffset + width, ...): Mesa adds them before it clips
-- or range-checks, so a sum past the largest GLint wraps, passes the check,
-- and GL reads or writes outside its memory (the process died of SIGSEGV).
-- Each call refuses such a sum at the script's line, naming the argument;
-- a rectangle that ends exactly at the largest GLint is still GL's to clip.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

local MAX = 2147483647
local SETUP = [[
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  local px = string.rep("\0", 256)
]]

-- Each case: the call, the argument named, its number, and the sum named.
local CASES = {
  {"glReadPixels(MAX, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE)", "x", 1, "x + width is 2147483651"},
  {"glReadPixels(0, MAX - 1, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE)", "y", 2, "y + height is 2147483650"},
  {"glReadPixels(-MAX - 1, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE)", "x", 1, "-x overflows a GLint"},
  {"glCopyPixels(MAX, 0, 4, 4, GL_COLOR)", "x", 1, "x + width is 2147483651"},
  {"glTexSubImage1D(GL_TEXTURE_1D, 0, MAX, 4, GL_RGBA, GL_UNSIGNED_BYTE, px)", "xoffset", 3,
   "xoffset + width is 2147483651"},
  {"glTexSubImage2D(GL_TEXTURE_2D, 0, 0, MAX, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px)", "yoffset", 4,
   "yoffset + height is 2147483651"},
  {"glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, MAX, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px)", "zoffset", 5,
   "zoffset + depth is 2147483651"},
  {"glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, MAX, 4, 4, 0)", "y", 5, "y + height is 2147483651"},
  {"glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, MAX, 0, 4)", "x", 4, "x + width is 2147483651"},
  {"glCopyTexSubImage2D(GL_TEXTURE_2D, 0, MAX, 0, 0, 0, 4, 4)", "xoffset", 3, "xoffset + width is 2147483651"},
  {"glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, MAX, 0, 0, 4, 4)", "zoffset", 5, "zoffset + 1 is 2147483648"},
}

describe("origin + size past the largest GLint", function()
  it("is refused by every call GL adds them in, at the script's line, naming the argument", function()
    local body = {"  local MAX = " .. MAX, SETUP}
    for i, case in ipairs(CASES) do
      body[#body + 1] = ("  emit(%d, select(2, pcall(function() %s end)))"):format(i, case[1])
    end
    local R = scene.state(table.concat(body, "\n"))
    -- The MAX line is line 3 of the scene, SETUP lines 4 to 8 (its last empty), so case i is on line 8 + i.
    for i, case in ipairs(CASES) do
      local fn = case[1]:match("^(%w+)")
      local want = ("%s:%d: %s: %s (argument %d) is "):format(scene.CHUNK, 8 + i, fn, case[2], case[3])
      assert.is_string(R[i], case[1])
      assert.equal(want, R[i]:sub(1, #want), case[1])
      assert.truthy(R[i]:find(case[4], 1, true), R[i])
      assert.truthy(R[i]:find("keep " .. case[2] .. " within the image", 1, true), R[i])
    end
  end)

  it("a rectangle ending exactly at the largest GLint is left to GL, which clips it to nothing", function()
    local R = scene.state([[
  local MAX = 2147483647
  glClearColor(1, 1, 1, 1)
  glClear(GL_COLOR_BUFFER_BIT)
  emit("far", glReadPixels(MAX - 4, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE))
  emit("near", glReadPixels(0, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE))
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)
  emit("sub", select(2, pcall(glTexSubImage2D, GL_TEXTURE_2D, 0, MAX - 4, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                              string.rep("\0", 64))))
]])
    -- Nothing of the framebuffer is there: the bytes stay as the buffer was made.
    assert.equal(string.rep("\0", 16), R.far)
    assert.equal(string.rep("\255", 16), R.near)
    -- GL's own range check, no longer fooled by a wrapped sum.
    assert.truthy(R.sub:find("glTexSubImage2D: GL_INVALID_VALUE", 1, true), R.sub)
  end)
end)

describe("an image past the bytes one call hands GL", function()
  it("is refused naming the call, the image and the pixel-store state to check", function()
    local R = scene.state([[
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 2^30)
  emit("tex", select(2, pcall(function() glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, "") end)))
  emit("bitmap", select(2, pcall(function() glBitmap(64, 64, 0, 0, 0, 0, "") end)))
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
  glPixelStorei(GL_PACK_SKIP_ROWS, 2^30)
  emit("read", select(2, pcall(function() glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE) end)))
]])
    local tail = " takes more bytes than glsandbox hands GL in one call (2 GiB) with the pixel-store state in force; "
      .. "check the sizes, and the %s row length, image height and skips set with glPixelStorei"
    assert.equal("inline.lua:4: glTexImage2D: a 4x4 GL_RGBA GL_UNSIGNED_BYTE image: it" .. tail:format("GL_UNPACK_*"), R.tex)
    assert.equal("inline.lua:5: glBitmap: a 64x64 bitmap: it" .. tail:format("GL_UNPACK_*"), R.bitmap)
    assert.equal("inline.lua:8: glReadPixels: a 4x4 GL_RGBA GL_UNSIGNED_BYTE image: it" .. tail:format("GL_PACK_*"), R.read)
  end)
end)
