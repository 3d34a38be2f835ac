-- Prints every piece of GL state a script can read, one "name value" line
-- each, so two renders' states can be compared line for line.
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(16, 16)

local function show(v)
  if type(v) ~= "table" then return tostring(v) end
  local out = {}
  for i, x in ipairs(v) do out[i] = type(x) == "number" and ("%.6g"):format(x) or tostring(x) end
  return "{" .. table.concat(out, ",") .. "}"
end

function init()
  local names = {}
  for name, value in pairs(_G) do
    if type(value) == "number" and name:match("^GL_") then names[#names + 1] = name end
  end
  table.sort(names)
  for _, name in ipairs(names) do
    local ok, v = pcall(glGetFloatv, _G[name])
    if ok then print(name, show(v)) end
  end
  for i = 0, 7 do
    for _, p in ipairs{"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION",
                       "GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                       "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"} do
      print("GL_LIGHT" .. i, p, show(glGetLightfv(GL_LIGHT0 + i, _G[p])))
    end
  end
  for _, face in ipairs{"GL_FRONT", "GL_BACK"} do
    for _, p in ipairs{"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS"} do
      print(face, p, show(glGetMaterialfv(_G[face], _G[p])))
    end
  end
  for i = 0, glGetIntegerv(GL_MAX_CLIP_PLANES) - 1 do
    print("GL_CLIP_PLANE" .. i, show(glGetClipPlane(GL_CLIP_PLANE0 + i)))
  end
  local stipple = glGetPolygonStipple()
  print("polygon stipple", (stipple:gsub(".", function(c) return ("%02x"):format(c:byte()) end)))
  for _, dim in ipairs{"MAP1", "MAP2"} do
    for _, what in ipairs{"COLOR_4", "INDEX", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3",
                          "TEXTURE_COORD_4", "VERTEX_3", "VERTEX_4"} do
      local target = _G["GL_" .. dim .. "_" .. what]
      for _, q in ipairs{"GL_ORDER", "GL_DOMAIN", "GL_COEFF"} do
        print("GL_" .. dim .. "_" .. what, q, show(glGetMapfv(target, _G[q])))
      end
    end
  end
  -- Last: tests/window_spec.lua ends a dump at this line.
  print("lists", tostring(glIsList(1)), tostring(glIsList(2)))
end

function display() end
