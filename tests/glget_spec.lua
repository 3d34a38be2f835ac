-- Every glGet name of GL 1.x (bindings/get_list.h, generated from gl.xml and
-- the GL 1.5 specification's state tables) against Mesa itself: each name is
-- accepted with no GL error, Mesa's glGetDoublev writes exactly as many
-- values as the table says (tests/helpers/glget_count.c counts them), and
-- each of the four glGet bindings returns that many.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local ROOT = scene.ROOT

-- The entries of get_list.h: {name, value, count, counted_by}.
local function get_entries()
  local text = assert(scene.read(ROOT .. "/bindings/get_list.h"))
  local entries = {}
  for name, value, count, by in text:gmatch("X%((GL_[%w_]+), (0x%x+), (%d+), GET_%u+, (0?x?%x*)%)") do
    entries[#entries + 1] = {name = name, value = tonumber(value), count = math.tointeger(tonumber(count)),
                             counted_by = tonumber(by)}
  end
  return entries
end

local function run(cmd)
  local p = assert(io.popen(cmd .. " 2>&1; echo \"exit $?\"", "r"))
  local out = p:read("a")
  p:close()
  return out
end

-- Mesa's count and GL error for every entry: name -> {count, error}.
local function mesa_counts(entries)
  local probe = temp.path("glget_count")
  local input = temp.path("pnames.txt")
  local ok, result = pcall(function()
    local out = run(("cc -O1 -o '%s' '%s/tests/helpers/glget_count.c' -lOSMesa"):format(probe, ROOT))
    assert(out == "exit 0\n", "compiling the probe: " .. out)
    local f = assert(io.open(input, "w"))
    for _, e in ipairs(entries) do f:write(e.name, " ", e.value, "\n") end
    f:close()
    out = run(("'%s' < '%s'"):format(probe, input))
    assert(out:match("exit 0\n$"), "the probe failed: " .. out)
    local counts = {}
    for name, count, err in out:gmatch("(GL_[%w_]+) (%d+) (%d+)\n") do
      counts[name] = {count = math.tointeger(tonumber(count)), error = math.tointeger(tonumber(err))}
    end
    return counts
  end)
  if not ok then error(result, 0) end
  return result
end

describe("glGet", function()
  local entries = get_entries()

  it("lists every GL 1.x state name: more than 300, with the ones classic labs read", function()
    assert.is_true(#entries > 300, #entries .. " entries")
    local names = {}
    for _, e in ipairs(entries) do names[e.name] = e.count end
    assert.are.same({1, 16, 4, 2, 1, 1, 3},
      {names.GL_LINE_WIDTH_GRANULARITY, names.GL_MODELVIEW_MATRIX, names.GL_CURRENT_RASTER_POSITION,
       names.GL_MAP1_GRID_DOMAIN, names.GL_NAME_STACK_DEPTH, names.GL_MAX_TEXTURE_UNITS,
       names.GL_POINT_DISTANCE_ATTENUATION})
  end)

  it("every GL 1.0-1.5 name of gl.xml's GetPName group answers glGet in the sandbox", function()
    package.path = ROOT .. "/bindings/generate/?.lua;" .. package.path
    local reg = require("registry").read("/usr/share/khronos-api/gl.xml")
    local names = {}
    for _, f in ipairs(reg.features) do
      if tonumber(f.number) < 2 then
        for _, name in ipairs(f.enums) do
          if reg.enums[name].groups.GetPName then names[#names + 1] = name end
        end
      end
    end
    table.sort(names)
    assert.is_true(#names > 250, #names .. " names")
    local body = {"local refused = {}"}
    for _, name in ipairs(names) do
      body[#body + 1] = ("if not pcall(glGetDoublev, %s) then refused[#refused + 1] = '%s' end"):format(name, name)
    end
    body[#body + 1] = "emit('refused', refused)"
    local R = scene.state(table.concat(body, "\n"))
    assert.are.same({}, R.refused)
  end)

  it("Mesa accepts every name with no GL error and writes exactly the listed number of values", function()
    local counts = mesa_counts(entries)
    local errors, wrong = {}, {}
    local by_value = {}
    for _, e in ipairs(entries) do by_value[e.value] = e end
    for _, e in ipairs(entries) do
      local m = counts[e.name]
      if not m then
        errors[#errors + 1] = e.name .. ": no answer"
      elseif m.error ~= 0 then
        errors[#errors + 1] = ("%s: GL error 0x%04X"):format(e.name, m.error)
      elseif e.count > 0 and m.count ~= e.count then
        wrong[#wrong + 1] = ("%s: Mesa writes %d, the table says %d"):format(e.name, m.count, e.count)
      end
    end
    assert.are.same({}, errors)
    assert.are.same({}, wrong)
  end)

  it("each of glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev returns that many values for every name", function()
    local body = {"local n = {}"}
    for _, e in ipairs(entries) do
      if e.count > 0 then
        body[#body + 1] = ("n[#n + 1] = {'%s', %d}"):format(e.name, e.count)
      end
    end
    body[#body + 1] = [[
      local function len(v) return type(v) == "table" and #v or 1 end
      local wrong = {}
      for _, item in ipairs(n) do
        local name, count = item[1], item[2]
        local pname = _G[name]
        local got = {len(glGetBooleanv(pname)), len(glGetIntegerv(pname)), len(glGetFloatv(pname)),
                     len(glGetDoublev(pname))}
        for _, g in ipairs(got) do
          if g ~= count then wrong[#wrong + 1] = name .. " " .. g .. " of " .. count end
        end
      end
      emit("wrong", wrong)
      emit("checked", #n)
    ]]
    local R = scene.state(table.concat(body, "\n"))
    assert.are.same({}, R.wrong)
    assert.is_true(R.checked > 300)
  end)

  it("GL_COMPRESSED_TEXTURE_FORMATS returns a table of GL_NUM_COMPRESSED_TEXTURE_FORMATS formats, as many as Mesa writes", function()
    local counts = mesa_counts({{name = "GL_COMPRESSED_TEXTURE_FORMATS", value = 0x86A3}})
    local R = scene.state [[
      local formats = glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS)
      emit("type", type(formats))
      emit("len", #formats)
      emit("num", glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS))
      emit("doubles", #glGetDoublev(GL_COMPRESSED_TEXTURE_FORMATS))
      emit("first", formats[1])
    ]]
    assert.are.equal("table", R.type)
    assert.are.equal(R.num, R.len)
    assert.are.equal(R.num, R.doubles)
    assert.are.equal(counts.GL_COMPRESSED_TEXTURE_FORMATS.count, R.len)
    assert.is_true(R.len > 0, "Mesa offers compressed formats")
    assert.are.equal("number", type(R.first))
  end)

  it("the types follow the state: capabilities and flags are booleans, enums and counts integers, masks unsigned", function()
    local R = scene.state [[
      glEnable(GL_TEXTURE_GEN_S)
      emit("gen_s", glGetIntegerv(GL_TEXTURE_GEN_S))
      emit("edge", glGetIntegerv(GL_EDGE_FLAG))
      emit("render_mode", glGetIntegerv(GL_RENDER_MODE))
      emit("max_lights", glGetFloatv(GL_MAX_LIGHTS))
      emit("granularity", math.type(glGetIntegerv(GL_LINE_WIDTH_GRANULARITY)))
      glStencilMask(0xFFFFFFFF)
      emit("mask", glGetIntegerv(GL_STENCIL_WRITEMASK))
      emit("as_bool", glGetBooleanv(GL_MAX_LIGHTS))
    ]]
    assert.are.same({true, true, 0x1C00, 8, "float", 0xFFFFFFFF, true},
      {R.gen_s, R.edge, R.render_mode, R.max_lights, R.granularity, R.mask, R.as_bool})
  end)
end)
