-- Writes bindings/gl_plain.c: the bindings of plain_calls.lua, each from its
-- gl.xml signature.
local M = {}

local RANGES = {
  GLint = {"INT32_MIN", "INT32_MAX", "GLint"},
  GLsizei = {"0", "INT32_MAX", "GLsizei"},
  GLuint = {"INT32_MIN", "UINT32_MAX", "GLuint"},
}
local NUMBERS = {GLfloat = "GLfloat", GLclampf = "GLfloat", GLdouble = "GLdouble", GLclampd = "GLdouble"}

-- fail(fmt, ...) reports a call the generator cannot bind.
function M.emit(reg, calls, kind_of_group, header, fail)
  local out = {}
  header(out, "gl_plain.c", "the bindings of the plain GL calls.")
  out[#out + 1] = [[

/* One binding per call of bindings/generate/plain_calls.lua, from its gl.xml
 * signature: the checks of its arguments by type and enum group, the call,
 * and GL's error reported at the script's line (check.h: need_context,
 * check_nargs, enum_check, bits_check, check_range, check_finite,
 * check_glbool, gl_check). */
#include "check.h"

#include <stdint.h>]]
  local regs = {}
  for _, name in ipairs(calls) do
    local cmd = reg.commands[name] or fail("plain_calls.lua: no command %s in gl.xml", name)
    local body, args = {}, {}
    body[#body + 1] = ("  need_context(L, \"%s\");"):format(name)
    body[#body + 1] = ("  check_nargs(L, %d, \"%s\");"):format(#cmd.params, name)
    for i, p in ipairs(cmd.params) do
      local var = "a_" .. p.name
      local t = p.type
      if t == "GLenum" or t == "GLbitfield" then
        local kind = p.group and kind_of_group[p.group]
        if not kind then fail("%s: parameter %s has group %s, which no kind of kinds.lua holds", name, p.name, tostring(p.group)) end
        if t == "GLenum" then
          body[#body + 1] = ("  GLenum %s = enum_check(L, %d, %s);"):format(var, i, kind)
        else
          body[#body + 1] = ("  GLbitfield %s = (GLbitfield)bits_check(L, %d, %s);"):format(var, i, kind)
        end
      elseif RANGES[t] then
        local r = RANGES[t]
        body[#body + 1] = ("  %s %s = (%s)check_range(L, %d, %s, %s);"):format(r[3], var, r[3], i, r[1], r[2])
      elseif NUMBERS[t] then
        body[#body + 1] = ("  %s %s = (%s)check_finite(L, %d);"):format(NUMBERS[t], var, NUMBERS[t], i)
      elseif t == "GLboolean" then
        body[#body + 1] = ("  GLboolean %s = check_glbool(L, %d);"):format(var, i)
      else
        fail("%s: parameter %s has type %s, which a plain call cannot take: write it by hand", name, p.name, t)
      end
      args[#args + 1] = var
    end
    local call = ("%s(%s)"):format(name, table.concat(args, ", "))
    local results
    if cmd.result == "void" then
      body[#body + 1] = "  " .. call .. ";"
      body[#body + 1] = ("  gl_check(L, \"%s\");"):format(name)
      results = 0
    elseif cmd.result == "GLboolean" then
      body[#body + 1] = "  GLboolean result = " .. call .. ";"
      body[#body + 1] = ("  gl_check(L, \"%s\");"):format(name)
      body[#body + 1] = "  lua_pushboolean(L, result);"
      results = 1
    else
      fail("%s returns %s, which a plain call cannot: write it by hand", name, cmd.result)
    end
    body[#body + 1] = ("  return %d;"):format(results)
    out[#out + 1] = ("\nstatic int l_%s(lua_State *L)\n{\n%s\n}"):format(name, table.concat(body, "\n"))
    regs[#regs + 1] = ("  {\"%s\", l_%s},"):format(name, name)
  end
  out[#out + 1] = "\nstatic const luaL_Reg plain_funcs[] = {\n" .. table.concat(regs, "\n") .. "\n  {NULL, NULL}\n};"
  out[#out + 1] = [[

void open_gl_plain(lua_State *L)
{
  bind_register(L, plain_funcs);
}]]
  return table.concat(out, "\n") .. "\n"
end

return M
