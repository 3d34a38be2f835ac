-- glsandbox exec FILE [ARGS...]: runs a trusted Lua program in this host,
-- with require "glsandbox" available. The program gets its arguments as
-- `...` and in `arg`; an integer it returns is the exit status.

local options = require "glsandbox.options"

local M = {}

function M.main(args)
  local file = args[1]
  if not file or file == "--help" then
    io.write("usage: glsandbox exec FILE [ARGS...]\n")
    return file and 0 or 2
  end
  local chunk, err = loadfile(file, "t")
  if not chunk then
    io.stderr:write(err, "\n")
    return 1
  end
  local rest = {table.unpack(args, 2)}
  _G.arg = {[0] = file, table.unpack(rest)}
  local ok, result = xpcall(chunk, debug.traceback, table.unpack(rest))
  if not ok then
    io.stderr:write(tostring(result), "\n")
    return 1
  end
  return math.tointeger(result) or 0
end

return M
