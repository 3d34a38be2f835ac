-- How the commands print script errors and warnings, read and write files,
-- and write JSON.

local gs = require "glsandbox"
local json = require "dkjson"
local utf8_text = require "glsandbox.utf8_text"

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

-- Ready for dkjson: tables that are sequences become arrays (an empty one
-- stays an object unless made with M.array), and every string, keys too,
-- becomes valid UTF-8 (dkjson copies bytes as they are).
local function prepare(v)
  if type(v) == "string" then return utf8_text.repair(v) end
  if type(v) ~= "table" then return v end
  local is_array = is_sequence(v)
  local renamed = {}
  for k, x in pairs(v) do
    v[k] = prepare(x)
    if type(k) == "string" and utf8_text.repair(k) ~= k then renamed[#renamed + 1] = k end
  end
  for _, k in ipairs(renamed) do
    v[utf8_text.repair(k)], v[k] = v[k], nil
  end
  if is_array and not getmetatable(v) then setmetatable(v, {__jsontype = "array"}) end
  return v
end

function M.encode(value)
  return json.encode(prepare(value), {indent = true})
end

-- A whole file's bytes, or nil when it can't be read.
function M.read_file(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local text = f:read("a")
  f:close()
  return text
end

-- Written as every output path is (core/output_file.h): a regular file
-- atomically, a link's target, a FIFO or device through, "-" to stdout.
-- true, or nil and "cannot write PATH: reason".
function M.write_file(path, text)
  return gs.write_file(path, text)
end

function M.write_json(path, value)
  return M.write_file(path, M.encode(value) .. "\n")
end

return M
