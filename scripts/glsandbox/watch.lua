-- glsandbox watch SCRIPT -o OUT.png: the hot-reload loop of `glsandbox run`,
-- headless. Renders once, then re-renders on every save of the script or of
-- a module it required, and writes the PNG atomically (a reader never sees
-- half a file). A broken save prints its error and leaves the last good PNG
-- in place; the next good save renders again. For students without a
-- display, and for tests and the benchmark (--max-reloads, --exit-after).
--
-- What it prints, one line each (stdout, flushed per line):
--   rendered SCRIPT -> OUT.png in T ms
--   watching SCRIPT (inotify|polling): ...           once, when ready
--   reload N: FILE changed; OUT.png written in T1 ms after the change was seen, T2 ms after the save
--   reload N: FILE changed; error (above), OUT.png keeps the last good frame
--   unchanged: FILE saved with the same content; not reloaded
-- Errors go to stderr as `path:line: message` and a traceback.

local gs = require "glsandbox"
local options = require "glsandbox.options"
local report = require "glsandbox.report"
local renderer = require "glsandbox.renderer"

local M = {}

M.HELP = [[
usage: glsandbox watch SCRIPT -o OUT.png [options]

Renders SCRIPT to OUT.png, then again on every save of SCRIPT or of a module
it required. A save that breaks the script prints the error (path:line) and
leaves OUT.png as it was; saving a fix renders again. A save that leaves the
content as it was does not re-render. Ctrl-C stops.

  --size WxH               image size (default: the script's glutInitWindowSize, else 512x512)
  --eye X,Y,Z              camera position (default: the script's camera{})
  --target X,Y,Z           point the camera looks at
  --frames N               render N frames at 1/60 s steps; the last is written
  --time S                 time of the first frame, in seconds
  --buffer color|stencil|depth|all|stencil-raw|depth-raw
                           which picture to write (as glsandbox render --help says)
  --trace OUT.json         write the per-draw GL state trace on every render
  --draws N                draw only the first N draws
  --supersample N          render at N x the size and box-filter down
  --trusted                lift the sandbox (an instructor's own script)
  --max-instructions N     Lua instructions per callback (default 200000000)
  --max-memory MIB         memory cap of the script (default 256)
  --max-seconds S          wall time per callback (default 10)
  --max-surface MIB        GL surface: 4 bytes a pixel, 8 with depth or stencil,
                           times the supersample squared (default 512)
  --quiet                  don't print teaching warnings
  --in-process             render in this process, not in a renderer process
                           of its own: a little faster, but a crash inside
                           Mesa or a C call stuck past its budget then ends
                           the watch
  --polling                poll the files instead of using inotify (network
                           file systems, containers that lack inotify)
  --max-reloads N          stop after N reloads
  --exit-after S           stop S seconds after starting

Each reload prints how long it took from the change being seen, and from the
file's modification time, to OUT.png being written.

Every render runs in a renderer process that lives across reloads: a save
that crashes it (a SIGSEGV inside Mesa, a C call stuck past --max-seconds)
prints "SCRIPT:LINE: the renderer crashed ...", keeps OUT.png, and the next
save renders in a new renderer.

exit status: 0 stopped (Ctrl-C, --max-reloads, --exit-after), 2 bad usage
]]

M.spec = options.merge(options.scene, {
  ["--output"] = options.text,
  ["--buffer"] = options.choice(require("glsandbox.buffer_output").CHOICES),
  ["--trace"] = options.text,
  ["--draws"] = options.int(0, 1 << 30),
  ["--quiet"] = options.flag,
  ["--polling"] = options.flag,
  ["--in-process"] = options.flag,
  ["--max-reloads"] = options.int(0, 1 << 30),
  ["--exit-after"] = options.number(0, 1e9),
  ["--help"] = options.flag,
})

local function ms(seconds)
  return ("%.1f ms"):format(seconds * 1000)
end

-- The files a reload watches: the script, what the last render loaded, and
-- after a failure also what the last good render loaded and the file the
-- error names (a module whose syntax error stopped its own require).
local function watch_set(script, extras, err, good)
  local set, seen = {}, {}
  local function add(p)
    if p and p:match("%.lua$") and not seen[p] and #set < 16 then
      seen[p] = true
      set[#set + 1] = p
    end
  end
  add(script)
  for _, p in ipairs(extras and extras.files or {}) do add(p) end
  if err then
    add(err.source)
    add(err.message and err.message:match("^(.-%.lua):%d+:"))
    for _, p in ipairs(good) do add(p) end
  end
  return set
end

-- The buffer the user asked for, and the trace: nil on success, else what
-- went wrong and whether the scene (rather than the output path) is at fault.
-- Runs where the frame is: in the renderer process.
local function write_outputs(frame, script, opts)
  local written, why, fault = require("glsandbox.buffer_output").write(frame, opts.output, opts.buffer, script)
  if not written then return fault == "output" and "glsandbox watch: " .. why or why, fault end
  if opts.trace then
    local trace = frame:trace()
    report.array(trace.draws)
    local written, werr = report.write_json(opts.trace, trace)
    if not written then return "glsandbox watch: " .. werr, "output" end
  end
  return nil
end

function M.main(args)
  local opts, files = options.parse(args, M.spec, "watch")
  if opts.help then io.write(M.HELP) return 0 end
  if #files ~= 1 then options.usage_error("watch: give exactly one SCRIPT (got %d); see 'glsandbox watch --help'", #files) end
  if not opts.output then options.usage_error("watch: give the output file with -o OUT.png") end
  if opts.output == "-" or opts.trace == "-" then
    options.usage_error("watch: it writes anew on every save, so '-' (standard output) can't be its output; give a file or a FIFO")
  end
  local script = files[1]
  local probe, why = io.open(script, "r")
  if not probe then options.usage_error("watch: cannot read the script: %s", why) end
  probe:close()

  -- A log file or a pipe reads each line as it happens.
  io.stdout:setvbuf("line")
  local ropts = options.render_options(opts)
  ropts.trace = opts.trace ~= nil
  ropts.draws = opts.draws
  ropts.echo = true
  -- One GL context for every reload, reset to GL's defaults each time, as
  -- the window does: a fresh context would pay for llvmpipe compiling its
  -- shaders again on every save.
  ropts.reuse_context = true
  local render = renderer.new(script, ropts, {
    isolated = not opts.in_process,
    outputs = function(frame)
      local problem, blame = write_outputs(frame, script, opts)
      return {problem = problem, blame = blame}
    end,
  })
  -- In process, a callback stuck inside a C function (a nested display
  -- list, a backtracking pattern) past its time budget ends the watch with
  -- a message instead of hanging it; a renderer process arms its own.
  if opts.in_process then gs.watchdog(true) end

  local started = gs.clock()
  -- Watching starts before the first render, so a save made during it is
  -- still seen afterwards.
  local watcher = gs.watch({script}, {polling = opts.polling, signals = true})
  local good_files = {script}
  local wrote_once = false

  -- One render and its outputs; returns whether OUT.png now shows it.
  local function attempt()
    local outcome = render:render()
    local err = outcome.err
    if not opts.quiet then report.warnings(outcome.warnings) end
    watcher:set(watch_set(script, outcome, err, good_files))
    if err then
      report.script_error(err)
      return false
    end
    good_files = watch_set(script, outcome, nil, good_files)
    local problem, blame = outcome.problem, outcome.blame
    if problem then
      if blame == "output" and not wrote_once then
        -- The first write decides whether -o names a place we can write.
        render:close()
        options.usage_error("watch: %s", (problem:gsub("^glsandbox watch: ", "")))
      end
      io.stderr:write(problem, "\n")
      return false
    end
    wrote_once = true
    return true
  end

  local t0 = gs.clock()
  if attempt() then
    io.write(("rendered %s -> %s in %s\n"):format(script, opts.output, ms(gs.clock() - t0)))
  else
    io.write(("no frame yet: %s stays as it was until a save renders\n"):format(opts.output))
  end
  io.write(("watching %s (%s): every save re-renders %s; Ctrl-C stops\n"):format(script, watcher:mode(), opts.output))

  local reloads = 0
  while not (opts.max_reloads and reloads >= opts.max_reloads) do
    local timeout
    if opts.exit_after then
      timeout = opts.exit_after - (gs.clock() - started)
      if timeout <= 0 then break end
    end
    local path, event = watcher:wait(timeout, {unchanged = true})
    if not path then
      if event == "interrupted" then io.write("stopped\n") end
      break
    end
    if not event.changed then
      io.write(("unchanged: %s saved with the same content; not reloaded\n"):format(path))
    else
      local seen = gs.clock()
      reloads = reloads + 1
      if attempt() then
        local took = gs.clock() - seen
        io.write(("reload %d: %s changed; %s written %s after the change was seen, %s after the save\n"):format(
          reloads, path, opts.output, ms(took), ms(took + math.max(0, event.since_mtime))))
      else
        io.write(("reload %d: %s changed; error (above), %s keeps the last good frame\n"):format(
          reloads, path, opts.output))
      end
    end
  end
  render:close()
  return 0
end

return M
