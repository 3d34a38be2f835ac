-- glsandbox render SCRIPT -o OUT.png: one headless render.

local gs = require "glsandbox"
local options = require "glsandbox.options"
local report = require "glsandbox.report"
local buffer_output = require "glsandbox.buffer_output"
local sequence = require "glsandbox.sequence"

local M = {}

M.HELP = ([[
usage: glsandbox render SCRIPT -o OUT.png [options]
       glsandbox render SCRIPT --frames N [--every K] -o 'frame%03d.png'|anim.gif [options]

OUT.png may be "-" (the PNG on standard output; the script's print() then
goes to standard error), a FIFO or a device (written through), or a link
(its target is written). A regular file is replaced atomically.

  --size WxH               image size (default: the script's glutInitWindowSize, else 512x512)
  --eye X,Y,Z              camera position (default: the script's camera{})
  --target X,Y,Z           point the camera looks at
  --frames N               render N frames at 1/60 s steps; the last is written,
                           or, with a sequence's name (below), every K-th
SEQUENCE
  --time S                 time of the first frame, in seconds
  --click X,Y[,BUTTON]     a mouse click before the last frame, at window pixels
                           with y from the top as GLUT gives them (BUTTON left,
                           middle or right; default left); give it again for more
BUFFER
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
]]):gsub("BUFFER\n", function() return buffer_output.HELP end):gsub("SEQUENCE\n", function() return sequence.HELP end)

M.spec = options.merge(options.scene, {
  ["--output"] = options.text,
  ["--buffer"] = options.choice(buffer_output.CHOICES),
  ["--every"] = options.int(1, 100000),
  ["--trace"] = options.text,
  ["--draws"] = options.int(0, 1 << 30),
  ["--click"] = options.many(options.click),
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
  local as_sequence = sequence.wanted(opts)
  local ropts = options.render_options(opts)
  ropts.trace = opts.trace ~= nil
  ropts.draws = opts.draws
  ropts.clicks = opts.click
  ropts.echo = true
  -- Standard output then carries only the PNG or the JSON.
  ropts.echo_to_stderr = opts.output == "-" or opts.trace == "-"
  gs.watchdog(true)
  local frame, err, extras
  if as_sequence then frame, err, extras = sequence.render(files[1], ropts, opts)
  else frame, err, extras = gs.render(files[1], ropts) end
  if not opts.quiet then report.warnings(extras and extras.warnings) end
  if not frame and err.kind == "output" then
    io.stderr:write("glsandbox render: ", err.message, "\n")
    return 2
  end
  if not frame then
    report.script_error(err)
    return (err.kind == "usage" or err.kind == "file") and 2 or 1  -- a missing script is bad usage
  end
  local written, why, fault = true, nil, nil
  if not as_sequence then written, why, fault = buffer_output.write(frame, opts.output, opts.buffer, files[1]) end
  if not written then
    if fault == "scene" then
      io.stderr:write(why, "\n")
      return 1
    end
    io.stderr:write("glsandbox render: ", why, "\n")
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
