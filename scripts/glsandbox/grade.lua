-- glsandbox grade --reference REF.lua [--spec SPEC.lua] SUBMISSION... --out DIR
--
-- The parent renders the reference once, from every view, before any fork;
-- submissions are then graded in forked workers (gs.parallel), which
-- inherit the reference's frames and the warm GL context through fork's
-- copy. A worker grades a small batch, writing each answer as it goes; when
-- a worker crashes or hangs, what it left unfinished is graded again, one
-- submission per worker, so the fault costs only the submission that made
-- it: the parent still writes its results.json, with score 0 and the reason.

local gs = require "glsandbox"
local lfs = require "lfs"
local json = require "dkjson"
local utf8_text = require "glsandbox.utf8_text"
local options = require "glsandbox.options"
local report = require "glsandbox.report"
local class = require "glsandbox.grade_class"
local class_report = require "glsandbox.grade_report"
local files = require "glsandbox.grade_files"
local formats = require "glsandbox.grade_formats"
local hints = require "glsandbox.grade_hints"
local run = require "glsandbox.grade_run"
local specs = require "glsandbox.grade_spec"
local T = require "glsandbox.grade_trace"
local views = require "glsandbox.grade_views"

local M = {}

M.DEFAULT_TIMEOUT = 10
-- A lab's script needs a few MiB; a low cap stops a memory bomb in about a
-- second instead of letting it page the machine.
M.DEFAULT_MAX_MEMORY = 64
-- Submissions per worker: a fork and the first render in a fresh worker
-- cost more than grading one more submission in a warm one (each fork of
-- this process, with the reference's context and frames, costs about as
-- much CPU as grading three submissions). The timeout stays per submission:
-- a worker reports progress after each (gs.parallel_progress).
local MAX_BATCH = 100
local BATCHES_PER_WORKER = 2   -- so the last batches still spread over the workers
local PARTIAL = ".grade-answer.json"      -- what a worker leaves when the grader itself raised
local NORMALIZED = ".grade-normalized.txt"
local MAX_SOURCE = run.MAX_SOURCE
-- The run's title, for grade-merge to write the same report.
local RUN_INFO = ".grade-run.json"
M.RUN_INFO = RUN_INFO
-- A worker's answer when it could not save a submission's result: the disk
-- is at fault, not the submission, so nothing is graded again.
local UNSAVED = "unsaved: "

M.HELP = [[
usage: glsandbox grade --reference REF.lua [--spec SPEC.lua] SUBMISSION... --out DIR
                       [--jobs N] [--format json|gradescope|prairielearn]

A SUBMISSION is a .lua file or a folder holding one (with several, the one
named like REF.lua, else lab.lua, solution.lua or main.lua). Each is graded
in its own sandboxed worker against REF.lua rendered in the same run. A
file called like that (lab.lua) is known by its folder's name. A folder
that Gradescope's "Export Submissions" made (submission_metadata.yml beside
submission_<id>/ folders) or that holds PrairieLearn's downloaded files
(<uid>_..._<file>.lua) is a whole class: one submission per student, named
by e-mail or uid, with the student's name from the metadata.

  --reference REF.lua      the lab's solution
  --spec SPEC.lua          views, tests, points and messages (see
                           examples/reflection/grading.lua); without it, four
                           views around the reference's draws (two above, one
                           grazing the floor, one below), each with a colour and
                           a stencil compare worth a point, and hints from the
                           state trace; each view is graded on a later
                           frame, the one before it drawn from the view before
                           it in the same context (one render orbiting through
                           the views), so buffers left uncleared show;
                           a reference with a mouse callback is also graded
                           after a click on each of its first four objects
                           on screen and after one beside them all
  --out DIR                DIR/<name>/results.json and its pictures, and
                           DIR/summary.csv (path in the class folder, name,
                           student, e-mail, score, status, one column per test
                           by its id, hints); <name> is the file's name without
                           .lua, or the folder's name, made file-safe. Grading
                           into a DIR graded before merges: the submissions
                           graded again replace their rows, the others stay
  --jobs N                 workers side by side (default: the CPUs, at most 64)
  --format F               results.json as json (glsandbox's own, default),
                           gradescope or prairielearn
  --timeout S              wall time per submission, all views (default 10)
  --size WxH               size of the views that don't set one (default 256)
  --max-instructions N     Lua instructions per callback (default 200000000)
  --max-memory MIB         memory cap of a submission's script (default 64)
  --max-seconds S          wall time per callback (default: half the timeout)
  --follow-links           grade a SUBMISSION that is a symbolic link, and
                           scripts and folders inside a submission that are
                           links (by default they are refused with the reason:
                           a link can point at any file on this machine, whose
                           text the results would then show the student)
  --shard K/N              grade only the K-th of N slices of the class (every
                           N-th submission from the K-th, in a fixed order), for
                           a class spread over machines: run the N shards into
                           N folders, then glsandbox grade-merge DIR... joins
                           them into one report
  --quiet                  don't print the table

Submissions always run sandboxed: grade has no --trusted.

exit status: 0 every submission graded (whatever its score; a script that
errs, crashes or hangs is graded 0 with the reason); 1 some submission could
not be graded (no script found, unreadable, or a syntax error: gradable false
for PrairieLearn), its results.json written all the same; 2 bad usage, a
reference that fails or a bad spec; 3 the grader itself broke.
]]

M.spec = {
  ["--reference"] = options.text,
  ["--spec"] = options.text,
  ["--out"] = options.text,
  ["--jobs"] = options.int(1, 64),
  ["--format"] = options.choice(formats.NAMES),
  ["--timeout"] = options.number(0.1, 86400),
  ["--size"] = options.size,
  ["--max-instructions"] = options.int(1000, 1 << 50),
  ["--max-memory"] = options.int(1, 65536),
  ["--max-seconds"] = options.number(0.001, 86400),
  ["--trusted"] = options.flag,
  ["--follow-links"] = options.flag,
  ["--quiet"] = options.flag,
  ["--shard"] = options.text,
  ["--help"] = options.flag,
}

local function cpu_count()
  local f = io.open("/proc/cpuinfo", "r")
  if not f then return 1 end
  local n = 0
  for line in f:lines() do
    if line:match("^processor%s*:") then n = n + 1 end
  end
  f:close()
  return math.max(1, math.min(n, 64))
end

local function usage_exit(fmt, ...)
  io.stderr:write("glsandbox grade: ", fmt:format(...), "\n")
  return 2
end

-- The eye, target, size and camera path of every view.
local function place_views(spec, info)
  local placed = {}
  for i, v in ipairs(spec.views) do
    local out = {}
    for k, x in pairs(v) do out[k] = x end
    if v.own then
      out.eye, out.target = nil, nil
    elseif not v.eye then
      if info.own_view then return nil, v.name end
      out.eye, out.target = views.place(v, info, v.size[1], v.size[2])
    end
    if v.path then
      out.path = {}
      for k, c in ipairs(v.path) do
        if c.eye then
          out.path[k] = {eye = c.eye, target = c.target or out.target or {0, 0, 0}}
        else
          if info.own_view then return nil, v.name end
          local eye, target = views.place(c, info, v.size[1], v.size[2])
          out.path[k] = {eye = eye, target = target}
        end
      end
    end
    placed[i] = out
  end
  for i, v in ipairs(placed) do
    if not v.path then v.path = views.path_before(placed, i) end
  end
  return placed
end

-- A result for a submission no worker graded, or whose worker died.
local function failed_result(job, reason, graded, spec, seconds)
  local res = {name = job.name, submission = job.shown, script = job.script, graded = graded, reason = reason,
               tests = {}, hints = {}, warnings = {}, output = "", score = 0, max_score = 0, passed = false,
               seconds = seconds or 0}
  local shown = graded and ("Not graded: the grader stopped your submission: " .. reason) or ("Not graded: " .. reason)
  for _, t in ipairs(spec.tests) do
    res.tests[#res.tests + 1] = {id = t.id, name = t.name, group = t.group, kind = t.kind, view = t.view,
                                 points = 0, max_points = t.points, passed = false, output = shown,
                                 visibility = t.visibility}
    res.max_score = res.max_score + t.points
  end
  return res
end

local function worker_reason(reason, timeout)
  if reason:match("^killed after the wall%-time budget") then
    return ("it ran past the %g s time limit (a hang, or an endless loop inside a GL call)"):format(timeout), "timeout"
  elseif reason:match("^crashed") then
    return "the renderer " .. reason .. " while running it", "crashed"
  end
  return reason, "crashed"
end

local function status_of(res)
  if not res.graded then return "ungradable" end
  if res.status then return res.status end
  if res.error then return "error" end
  return res.passed and "passed" or "failed"
end

-- results.json in the format asked for, and glsandbox.json (the richest
-- form, with the script's text) that the class report and grade-merge read.
local function write_result(out_dir, res, format)
  local dir = out_dir .. "/" .. res.name
  local ok, err = files.make_dirs(dir)
  if not ok then return nil, err end
  -- The student's answer first: on a full disk it is the one that matters.
  -- In glsandbox's own format the two are the same text: encoded once.
  local rich = report.encode(formats.json(res)) .. "\n"
  ok, err = report.write_file(dir .. "/results.json", format == "json" and rich or
    report.encode(formats[format](res)) .. "\n")
  if not ok then return nil, err end
  return report.write_file(dir .. "/" .. class_report.RESULT, rich)
end

local function shorten(s, n)
  s = tostring(s or ""):gsub("%s+", " ")
  if #s > n then s = s:sub(1, n - 3) .. "..." end
  return s
end

local function print_table(results, seconds, out_dir)
  local width = 4
  for _, r in ipairs(results) do width = math.max(width, #r.name) end
  width = math.min(width, 40)
  local row = "%-" .. width .. "s  %9s  %-10s  %s\n"
  io.write(row:format("name", "score", "status", "note"))
  for _, r in ipairs(results) do
    local note = r.reason or (r.hints and r.hints[1] and r.hints[1].message) or ""
    io.write(row:format(shorten(r.name, width), ("%g/%g"):format(r.score, r.max_score), r.status, shorten(note, 70)))
  end
  io.write(("%d submission%s graded in %.2f s (%.3f s each); %s/summary.csv\n"):format(#results,
    #results == 1 and "" or "s", seconds, #results > 0 and seconds / #results or 0, out_dir))
end

function M.main(args)
  local started = gs.clock()
  local opts, subs = options.parse(args, M.spec, "grade")
  if opts.help then io.write(M.HELP) return 0 end
  if opts.trusted then
    options.usage_error("grade: --trusted is refused: submissions are student code and always run sandboxed")
  end
  if not opts.reference then options.usage_error("grade: give the lab's solution with --reference REF.lua") end
  if not opts.out then options.usage_error("grade: give the output folder with --out DIR") end
  if #subs == 0 then options.usage_error("grade: give at least one SUBMISSION (a .lua file or a folder)") end
  local shard_k, shard_n = 1, 1
  if opts.shard then
    local k, n = opts.shard:match("^(%d+)/(%d+)$")
    k, n = tonumber(k), tonumber(n)
    if not k or n < 1 or k < 1 or k > n then
      options.usage_error("grade: --shard takes K/N with 1 <= K <= N, such as 2/4, not '" .. opts.shard .. "'")
    end
    shard_k, shard_n = k, n
  end
  local format = opts.format or "json"
  local timeout = opts.timeout or M.DEFAULT_TIMEOUT
  local jobs = opts.jobs or cpu_count()

  local ok, err = files.make_dirs(opts.out)
  if not ok then return usage_exit("--out: %s", err) end
  local out_dir = files.real_dir(opts.out)
  if not out_dir then return usage_exit("--out: cannot enter %s", opts.out) end

  local spec
  if opts.spec then
    local loaded, value = pcall(specs.load, opts.spec)
    if not loaded then
      if specs.is_spec_error(value) then return usage_exit("%s", value.message) end
      error(value, 0)
    end
    spec = value
  end

  -- The reference renders under the students' sandbox and budgets, so both
  -- run alike; every render keeps its GL context for the next.
  local render = {reuse_context = true, max_instructions = opts.max_instructions,
                  max_memory = opts.max_memory or M.DEFAULT_MAX_MEMORY,
                  max_seconds = opts.max_seconds or math.min(timeout / 2, 10)}
  local size = opts.size or {specs.DEFAULT_SIZE, specs.DEFAULT_SIZE}
  local probe_opts = {}
  for k, v in pairs(render) do probe_opts[k] = v end
  probe_opts.size = size
  local info, rerr = views.measure(opts.reference, probe_opts)
  if not info then
    report.script_error(rerr)
    return usage_exit("the reference %s fails, so nothing can be graded against it", opts.reference)
  end
  local default = not spec
  if default then spec = specs.default(info.stencil_bits > 0, info.own_view) end
  local function sized(sp)
    if opts.size then
      for _, v in ipairs(sp.views) do
        if not v.size_set then
          if v.clicks then v.clicks = specs.scale_clicks(v.clicks, v.size, opts.size) end
          v.size = opts.size
        end
      end
    end
    return sp
  end
  spec = sized(spec)
  -- Frames are read back without depth unless a test compares it.
  render.read_depth = false
  for _, t in ipairs(spec.tests) do
    if t.kind == "depth" then render.read_depth = true end
  end
  local placed, unplaced = place_views(spec, info)
  -- Without a spec, a reference that picks with the mouse is clicked too:
  -- on its draws, from the first view, and once beside them all.
  if default and placed and info.mouse_callback then
    local first = placed[1]
    local o = run.view_options(render, first, spec)
    o.trace, o.frames, o.path, o.read_depth = true, 1, nil, true  -- the clicks are placed by depth
    local frame = gs.render(opts.reference, o)
    if frame then
      local points, nothing = views.click_points(frame, frame:trace())
      if #points > 0 then
        spec = sized(specs.default(info.stencil_bits > 0, info.own_view, {from = first, size = first.size,
          points = points, nothing = nothing}))
        placed, unplaced = place_views(spec, info)
      end
    end
  end
  if not placed then
    report.warnings(info.warnings)
    return usage_exit("%s: the view '%s' is placed by elevation and azimuth around the scene, which moves the "
                      .. "host's camera, and the reference has none; give the view an eye, or add camera{} to the "
                      .. "reference", opts.spec, unplaced)
  end
  local view_by_name = {}
  for _, v in ipairs(placed) do view_by_name[v.name] = v end

  local ref_frames, ref_trace = {}, nil
  local ref_lines = T.split_lines((function()
    local f = io.open(opts.reference, "rb")
    if not f then return "" end
    local text = f:read("a")
    f:close()
    return text
  end)())
  -- The reference renders its views as each submission will.
  local frames_of, ref_views, _, _, ref_err, failed_view = run.render_views(opts.reference, placed, render, spec,
    ref_lines, info)
  if ref_err then
    report.script_error(ref_err)
    return usage_exit("the reference %s fails %s", opts.reference,
      failed_view and ("from the view '" .. failed_view .. "'") or "while rendering its views")
  end
  ref_frames = frames_of
  ref_trace = ref_views[spec.trace_view].trace
  views.check_camera(info, ref_frames[spec.trace_view]:trace(), opts.reference)
  ref_trace.views = ref_views
  for _, t in ipairs(spec.tests) do
    if t.within and ref_frames[t.view].stencil_bits == 0 then
      return usage_exit("%s: the test '%s' compares within = '%s', the reference's stencil marks, but the reference " ..
        "has no stencil buffer (GLUT_STENCIL)", opts.spec, t.name, t.within)
    end
  end
  -- The reference's renders of one step's draws on their own, for the
  -- tests that ask for them.
  local ref_isolated = {}
  for _, t in ipairs(spec.tests) do
    if t.draws then
      local key = run.isolated_key(t)
      if not ref_isolated[key] then
        local frame, e = run.render_isolated(opts.reference, view_by_name[t.view], t, ref_trace, render)
        if not frame then
          report.script_error(e)
          return usage_exit("the reference %s fails rendering the draws of the test '%s'", opts.reference, t.name)
        end
        ref_isolated[key] = frame
      end
    end
  end
  report.warnings(info.warnings)

  local rctx = {words = spec.words, plane = info}
  local hint_rules = spec.hints
  if hint_rules == "default" then hint_rules = hints.for_reference(ref_trace, rctx) end
  for _, t in ipairs(spec.tests) do
    if t.kind == "rule" then
      local ran, passed = pcall(t.rule.check, ref_trace, ref_trace, rctx)
      if not ran then
        return usage_exit("%s: the rule of the test '%s' raised on the reference: %s", opts.spec, t.name, tostring(passed))
      elseif not passed then
        io.stderr:write(("glsandbox grade: warning: the reference itself fails the rule of the test '%s'\n"):format(t.name))
      end
    end
  end

  -- The submissions (class exports read into one per student) and their
  -- names: a student's e-mail or uid where the platform gives one, else the
  -- file's or folder's name; files all called lab.lua are told apart by
  -- their folders.
  local expanded
  local expand_ok, expand_err = pcall(function()
    expanded = class.expand(subs, function(uid)
      local dir = out_dir .. "/.class/" .. files.sanitize(uid)
      local made, merr = files.make_dirs(dir)
      if not made then return nil, merr end
      return dir
    end)
  end)
  if not expand_ok then
    if type(expand_err) == "table" and expand_err.class_error then return usage_exit("%s", expand_err.class_error) end
    error(expand_err, 0)
  end
  -- A script with a generic name (lab.lua) is known by its folder, which
  -- is then the submission's place in the class folder too.
  local origins = {}
  for i, e in ipairs(expanded) do
    if not e.raw_name and lfs.attributes(e.path, "mode") == "file" and
       files.generic(files.basename(e.path):gsub("%.lua$", ""), opts.reference) then
      local folder = files.real_dir(files.dirname(e.path))
      if folder and folder ~= "/" then
        e.origin, e.raw_name = folder, files.basename(folder)
      end
    end
    origins[i] = e.origin
  end
  local root = class.class_root(origins, files.absolute)
  local used, queue, results, jobs_by_index = {}, {}, {}, {}
  local resolved = {}
  for i, e in ipairs(expanded) do
    local job = files.resolve(e.path, opts.reference, opts.follow_links)
    if e.raw_name then job.raw_name = e.raw_name end
    job.student, job.email = e.student, e.email
    job.rel = class.relative(e.origin, root, files.absolute)
    if job.dir and lfs.attributes(e.origin, "mode") == "directory" then job.rel = job.rel .. "/" .. job.shown end
    resolved[i] = job
  end
  -- Names are given over the whole class, so every shard names a
  -- submission alike; then the shard keeps its slice.
  for i, job in ipairs(resolved) do
    job.order = i
    job.name = files.unique(files.sanitize(job.raw_name), used)
  end
  if shard_n > 1 then
    local slice = {}
    for i, job in ipairs(resolved) do
      if (i - 1) % shard_n == shard_k - 1 then slice[#slice + 1] = job end
    end
    resolved = slice
  end
  for i, job in ipairs(resolved) do
    job.index = i
    jobs_by_index[i] = job
    local dir = out_dir .. "/" .. job.name
    local made, merr = files.make_dirs(dir)
    if not made then return usage_exit("--out: %s", merr) end
    files.clear_results(dir)
    if job.error then
      results[i] = failed_result(job, job.error, false, spec)
    else
      queue[#queue + 1] = job
    end
  end

  local ctx = {spec = spec, views = placed, view_by_name = view_by_name, plane = info,
               reference = {frames = ref_frames, trace = ref_trace, isolated = ref_isolated}, hint_rules = hint_rules,
               render = render, format = format, out_dir = out_dir}

  -- The submissions the grader itself failed on, by index.
  local broken = {}
  -- A result as its files keep it: the grade and what the class knows of
  -- the submission.
  local function complete(job, res)
    res.status = status_of(res)
    res.path, res.student, res.email, res.order = job.rel, job.student, job.email, job.order
    if job.dir and job.script then
      local text = report.read_file(job.dir .. "/" .. job.script)
      if text and #text <= MAX_SOURCE then res.source = utf8_text.repair(text) end
    end
  end
  -- The normalised text is for this run's class page, not the files: a
  -- worker leaves it beside them.
  local function normalized_path(job) return out_dir .. "/" .. job.name .. "/" .. NORMALIZED end
  local function save(job, res)
    local normalized = res.normalized
    res.normalized = nil
    local written, werr = write_result(out_dir, res, format)
    res.normalized = normalized
    return written, werr
  end
  -- saved: the worker completed the result and wrote its files already.
  local function finish(job, res, saved)
    job = jobs_by_index[job.index] or job
    if not saved then complete(job, res) end
    if (res.rule_errors or 0) > 0 then broken[job.index] = true end
    for _, e in ipairs(res.grader_errors or {}) do
      io.stderr:write(("glsandbox grade: %s: %s\n"):format(res.name, e))
    end
    if not saved then
      local written, werr = save(job, res)
      if not written then
        io.stderr:write("glsandbox grade: ", werr, "\n")
        broken[job.index] = true
      end
    end
    results[job.index] = res
  end
  for i, res in pairs(results) do finish(jobs_by_index[i], res) end

  -- A worker grades a batch of submissions, leaving each one's answer in
  -- its folder as soon as it has it. Whatever a dead worker (crash, hang)
  -- did not finish is graded again alone, so the submission at fault gets
  -- score 0 with the reason and the others their true grade.
  local function partial_path(job) return out_dir .. "/" .. job.name .. "/" .. PARTIAL end
  -- A worker's answer for job: its result (read back from the files it
  -- wrote, saved = true), a failed result when the grader itself raised,
  -- or nil when it left none.
  local function take_partial(job)
    local failure = report.read_file(partial_path(job))
    local text = not failure and report.read_file(out_dir .. "/" .. job.name .. "/" .. class_report.RESULT)
    if not failure and not text then return nil end
    os.remove(partial_path(job))
    local res = text and json.decode(text)
    if type(res) ~= "table" then
      local answer = failure and json.decode(failure)
      local why = type(answer) == "table" and answer.internal_error or "its answer was not JSON"
      io.stderr:write(("glsandbox grade: internal error grading %s: %s\n"):format(job.shown, why))
      broken[job.index] = true
      return failed_result(job, "the grader failed on this submission; the instructor has been told", true, spec)
    end
    res.normalized = report.read_file(normalized_path(job))
    os.remove(normalized_path(job))
    return res, true
  end
  local function grade_batches(batches, alone)
    local retry, taken, handled = {}, {}, {}
    gs.parallel(#batches, math.min(jobs, math.max(#batches, 1)), function(b)
      for _, job in ipairs(batches[b]) do
        local done, res = xpcall(run.grade, debug.traceback, job, ctx)
        local written, werr
        if done then
          -- The worker writes the result's files itself, side by side with
          -- the other workers, and the parent reads them back.
          complete(job, res)
          written, werr = save(job, res)
          if written and res.normalized then written, werr = report.write_file(normalized_path(job), res.normalized) end
        else
          written, werr = report.write_file(partial_path(job), report.encode({internal_error = tostring(res)}))
        end
        if not written then return UNSAVED .. werr end
        gs.parallel_progress()
        collectgarbage()
      end
      return "done"
    end, {timeout = timeout, on_progress = function(b, beats)
      -- Each beat is one more submission of batch b answered: its result
      -- is written out now, while the worker grades the next.
      for k = (taken[b] or 0) + 1, math.min(beats, #batches[b]) do
        local job = batches[b][k]
        local res, saved = take_partial(job)
        if res then
          finish(job, res, saved)
          handled[job] = true
        end
      end
      taken[b] = math.max(taken[b] or 0, math.min(beats, #batches[b]))
    end, on_done = function(b, answer)
      local unsaved = answer.ok and answer.value:sub(1, #UNSAVED) == UNSAVED and answer.value:sub(#UNSAVED + 1)
      if unsaved then io.stderr:write("glsandbox grade: ", unsaved, "\n") end
      for _, job in ipairs(batches[b]) do
        local res, saved
        if not handled[job] then res, saved = take_partial(job) end
        if handled[job] then
          -- answered as it went
        elseif res then
          finish(job, res, saved)
        elseif unsaved then
          broken[job.index] = true
          finish(job, failed_result(job, "the grader failed on this submission; the instructor has been told", true,
            spec))
        elseif not alone then
          retry[#retry + 1] = {job}
        else
          local reason, status = worker_reason(answer.ok and "the worker ended without an answer" or answer.reason,
            timeout)
          res = failed_result(job, reason, true, spec, status == "timeout" and timeout or 0)
          res.status = status
          finish(job, res)
        end
      end
    end})
    return retry
  end
  local size_of_batch = math.max(1, math.min(MAX_BATCH, math.ceil(#queue / (jobs * BATCHES_PER_WORKER))))
  local batches = {}
  for i, job in ipairs(queue) do
    if (i - 1) % size_of_batch == 0 then batches[#batches + 1] = {} end
    table.insert(batches[#batches], job)
  end
  local retry = grade_batches(batches, size_of_batch == 1)
  if #retry > 0 then grade_batches(retry, true) end

  local ungradable = 0
  local rows = {}
  for i = 1, #resolved do
    rows[i] = results[i]
    if not results[i].graded then ungradable = ungradable + 1 end
  end
  local csv_text, kept, replaced = formats.summary(rows, spec, report.read_file(out_dir .. "/summary.csv"))
  local written, werr = report.write_file(out_dir .. "/summary.csv", utf8_text.repair(csv_text))
  if not written then
    io.stderr:write("glsandbox grade: ", werr, "\n")
    return 3
  end
  report.write_json(out_dir .. "/" .. RUN_INFO, {title = spec.title or "Class report"})
  -- The class report is the instructor's: a failure to write it is told
  -- and counted, after the students' results.
  local graded = {}
  for _, res in pairs(results) do graded[res.name] = res end
  local reported, rerr = class_report.write(out_dir, spec.title, graded)
  if not reported then io.stderr:write("glsandbox grade: ", rerr, "\n") end
  if kept + replaced > 0 then
    io.write(("merged into the earlier %s/summary.csv: %d regraded (their rows replaced), %d new, %d kept as they " ..
      "were\n"):format(out_dir, replaced, #rows - replaced, kept))
  end
  if not opts.quiet then print_table(results, gs.clock() - started, out_dir) end
  local failures = 0
  for _ in pairs(broken) do failures = failures + 1 end
  if not reported and failures == 0 then return 3 end
  if failures > 0 then
    io.stderr:write(("glsandbox grade: the grader failed on %d submission%s (see above); their results may be wrong\n")
      :format(failures, failures == 1 and "" or "s"))
    return 3
  end
  return ungradable > 0 and 1 or 0
end

return M
