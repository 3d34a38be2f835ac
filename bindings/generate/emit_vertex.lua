-- Writes bindings/gl_vertex.c: every per-vertex call of GL 1.x
-- (glVertex{2,3,4}{s,i,f,d}{,v}, glColor{3,4}{b,s,i,f,d,ub,us,ui}{,v},
-- glNormal3{b,s,i,f,d}{,v}, glTexCoord{1,2,3,4}{s,i,f,d}{,v}, glFogCoord{f,d}{,v},
-- glEdgeFlag{,v}),
-- each from its gl.xml signature. The readers are vertex_args.h's.
local M = {}

-- The C type of each suffix, and the reader vertex_args.h has for it.
local SUFFIX_OF = {
  GLbyte = "b", GLshort = "s", GLint = "i", GLfloat = "f", GLdouble = "d",
  GLubyte = "ub", GLushort = "us", GLuint = "ui", GLboolean = "bool",
}

local function calls()
  local list = {}
  local function add(base, counts, types)
    for _, n in ipairs(counts) do
      for _, t in ipairs(types) do
        list[#list + 1] = {base = base, n = n, name = ("gl%s%d%s"):format(base, n, t)}
        list[#list + 1] = {base = base, n = n, name = ("gl%s%d%sv"):format(base, n, t), vector = true}
      end
    end
  end
  add("Vertex", {2, 3, 4}, {"s", "i", "f", "d"})
  add("Color", {3, 4}, {"b", "s", "i", "f", "d", "ub", "us", "ui"})
  add("Normal", {3}, {"b", "s", "i", "f", "d"})
  add("TexCoord", {1, 2, 3, 4}, {"s", "i", "f", "d"})
  for _, t in ipairs({"f", "d"}) do
    list[#list + 1] = {base = "FogCoord", n = 1, name = "glFogCoord" .. t}
    list[#list + 1] = {base = "FogCoord", n = 1, name = "glFogCoord" .. t .. "v", vector = true}
  end
  list[#list + 1] = {base = "EdgeFlag", n = 1, name = "glEdgeFlag"}
  list[#list + 1] = {base = "EdgeFlag", n = 1, name = "glEdgeFlagv", vector = true}
  return list
end

-- What the call does with its n values v[1..n] (C expressions) beyond GL's
-- call: a vertex is skipped in a skipped draw and feeds the trace's box;
-- a float colour is checked for [0, 1]; a normal is noted.
local function body(c, suffix, v, gl_call)
  local lines = {}
  if c.base == "Vertex" then
    local x, y = v[1], v[2]
    local z, w = v[3] or "0", v[4] or "1"
    lines[#lines + 1] = ("  if (!B->skipping) {\n    %s;\n    if (B->trace) trace_vertex(B->trace, %s, %s, %s, %s);\n  }")
      :format(gl_call, x, y, z, w)
  else
    if c.base == "Color" and (suffix == "f" or suffix == "d") then
      lines[#lines + 1] = ("  silent_color(L, \"%s\", %d, %s, %s, %s, %s);"):format(c.name, c.n, v[1], v[2], v[3], v[4] or "1")
    elseif c.base == "Normal" then
      lines[#lines + 1] = "  B->silent.normals_given = 1;"
    elseif c.base == "TexCoord" then
      lines[#lines + 1] = "  B->silent.texcoords_given = 1;"
    end
    -- Current colour, normal, texture coordinate and edge flag are state
    -- that outlives the draw, so they are set even inside a skipped draw.
    lines[#lines + 1] = "  " .. gl_call .. ";"
  end
  return table.concat(lines, "\n")
end

function M.emit(reg, header, fail)
  local out = {}
  header(out, "gl_vertex.c", "every per-vertex call of GL 1.x.")
  out[#out + 1] = [[

/* glVertex, glColor, glNormal, glTexCoord and glEdgeFlag in every form GL
 * 1.x has, each from its gl.xml signature. Each reads its arguments as C
 * converts them to the suffix's type (vertex_args.h) and makes the real C
 * call with that type, so GL scales the integer forms itself; a "v" form
 * takes a table, as C takes an array. */
#include "vertex_args.h"
#include "trace.h"]]
  local regs = {}
  for _, c in ipairs(calls()) do
    local cmd = reg.commands[c.name] or fail("emit_vertex.lua: no command %s in gl.xml", c.name)
    local params = cmd.params
    local ctype, suffix
    if c.vector then
      if #params ~= 1 then fail("%s: %d parameters, one array expected", c.name, #params) end
      ctype = params[1].type:match("^const (GL%w+) %*$") or fail("%s: parameter type %s", c.name, params[1].type)
      if params[1].len and tonumber(params[1].len) ~= c.n then
        fail("%s: array of %s, %d expected", c.name, params[1].len, c.n)
      end
    else
      if #params ~= c.n then fail("%s: %d parameters, %d expected", c.name, #params, c.n) end
      ctype = params[1].type
      for _, p in ipairs(params) do
        if p.type ~= ctype then fail("%s: mixed parameter types", c.name) end
      end
    end
    suffix = SUFFIX_OF[ctype] or fail("%s: type %s has no reader", c.name, ctype)
    local lines = {}
    local v = {}
    if c.vector then
      lines[#lines + 1] = ("  BindState *B = vector_call(L, %d, \"%s\");"):format(c.n, c.name)
      lines[#lines + 1] = ("  %s v[%d];"):format(ctype, c.n)
      if suffix == "bool" then
        lines[#lines + 1] = "  v[0] = vector_glbool(L);"
      else
        lines[#lines + 1] = ("  VECTOR_READ(%s, v, %d)"):format(suffix, c.n)
      end
      for i = 1, c.n do v[i] = ("v[%d]"):format(i - 1) end
      lines[#lines + 1] = body(c, suffix, v, ("%s(v)"):format(c.name))
    else
      lines[#lines + 1] = ("  BindState *B = vertex_call(L, %d, \"%s\");"):format(c.n, c.name)
      -- Read left to right, so the first bad argument is the one named.
      for i = 1, c.n do
        v[i] = "a" .. i
        local reader = suffix == "bool" and ("check_glbool(L, %d)"):format(i) or ("arg_%s(L, %d)"):format(suffix, i)
        lines[#lines + 1] = ("  %s a%d = %s;"):format(ctype, i, reader)
      end
      lines[#lines + 1] = body(c, suffix, v, ("%s(%s)"):format(c.name, table.concat(v, ", ")))
    end
    if not (c.base == "Vertex" or c.base == "Normal" or c.base == "TexCoord") then lines[#lines + 1] = "  (void)B;" end
    lines[#lines + 1] = "  return 0;"
    out[#out + 1] = ("\nstatic int l_%s(lua_State *L)\n{\n%s\n}"):format(c.name, table.concat(lines, "\n"))
    regs[#regs + 1] = ("  {\"%s\", l_%s},"):format(c.name, c.name)
  end
  out[#out + 1] = "\nstatic const luaL_Reg vertex_funcs[] = {\n" .. table.concat(regs, "\n") .. "\n  {NULL, NULL}\n};"
  out[#out + 1] = [[

void open_gl_vertex(lua_State *L)
{
  bind_register(L, vertex_funcs);
}]]
  return table.concat(out, "\n") .. "\n"
end

return M
