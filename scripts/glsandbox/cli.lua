-- glsandbox's command line: dispatches to one file per command.
--
-- Exit status: 0 success, 1 a script error (printed as path:line: message),
-- 2 bad usage, 3 glsandbox itself broke.

local args = ...
local options = require "glsandbox.options"
local backend = require "glsandbox.backend"

local commands = {
  render = "glsandbox.render",
  watch = "glsandbox.watch",
  test = "glsandbox.test",
  grade = "glsandbox.grade",
  ["grade-merge"] = "glsandbox.grade_merge",
  exec = "glsandbox.exec",
  -- Started by the live window, not listed for people.
  ["check-server"] = "glsandbox.check_server",
}

local HELP = [[
usage: glsandbox COMMAND [options]

commands:
  render SCRIPT -o OUT.png   render a scene headless to a PNG
  run SCRIPT                 open the scene in a window that reloads on save
  watch SCRIPT -o OUT.png    re-render headless on every save
  test [PATH...]             run busted specs written with require "glsandbox"
  grade --reference REF.lua SUBMISSION... --out DIR
                             grade student variants of a lab
  grade-merge DIR... [--out OUT]
                             join shards graded with grade --shard K/N
  exec FILE [ARGS...]        run a trusted Lua program with require "glsandbox"
                             (benchmarks, an instructor's tooling)
  --version                  the backends built in, and the one in use

Every command but run takes --backend osmesa|egl (default: GLSANDBOX_BACKEND,
else the first backend built in).

'glsandbox COMMAND --help' describes a command's options.
]]

local function main()
  local name = args[1]
  if name == nil or name == "--help" or name == "-h" or name == "help" then
    io.write(HELP)
    return name == nil and 2 or 0
  end
  if name == "run" then
    -- require returns the loader data (the file name) as well: only the text.
    local text = require("glsandbox.run_help")
    io.write(text)
    return 0
  end
  if backend.COMMANDS[name] then
    local ok, rest = pcall(backend.choose, name, {table.unpack(args, 2)})
    if not ok then
      if options.is_usage_error(rest) then
        io.stderr:write("glsandbox ", rest.message, "\n")
        return 2
      end
      io.stderr:write("glsandbox: ", tostring(rest), "\n")
      return 3
    end
    args = {name, table.unpack(rest)}
  end
  if name == "--version" then return backend.version() end
  local module = commands[name]
  if not module then
    local hint = ""
    for k in pairs(commands) do
      if k ~= "check-server" and k:sub(1, 2) == name:sub(1, 2) then hint = " (did you mean " .. k .. "?)" end
    end
    io.stderr:write(("glsandbox: unknown command '%s'%s; see 'glsandbox --help'\n"):format(name, hint))
    return 2
  end
  local rest = {table.unpack(args, 2)}
  local ok, code = xpcall(require(module).main, function(e)
    if options.is_usage_error(e) then return e end
    return debug.traceback(tostring(e), 2)
  end, rest)
  if ok then return code or 0 end
  if options.is_usage_error(code) then
    io.stderr:write("glsandbox ", code.message, "\n")
    return 2
  end
  io.stderr:write("glsandbox: internal error: ", tostring(code), "\n")
  return 3
end

return main()
