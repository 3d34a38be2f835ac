-- glsandbox render SCRIPT -o OUT.png: one headless render.

local gs = require "glsandbox"
local options = require "glsandbox.options"
local report = require "glsandbox.report"

local M = {}

M.HELP = [[
usage: glsandbox render SCRIPT -o OUT.png [options]

OUT.png may be "-" (the PNG on standard output; the script's print() then
goes to standard error), a FIFO or a device (written through), or a link
(its target is written). A regular file is replaced atomically.

  --size WxH               image size (default: the script's glutInitWindowSize, else 512x512)
  --eye X,Y,Z              camera position (default: the script's camera{})
  --target X,Y,Z           point the camera looks at
  --frames N               render N frames at 1/60 s steps; the last is written
  --time S                 time of the first frame, in seconds
  --buffer color|depth|stencil
                           which buffer to write: stencil as its raw 8-bit values,
                           depth as 16-bit grey (0 near, 65535 far)
  --trace OUT.json         write the per-draw GL state trace ("-": standard output)
  --draws N                draw only the first N draws (what step mode shows)
  --supersample N          render at N x the size and box-filter down
  --trusted                lift the sandbox (an instructor's own script)
  --max-instructions N     Lua instructions per callback (default 200000000)
  --max-memory MIB         memory cap of the script (default 256)
  --max-seconds S          wall time per callback (default 10)
  --max-surface MIB        GL surface: 4 bytes a pixel, 8 with depth or stencil,
                           times the supersample squared (default 512)
  --quiet                  don't print teaching warnings

exit status: 0 written, 1 script error (path:line: message on stderr), 2 bad usage
]]

M.spec = options.merge(options.scene, {
  ["--output"] = options.text,
  ["--buffer"] = options.choice({"color", "depth", "stencil"}),
  ["--trace"] = options.text,
  ["--draws"] = options.int(0, 1 << 30),
  ["--quiet"] = options.flag,
  ["--help"] = options.flag,
})

function M.main(args)
  local opts, files = options.parse(args, M.spec, "render")
  if opts.help then io.write(M.HELP) return 0 end
  if #files ~= 1 then options.usage_error("render: give exactly one SCRIPT (got %d); see 'glsandbox render --help'", #files) end
  if not opts.output then options.usage_error("render: give the output file with -o OUT.png") end
  if opts.output == "-" and opts.trace == "-" then
    options.usage_error("render: -o - and --trace - would both write to standard output; send one of them to a file")
  end
  local ropts = options.render_options(opts)
  ropts.trace = opts.trace ~= nil
  ropts.draws = opts.draws
  ropts.echo = true
  -- Standard output then carries only the PNG or the JSON.
  ropts.echo_to_stderr = opts.output == "-" or opts.trace == "-"
  gs.watchdog(true)
  local frame, err, extras = gs.render(files[1], ropts)
  if not opts.quiet then report.warnings(extras and extras.warnings) end
  if not frame then
    report.script_error(err)
    return (err.kind == "usage" or err.kind == "file") and 2 or 1  -- a missing script is bad usage
  end
  local buffer = opts.buffer or "color"
  if buffer == "stencil" and frame.stencil_bits == 0 then
    io.stderr:write(files[1], ": --buffer stencil: the scene has no stencil buffer; add GLUT_STENCIL to its glutInitDisplayMode\n")
    return 1
  end
  if buffer == "depth" and frame.depth_bits == 0 then
    io.stderr:write(files[1], ": --buffer depth: the scene has no depth buffer; add GLUT_DEPTH to its glutInitDisplayMode\n")
    return 1
  end
  local ok, why = pcall(frame.save, frame, opts.output, buffer)
  if not ok then
    io.stderr:write("glsandbox render: ", tostring(why), "\n")
    return 2
  end
  if opts.trace then
    local trace = frame:trace()
    report.array(trace.draws)
    local written, werr = report.write_json(opts.trace, trace)
    if not written then
      io.stderr:write("glsandbox render: ", werr, "\n")
      return 2
    end
  end
  return 0
end

return M
