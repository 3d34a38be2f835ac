-- Generates the sandbox's constant, kind and glGet tables from the OpenGL
-- registry (gl.xml, Debian's khronos-api) and the GLU and GLUT headers:
--   bindings/kind_list.h      the kinds of constant argument checks use
--   bindings/enum_list.h      every GL_* constant: value and kinds, and the
--                             index by value
--   bindings/get_list.h       every glGet name: value, count and type
--   bindings/glu_glut_list.h  every GLU_* and GLUT_* constant, GLUT's fonts
--   bindings/gl_plain.c       the bindings of the plain calls (plain_calls.lua)
--   bindings/gl_vertex.c      every per-vertex call (emit_vertex.lua)
--
--   lua5.4 bindings/generate/generate.lua [--check] [ROOT]
--
-- The inputs beside the registry are this folder's kinds.lua (kinds as
-- registry groups), course_order.lua (which names come first),
-- extensions.lua (which extensions' names scripts get), glget.lua (counts
-- and types) and plain_calls.lua (which calls are generated whole). --check writes nothing and exits 1 if a file on disk
-- differs from what it would write. Needs lua5.4, lua-expat, khronos-api.
local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
package.path = here .. "?.lua;" .. package.path

local registry = require "registry"
local headers = require "headers"
local emit_plain = require "emit_plain"
local emit_vertex = require "emit_vertex"

local check, root = false, here .. "../.."
for _, a in ipairs(arg) do
  if a == "--check" then check = true else root = a end
end

local GL_XML = os.getenv("GL_XML") or "/usr/share/khronos-api/gl.xml"
local GLU_H = "/usr/include/GL/glu.h"
local GLUT_H = "/usr/include/GL/freeglut_std.h"
local REGENERATE = "lua5.4 bindings/generate/generate.lua"

local function fail(fmt, ...)
  io.stderr:write("generate.lua: ", string.format(fmt, ...), "\n")
  os.exit(2)
end

local reg = registry.read(GL_XML)
local kinds = dofile(here .. "kinds.lua")
local course_order = dofile(here .. "course_order.lua")
local extensions = dofile(here .. "extensions.lua")
local glget = dofile(here .. "glget.lua")
local plain_calls = dofile(here .. "plain_calls.lua")

-- {====== the constants: GL 1.0-1.5, the chosen extensions, a few later

local order, listed = {}, {}
local function take(name, why)
  if listed[name] then return end
  if name == "GL_TRUE" or name == "GL_FALSE" then return end -- Lua booleans
  if not reg.enums[name] then fail("%s (%s) is not an enum of gl.xml", name, why) end
  listed[name] = true
  order[#order + 1] = reg.enums[name]
end

local core = {}
for _, f in ipairs(reg.features) do
  if tonumber(f.number) < 2 then
    for _, name in ipairs(f.enums) do core[name] = true end
  end
end
local later = {}
for _, name in ipairs(extensions.later) do later[name] = true end

for _, name in ipairs(course_order) do
  if not (core[name] or later[name]) then fail("course_order.lua: %s is not GL 1.x", name) end
  take(name, "course_order.lua")
end
for _, f in ipairs(reg.features) do
  if tonumber(f.number) < 2 then
    for _, name in ipairs(f.enums) do take(name, f.name) end
  end
end
for _, list in ipairs({extensions.gl_h, extensions.glext_h}) do
  for _, ext_name in ipairs(list) do
    local ext = reg.extensions[ext_name] or fail("extensions.lua: no extension %s in gl.xml", ext_name)
    for _, name in ipairs(ext.enums) do take(name, ext_name) end
  end
end
for _, name in ipairs(extensions.gl_h_enums) do take(name, "extensions.lua") end
for _, def in ipairs(extensions.gl_h_only) do
  if reg.enums[def[1]] then fail("extensions.lua: %s is in gl.xml now: move it to gl_h_enums", def[1]) end
  reg.enums[def[1]] = {name = def[1], value = def[2], groups = {}, order = math.huge}
  take(def[1], "extensions.lua")
end
for _, name in ipairs(extensions.later) do take(name, "extensions.lua") end

-- }======

-- {====== kinds

if #kinds > 31 then fail("kinds.lua: %d kinds, at most 31 fit an unsigned int's bits", #kinds) end
local kind_bit = {}
for i, k in ipairs(kinds) do kind_bit[k[1]] = i - 1 end

local get_names = {}
do
  -- A second name of a value (GL_INDEX_LOGIC_OP, GL_LOGIC_OP's) is not
  -- another glGet entry: get_find() finds the value under its first name.
  local seen, seen_value = {}, {}
  local function add(name, why)
    if not listed[name] then fail("glget.lua: %s (%s) is not a listed constant", name, why) end
    if seen[name] or seen_value[reg.enums[name].value] then return end
    seen[name], seen_value[reg.enums[name].value] = true, true
    get_names[#get_names + 1] = name
  end
  for _, e in ipairs(order) do
    if e.groups.GetPName and (core[e.name]) then add(e.name, "GetPName") end
  end
  local first_of_value = {}
  for _, e in ipairs(order) do first_of_value[e.value] = first_of_value[e.value] or e.name end
  for _, name in ipairs(glget.extra) do
    local first = listed[name] and first_of_value[reg.enums[name].value]
    if first and first ~= name then
      fail("glget.lua: extra lists %s, a later name of %s's value: list %s", name, first, first)
    end
    add(name, "extra")
  end
end
local is_get, get_of_value = {}, {}
for _, name in ipairs(get_names) do
  is_get[name] = true
  get_of_value[reg.enums[name].value] = name
end
-- glget.lua may name an entry by any of its names (GL_FOG_COORD_SRC is
-- GL_FOG_COORDINATE_SOURCE).
local function get_entry(name)
  local e = listed[name] and reg.enums[name]
  return e and get_of_value[e.value]
end

-- The kind bits of each name, before sharing values is resolved.
local raw_kinds = {}
for _, k in ipairs(kinds) do
  local members = {}
  if k[1] == "K_GET" then
    members = is_get
  else
    for _, e in ipairs(order) do
      for _, g in ipairs(k.groups) do
        if e.groups[g] then members[e.name] = true end
      end
    end
    for _, name in ipairs(k.add or {}) do
      if not listed[name] then fail("kinds.lua: %s adds %s, which is not listed", k[1], name) end
      members[name] = true
    end
    -- A dropped name takes its other names along (GL_TEXTURE_DEPTH_EXT
    -- with GL_TEXTURE_DEPTH): they are the same constant.
    local dropped = {}
    for _, name in ipairs(k.drop or {}) do
      if not listed[name] then fail("kinds.lua: %s drops %s, which is not listed", k[1], name) end
      dropped[reg.enums[name].value] = true
    end
    for name in pairs(members) do
      if dropped[reg.enums[name].value] then members[name] = nil end
    end
  end
  for name in pairs(members) do
    raw_kinds[name] = raw_kinds[name] or {}
    raw_kinds[name][k[1]] = true
  end
end

-- Only the first-listed name of a value gets each kind, so a lookup by
-- value and kind has one answer: GL_TEXTURE0, not GL_TEXTURE0_ARB.
local kinds_of, claimed = {}, {}
for _, e in ipairs(order) do
  local set = {}
  for kname in pairs(raw_kinds[e.name] or {}) do
    local key = kname .. "@" .. e.value
    if not claimed[key] then
      claimed[key] = e.name
      set[#set + 1] = kname
    end
  end
  table.sort(set, function(a, b) return kind_bit[a] < kind_bit[b] end)
  kinds_of[e.name] = set
end
-- A message names a value by its first name unless it wants a kind, so
-- that name must have one if any name of the value has (the check the
-- hand-written list had at run time).
do
  local first = {}
  for _, e in ipairs(order) do
    local f = first[e.value]
    if not f then
      first[e.value] = e
    elseif #kinds_of[f.name] == 0 and #kinds_of[e.name] > 0 then
      fail("%s has kinds but %s, the first name of its value 0x%04X, has none: reorder course_order.lua",
           e.name, f.name, e.value)
    end
  end
end
for _, name in ipairs(get_names) do
  local has = false
  for _, k in ipairs(kinds_of[name]) do has = has or k == "K_GET" end
  if not has then fail("glGet name %s shares its value with %s, listed earlier", name,
                       claimed["K_GET@" .. reg.enums[name].value]) end
end

-- }======

-- {====== output

local function hex(v)
  if v < 0 then return tostring(v) end
  return string.format("0x%04X", v)
end

-- The banner of a generated file; a header also opens its include guard.
-- source says what it is generated from, the registry unless given.
local function header(out, name, what, source)
  source = source or "the OpenGL registry\n * (gl.xml of Debian's khronos-api)"
  local text = string.format([[
/* %s - %s
 *
 * GENERATED by bindings/generate/generate.lua from %s
 * and the inputs in bindings/generate/. Do not edit: change the generator's
 * inputs and run
 *   %s
 * tests/constants_spec.lua checks this file equals a fresh generation. */]], name, what, source, REGENERATE)
  if name:match("%.h$") then
    local guard = "GLSANDBOX_" .. name:upper():gsub("[^%w]", "_")
    text = text .. ("\n#ifndef %s\n#define %s\n"):format(guard, guard)
  end
  out[#out + 1] = text
end

local function macro_lines(out, lines)
  for i, l in ipairs(lines) do
    out[#out + 1] = "  " .. l .. (i < #lines and " \\" or "")
  end
end

local files = {}

do -- kind_list.h
  local out = {}
  header(out, "kind_list.h", "the kinds of GL constant, in bit order.")
  out[#out + 1] = [[
/* X(kind, phrase): the phrase completes "GL_GREATER is ..." and "..., not ..."
 * in messages. The bit of a kind is its place here; when a value must be
 * described by one phrase the lowest bit wins. */]]
  out[#out + 1] = "#define GL_KIND_LIST(X) \\"
  local lines = {}
  for _, k in ipairs(kinds) do
    local groups = k.groups and (" /* " .. table.concat(k.groups, ", ") .. " */") or ""
    lines[#lines + 1] = string.format('X(%s, "%s")%s', k[1], k[2], groups)
  end
  macro_lines(out, lines)
  out[#out + 1] = "\n#endif"
  files["bindings/kind_list.h"] = table.concat(out, "\n") .. "\n"
end

do -- enum_list.h
  local out = {}
  header(out, "enum_list.h", "every GL_* constant scripts get.")
  out[#out + 1] = string.format([[
/* X(NAME, value, kinds): %d names, in the order of
 * bindings/generate/course_order.lua, then GL 1.0-1.5's in gl.xml's order, then
 * the extensions' of bindings/generate/extensions.lua. Kinds are the K_* bits of
 * kind_list.h, from gl.xml's groups (bindings/generate/kinds.lua); only the
 * first name of a value has a kind, so GL_TEXTURE0_ARB has none.
 * GL_TRUE and GL_FALSE are absent: the host defines them as Lua booleans,
 * because in Lua 0 is truthy and `if glIsEnabled(x)` must work. */]], #order)
  out[#out + 1] = "#define GL_ENUM_LIST(X) \\"
  local lines = {}
  for _, e in ipairs(order) do
    local k = #kinds_of[e.name] > 0 and table.concat(kinds_of[e.name], " | ") or "0"
    lines[#lines + 1] = string.format("X(%s, %s, %s)", e.name, hex(e.value), k)
  end
  macro_lines(out, lines)

  -- The index by value: list indices sorted by value, ties in list order.
  local idx = {}
  for i = 1, #order do idx[i] = i end
  table.sort(idx, function(a, b)
    if order[a].value ~= order[b].value then return order[a].value < order[b].value end
    return a < b
  end)
  out[#out + 1] = "\n/* Indices into GL_ENUM_LIST sorted by value, ties in list order, for\n * the binary search of enum_find(). */"
  out[#out + 1] = "#define GL_ENUM_BY_VALUE \\"
  lines = {}
  local row = {}
  for i, v in ipairs(idx) do
    row[#row + 1] = tostring(v - 1) .. ","
    if #row == 16 or i == #idx then lines[#lines + 1] = table.concat(row, " "); row = {} end
  end
  macro_lines(out, lines)

  -- The OR of every value of each kind, for bits_check().
  out[#out + 1] = "\n/* The OR of the values of each kind, in kind order, for bits_check(). */"
  out[#out + 1] = "#define GL_KIND_VALUE_BITS \\"
  lines = {}
  for i, k in ipairs(kinds) do
    local bits = 0
    for _, e in ipairs(order) do
      for _, kn in ipairs(kinds_of[e.name]) do
        if kn == k[1] then bits = bits | e.value end
      end
    end
    lines[#lines + 1] = string.format("%s,%s/* %s */", hex(bits), i < #kinds and "" or "", k[1])
  end
  macro_lines(out, lines)
  out[#out + 1] = "\n#endif"
  files["bindings/enum_list.h"] = table.concat(out, "\n") .. "\n"
end

do -- get_list.h
  local count_of, type_of = {}, {}
  for n, names in pairs(glget.counts) do
    for _, name in ipairs(names) do
      local entry = get_entry(name) or fail("glget.lua: %s has a count but is no glGet name", name)
      if count_of[entry] then fail("glget.lua: %s has two counts", name) end
      count_of[entry] = n
    end
  end
  for t, names in pairs(glget.types) do
    for _, name in ipairs(names) do
      local entry = get_entry(name) or fail("glget.lua: %s has a type but is no glGet name", name)
      if type_of[entry] then fail("glget.lua: %s has two types", name) end
      type_of[entry] = t
    end
  end
  local out = {}
  header(out, "get_list.h", "every glGet name of GL 1.x.")
  out[#out + 1] = string.format([[
/* X(NAME, value, count, type, counted_by): %d names, gl.xml's GetPName group
 * (GL 1.0-1.5) and bindings/generate/glget.lua's extra ones. count is how many
 * values glGet*v writes (the GL 1.5 specification's state tables); a name
 * whose count is another name's value (GL_COMPRESSED_TEXTURE_FORMATS) has
 * count 0 and that name's value as counted_by. */]], #get_names)
  out[#out + 1] = "#define GL_GET_LIST(X) \\"
  local lines = {}
  for _, name in ipairs(get_names) do
    local e = reg.enums[name]
    local is_cap = false
    for _, k in ipairs(kinds_of[name]) do is_cap = is_cap or k == "K_CAP" end
    local t = type_of[name] or (is_cap and "GET_BOOL") or "GET_INT"
    local by = glget.counted_by[name]
    if by and not get_entry(by) then fail("glget.lua: %s is counted by %s, no glGet name", name, by) end
    local count = by and 0 or (count_of[name] or 1)
    lines[#lines + 1] = string.format("X(%s, %s, %d, %s, %s)", name, hex(e.value), count, t,
                                      by and hex(reg.enums[by].value) or "0")
  end
  macro_lines(out, lines)
  out[#out + 1] = "\n#endif"
  files["bindings/get_list.h"] = table.concat(out, "\n") .. "\n"
end

do -- glu_glut_list.h
  local out = {}
  header(out, "glu_glut_list.h", "every GLU_* and GLUT_* constant scripts get.",
         "<GL/glu.h>, <GL/freeglut_std.h>")
  local ints, floats, fonts = {}, {}, {}
  for _, src in ipairs({{GLU_H, "GLU_"}, {GLUT_H, "GLUT_"}}) do
    local values, names = headers.defines(src[1], src[2])
    for _, name in ipairs(names) do
      local v = values[name]
      if v:match("^%(%(void %*%)") then
        fonts[#fonts + 1] = name
      elseif v:match("^0[xX]%x+$") or v:match("^%-?%d+$") then
        ints[#ints + 1] = string.format("X(%s, %s)", name, v)
      elseif tonumber(v) then
        floats[#floats + 1] = string.format("X(%s, %s)", name, v)
      else
        fail("%s: %s is %s, neither a number nor a font", src[1], name, v)
      end
    end
  end
  out[#out + 1] = string.format([[
/* X(NAME, value) from %s and %s, as written there. */]], GLU_H, GLUT_H)
  out[#out + 1] = "#define GLU_GLUT_INT_LIST(X) \\"
  macro_lines(out, ints)
  out[#out + 1] = "\n/* The constants that are not integers (GLU_TESS_MAX_COORD). */"
  out[#out + 1] = "#define GLU_GLUT_NUMBER_LIST(X) \\"
  macro_lines(out, floats)
  out[#out + 1] = [[

/* X(NAME): GLUT's fonts, in freeglut's order. C passes them as opaque
 * pointers; scripts get opaque light userdata that glut_font_index() knows. */]]
  out[#out + 1] = "#define GLUT_FONT_LIST(X) \\"
  local lines = {}
  for _, f in ipairs(fonts) do lines[#lines + 1] = string.format("X(%s)", f) end
  macro_lines(out, lines)
  out[#out + 1] = "\n#endif"
  files["bindings/glu_glut_list.h"] = table.concat(out, "\n") .. "\n"
end

do -- gl_plain.c
  local kind_of_group = {}
  for _, k in ipairs(kinds) do
    for _, g in ipairs(k.groups or {}) do
      if kind_of_group[g] then fail("kinds.lua: group %s is in %s and %s", g, kind_of_group[g], k[1]) end
      kind_of_group[g] = k[1]
    end
  end
  files["bindings/gl_plain.c"] = emit_plain.emit(reg, plain_calls, kind_of_group, header, fail)
end

files["bindings/gl_vertex.c"] = emit_vertex.emit(reg, header, fail)

-- }======

local paths = {}
for path in pairs(files) do paths[#paths + 1] = path end
table.sort(paths)
local stale = 0
for _, path in ipairs(paths) do
  local full = root .. "/" .. path
  local f = io.open(full, "rb")
  local old = f and f:read("a")
  if f then f:close() end
  if old ~= files[path] then
    if check then
      io.stderr:write(path, " differs from a fresh generation: run ", REGENERATE, "\n")
      stale = stale + 1
    else
      local w = assert(io.open(full .. ".tmp", "wb"))
      assert(w:write(files[path]))
      assert(w:close())
      assert(os.rename(full .. ".tmp", full))
      print("wrote " .. path)
    end
  end
end
os.exit(stale == 0 and 0 or 1)
