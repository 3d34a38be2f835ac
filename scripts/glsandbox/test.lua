-- glsandbox test [PATH...]: runs busted specs (files ending in _spec.lua)
-- inside this host, where require "glsandbox" renders headless.

local options = require "glsandbox.options"

local M = {}

M.HELP = [[
usage: glsandbox test [PATH...] [--tap] [--filter PATTERN]

Runs the busted specs (*_spec.lua) under each PATH (default: tests).
Specs use require "glsandbox" to render scenes and probe their frames.
Ends with a line "N passed, N failed"; exit status 0 when nothing failed.
]]

M.spec = {
  ["--tap"] = options.flag,
  ["--filter"] = options.text,
  ["--help"] = options.flag,
}

function M.main(args)
  local opts, paths = options.parse(args, M.spec, "test")
  if opts.help then io.write(M.HELP) return 0 end
  if #paths == 0 then paths = {"tests"} end
  for _, p in ipairs(paths) do
    local f = io.open(p, "r")
    if not f then options.usage_error("test: no such file or folder '%s'", p) end
    f:close()
  end
  local ok_busted = pcall(require, "busted.runner")
  if not ok_busted then
    io.stderr:write("glsandbox test: busted is not installed; run: sudo apt-get install lua-busted\n")
    return 2
  end
  require("glsandbox.test_settings").tap = opts.tap or false
  local busted_args = {[0] = "glsandbox test", "--output=glsandbox.test_output", "--pattern=_spec"}
  if opts.filter then busted_args[#busted_args + 1] = "--filter=" .. opts.filter end
  for _, p in ipairs(paths) do busted_args[#busted_args + 1] = p end
  _G.arg = busted_args
  -- busted ends the process itself (os.exit) when anything failed.
  require("busted.runner")({standalone = false, output = "glsandbox.test_output"})
  return 0
end

return M
