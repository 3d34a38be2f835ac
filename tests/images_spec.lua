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

  it("a texture is charged what its internal format takes: 16 bytes a float texel, a third more with GL_GENERATE_MIPMAP", function()
    -- 2048² RGBA8 is 16 MiB and fits a 24 MiB budget; as GL_RGBA32F it is 64 MiB.
    local fits = scene.state("glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)\n"
      .. "emit('err', glGetError())", {render = {size = 16}, max_memory = 24})
    assert.equal(0, fits.err)
    -- GL_RGBA32F (0x8814) is GL 3.0, so no constant names it; GL takes the number.
    local err = scene.fail(scene.source("glTexImage2D(GL_TEXTURE_2D, 0, 0x8814, 2048, 2048, 0, GL_RGBA, GL_FLOAT, nil)"),
      {max_memory = 24})
    assert.matches("^inline.lua:3: glTexImage2D: this texture level takes 64 MiB of GL memory", err.message)
    err = scene.fail(scene.source("glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_SHORT, nil)"),
      {max_memory = 24})
    assert.matches("^inline.lua:3: glTexImage2D: this texture level takes 32 MiB of GL memory", err.message)
    -- 16 MiB and the 5.3 MiB of levels GL builds from it pass a 20 MiB budget's remainder.
    err = scene.fail(scene.source("glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)\n"
      .. "glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nil)"), {max_memory = 20})
    assert.matches("^inline.lua:4: glTexImage2D: this texture level takes 21 MiB of GL memory", err.message)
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

-- {====== the C twins: each pair renders bit for bit the same frame

local gs = require "glsandbox"
local temp = require "helpers.temp"
local TWINS = scene.ROOT .. "/tests/twins"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}
local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local built, build_log
local function build_twins()
  if built ~= nil then return built end
  local log = temp.path("build.log")
  built = os.execute(("cd %s && make -s -f tests/twins/Makefile >%s 2>&1"):format(q(scene.ROOT), q(log))) == true
  build_log = scene.read(log) or ""
  return built
end

describe("the texture and pixel twins", function()
  for _, case in ipairs{
    {"tex_filters", "a checkerboard with each filter and wrap mode, glTexSubImage2D, mipmaps given by level"},
    {"tex_units", "two units with the combiner, sphere mapping, a cube map of six pixel types, a 3D texture"},
    {"pixel_ops", "glDrawPixels zoomed and through the pixel store, glReadPixels drawn back, glCopyPixels, glBitmap"},
    {"picture", "a PNG of the script's folder through load_image, as glDrawPixels and a texture",
     TWINS .. "/picture.png"},
  } do
    local name, what, arg = case[1], case[2], case[3]
    it(name .. ".lua (" .. what .. ") renders bit for bit what " .. name .. ".c renders", function()
      assert(build_twins(), build_log)
      local png = temp.path(name .. ".png")
      assert(os.execute(("TWIN_FRAMES=1 TWIN_OUT=%s %s/build/twins/%s-headless %s"):format(q(png), q(scene.ROOT), name,
        arg and q(arg) or "")) == true)
      local want = assert(gs.load_png(png))
      local got, err, extras = gs.render(TWINS .. "/" .. name .. ".lua", {frames = 1})
      assert(got, err and err.message)
      assert.same({}, extras.warnings)
      local r = gs.compare(got, want, EXACT)
      assert.equal(0, r.mismatched, name .. ": max difference " .. tostring(r.max_diff))
      local r0, g0, b0 = got:pixel(0, 0)
      assert(got:count{color = {r0, g0, b0}} < got.width * got.height - 100, name .. " draws more than its clear colour")
    end)
  end
end)

-- {====== load_image

local lfs = require "lfs"

local function crc32(s)
  local crc = 0xFFFFFFFF
  for i = 1, #s do
    crc = crc ~ s:byte(i)
    for _ = 1, 8 do crc = (crc >> 1) ~ (0xEDB88320 & -(crc & 1)) end
  end
  return crc ~ 0xFFFFFFFF
end

local function chunk(kind, data)
  return string.pack(">I4", #data) .. kind .. data .. string.pack(">I4", crc32(kind .. data))
end

-- A PNG whose header says w x h: the refusal comes before its pixels
-- would be decoded, so a few bytes of them are enough.
local function bomb(w, h)
  return "\137PNG\r\n\26\n" .. chunk("IHDR", string.pack(">I4I4BBBBB", w, h, 8, 6, 0, 0, 0))
    .. chunk("IDAT", "\120\156\237\193\1\1\0\0\0\128\144\254\175") .. chunk("IEND", "")
end

local function lab(files)
  local dir = temp.dir()
  for name, bytes in pairs(files) do
    local f = assert(io.open(dir .. "/" .. name, "wb"))
    f:write(bytes)
    f:close()
  end
  return dir
end

local function read(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

describe("load_image", function()
  local PNG = read(TWINS .. "/picture.png")
  local SHOW = "local img = load_image(%q)\nprint(img.width, img.height, #img.data, img.format == GL_RGBA)\n"
    .. "function display() end\n"

  it("reads a PNG beside the script as RGBA bytes, top row first, and hot reload watches it", function()
    local dir = lab{["brick.png"] = PNG, ["lab.lua"] = SHOW:format("brick.png")}
    local frame, err, extras = gs.render(dir .. "/lab.lua", {size = 4})
    assert(frame, err and err.message)
    assert.equal("16\t8\t512\ttrue\n", extras.output)
    assert.same({dir .. "/lab.lua", dir .. "/brick.png"}, extras.files)
  end)

  it("refuses names outside the folder, links, and what is not a regular file", function()
    local dir = lab{["ok.png"] = PNG}
    lfs.mkdir(dir .. "/sub")
    assert(lfs.link(dir .. "/ok.png", dir .. "/link.png", true))
    assert(lfs.link(dir, dir .. "/sub/up", true))
    local cases = {
      {"../ok.png", "bad argument #1 to 'load_image' (a picture's name is a path inside the script's folder"},
      {"/etc/passwd", "bad argument #1 to 'load_image' (a picture's name is a path inside the script's folder"},
      {"link.png", "load_image 'link.png': " .. dir .. "/link.png is a link; pictures are files in the script's folder"},
      {"sub/up/ok.png", "load_image 'sub/up/ok.png': " .. dir .. "/sub/up/ok.png is reached through a link"},
      {"sub", "load_image 'sub': " .. dir .. "/sub is not a regular file"},
      {"none.png", "load_image 'none.png': " .. dir .. "/none.png does not exist"},
    }
    for _, c in ipairs(cases) do
      local f = assert(io.open(dir .. "/lab.lua", "w"))
      f:write(SHOW:format(c[1]))
      f:close()
      local frame, err = gs.render(dir .. "/lab.lua", {size = 4})
      assert.is_nil(frame)
      local want = dir .. "/lab.lua:1: " .. c[2]
      assert.equal(want, err.message:sub(1, #want))
    end
  end)

  it("a corrupt, cut short or non-PNG file is an error at the call's line, not a crash", function()
    local corrupt = PNG:sub(1, 60) .. string.rep("\255", 20) .. PNG:sub(81)
    local dir = lab{["cut.png"] = PNG:sub(1, #PNG // 2), ["bad.png"] = corrupt, ["text.png"] = "not a picture\n"}
    for _, c in ipairs{{"cut.png", "is corrupt or cut short"}, {"bad.png", "is corrupt or cut short"},
                       {"text.png", "is not a PNG libpng can read"}} do
      local f = assert(io.open(dir .. "/lab.lua", "w"))
      f:write("\n" .. SHOW:format(c[1]))
      f:close()
      local frame, err = gs.render(dir .. "/lab.lua", {size = 4})
      assert.is_nil(frame)
      assert.matches("^" .. dir:gsub("%p", "%%%0") .. "/lab%.lua:2: load_image '" .. c[1]:gsub("%p", "%%%0") .. "': .* "
        .. c[2]:gsub("%p", "%%%0"), err.message)
    end
  end)

  it("a PNG bomb, small on disk and huge decoded, is refused from its header before memory is taken", function()
    local dir = lab{["bomb.png"] = bomb(16384, 16384), ["wide.png"] = bomb(100000, 2)}
    local f = assert(io.open(dir .. "/lab.lua", "w"))
    f:write(SHOW:format("bomb.png"))
    f:close()
    local frame, err = gs.render(dir .. "/lab.lua", {size = 4})
    assert.is_nil(frame)
    assert.matches("load_image 'bomb.png': the 16384x16384 picture decodes to 1024 MiB, more than the memory budget "
      .. "has left", err.message, 1, true)
    f = assert(io.open(dir .. "/lab.lua", "w"))
    f:write(SHOW:format("wide.png"))
    f:close()
    frame, err = gs.render(dir .. "/lab.lua", {size = 4})
    assert.is_nil(frame)
    assert.matches("load_image 'wide.png': the picture is 100000x2, larger than load_image decodes (16384x16384)",
      err.message, 1, true)
  end)
end)

-- {====== teaching warnings

describe("texture warnings", function()
  local function warnings(body)
    local _, _, extras = scene.state(body, {render = {size = 8}})
    return extras.warnings
  end

  it("GL_TEXTURE_2D on with a one-level texture and the default mipmap filter: incomplete, drawn untextured", function()
    local w = warnings([[
  glBindTexture(GL_TEXTURE_2D, 1)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, string.rep("\255", 16))
  glEnable(GL_TEXTURE_2D)
  glBegin(GL_TRIANGLES) glTexCoord2f(0, 0) glVertex2f(0, 0) glVertex2f(1, 0) glVertex2f(0, 1) glEnd()
]])
    assert.same({"inline.lua:6: warning: glBegin draws with GL_TEXTURE_2D on, but texture 1 is incomplete: its "
      .. "GL_TEXTURE_MIN_FILTER is GL_NEAREST_MIPMAP_LINEAR (GL's default), which needs every mipmap level down to "
      .. "1x1, and it has not all of them, so GL draws as if texturing were off. Set "
      .. "glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR), or build the levels with "
      .. "gluBuild2DMipmaps"}, w)
  end)

  it("a textured glBegin in a scene that never gives texture coordinates, and a size that is not a power of two", function()
    local w = warnings([[
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, string.rep("\255", 24))
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
  glEnable(GL_TEXTURE_2D)
  glBegin(GL_TRIANGLES) glVertex2f(0, 0) glVertex2f(1, 0) glVertex2f(0, 1) glEnd()
]])
    assert.same({"inline.lua:3: warning: glTexImage2D of a 3x2 image: a side that is not a power of two (without 2 * "
      .. "border) is refused by OpenGL before 2.0 (GL_INVALID_VALUE), which many course machines run; glsandbox's "
      .. "Mesa takes it. Use 64, 128, 256, ... or scale the image with gluScaleImage or gluBuild2DMipmaps",
      "inline.lua:6: warning: this glBegin draws with GL_TEXTURE_2D on, but the script has given no texture "
      .. "coordinates: every vertex samples the texel at (0, 0), so the shape comes out one flat colour. Call "
      .. "glTexCoord2f(s, t) before each glVertex, or turn on glTexGen"}, w)
  end)
end)
