-- The signatures of the rest of fixed-function GL 1.x (every per-vertex
-- form, fog, clip planes, stipple, point parameters, multisample, vertex
-- arrays, the accumulation buffer), in editor_defs.lua's form: sections of
-- {name, parameters, doc, returns}. The per-vertex families, one call per
-- count and type as bindings/gl_vertex.c has them, are generated here.

local TYPE_DOC = {
  b = {"integer", "signed bytes, -128..127 (GL maps 127 to 1.0)"},
  s = {"integer", "shorts, -32768..32767"},
  i = {"integer", "integers"},
  f = {"number", "floats"},
  d = {"number", "doubles"},
  ub = {"integer", "unsigned bytes, 0..255 (GL maps 255 to 1.0)"},
  us = {"integer", "unsigned shorts, 0..65535"},
  ui = {"integer", "unsigned integers, 0..4294967295"},
}

local function family(out, base, counts, types, names, what)
  for _, n in ipairs(counts) do
    for _, t in ipairs(types) do
      local ltype, tdoc = TYPE_DOC[t][1], TYPE_DOC[t][2]
      local params = {}
      for i = 1, n do params[#params + 1] = names[n][i] .. ":" .. ltype end
      local name = ("gl%s%d%s"):format(base, n, t)
      out[#out + 1] = {name, table.concat(params, " "), ("%s from %d %s."):format(what, n, tdoc)}
      out[#out + 1] = {name .. "v", "v:" .. ltype .. "[]", ("%s from a table of %d %s."):format(what, n, tdoc)}
    end
  end
end

local vertex = {}
local xyzw = {[2] = {"x", "y"}, [3] = {"x", "y", "z"}, [4] = {"x", "y", "z", "w"}}
family(vertex, "Vertex", {2, 3, 4}, {"s", "i", "f", "d"}, xyzw, "A vertex (z = 0 and w = 1 unless given)")
family(vertex, "Color", {3, 4}, {"b", "s", "i", "f", "d", "ub", "us", "ui"},
       {[3] = {"red", "green", "blue"}, [4] = {"red", "green", "blue", "alpha"}},
       "The current colour (floats in 0..1; integer types scaled by GL)")
family(vertex, "Normal", {3}, {"b", "s", "i", "f", "d"}, {[3] = {"nx", "ny", "nz"}},
       "The current normal, for lighting")
family(vertex, "TexCoord", {1, 2, 3, 4}, {"s", "i", "f", "d"},
       {[1] = {"s"}, [2] = {"s", "t"}, [3] = {"s", "t", "r"}, [4] = {"s", "t", "r", "q"}},
       "The current texture coordinates")
vertex[#vertex + 1] = {"glEdgeFlag", "flag:boolean", "Whether the next vertices start boundary edges (GL_LINE polygon mode)."}
vertex[#vertex + 1] = {"glEdgeFlagv", "v:boolean[]", "glEdgeFlag from a table {flag}."}

for _, t in ipairs({"f", "d"}) do
  vertex[#vertex + 1] = {"glFogCoord" .. t, "coord:number", "The current fog coordinate (with GL_FOG_COORD_SRC = GL_FOG_COORD)."}
  vertex[#vertex + 1] = {"glFogCoord" .. t .. "v", "v:number[]", "glFogCoord" .. t .. " from a table {coord}."}
end

local fog = {
  {"glFogf", "pname:K_FOG_PARAM param:number", "A fog parameter: GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, ..."},
  {"glFogi", "pname:K_FOG_PARAM param:integer", "glFogf with an integer (glFogi(GL_FOG_MODE, GL_EXP))."},
  {"glFogfv", "pname:K_FOG_PARAM params:number[]", "A fog parameter from a table: GL_FOG_COLOR takes {r, g, b, a}."},
  {"glFogiv", "pname:K_FOG_PARAM params:integer[]", "glFogfv with integers, scaled by GL for GL_FOG_COLOR."},
  {"glClipPlane", "plane:integer equation:number[]", "Clip plane GL_CLIP_PLANE0 + i: {a, b, c, d}, in eye coordinates."},
  {"glGetClipPlane", "plane:integer", "The clip plane's {a, b, c, d} in eye coordinates.", "number[]"},
  {"glLineStipple", "factor:integer pattern:integer", "The 16-bit line pattern, each bit repeated factor times."},
  {"glPolygonStipple", "mask:string|integer[]", "The 32x32 polygon mask: 128 bytes as a string or a table."},
  {"glGetPolygonStipple", "", "The polygon mask's 128 bytes.", "string"},
  {"glPointParameterf", "pname:integer param:number", "GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX or GL_POINT_FADE_THRESHOLD_SIZE."},
  {"glPointParameteri", "pname:integer param:integer", "glPointParameterf with an integer."},
  {"glPointParameterfv", "pname:integer params:number[]", "A point parameter from a table: GL_POINT_DISTANCE_ATTENUATION takes {a, b, c}."},
  {"glPointParameteriv", "pname:integer params:integer[]", "glPointParameterfv with integers."},
  {"glSampleCoverage", "value:number invert:boolean", "The multisample coverage mask's value (needs sample buffers)."},
  {"glAccum", "op:integer value:number", "GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT or GL_ADD on the accumulation buffer (GLUT_ACCUM)."},
  {"glClearAccum", "red:number green:number blue:number alpha:number", "The accumulation buffer's clear value."},
}

local T = "table: flat numbers of the C type (stride in bytes, 0 = packed) or one {..} per vertex; read at each draw"
local arrays = {
  {"glEnableClientState", "array:integer", "Turns on an array: GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY."},
  {"glDisableClientState", "array:integer", "Turns off an array glEnableClientState turned on."},
  {"glPushClientAttrib", "mask:integer", "Saves client state: GL_CLIENT_VERTEX_ARRAY_BIT, GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_ALL_ATTRIB_BITS."},
  {"glPopClientAttrib", "", "Restores what the last glPushClientAttrib saved."},
  {"glVertexPointer", "size:integer type:integer stride:integer table:table", "Positions (size 2..4; GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE); " .. T .. "."},
  {"glColorPointer", "size:integer type:integer stride:integer table:table", "Colours (size 3 or 4, any integer or float type); " .. T .. "."},
  {"glNormalPointer", "type:integer stride:integer table:table", "Normals (3 each; GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE); " .. T .. "."},
  {"glTexCoordPointer", "size:integer type:integer stride:integer table:table", "Texture coordinates (size 1..4); " .. T .. "."},
  {"glIndexPointer", "type:integer stride:integer table:table", "Colour indices (colour-index mode); " .. T .. "."},
  {"glEdgeFlagPointer", "stride:integer table:table", "Edge flags (booleans or 0/1); " .. T .. "."},
  {"glInterleavedArrays", "format:integer stride:integer table:number[]", "Enables and sets the arrays of a format (GL_C4UB_V3F, GL_T2F_N3F_V3F, ...); each vertex's numbers in the format's order, stride 0 or the format's size."},
  {"glDrawArrays", "mode:K_PRIMITIVE first:integer count:integer", "Draws vertices first..first+count-1 of the enabled arrays: one draw."},
  {"glMultiDrawArrays", "mode:K_PRIMITIVE firsts:integer[] counts:integer[]", "glDrawArrays for each firsts[i], counts[i]."},
  {"glDrawElements", "mode:K_PRIMITIVE count:integer type:integer indices:integer[]", "Draws the vertices the first count indices name (type GL_UNSIGNED_BYTE/SHORT/INT): one draw."},
  {"glDrawRangeElements", "mode:K_PRIMITIVE start:integer last:integer count:integer type:integer indices:integer[]", "glDrawElements with every index in start..last (C names last `end`)."},
  {"glArrayElement", "i:integer", "Vertex i of the enabled arrays, between glBegin and glEnd."},
}

return {
  {"Per-vertex calls, every form", vertex},
  {"Vertex arrays", arrays},
  {"Fog, clip planes, stipple, points, multisample, accumulation", fog},
}
