-- glsandbox check-server SCRIPT [scene options]: the live window's check of
-- each save, in a process that renders nothing itself. The window writes one
-- request line, "WIDTH HEIGHT" (0 0: the script's own size), before it loads
-- a save into its own GL context; this renders the save in a renderer
-- process (glsandbox.renderer) and answers one line:
--   ok                  it rendered, or failed with an ordinary script error
--                       (the window's own load reports that one)
--   crash MESSAGE       the renderer died on it (a SIGSEGV inside Mesa, a C
--                       call stuck past its budget): the window must not load
--                       it. MESSAGE is "path:line: ..." on one line.
-- It ends when the window closes its end of the pipe. Not for people: the
-- window starts it (core/window_check.c).

local options = require "glsandbox.options"
local renderer = require "glsandbox.renderer"

local M = {}

M.spec = options.merge(options.scene, {["--help"] = options.flag})

function M.main(args)
  local opts, files = options.parse(args, M.spec, "check-server")
  if opts.help or #files ~= 1 then
    io.stderr:write("usage: glsandbox check-server SCRIPT [scene options] (started by glsandbox run)\n")
    return 2
  end
  io.stdout:setvbuf("line")
  local ropts = options.render_options(opts)
  ropts.reuse_context = true
  local r = renderer.new(files[1], ropts)
  for line in io.stdin:lines() do
    local w, h = line:match("^(%d+) (%d+)$")
    local overrides = {}
    if w and tonumber(w) > 0 and tonumber(h) > 0 then overrides.size = {tonumber(w), tonumber(h)} end
    local outcome = r:render(overrides)
    if outcome.crashed then
      io.stdout:write("crash ", (outcome.err.message:gsub("[\r\n]", " ")), "\n")
    else
      io.stdout:write("ok\n")
    end
  end
  r:close()
  return 0
end

return M
