-- How the commands print script errors and warnings, read and write files,
-- and write JSON.

local json = require "dkjson"

local M = {}

function M.script_error(err)
  io.stderr:write(err.message, "\n")
  if err.traceback and err.traceback ~= "" and err.kind ~= "syntax" then
    io.stderr:write(err.traceback, "\n")
  end
end

function M.warnings(list)
  for _, w in ipairs(list or {}) do io.stderr:write(w, "\n") end
end

-- Lists stay JSON arrays even when empty.
function M.array(t)
  return setmetatable(t or {}, {__jsontype = "array"})
end

local function is_sequence(t)
  local n, count = #t, 0
  for _ in pairs(t) do count = count + 1 end
  return n > 0 and count == n
end

-- Tables that are sequences become arrays; an empty one stays an object
-- unless made with M.array.
local function mark_arrays(v)
  if type(v) ~= "table" then return v end
  local is_array = is_sequence(v)
  for k, x in pairs(v) do v[k] = mark_arrays(x) end
  if is_array and not getmetatable(v) then setmetatable(v, {__jsontype = "array"}) end
  return v
end

function M.encode(value)
  return json.encode(mark_arrays(value), {indent = true})
end

-- A whole file's bytes, or nil when it can't be read.
function M.read_file(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local text = f:read("a")
  f:close()
  return text
end

-- Written through a temporary file and a rename: a reader never sees half.
function M.write_file(path, text)
  local tmp = path .. ".tmp"
  local f, err = io.open(tmp, "wb")
  if not f then return nil, ("cannot write %s: %s"):format(path, err) end
  local ok, werr = f:write(text)
  f:close()
  if not ok then os.remove(tmp) return nil, ("cannot write %s: %s"):format(path, werr) end
  local renamed, rerr = os.rename(tmp, path)
  if not renamed then os.remove(tmp) return nil, ("cannot write %s: %s"):format(path, rerr) end
  return true
end

function M.write_json(path, value)
  return M.write_file(path, M.encode(value) .. "\n")
end

return M
