-- The constants scripts see against the C headers a C lab is compiled with:
-- every value name of Debian's <GL/gl.h>, the GL 1.2-1.5 and GL 1.x
-- extension names of <GL/glext.h>, every GLU_* of <GL/glu.h> and every
-- GLUT_* of <GL/freeglut_std.h> is a global with the header's value, and no
-- global is a name the headers lack. The tables are generated from gl.xml
-- (bindings/generate/generate.lua); the committed ones must equal a fresh
-- generation.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

local ROOT = scene.ROOT
local GL_H = "/usr/include/GL/gl.h"
local GLEXT_H = "/usr/include/GL/glext.h"
local GLU_H = "/usr/include/GL/glu.h"
local GLUT_H = "/usr/include/GL/freeglut_std.h"

local function lines_of(path)
  local text = scene.read(path)
  assert(text, path .. " is installed (libosmesa6-dev, libglu1-mesa-dev, freeglut3-dev)")
  local lines = {}
  for line in (text .. "\n"):gmatch("([^\n]*)\n") do lines[#lines + 1] = line end
  return lines
end

-- name -> integer for every "#define NAME <integer>" of a header, except the
-- guards that say a version or extension is declared ("#ifndef GL_VERSION_1_2
-- / #define GL_VERSION_1_2 1"), which are not values. block names the
-- version or extension block each name is in.
local function header_values(path, prefix)
  local values, block, guards = {}, {}, {}
  local current
  for _, line in ipairs(lines_of(path)) do
    local guard = line:match("^#ifndef%s+([%w_]+)%s*$")
    if guard then
      guards[guard] = true
      current = guard
    end
    if line:match("^#endif") then current = nil end
    local name, value = line:match("^%s*#%s*define%s+([%w_]+)%s+(%S+)")
    -- GL_VERSION_1_1, GL_ARB_imaging and GLU_EXT_nurbs_tessellator say what
    -- a header declares: they are not values
    local marker = guards[name] or (name and (name:match("_VERSION_%d+_%d+$") or name:match("%l")))
    if name and name:sub(1, #prefix) == prefix and not marker then
      local v = value:match("^0[xX]%x+$") and tonumber(value:sub(3), 16) or math.tointeger(tonumber(value))
      if v then
        values[name] = v
        block[name] = current
      end
    end
  end
  return values, block, guards
end

-- The globals with prefix: numbers and booleans as they are, anything else
-- as its type.
local function sandbox_globals(prefix)
  local R = scene.state(([[
    local t = {}
    for k, v in pairs(_G) do
      if type(k) == "string" and k:find("^%s") then
        if type(v) == "number" or type(v) == "boolean" then t[k] = v else t[k] = type(v) end
      end
    end
    emit("globals", t)
  ]]):format(prefix))
  return R.globals
end

-- Every name of want is a global with want's value: the names missing and
-- the names with another value, sorted, so a failure lists them all.
local function compare(want, globals)
  local missing, wrong = {}, {}
  for name, value in pairs(want) do
    if globals[name] == nil then
      missing[#missing + 1] = name
    elseif globals[name] ~= value then
      wrong[#wrong + 1] = name .. " = " .. tostring(globals[name]) .. ", not " .. value
    end
  end
  table.sort(missing)
  table.sort(wrong)
  return missing, wrong
end

local function count(t)
  local n = 0
  for _ in pairs(t) do n = n + 1 end
  return n
end

describe("GL constants", function()
  local globals = sandbox_globals("GL_")

  it("every value name of <GL/gl.h> is a global with gl.h's value", function()
    local want = header_values(GL_H, "GL_")
    want.GL_TRUE, want.GL_FALSE = nil, nil
    assert.is_true(count(want) >= 780, count(want) .. " names read from gl.h")
    local missing, wrong = compare(want, globals)
    assert.are.same({}, missing)
    assert.are.same({}, wrong)
  end)

  it("GL_TRUE and GL_FALSE are the Lua booleans, because 0 is true in Lua", function()
    assert.are.equal(true, globals.GL_TRUE)
    assert.are.equal(false, globals.GL_FALSE)
  end)

  it("the names classic C labs use are there with gl.h's values", function()
    local want = {GL_BYTE = 0x1400, GL_INT = 0x1404, GL_RENDER = 0x1C00, GL_SELECT = 0x1C02,
                  GL_ACCUM = 0x0100, GL_S = 0x2000, GL_T = 0x2001, GL_VERTEX_ARRAY = 0x8074,
                  GL_MAP1_VERTEX_3 = 0x0D97, GL_TEXTURE_1D = 0x0DE0,
                  GL_LINE_WIDTH_GRANULARITY = 0x0B23}
    local missing, wrong = compare(want, globals)
    assert.are.same({}, missing)
    assert.are.same({}, wrong)
  end)

  it("every name of glext.h's GL 1.2-1.5 blocks and of the GL 1.x extensions' blocks is a global with its value", function()
    local extensions = dofile(ROOT .. "/bindings/generate/extensions.lua")
    local blocks = {GL_VERSION_1_2 = true, GL_VERSION_1_3 = true, GL_VERSION_1_4 = true, GL_VERSION_1_5 = true}
    for _, list in ipairs({extensions.gl_h, extensions.glext_h}) do
      for _, name in ipairs(list) do blocks[name] = true end
    end
    local values, block, guards = header_values(GLEXT_H, "GL_")
    local want = {}
    for name, value in pairs(values) do
      if blocks[block[name]] then want[name] = value end
    end
    for name in pairs(blocks) do
      -- GL_ARB_imaging is declared by gl.h alone; glext.h has no block for it
      if name ~= "GL_ARB_imaging" then assert.is_true(guards[name], name .. " has a block in glext.h") end
    end
    assert.is_true(count(want) > 400, count(want) .. " names read from glext.h")
    local missing, wrong = compare(want, globals)
    assert.are.same({}, missing)
    assert.are.same({}, wrong)
  end)

  it("every GL_* global is a name of gl.h or glext.h, with the header's value", function()
    local header = header_values(GL_H, "GL_")
    for name, value in pairs(header_values(GLEXT_H, "GL_")) do
      if header[name] == nil then header[name] = value end
    end
    local unknown, wrong = {}, {}
    for name, value in pairs(globals) do
      if type(value) == "number" then
        if header[name] == nil then unknown[#unknown + 1] = name
        elseif header[name] ~= value then wrong[#wrong + 1] = name end
      end
    end
    table.sort(unknown)
    table.sort(wrong)
    assert.are.same({}, unknown)
    assert.are.same({}, wrong)
  end)
end)

describe("GLU and GLUT constants", function()
  it("every GLU_* of <GL/glu.h> is a global with its value, and no other GLU_* global exists", function()
    local want = header_values(GLU_H, "GLU_")
    want.GLU_TESS_MAX_COORD = 1.0e150 -- the one that is no integer
    assert.is_true(count(want) >= 150, count(want) .. " names read from glu.h")
    local globals = sandbox_globals("GLU_")
    local missing, wrong = compare(want, globals)
    assert.are.same({}, missing)
    assert.are.same({}, wrong)
    assert.are.equal(count(want), count(globals))
  end)

  it("every numeric GLUT_* of <GL/freeglut_std.h> is a global with its value, and no other GLUT_* number exists", function()
    local want = header_values(GLUT_H, "GLUT_")
    assert.is_true(count(want) >= 160, count(want) .. " names read from freeglut_std.h")
    local globals = sandbox_globals("GLUT_")
    local missing, wrong = compare(want, globals)
    assert.are.same({}, missing)
    assert.are.same({}, wrong)
    local numbers = 0
    for _, v in pairs(globals) do
      if type(v) == "number" then numbers = numbers + 1 end
    end
    assert.are.equal(count(want), numbers)
  end)

  it("GLUT's nine fonts are distinct opaque values, as C's font pointers are", function()
    local R = scene.state([[
      local fonts = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13,
                     GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
                     GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18}
      local types, distinct = {}, {}
      for i, f in ipairs(fonts) do
        types[i] = type(f)
        distinct[tostring(f)] = true
      end
      local n = 0
      for _ in pairs(distinct) do n = n + 1 end
      emit("count", #fonts)
      emit("types", types)
      emit("distinct", n)
    ]])
    assert.are.equal(9, R.count)
    assert.are.same({"userdata", "userdata", "userdata", "userdata", "userdata", "userdata", "userdata",
                     "userdata", "userdata"}, R.types)
    assert.are.equal(9, R.distinct)
  end)
end)

describe("the generated tables", function()
  it("the committed bindings/*_list.h and bindings/gl_plain.c equal a fresh generation from gl.xml", function()
    local p = assert(io.popen("cd '" .. ROOT .. "' && lua5.4 bindings/generate/generate.lua --check 2>&1; echo \"exit $?\"", "r"))
    local out = p:read("a")
    p:close()
    assert.are.equal("exit 0\n", out)
  end)

  it("a generated plain call checks each argument by its gl.xml type and group, naming the argument", function()
    local function message(body)
      local err = scene.fail(scene.source(body))
      return err.message
    end
    assert.are.equal("inline.lua:3: bad argument #1 to 'glPolygonMode' (GL_LESS is a comparison function, not a "
      .. "face; expected one of GL_BACK, GL_FRONT, GL_FRONT_AND_BACK)", message("glPolygonMode(GL_LESS, GL_FILL)"))
    assert.are.equal("inline.lua:3: bad argument #2 to 'glDepthRange' (number is NaN; pass a finite number)",
      message("glDepthRange(0, 0/0)"))
    assert.are.equal("inline.lua:3: bad argument #1 to 'glPushAttrib' (-1 is not a 32-bit mask; expected a "
      .. "combination of GL_ACCUM_BUFFER_BIT, GL_COLOR_BUFFER_BIT, GL_CURRENT_BIT, GL_DEPTH_BUFFER_BIT, "
      .. "GL_ENABLE_BIT, GL_LIGHTING_BIT, GL_POINT_BIT, GL_POLYGON_BIT, GL_STENCIL_BUFFER_BIT, GL_TEXTURE_BIT, "
      .. "GL_TRANSFORM_BIT, GL_VIEWPORT_BIT and 10 more)", message("glPushAttrib(-1)"))
    assert.are.equal("inline.lua:3: glHint takes 2 arguments, got 3", message("glHint(GL_FOG_HINT, GL_NICEST, 1)"))
  end)

  it("a generated plain call does what C's does: the state reads back, a GLuint -1 is all ones, a GLboolean result is a boolean", function()
    local R = scene.state [[
      glStencilMask(-1)
      emit("mask", glGetIntegerv(GL_STENCIL_WRITEMASK))
      glPolygonMode(GL_FRONT, GL_LINE)
      emit("mode", glGetIntegerv(GL_POLYGON_MODE))
      glDepthRange(0.25, 0.75)
      emit("range", glGetDoublev(GL_DEPTH_RANGE))
      glDisable(GL_DITHER)
      emit("dither", glIsEnabled(GL_DITHER))
      glHint(GL_FOG_HINT, GL_NICEST)
      emit("hint", glGetIntegerv(GL_FOG_HINT))
    ]]
    assert.are.same({0xFFFFFFFF, {0x1B01, 0x1B02}, {0.25, 0.75}, false, 0x1102},
      {R.mask, R.mode, R.range, R.dither, R.hint})
  end)
end)
