-- Which headless backend renders: `--backend NAME` on render, watch, test,
-- grade, exec and --version, else GLSANDBOX_BACKEND, else the first built
-- in (OSMesa where it was built). Each backend is its own executable and
-- build/glsandbox (core/launcher.c) has started the chosen one; here the
-- option is checked and taken out of the arguments, the choice goes on in
-- GLSANDBOX_BACKEND to the processes a command starts, and an executable
-- started directly with another backend's name execs that one.

local gs = require "glsandbox"
local options = require "glsandbox.options"

local M = {}

M.COMMANDS = {render = true, watch = true, test = true, grade = true, exec = true, ["--version"] = true}

-- The backend asked for with --backend, and args without it. exec's own
-- options end at its FILE: what follows is the program's.
function M.take(command, args)
  local rest, name = {}, nil
  local i, options_end = 1, false
  while i <= #args do
    local a = args[i]
    local inline = not options_end and a:match("^%-%-backend=(.*)$")
    if inline then
      name = inline
    elseif not options_end and a == "--backend" then
      name = args[i + 1]
      if name == nil then options.usage_error("%s: --backend needs a value", command) end
      i = i + 1
    else
      rest[#rest + 1] = a
      if command == "exec" and a:sub(1, 1) ~= "-" then options_end = true end
    end
    i = i + 1
  end
  return name, rest
end

-- Applies the choice for `command args...`: returns args without --backend
-- when this executable's backend is the one, else execs the other's.
function M.choose(command, args)
  local flag, rest = M.take(command, args)
  local env = os.getenv("GLSANDBOX_BACKEND")
  if env == "" then env = nil end
  local name = flag or env
  if not name then return rest end
  local built = gs.backends()
  local known = false
  for _, b in ipairs(built) do known = known or b == name end
  if not known then
    options.usage_error("%s: %s '%s' is not a backend built into this glsandbox (built in: %s)", command,
      flag and "--backend" or "GLSANDBOX_BACKEND", name, table.concat(built, ", "))
  end
  local argv = {command, table.unpack(rest)}
  local ok, err = gs.use_backend(name, argv)
  if ok == nil and err then error(err, 0) end
  return rest
end

-- `glsandbox --version`: the backends built in, and the one in use with the
-- GL renderer it reaches.
function M.version()
  io.write("glsandbox\nbackends built in: ", table.concat(gs.backends(), ", "), "\n")
  local info, err = gs.backend_info()
  if not info then
    io.write("backend in use: ", gs.backend(), ": cannot open a surface: ", err, "\n")
    return 1
  end
  local where = info.where ~= "" and (" (" .. info.where .. ")") or ""
  io.write(("backend in use: %s%s: %s, OpenGL %s\n"):format(info.name, where, info.renderer, info.version))
  return 0
end

return M
