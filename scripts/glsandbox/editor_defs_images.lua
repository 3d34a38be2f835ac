-- The signatures of the image calls (textures, pixel operations), in
-- editor_defs.lua's form: sections of {name, parameters, doc, returns}.
-- The families with one form per count and type (glRasterPos2f ...
-- glMultiTexCoord4dv) are generated here.

local function family(out, pattern, counts, types, doc, vector_doc, extra, names)
  local tnames = {s = "integer", i = "integer", f = "number", d = "number"}
  for _, n in ipairs(counts) do
    for t in types:gmatch(".") do
      local params = {}
      for i = 1, n do params[#params + 1] = names[i] .. ":" .. tnames[t] end
      local name = pattern:format(n, t)
      out[#out + 1] = {name, (extra and extra .. " " or "") .. table.concat(params, " "), doc}
      out[#out + 1] = {name .. "v", (extra and extra .. " " or "") .. "v:" .. tnames[t] .. "[]", vector_doc}
    end
  end
end

local pixels = {
  {"glPixelStorei", "pname:integer param:integer|boolean",
   "How pixel data is laid out in the script's strings and tables: GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_PACK_*, ..."},
  {"glPixelStoref", "pname:integer param:number|boolean", "glPixelStorei with a number."},
  {"glPixelTransferi", "pname:integer param:integer|boolean",
   "Scales, biases and maps applied to pixels on their way: GL_RED_SCALE, GL_MAP_COLOR, ..."},
  {"glPixelTransferf", "pname:integer param:number|boolean", "glPixelTransferi with a number."},
  {"glPixelZoom", "xfactor:number yfactor:number", "How much glDrawPixels and glCopyPixels enlarge each pixel."},
  {"glPixelMapfv", "map:integer mapsize:integer values:number[]", "Sets a pixel map (GL_PIXEL_MAP_R_TO_R, ...)."},
  {"glPixelMapuiv", "map:integer mapsize:integer values:integer[]", "glPixelMapfv with unsigned integers."},
  {"glPixelMapusv", "map:integer mapsize:integer values:integer[]", "glPixelMapfv with unsigned shorts."},
  {"glGetPixelMapfv", "map:integer", "A pixel map's values.", "number[]"},
  {"glGetPixelMapuiv", "map:integer", "A pixel map's values as unsigned integers.", "integer[]"},
  {"glGetPixelMapusv", "map:integer", "A pixel map's values as unsigned shorts.", "integer[]"},
  {"glDrawPixels", "width:integer height:integer format:K_PIXEL type:K_PIXEL pixels:string|table",
   "Draws an image at the raster position: a byte string (glReadPixels') or a table, flat or nested as in C."},
  {"glReadPixels", "x:integer y:integer width:integer height:integer format:K_PIXEL type:K_PIXEL",
   "The pixels of a rectangle of the frame, as a byte string that glDrawPixels and glTexImage2D take back.", "string"},
  {"glCopyPixels", "x:integer y:integer width:integer height:integer type:integer",
   "Copies a rectangle of the frame to the raster position (GL_COLOR, GL_DEPTH or GL_STENCIL)."},
  {"glBitmap", "width:integer height:integer xorig:number yorig:number xmove:number ymove:number bitmap:string|integer[]|nil",
   "Draws a bitmap (8 pixels a byte) in the current raster colour and moves the raster position."},
}
family(pixels, "glRasterPos%d%s", {2, 3, 4}, "sifd", "Sets the raster position, transformed like a vertex.",
  "glRasterPos with the coordinates as a table.", nil, {"x", "y", "z", "w"})
family(pixels, "glWindowPos%d%s", {2, 3}, "sifd", "Sets the raster position in window coordinates.",
  "glWindowPos with the coordinates as a table.", nil, {"x", "y", "z"})

local IMAGE = "format:K_PIXEL type:K_PIXEL pixels:string|table|nil"
local textures = {
  {"glTexImage1D", "target:K_TEX_TARGET level:integer internalformat:integer width:integer border:integer " .. IMAGE,
   "Gives the bound 1D texture an image (a byte string or a table of its pixels)."},
  {"glTexImage2D", "target:K_TEX_TARGET level:integer internalformat:integer width:integer height:integer border:integer " .. IMAGE,
   "Gives the bound 2D texture (or a cube map face) an image: a byte string or a table, flat or nested as in C."},
  {"glTexImage3D", "target:K_TEX_TARGET level:integer internalformat:integer width:integer height:integer depth:integer border:integer " .. IMAGE,
   "Gives the bound 3D texture an image."},
  {"glTexSubImage1D", "target:K_TEX_TARGET level:integer xoffset:integer width:integer " .. IMAGE,
   "Replaces part of a 1D texture's image."},
  {"glTexSubImage2D", "target:K_TEX_TARGET level:integer xoffset:integer yoffset:integer width:integer height:integer " .. IMAGE,
   "Replaces a rectangle of a 2D texture's image."},
  {"glTexSubImage3D", "target:K_TEX_TARGET level:integer xoffset:integer yoffset:integer zoffset:integer width:integer height:integer depth:integer " .. IMAGE,
   "Replaces a box of a 3D texture's image."},
  {"glCopyTexImage1D", "target:K_TEX_TARGET level:integer internalformat:integer x:integer y:integer width:integer border:integer",
   "Gives the bound 1D texture an image copied from the frame."},
  {"glCopyTexImage2D", "target:K_TEX_TARGET level:integer internalformat:integer x:integer y:integer width:integer height:integer border:integer",
   "Gives the bound 2D texture an image copied from the frame."},
  {"glCopyTexSubImage1D", "target:K_TEX_TARGET level:integer xoffset:integer x:integer y:integer width:integer",
   "Replaces part of a 1D texture's image with pixels of the frame."},
  {"glCopyTexSubImage2D", "target:K_TEX_TARGET level:integer xoffset:integer yoffset:integer x:integer y:integer width:integer height:integer",
   "Replaces a rectangle of a 2D texture's image with pixels of the frame."},
  {"glCopyTexSubImage3D", "target:K_TEX_TARGET level:integer xoffset:integer yoffset:integer zoffset:integer x:integer y:integer width:integer height:integer",
   "Replaces a rectangle of one slice of a 3D texture with pixels of the frame."},
  {"glGetTexImage", "target:K_TEX_TARGET level:integer format:K_PIXEL type:K_PIXEL",
   "A texture level's pixels as a byte string.", "string"},
  {"glGenTextures", "n:integer", "Returns n unused texture names.", "integer ..."},
  {"glDeleteTextures", "n:integer textures:integer[]|integer", "Frees n textures (a table of names, or the one name)."},
  {"glBindTexture", "target:K_TEX_TARGET texture:integer", "Makes a texture the current one of its target."},
  {"glIsTexture", "texture:integer", "Whether the name is a texture.", "boolean"},
  {"glPrioritizeTextures", "n:integer textures:integer[]|integer priorities:number[]|number",
   "Sets the textures' residence priorities (0 to 1)."},
  {"glAreTexturesResident", "n:integer textures:integer[]|integer",
   "Whether all the textures are resident, and a table of each one's residence.", "boolean, boolean[]"},
  {"glGetTexLevelParameteriv", "target:K_TEX_TARGET level:integer pname:integer",
   "A level's width, height, internal format, ...; proxy targets answer whether GL would take an image.", "integer"},
  {"glGetTexLevelParameterfv", "target:K_TEX_TARGET level:integer pname:integer", "glGetTexLevelParameteriv as a number.", "number"},
  {"gluBuild2DMipmaps", "target:K_TEX_TARGET internalFormat:integer width:integer height:integer " .. IMAGE,
   "Scales the image to powers of two and gives the bound texture it and all its mipmap levels (GLU's).", "integer"},
  {"gluBuild1DMipmaps", "target:K_TEX_TARGET internalFormat:integer width:integer " .. IMAGE,
   "gluBuild2DMipmaps for a 1D texture.", "integer"},
  {"gluScaleImage", "format:K_PIXEL widthin:integer heightin:integer typein:K_PIXEL datain:string|table widthout:integer heightout:integer typeout:K_PIXEL",
   "The image scaled to a new size by GLU, as a byte string laid out with the pack state.", "string"},
  {"glActiveTexture", "texture:integer", "Which texture unit (GL_TEXTURE0 ...) the texture calls set."},
  {"glClientActiveTexture", "texture:integer", "Which texture unit the texture-coordinate array calls set."},
}
for _, p in ipairs{{"TexParameter", "target:K_TEX_TARGET pname:K_TEX_PARAM", "a texture parameter (filters, wraps, ...)", "if"},
                   {"TexEnv", "target:K_TEX_ENV_PARAM pname:K_TEX_ENV_PARAM", "a texture-environment parameter (GL_TEXTURE_ENV_MODE, the combiner's)", "if"},
                   {"TexGen", "coord:integer pname:integer", "a texture-coordinate generation parameter (GL_TEXTURE_GEN_MODE, the planes)", "ifd"}} do
  for t in p[4]:gmatch(".") do
    local ty = t == "i" and "integer" or "number"
    textures[#textures + 1] = {"gl" .. p[1] .. t, p[2] .. " param:" .. ty .. "|boolean", "Sets " .. p[3] .. "."}
    textures[#textures + 1] = {"gl" .. p[1] .. t .. "v", p[2] .. " params:" .. ty .. "|" .. ty .. "[]",
      "Sets " .. p[3] .. ": a table for the colours and planes."}
    textures[#textures + 1] = {"glGet" .. p[1] .. t .. "v", p[2], "Reads " .. p[3] .. ": a value, or a table for the colours and planes.",
      ty .. "|" .. ty .. "[]"}
  end
end
family(textures, "glMultiTexCoord%d%s", {1, 2, 3, 4}, "sifd", "The current texture coordinates of a texture unit.",
  "glMultiTexCoord with the coordinates as a table.", "target:integer", {"s", "t", "r", "q"})

local text = {
  {"glutBitmapCharacter", "font:lightuserdata character:integer|string",
   "Draws one character of a bitmap font (GLUT_BITMAP_*) at the raster position and moves it on, as freeglut does."},
  {"glutBitmapString", "font:lightuserdata string:string",
   "Draws a string in a bitmap font at the raster position; \\n starts the next line below."},
  {"glutBitmapWidth", "font:lightuserdata character:integer|string", "A character's width in pixels.", "integer"},
  {"glutBitmapLength", "font:lightuserdata string:string", "The width of a string's longest line in pixels.", "integer"},
  {"glutBitmapHeight", "font:lightuserdata", "The height of a bitmap font's lines in pixels.", "integer"},
  {"glutStrokeCharacter", "font:lightuserdata character:integer|string",
   "Draws one character of a stroke font (GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN) as lines and translates past it: one draw."},
  {"glutStrokeString", "font:lightuserdata string:string", "Draws a string in a stroke font; \\n starts the next line: one draw."},
  {"glutStrokeWidth", "font:lightuserdata character:integer|string", "A stroke character's advance, rounded.", "integer"},
  {"glutStrokeWidthf", "font:lightuserdata character:integer|string", "A stroke character's advance.", "number"},
  {"glutStrokeLength", "font:lightuserdata string:string", "The advance of a string's longest line, rounded.", "integer"},
  {"glutStrokeLengthf", "font:lightuserdata string:string", "The advance of a string's longest line.", "number"},
  {"glutStrokeHeight", "font:lightuserdata", "A stroke font's line height.", "number"},
  {"glListBase", "base:integer", "The offset glCallLists adds to each list name."},
  {"glCallLists", "n:integer type:integer lists:string|number[]",
   "Calls n lists whose names (plus the list base) are a string of bytes or a table in type (GL_UNSIGNED_BYTE, GL_INT, GL_2_BYTES, ...): one draw."},
}

return {
  {"Pixels", pixels},
  {"Textures", textures},
  {"Text", text},
}
