-- Reads the constants a C header #defines: name -> value text, as written.
-- The names that only say what the header declares (GLU_VERSION_1_3,
-- GLU_EXT_nurbs_tessellator) are not constants and are left out.
-- Used for GLU and GLUT, which have no registry; a name defined twice (the
-- Windows and the other branch of freeglut_std.h) keeps its last definition,
-- the one a Linux compiler sees.
local M = {}

function M.defines(path, prefix)
  local values, order = {}, {}
  for line in io.lines(path) do
    local name, value = line:match("^%s*#%s*define%s+([%w_]+)%s+(.-)%s*$")
    local marker = name and (name:match("_VERSION_%d+_%d+$") or name:match("%l"))
    if name and name:sub(1, #prefix) == prefix and not marker then
      value = value:gsub("%s*/%*.*$", "")
      if not values[name] then order[#order + 1] = name end
      values[name] = value
    end
  end
  return values, order
end

return M
