-- Plain values (nil, booleans, numbers, strings, and tables of them) as
-- text and back, exactly: what a renderer process sends its parent. Strings
-- keep every byte (%q); the text is read back by load() with no
-- environment, so it can only build the tables it describes.

local M = {}

local function encode(v, out, depth)
  local t = type(v)
  if t == "string" or t == "number" or t == "boolean" or t == "nil" then
    out[#out + 1] = ("%q"):format(v)
  elseif t == "table" then
    if depth > 32 then error("wire: tables nest deeper than 32", 0) end
    out[#out + 1] = "{"
    for k, x in pairs(v) do
      local kt = type(k)
      if kt ~= "string" and kt ~= "number" then error("wire: a " .. kt .. " key can't be sent", 0) end
      out[#out + 1] = "["
      encode(k, out, depth + 1)
      out[#out + 1] = "]="
      encode(x, out, depth + 1)
      out[#out + 1] = ","
    end
    out[#out + 1] = "}"
  else
    error("wire: a " .. t .. " can't be sent", 0)
  end
end

function M.encode(v)
  local out = {"return "}
  encode(v, out, 0)
  return table.concat(out)
end

function M.decode(text)
  local chunk, err = load(text, "=wire", "t", {})
  if not chunk then error("wire: unreadable reply: " .. err, 0) end
  return chunk()
end

return M
