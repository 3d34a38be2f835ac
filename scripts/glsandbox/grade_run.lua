-- Grading one submission: runs in a forked worker (see grade.lua), so what
-- the student's script does, a crash inside Mesa included, ends here.
--
-- Every view is rendered in one kept GL context (reset to GL's defaults
-- between renders), compared with the reference rendered before the fork,
-- and the trace of one view is judged by the spec's rules. A failing
-- compare leaves a triptych PNG beside results.json. The answer is the
-- richest form of the result (the json format); grade_formats.lua turns it
-- into Gradescope's or PrairieLearn's.

local gs = require "glsandbox"
local lfs = require "lfs"
local T = require "glsandbox.grade_trace"
local grade_hints = require "glsandbox.grade_hints"
local lexer = require "glsandbox.grade_lexer"
local utf8_text = require "glsandbox.utf8_text"

local M = {}

-- The script's text kept for the report's identical-submission groups.
M.MAX_SOURCE = 256 * 1024

local RED = {255, 0, 0}
local WITHIN = {marked = "nonzero", unmarked = "zero"}

local function copy(t)
  local out = {}
  for k, v in pairs(t) do out[k] = v end
  return out
end

local read_file = require("glsandbox.report").read_file

-- A rule's message as a sentence: capital first, full stop last.
local function sentence(text)
  -- "glColorMask is ..." keeps its case: only a plain lower-case word is capitalised.
  text = tostring(text):gsub("^(%l)(%l*[%s,])", function(a, b) return a:upper() .. b end)
  if not text:match("[.!?]$") then text = text .. "." end
  return text
end

local function percent(x)
  return ("%.2f %%"):format(100 * x)
end

local function box_words(box)
  if not box then return "" end
  return (" They lie in x %d..%d, y %d..%d (y = 0 is the bottom row)."):format(box[1], box[3], box[2], box[4])
end

local function in_any(rects, x, y)
  for _, r in ipairs(rects) do
    if x >= r[1] and x <= r[3] and y >= r[2] and y <= r[4] then return true end
  end
  return false
end

-- Area of the frame a test compares: its region less its ignored rectangles.
local function compared_area(test, w, h)
  local r = test.region or {0, 0, w - 1, h - 1}
  local x0, y0, x1, y1 = math.max(r[1], 0), math.max(r[2], 0), math.min(r[3], w - 1), math.min(r[4], h - 1)
  if x1 < x0 or y1 < y0 then return 0 end
  if not test.ignore then return (x1 - x0 + 1) * (y1 - y0 + 1) end
  local n = 0
  for y = y0, y1 do
    for x = x0, x1 do
      if not in_any(test.ignore, x, y) then n = n + 1 end
    end
  end
  return n
end

-- The ignored rectangles out of a gs.compare result: its counts and box
-- come back from the diff's red pixels outside them.
local function apply_ignore(test, cmp, w, h)
  if not test.ignore then return cmp end
  local n, box = cmp.diff:count{where = function(r, g, b, _, x, y)
    return r == RED[1] and g == RED[2] and b == RED[3] and not in_any(test.ignore, x, y)
  end, region = test.region}
  local compared = compared_area(test, w, h)
  cmp.mismatched, cmp.box, cmp.compared = n, box, compared
  cmp.fraction = compared > 0 and n / compared or 0
  cmp.passed = cmp.fraction <= (test.allowed or 0.001)
  return cmp
end

-- Depth compared in Lua (opt-in, so its cost is paid only where asked):
-- a pixel passes when some pixel within the slack of it in the other frame
-- is within the tolerance, both ways.
local function compare_depth(a, b, test)
  local tol, slack = test.tolerance or 1e-3, test.slack or 1
  local w, h = a.width, a.height
  local r = test.region or {0, 0, w - 1, h - 1}
  local function close(p, q, x, y)
    local v = p:depth(x, y)
    for dy = -slack, slack do
      for dx = -slack, slack do
        local nx, ny = x + dx, y + dy
        if nx >= 0 and ny >= 0 and nx < w and ny < h and math.abs(q:depth(nx, ny) - v) <= tol then return true end
      end
    end
    return false
  end
  local n, compared, box = 0, 0, nil
  for y = math.max(r[2], 0), math.min(r[4], h - 1) do
    for x = math.max(r[1], 0), math.min(r[3], w - 1) do
      if not (test.ignore and in_any(test.ignore, x, y)) then
        compared = compared + 1
        if not (close(a, b, x, y) and close(b, a, x, y)) then
          n = n + 1
          if not box then box = {x, y, x, y} end
          box = {math.min(box[1], x), math.min(box[2], y), math.max(box[3], x), math.max(box[4], y)}
        end
      end
    end
  end
  local fraction = compared > 0 and n / compared or 0
  return {mismatched = n, compared = compared, fraction = fraction, box = box, slack_saved = 0,
          passed = fraction <= (test.allowed or 0.001)}
end

local WHAT = {
  color = "differ from the reference's colour by more than %d levels",
  stencil = "differ from the reference's stencil buffer (marked against unmarked)",
  depth = "differ from the reference's depth by more than the tolerance",
}

-- Only a failing test shows a picture, so only its compare paints a diff;
-- ignored rectangles are recounted from the diff, so theirs always does.
local function diff_when(test)
  return test.ignore and "always" or "failed"
end

local function image_test(test, view, mine, ref, ctx, out_dir, mask)
  local r = {passed = false}
  local w, h = ref.width, ref.height
  local cmp
  if test.kind == "stencil" then
    if mine.stencil_bits == 0 then
      r.output = "Your scene has no stencil buffer: add GLUT_STENCIL to its glutInitDisplayMode."
      return r
    end
    cmp = gs.compare(mine, ref, {buffer = "stencil", stencil = "mask", slack = test.slack, allowed = test.allowed,
                                 region = test.region, within = mask, within_stencil = mask and WITHIN[test.within],
                                 diff = diff_when(test)})
    cmp = apply_ignore(test, cmp, w, h)
  elseif test.kind == "depth" then
    if mine.depth_bits == 0 then
      r.output = "Your scene has no depth buffer: add GLUT_DEPTH to its glutInitDisplayMode."
      return r
    end
    cmp = compare_depth(mine, ref, test)
  else
    cmp = gs.compare(mine, ref, {threshold = test.threshold, slack = test.slack, allowed = test.allowed,
                                 region = test.region, within = mask, within_stencil = mask and WITHIN[test.within],
                                 diff = diff_when(test)})
    cmp = apply_ignore(test, cmp, w, h)
  end
  r.passed = cmp.passed
  r.mismatched, r.compared, r.fraction, r.box = cmp.mismatched, cmp.compared, cmp.fraction, cmp.box
  r.slack_saved, r.max_diff = cmp.slack_saved, cmp.max_diff
  if r.passed then
    r.output = ("Matches the reference %s."):format(view.label)
    return r
  end
  local lines = {}
  lines[#lines + 1] = ("%s: %d of %d pixels (%s) %s; at most %s may.%s"):format(
    (view.label:gsub("^%l", string.upper)), cmp.mismatched, cmp.compared, percent(cmp.fraction),
    WHAT[test.kind]:format(test.threshold or 3), percent(test.allowed or 0.001), box_words(cmp.box))
  if (cmp.slack_saved or 0) > 0 then
    lines[#lines] = lines[#lines] .. (" %d more match only within %d px."):format(cmp.slack_saved, test.slack or 1)
  end
  if test.message then lines[#lines + 1] = test.message end
  if test.draws then lines[#lines + 1] = M.isolated_words(test) end
  if cmp.diff then
    local ok, err = pcall(function()
      local pic = gs.triptych(mine, ref, cmp.diff)
      pic:save(out_dir .. "/" .. test.id .. ".png")
    end)
    if ok then
      r.image = test.id .. ".png"
      -- Gradescope and PrairieLearn show the picture itself (image_data).
      if ctx.format == "json" then
        lines[#lines + 1] = ("Picture: %s (yours, the reference, the difference: red differs, yellow " ..
          "matches only within the slack)."):format(r.image)
      end
    else
      lines[#lines + 1] = "(The picture could not be written: " .. tostring(err) .. ")"
    end
  elseif test.kind == "depth" then
    local ok, err = pcall(function()
      mine:save(out_dir .. "/" .. test.id .. "-yours.png", "depth")
      ref:save(out_dir .. "/" .. test.id .. "-reference.png", "depth")
    end)
    if not ok then lines[#lines + 1] = "(The depth pictures could not be written: " .. tostring(err) .. ")" end
  end
  r.output = table.concat(lines, "\n\n")
  return r
end

-- {====== a view's render, and what rules may read of it

-- gs.render's options for a view: its size, camera, frames and clicks.
-- The trace view is traced, and so is every view with clicks: a rule
-- judges a pick by what the frame after it drew.
function M.view_options(render, view, spec)
  local o = copy(render)
  o.size, o.eye, o.target, o.time, o.frames, o.path = view.size, view.eye, view.target, view.time, view.frames,
    view.path
  o.clicks = view.clicks
  o.trace = view.name == spec.trace_view or view.clicks ~= nil
  return o
end

-- What rules read of a view (trace.views[name]): its clicks and size, the
-- hit records of each glRenderMode that left GL_SELECT (extras.selections),
-- and its wrapped trace when it was traced (lines: the script's text lines).
function M.view_record(view, frame, extras, lines)
  local rec = {name = view.name, clicks = view.clicks, size = view.size,
               selections = extras and extras.selections or {}}
  if lines then
    rec.trace = T.wrap(frame:trace(), view, lines)
    rec.trace.selections = rec.selections
  end
  return rec
end

-- {====== every view of a submission

local function same_camera(c, eye, target)
  if not (c and c.eye) then return false end
  local t = c.target or {0, 0, 0}
  for k = 1, 3 do
    if c.eye[k] ~= eye[k] or t[k] ~= (target or {0, 0, 0})[k] then return false end
  end
  return true
end

-- Each view is graded on its second frame, the first drawn from the view
-- before it in the list. When every view is just that (host camera, same
-- size and time, no clicks), one render can orbit through them all in the
-- list's order, each view's frame coming right after the one before it, as
-- a student orbiting in the window makes them: one script start and n + 1
-- frames instead of n starts and 2n frames, for about half a submission's
-- grading time. A buffer the script never clears then holds what every
-- earlier view of the orbit left, whichever view is traced. Returns the
-- traced view's place in the list, or nil for one render a view.
function M.orbit_traced(views, spec, info)
  local n = #views
  -- gs.render's camera path holds the n views' cameras but the last's.
  if n < 2 or n > gs.RENDER_MAX_PATH or (info and info.mouse_callback) then return nil end
  local first, traced = views[1], nil
  for i, v in ipairs(views) do
    if v.own or v.clicks or not v.eye or (v.frames or 1) ~= 2 or not v.path or #v.path ~= 1 then return nil end
    if v.size[1] ~= first.size[1] or v.size[2] ~= first.size[2] or v.time ~= first.time then return nil end
    local before = views[(i - 2) % n + 1]
    if not same_camera(v.path[1], before.eye, before.target) then return nil end
    if v.name == spec.trace_view then traced = i end
  end
  return traced
end

-- Renders every view: returns the frames and the views' records by name,
-- the warnings in order (each once), the output, the error that stopped
-- the renders if one did, and then the name of the view it stopped at
-- (nil when the views were rendered as one orbit).
function M.render_views(script, views, render, spec, lines, info)
  local frames, records, warnings, seen = {}, {}, {}, {}
  local function take(extras)
    for _, w in ipairs(extras and extras.warnings or {}) do
      if not seen[w] then
        seen[w] = true
        warnings[#warnings + 1] = w
      end
    end
  end
  local traced = M.orbit_traced(views, spec, info)
  if traced then
    local n, last = #views, views[#views]
    local o = M.view_options(render, last, spec)
    o.frames, o.path = n + 1, {views[1].path[1]}
    for k = 1, n - 1 do o.path[k + 1] = {eye = views[k].eye, target = views[k].target or {0, 0, 0}} end
    -- The frames of the views before the last; the first (the view the
    -- orbit comes from) and the last (the render's own) are not read back.
    -- Frame k is views[k]'s, and the traced view's frame carries the trace.
    local got = {}
    o.handed = {1, n - 1}
    o.trace = true   -- the traced view is one of the orbit's
    if traced < n then o.traced = traced end
    o.on_frame = function(frame, index) got[views[index].name] = frame end
    local f, e, extras = gs.render(script, o)
    take(extras)
    if not f then return frames, records, warnings, extras and extras.output or "", e end
    got[last.name] = f
    local untraced = {selections = {}}
    for i, v in ipairs(views) do
      frames[v.name] = got[v.name]
      local is_traced = i == traced
      records[v.name] = M.view_record(v, got[v.name], is_traced and extras or untraced, is_traced and lines)
    end
    return frames, records, warnings, extras and extras.output or ""
  end
  local output = ""
  for i, view in ipairs(views) do
    local o = M.view_options(render, view, spec)
    local f, e, extras = gs.render(script, o)
    take(extras)
    if i == 1 and extras then output = extras.output or "" end
    if not f then return frames, records, warnings, output, e, view.name end
    frames[view.name] = f
    records[view.name] = M.view_record(view, f, extras, o.trace and lines)
  end
  return frames, records, warnings, output
end

-- }======

-- {====== one step's draws on their own (a test's `draws`)

-- Tests that render the same draws of the same view with the same state
-- share the render.
function M.isolated_key(test)
  local force = {}
  for k, v in pairs(test.force or {}) do force[#force + 1] = k .. "=" .. tostring(v) end
  table.sort(force)
  local roles = {table.unpack(test.draws)}
  table.sort(roles)
  return test.view .. "|" .. table.concat(roles, ",") .. "|" .. table.concat(force, ",")
end

-- The frame of `script` from `view` with only the draws of the test's
-- roles in `trace` (the script's own), each with the test's forced state,
-- through the view's frames and camera path like every other render.
function M.render_isolated(script, view, test, trace, render)
  local o = copy(render)
  o.size, o.eye, o.target, o.time, o.frames, o.path = view.size, view.eye, view.target, view.time, view.frames,
    view.path
  o.clicks = view.clicks
  o.only = trace:role_indices(test.draws)
  o.force = test.force
  return gs.render(script, o)
end

local ROLE_WORDS = {mirrored = "mirrored draws", stencil_pass = "stencil pass", after_reflection =
  "draws after the last mirrored one", blended = "blended draws"}

function M.isolated_words(test)
  local parts = {}
  for i, r in ipairs(test.draws) do parts[i] = ROLE_WORDS[r] or r end
  local forced = {}
  for k, v in pairs(test.force or {}) do forced[#forced + 1] = k .. (v and " on" or " off") end
  table.sort(forced)
  local text = "This test draws only your " .. table.concat(parts, " and ")
  if #forced > 0 then text = text .. ", with " .. table.concat(forced, ", ") end
  return text .. ", so that a mistake elsewhere in the lab does not count here."
end

-- }======

-- {====== what only the instructor can act on

-- The grader's flags are the instructor's, not the student's: "raise it
-- with --max-seconds" becomes advice the student can follow, and the flag
-- goes into the instructor's note.
local FLAG_CLAUSES = {
  {"[;,]?%s*raise it with (%-%-max%-[%a-]+)", ""},
  {"[;,]?%s*or raise the budget with (%-%-max%-[%a-]+)", ""},
  {"[;,]?%s*or raise (%-%-max%-[%a-]+)", ""},
  {"Raise the budget with (%-%-max%-[%a-]+), or make", "Make"},
}

function M.for_student(message)
  local text, flags = tostring(message or ""), {}
  for _, c in ipairs(FLAG_CLAUSES) do
    text = text:gsub(c[1], function(flag)
      flags[#flags + 1] = flag
      return c[2]
    end)
  end
  if #flags == 0 then return text, nil end
  if text:match("budget exceeded") and not text:match("endless loop") then
    text = text .. " (look for a loop that never ends, or work that grows every frame)"
  end
  return text, ("the student's script hit a budget; if the lab needs more, raise it with %s"):format(
    table.concat(flags, " or "))
end

-- }======

local function hint_block(hints)
  if #hints == 0 then return nil end
  local out = {"What your code does:"}
  for _, h in ipairs(hints) do out[#out + 1] = "- " .. h.message end
  return table.concat(out, "\n")
end

-- true | false, message | nil, error. A missing requirement fails a graded
-- rule and silences a hint (quiet = true).
local function run_rule(rule, s, r, rctx, quiet)
  if rule.requires then
    local ok, met, why = pcall(rule.requires, s, r, rctx)
    if not ok then return nil, tostring(met) end
    if not met then
      if quiet then return true end
      return false, why, true
    end
  end
  local ok, passed, message = pcall(rule.check, s, r, rctx)
  if not ok then return nil, tostring(passed) end
  return passed and true or false, message
end

local function data_uri(path)
  local bytes = read_file(path)
  if not bytes then return nil end
  return "data:image/png;base64," .. (require("mime").b64(bytes) or "")
end

-- Grades job = {name, dir (absolute), script (file name in dir), shown
-- (the path the student knows)}; ctx is what grade.lua prepared before the
-- fork. Returns the result table.
function M.grade(job, ctx)
  local started = gs.clock()
  local res = {name = job.name, submission = job.shown, script = job.script, graded = true,
               tests = {}, hints = {}, warnings = {}, output = "", grader_errors = {}, instructor_notes = {}}
  local out_dir = ctx.out_dir .. "/" .. job.name
  local moved, why = lfs.chdir(job.dir)
  if not moved then
    res.graded, res.reason = false, ("cannot enter %s: %s"):format(job.shown, why)
  end
  local text = read_file(job.script)
  local lines = T.split_lines(text)
  -- The class page's groups of submissions identical once normalised: the
  -- lexing is done here, in the workers side by side, not in the parent.
  if text and #text <= M.MAX_SOURCE then res.normalized = lexer.normalize(utf8_text.repair(text)) or false end
  local frames, recorded, warnings, output, err = M.render_views(job.script, moved and ctx.views or {}, ctx.render,
    ctx.spec, lines, ctx.plane)
  for _, w in ipairs(warnings) do res.warnings[#res.warnings + 1] = (M.for_student(w)) end
  res.output = output
  if err then
    -- What the student reads leaves out what only the instructor can act
    -- on (the grader's flags); that goes to instructor_notes.
    local message, note = M.for_student(err.message)
    res.error = {message = message, kind = err.kind, source = err.source, line = err.line,
                 traceback = err.traceback and (M.for_student(err.traceback))}
    res.reason = message
    res.instructor_reason = err.message
    if note then res.instructor_notes[#res.instructor_notes + 1] = note end
    if err.kind == "syntax" or err.kind == "file" then res.graded = false end
  end
  local s
  if not res.reason then
    s = recorded[ctx.spec.trace_view].trace
    s.views = recorded
  end
  local rctx = {words = ctx.spec.words, plane = ctx.plane}
  -- Hints first: failing image tests carry them.
  local as_tests = {}
  for _, t in ipairs(ctx.spec.tests) do
    if t.kind == "rule" then as_tests[t.rule] = true end
  end
  if s then
    for _, rule in ipairs(ctx.hint_rules) do
      if not as_tests[rule] then
        local passed, message = run_rule(rule, s, ctx.reference.trace, rctx, true)
        if passed == nil then
          res.rule_errors = (res.rule_errors or 0) + 1
          res.grader_errors[#res.grader_errors + 1] = ("the hint rule %s raised: %s"):format(tostring(rule.id), message)
        elseif not passed then
          res.hints[#res.hints + 1] = {id = rule.id, message = sentence(message or rule.id)}
        end
      end
    end
  end
  for _, h in ipairs(grade_hints.from_warnings(res.warnings)) do
    res.hints[#res.hints + 1] = {id = h.id, message = sentence(h.message)}
  end
  local score, max_score = 0, 0
  local rule_failures = {}
  for _, t in ipairs(ctx.spec.tests) do
    if t.kind == "rule" and s then
      local passed, message, unmet = run_rule(t.rule, s, ctx.reference.trace, rctx)
      if passed == nil then
        res.rule_errors = (res.rule_errors or 0) + 1
        res.grader_errors[#res.grader_errors + 1] = ("the rule of the test '%s' raised: %s"):format(t.name, message)
        -- The spec's error is the instructor's: the student is told only that it failed.
        rule_failures[t] = {passed = false, output = "This check could not run on your submission, and it is the " ..
          "grader's fault, not yours: your instructor has been told."}
        res.instructor_notes[#res.instructor_notes + 1] = ("the rule of the test '%s' raised: %s"):format(t.name,
          message)
      else
        rule_failures[t] = {passed = passed, message = message and sentence(message)}
        -- An unmet requirement is named by the rule that checks it.
        if not passed and not unmet then
          res.hints[#res.hints + 1] = {id = t.rule.id, message = sentence(message or t.message or t.name)}
        end
      end
    end
  end
  local hints_md = hint_block(res.hints)
  local isolated = {}
  for _, t in ipairs(ctx.spec.tests) do
    local r
    if res.reason then
      r = {passed = false, output = (res.graded and "Not graded: your script stopped with an error:\n\n    "
        or "Not graded: ") .. res.reason}
    elseif t.kind == "rule" then
      r = rule_failures[t]
      if r.output == nil then
        r.output = r.passed and "Passed." or table.concat({r.message or t.message or "This check failed.",
          r.message and t.message or nil}, "\n\n")
      end
    elseif t.draws then
      local key = M.isolated_key(t)
      local view = ctx.view_by_name[t.view]
      if isolated[key] == nil then
        local f, e = M.render_isolated(job.script, view, t, s, ctx.render)
        isolated[key] = f or e
      end
      local mine = isolated[key]
      if type(mine) ~= "userdata" then
        r = {passed = false, output = "Not graded: this test's render of your draws stopped with an error:\n\n    " ..
          tostring(mine.message)}
      else
        r = image_test(t, view, mine, ctx.reference.isolated[key], ctx, out_dir,
          t.within and ctx.reference.frames[t.view] or nil)
      end
      if not r.passed and hints_md then r.output = r.output .. "\n\n" .. hints_md end
    else
      r = image_test(t, ctx.view_by_name[t.view], frames[t.view], ctx.reference.frames[t.view], ctx, out_dir,
        t.within and ctx.reference.frames[t.view] or nil)
      if not r.passed and hints_md then r.output = r.output .. "\n\n" .. hints_md end
    end
    r.id, r.name, r.group, r.kind, r.view = t.id, t.name, t.group, t.kind, t.view
    r.max_points, r.visibility = t.points, t.visibility
    r.points = r.passed and t.points or 0
    if r.image and ctx.format ~= "json" then r.image_data = data_uri(out_dir .. "/" .. r.image) end
    score, max_score = score + r.points, max_score + t.points
    res.tests[#res.tests + 1] = r
  end
  if res.reason then score = 0 end
  res.score, res.max_score = score, max_score
  res.passed = score == max_score and not res.reason
  res.seconds = gs.clock() - started
  return res
end

return M
