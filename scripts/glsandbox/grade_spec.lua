-- Grading specs: what is compared, from where, for how many points, and
-- what a student reads when a test fails.
--
-- A spec is a Lua file an instructor writes (run trusted, with the helper
-- table below as `...`) returning:
--
--   local grade = ...
--   return {
--     title = "Reflection lab",
--     size = 256,                      -- views' default size (N or {w, h})
--     words = {reflection = "reflected cube", floor = "floor"},  -- for hints
--     visibility = "visible",          -- tests' default (Gradescope's values)
--     views = {
--       {name = "above", elevation = 35, azimuth = 30},  -- placed around the reference
--       {name = "side", eye = {4, 1, 0}, target = {0, 0, 0}, size = 128, time = 0.5},
--       {name = "mine", own = true},   -- the script's own view: no host camera
--       {name = "orbit", elevation = 20, azimuth = 0, frames = 3,       -- graded on frame 3; frames 1
--        path = {{elevation = 60, azimuth = 90}, {eye = {0, -2, 5}, target = {0, 0, 0}}}},  -- and 2 from here
--       -- without path: frames = 2 (default), frame 1 from the view listed before this one
--       -- (frames = 1: a first frame only; own views: frames of the same view)
--       {name = "picked", own = true, clicks = {{x = 35, y = 25}, {x = 5, y = 120, button = "left"}}},
--       -- clicks (at most 16): window pixels of the view, y = 0 the top row as GLUT gives it;
--       -- button "left" (default), "middle" or "right". Each is a press then a release to the
--       -- script's mouse callback, after the frame before the graded one; the graded frame shows
--       -- what they did. grade --size moves them with the view.
--     },
--     trace_view = "above",            -- the view whose trace rules read (default: the first)
--     hints = "default",               -- grade.hints rules shown with failing tests; false for none
--     groups = {
--       {name = "Step 1", tests = {
--         {name = "...", view = "above", compare = "color", points = 1,
--          threshold = 3, slack = 1, allowed = 0.001,    -- gs.compare's defaults
--          region = {x0, y0, x1, y1}, ignore = {{x0, y0, x1, y1}, ...},  -- pixels, y = 0 at the bottom
--          message = "what to check", visibility = "after_published"},
--         {name = "...", view = "below", compare = "stencil", points = 1},  -- as masks
--         {name = "...", view = "above", compare = "depth", tolerance = 0.001, points = 1},
--         -- One step's draws on their own (each script's, found in its trace), with some
--         -- state forced for them, compared where the reference's stencil is (un)marked:
--         {name = "...", view = "grazing", compare = "color", draws = {"stencil_pass", "mirrored"},
--          force = {GL_DEPTH_TEST = false}, within = "unmarked"},
--         -- draws: mirrored, stencil_pass, after_reflection, blended;
--         -- force: GL_STENCIL_TEST, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_COLOR_WRITEMASK,
--         --        GL_DEPTH_WRITEMASK = true | false
--         {name = "...", rule = grade.hints.reflection_confined, points = 2},
--         {name = "...", rule = function(s, r, ctx) return ok, message end, points = 1},
--       }},
--     },
--   }
--
-- `tests = {...}` may stand in for `groups` when there is a single group.
-- Rule functions see the student's and the reference's traces through
-- glsandbox.grade_trace (s:mirrored(), s:stencil_pass(), s:where(d) ...).
-- Both also have s.views[name] for every view: {clicks, size, selections =
-- what each glRenderMode leaving GL_SELECT returned there (gs.render's
-- extras.selections), trace = the view's wrapped trace (the trace view's
-- and every view with clicks)}; glsandbox.grade_pick judges a pick from them
-- (examples/picking/grading.lua).

local hints = require "glsandbox.grade_hints"
local views = require "glsandbox.grade_views"
local trace = require "glsandbox.grade_trace"
local lexer = require "glsandbox.grade_lexer"

local M = {}

M.VISIBILITY = {visible = true, hidden = true, after_due_date = true, after_published = true}
M.COMPARE = {color = true, stencil = true, depth = true}
M.FORCE = {GL_STENCIL_TEST = true, GL_DEPTH_TEST = true, GL_BLEND = true, GL_CULL_FACE = true,
           GL_COLOR_WRITEMASK = true, GL_DEPTH_WRITEMASK = true}
M.WITHIN = {marked = "nonzero", unmarked = "zero"}
M.DEFAULT_SIZE = 256
M.DEFAULT_FRAMES = 2
M.MAX_PATH = 16   -- core/render.h RENDER_MAX_PATH

-- What a spec file receives as `...`.
M.helpers = {hints = hints, trace = trace, views = views}

local SpecError = {}
SpecError.__index = SpecError
SpecError.__tostring = function(e) return e.message end

local function fail(path, where, fmt, ...)
  error(setmetatable({message = ("%s: %s%s"):format(path, where ~= "" and where .. ": " or "",
    fmt:format(...))}, SpecError), 0)
end

function M.is_spec_error(e) return getmetatable(e) == SpecError end

local KNOWN = {
  spec = {title = 1, size = 1, words = 1, visibility = 1, views = 1, trace_view = 1, hints = 1, groups = 1, tests = 1},
  view = {name = 1, label = 1, eye = 1, target = 1, elevation = 1, azimuth = 1, distance = 1, size = 1, time = 1,
          own = 1, frames = 1, path = 1, clicks = 1},
  click = {x = 1, y = 1, button = 1},
  camera = {eye = 1, target = 1, elevation = 1, azimuth = 1, distance = 1},
  group = {name = 1, tests = 1},
  test = {name = 1, view = 1, compare = 1, points = 1, threshold = 1, slack = 1, allowed = 1, region = 1,
          ignore = 1, tolerance = 1, message = 1, visibility = 1, rule = 1, draws = 1, force = 1, within = 1, id = 1},
}

local function check_keys(path, where, t, kind)
  for k in pairs(t) do
    if not KNOWN[kind][k] then
      local best
      for name in pairs(KNOWN[kind]) do
        if type(k) == "string" and name:sub(1, 3) == k:sub(1, 3) then best = name end
      end
      fail(path, where, "unknown field '%s'%s", tostring(k), best and (" (did you mean " .. best .. "?)") or "")
    end
  end
end

local function finite(x) return type(x) == "number" and x == x and x ~= math.huge and x ~= -math.huge end

local function vec3(path, where, v, key)
  if v == nil then return nil end
  if type(v) ~= "table" or #v ~= 3 or not (finite(v[1]) and finite(v[2]) and finite(v[3])) then
    fail(path, where, "%s must be {x, y, z} of finite numbers", key)
  end
  return {v[1], v[2], v[3]}
end

-- {====== clicks: the line of the spec they are on, for their errors

-- The spec's tokens (glsandbox.grade_lexer, comments left out), its text,
-- and for each token the place of the `{` of the table it is directly in
-- (0 outside every table); read once per spec file; nil for a spec given
-- as a table (the default spec) or a file that can't be read or lexed.
local spec_tokens = {}

local function is_op(t, op) return t and t[1] == "op" and t[2] == op end

local function tokens_of(path)
  if spec_tokens[path] == nil then
    local f = io.open(path, "rb")
    local text = f and f:read("a")
    if f then f:close() end
    local toks = text and lexer.tokens(text)
    local parent, open = {}, {0}
    for j, t in ipairs(toks or {}) do
      if is_op(t, "}") and #open > 1 then open[#open] = nil end
      parent[j] = open[#open]
      if is_op(t, "{") then open[#open + 1] = j end
    end
    spec_tokens[path] = toks and {toks = toks, text = text, parent = parent} or false
  end
  return spec_tokens[path] or nil
end

-- The line of click k of the view called name: the table holding the
-- field name = "..." and a field clicks = {...}, and the k-th table in its
-- clicks; else the clicks line. Tokens, not lines: comments, field order
-- and line breaks don't matter. A spec that builds its clicks elsewhere,
-- or in a way tokens can't follow, gets no line.
local function click_line(path, name, k)
  local spec = tokens_of(path)
  if not spec then return nil end
  local toks, parent = spec.toks, spec.parent
  local function line(j)
    local _, newlines = spec.text:sub(1, toks[j][3] - 1):gsub("\n", "")
    return newlines + 1
  end
  -- The `{` of field key = {...} directly in the table opened at toks[table].
  local function field(table, key)
    for j = table + 1, #toks - 2 do
      if parent[j] == table and toks[j][1] == "name" and toks[j][2] == key and is_op(toks[j + 1], "=") and
         is_op(toks[j + 2], "{") then
        return j + 2
      end
    end
  end
  for j = 1, #toks - 2 do
    local s = toks[j + 2]
    if toks[j][1] == "name" and toks[j][2] == "name" and is_op(toks[j + 1], "=") and s[1] == "string" and
       (s[2]:sub(1, 1) == '"' or s[2]:sub(1, 1) == "'") and s[2]:sub(2, -2) == tostring(name) then
      local clicks = parent[j] > 0 and field(parent[j], "clicks")
      if clicks then
        local seen = 0
        for c = clicks + 1, #toks do
          if parent[c] == clicks and is_op(toks[c], "{") then
            seen = seen + 1
            if seen == k then return line(c) end
          end
        end
        return line(clicks)
      end
    end
  end
  return nil
end

local function fail_click(path, view, k, where, fmt, ...)
  local line = click_line(path, view, k)
  if line then path = path .. ":" .. line end
  fail(path, where, fmt, ...)
end

M.BUTTONS = {left = true, middle = true, right = true}
M.MAX_CLICKS = 16   -- core/render.h RENDER_MAX_CLICKS

-- clicks = {{x =, y =, button = "left"}, ...}: window coordinates of the
-- view (y = 0 the top row, as GLUT gives them), delivered to the script's
-- mouse callback before the view's graded frame.
local function check_clicks(path, where, name, v, size)
  if type(v) ~= "table" or #v < 1 or #v > M.MAX_CLICKS then
    fail_click(path, name, 1, where, "clicks must be a list of 1..%d clicks {x = X, y = Y, button = \"left\"}",
      M.MAX_CLICKS)
  end
  local out = {}
  for k, c in ipairs(v) do
    local at = ("%s.clicks[%d]"):format(where, k)
    if type(c) ~= "table" then
      fail_click(path, name, k, at, "a click is {x = X, y = Y, button = \"left\"} (button may be left out)")
    end
    for key in pairs(c) do
      if not KNOWN.click[key] then
        fail_click(path, name, k, at, "unknown field '%s' (a click has x, y and button)", tostring(key))
      end
    end
    for i, key in ipairs({"x", "y"}) do
      local n = c[key]
      if math.type(n) ~= "integer" then
        fail_click(path, name, k, at, "%s must be a whole number of pixels, not %s", key,
          type(n) == "number" and tostring(n) or type(n))
      end
      if n < 0 or n >= size[i] then
        fail_click(path, name, k, at, "the click (%s, %s) is outside the view's %dx%d pixels: x in 0..%d and y in " ..
          "0..%d, y counted from the top as GLUT gives it", tostring(c.x), tostring(c.y), size[1], size[2],
          size[1] - 1, size[2] - 1)
      end
    end
    if c.button ~= nil and not M.BUTTONS[c.button] then
      fail_click(path, name, k, at, "button must be \"left\", \"middle\" or \"right\", not %s",
        type(c.button) == "string" and ("'" .. c.button .. "'") or tostring(c.button))
    end
    out[k] = {x = c.x, y = c.y, button = c.button or "left"}
  end
  return out
end

-- Clicks made for one view size, moved to another (grade --size): each to
-- the pixel under its pixel's centre.
function M.scale_clicks(clicks, from, to)
  local out = {}
  for k, c in ipairs(clicks) do
    out[k] = {x = math.min(to[1] - 1, math.floor((c.x + 0.5) * to[1] / from[1])),
              y = math.min(to[2] - 1, math.floor((c.y + 0.5) * to[2] / from[2])), button = c.button}
  end
  return out
end

local function clicks_words(clicks)
  local parts = {}
  for k, c in ipairs(clicks) do
    parts[k] = ("(%d, %d)%s"):format(c.x, c.y, (c.button or "left") ~= "left" and (" with the " .. c.button .. " button") or "")
  end
  return (#clicks == 1 and " after a click at " or " after clicks at ") .. table.concat(parts, ", then ")
end

-- }======

function M.size(path, where, v, default)
  if v == nil then return default end
  local w, h
  if type(v) == "number" then w, h = v, v
  elseif type(v) == "table" then w, h = v[1], v[2] end
  if math.type(w) ~= "integer" or math.type(h) ~= "integer" or w < 1 or h < 1 or w > 16384 or h > 16384 then
    fail(path, where, "size must be N or {width, height}, whole numbers in 1..16384")
  end
  return {w, h}
end

local function rect(path, where, r, key)
  if type(r) ~= "table" or #r ~= 4 then fail(path, where, "%s must be {x0, y0, x1, y1} in pixels", key) end
  for i = 1, 4 do
    if math.type(r[i]) ~= "integer" then fail(path, where, "%s must be {x0, y0, x1, y1} of whole pixels", key) end
  end
  if r[3] < r[1] or r[4] < r[2] then fail(path, where, "%s has x1 < x0 or y1 < y0", key) end
  return {r[1], r[2], r[3], r[4]}
end

local function file_safe(s)
  return (tostring(s):gsub("[^%w_.-]", "_"):gsub("^%.+", "_"))
end

local function check_view(path, where, v, spec_size)
  if type(v) ~= "table" then fail(path, where, "a view is a table {name = ..., eye = ... or elevation = ...}") end
  check_keys(path, where, v, "view")
  if type(v.name) ~= "string" or v.name == "" then fail(path, where, "a view needs a name") end
  local out = {name = v.name, label = v.label, size = M.size(path, where, v.size, spec_size), size_set = v.size ~= nil}
  out.eye = vec3(path, where, v.eye, "eye")
  out.target = vec3(path, where, v.target, "target")
  for _, k in ipairs({"elevation", "azimuth", "distance", "time"}) do
    if v[k] ~= nil and not finite(v[k]) then fail(path, where, "%s must be a finite number", k) end
    out[k] = v[k]
  end
  if out.distance and out.distance <= 0 then fail(path, where, "distance must be > 0") end
  if out.time and out.time < 0 then fail(path, where, "time must be >= 0") end
  if out.eye and (out.elevation or out.azimuth) then
    fail(path, where, "give either eye (and target) or elevation/azimuth, not both")
  end
  if v.own ~= nil and type(v.own) ~= "boolean" then fail(path, where, "own must be true or false") end
  out.own = v.own == true
  if out.own and (out.eye or out.elevation or out.azimuth or out.distance) then
    fail(path, where, "own = true is the script's own view: give it no eye, elevation, azimuth or distance")
  end
  if v.frames ~= nil and (math.type(v.frames) ~= "integer" or v.frames < 1 or v.frames > M.MAX_PATH + 1) then
    fail(path, where, "frames must be a whole number in 1..%d", M.MAX_PATH + 1)
  end
  if v.path ~= nil then
    if out.own then
      fail(path, where, "path moves the host's camera, which the script's own view (own = true) has none of; give " ..
        "frames alone")
    end
    if type(v.path) ~= "table" or #v.path < 1 or #v.path > M.MAX_PATH then
      fail(path, where, "path must be a list of 1..%d cameras {eye =, target =} or {elevation =, azimuth =}", M.MAX_PATH)
    end
    out.path = {}
    for i, c in ipairs(v.path) do
      local at = ("%s.path[%d]"):format(where, i)
      if type(c) ~= "table" then fail(path, at, "a camera is {eye =, target =} or {elevation =, azimuth =}") end
      check_keys(path, at, c, "camera")
      local cam = {eye = vec3(path, at, c.eye, "eye"), target = vec3(path, at, c.target, "target")}
      for _, k in ipairs({"elevation", "azimuth", "distance"}) do
        if c[k] ~= nil and not finite(c[k]) then fail(path, at, "%s must be a finite number", k) end
        cam[k] = c[k]
      end
      if cam.eye and (cam.elevation or cam.azimuth) then
        fail(path, at, "give either eye (and target) or elevation/azimuth, not both")
      end
      if not cam.eye and not cam.elevation and not cam.azimuth then
        fail(path, at, "a camera needs an eye, or an elevation and azimuth")
      end
      if cam.elevation and (cam.elevation <= -90 or cam.elevation >= 90) then
        fail(path, at, "elevation must be between -90 and 90 degrees, exclusive")
      end
      out.path[i] = cam
    end
    if v.frames ~= nil and v.frames ~= #v.path + 1 then
      fail(path, where, "frames = %d, but the path has %d cameras: the path is the frames before the graded one, " ..
        "so frames must be %d", v.frames, #v.path, #v.path + 1)
    end
  end
  -- By default a view is graded on its second frame: what the first left
  -- in the buffers shows, as in the window (see grade_views.path_before).
  out.frames = v.frames or (out.path and #out.path + 1) or M.DEFAULT_FRAMES
  if v.clicks ~= nil then out.clicks = check_clicks(path, where, v.name, v.clicks, out.size) end
  local after = out.clicks and not v.label and clicks_words(out.clicks) or ""
  if out.own then
    out.label = (out.label or "the script's own view") .. after
    return out
  end
  if not out.eye and not out.elevation and not out.azimuth then out.elevation, out.azimuth = 30, 0 end
  if out.elevation and (out.elevation <= -90 or out.elevation >= 90) then
    fail(path, where, "elevation must be between -90 and 90 degrees, exclusive")
  end
  out.label = (out.label or (out.eye and ("from the view '%s'"):format(out.name)
    or ("from the view '%s' (azimuth %g°, elevation %g°)"):format(out.name, out.azimuth or 0, out.elevation))) .. after
  return out
end

local function check_rule(path, where, r)
  if type(r) == "function" then return {id = "rule", check = r} end
  if type(r) == "table" and type(r.check) == "function" then return r end
  fail(path, where, "rule must be a function(s, r, ctx) returning ok[, message], or one of grade.hints")
end

local function check_test(path, where, t, spec, view_names, group)
  if type(t) ~= "table" then fail(path, where, "a test is a table") end
  check_keys(path, where, t, "test")
  if type(t.name) ~= "string" or t.name == "" then fail(path, where, "a test needs a name") end
  if t.id ~= nil and (type(t.id) ~= "string" or not t.id:match("^[%w_][%w_.-]*$") or #t.id > 60) then
    fail(path, where, "id must be a file-safe name: letters, digits, _ . - (at most 60), not starting with . or -")
  end
  local out = {name = t.name, group = group, message = t.message, id = t.id,
               visibility = t.visibility or spec.visibility or "visible"}
  if not M.VISIBILITY[out.visibility] then
    fail(path, where, "visibility must be visible, hidden, after_due_date or after_published, not '%s'",
      tostring(out.visibility))
  end
  if t.message ~= nil and type(t.message) ~= "string" then fail(path, where, "message must be a string") end
  out.points = t.points == nil and 1 or t.points
  if not finite(out.points) or out.points < 0 then fail(path, where, "points must be a number >= 0") end
  if t.rule ~= nil then
    if t.compare or t.view then fail(path, where, "a test is either a rule or a compare (with a view), not both") end
    out.kind = "rule"
    out.rule = check_rule(path, where, t.rule)
    return out
  end
  out.kind = t.compare or "color"
  if not M.COMPARE[out.kind] then
    fail(path, where, "compare must be 'color', 'stencil' or 'depth', not '%s'", tostring(t.compare))
  end
  if t.view == nil then fail(path, where, "a compare test needs a view (one of: %s)", table.concat(view_names, ", ")) end
  local known = false
  for _, n in ipairs(view_names) do known = known or n == t.view end
  if not known then fail(path, where, "no view named '%s' (views: %s)", tostring(t.view), table.concat(view_names, ", ")) end
  out.view = t.view
  if t.threshold ~= nil and (math.type(t.threshold) ~= "integer" or t.threshold < 0 or t.threshold > 255) then
    fail(path, where, "threshold must be a whole number in 0..255 (levels per channel)")
  end
  if t.slack ~= nil and (math.type(t.slack) ~= "integer" or t.slack < 0 or t.slack > 8) then
    fail(path, where, "slack must be a whole number of pixels in 0..8")
  end
  if t.allowed ~= nil and (not finite(t.allowed) or t.allowed < 0 or t.allowed > 1) then
    fail(path, where, "allowed must be a fraction of the pixels in 0..1")
  end
  if t.tolerance ~= nil and (not finite(t.tolerance) or t.tolerance < 0) then
    fail(path, where, "tolerance must be a depth difference >= 0 (depth runs 0..1)")
  end
  if t.tolerance ~= nil and out.kind ~= "depth" then fail(path, where, "tolerance is for compare = 'depth'") end
  out.threshold, out.slack, out.allowed, out.tolerance = t.threshold, t.slack, t.allowed, t.tolerance
  if t.region ~= nil then out.region = rect(path, where, t.region, "region") end
  if t.draws ~= nil then
    local list = type(t.draws) == "string" and {t.draws} or t.draws
    local roles = {}
    for r in pairs(trace.ROLES) do roles[#roles + 1] = r end
    table.sort(roles)
    if type(list) ~= "table" or #list == 0 then
      fail(path, where, "draws must be one of %s, or a list of them", table.concat(roles, ", "))
    end
    for _, r in ipairs(list) do
      if not trace.ROLES[r] then
        fail(path, where, "draws: no draws called '%s' (one of: %s)", tostring(r), table.concat(roles, ", "))
      end
    end
    out.draws = {table.unpack(list)}
  end
  if t.force ~= nil then
    if not out.draws then fail(path, where, "force is for a test that renders some draws on their own (draws =)") end
    if type(t.force) ~= "table" then fail(path, where, "force must be a table {GL_STENCIL_TEST = false, ...}") end
    out.force = {}
    for k, v in pairs(t.force) do
      if not M.FORCE[k] or type(v) ~= "boolean" then
        fail(path, where, "force takes GL_STENCIL_TEST, GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_COLOR_WRITEMASK " ..
          "or GL_DEPTH_WRITEMASK = true or false, not %s = %s", tostring(k), tostring(v))
      end
      out.force[k] = v
    end
  end
  if t.within ~= nil then
    if not M.WITHIN[t.within] then fail(path, where, "within must be 'marked' or 'unmarked', not '%s'", tostring(t.within)) end
    if out.kind == "depth" then fail(path, where, "within is for colour and stencil compares") end
    out.within = t.within
  end
  if t.ignore ~= nil then
    if type(t.ignore) ~= "table" then fail(path, where, "ignore must be a list of {x0, y0, x1, y1}") end
    out.ignore = {}
    for i, r in ipairs(t.ignore) do out.ignore[i] = rect(path, where, r, ("ignore[%d]"):format(i)) end
  end
  return out
end

-- Gives every test a unique file-safe id (its images' names, its column
-- in summary.csv), made from what the test is, never from its position: the
-- spec's own id, a rule's id (or its test's name), a compare's view, kind,
-- draws and region. A regrade with tests added or moved keeps the columns.
local function slug(s)
  local out = tostring(s):lower():gsub("[^%w]+", "-"):gsub("^%-+", ""):gsub("%-+$", "")
  return out ~= "" and out:sub(1, 60) or "test"
end

local function name_tests(tests)
  local used = {}
  for _, t in ipairs(tests) do
    local base = t.id
    if not base and t.kind == "rule" then
      base = (t.rule.id and t.rule.id ~= "rule") and t.rule.id or slug(t.name)
    elseif not base then
      base = t.view .. "-" .. t.kind
      if t.draws then base = base .. "-" .. table.concat(t.draws, "+") end
      if t.within then base = base .. "-" .. t.within end
      if t.region then base = base .. "-" .. table.concat(t.region, "_") end
    end
    base = file_safe(base)
    local id, n = base, 1
    while used[id:lower()] do
      n = n + 1
      id = base .. "-" .. n
    end
    used[id:lower()] = true
    t.id = id
  end
end

-- Validates a spec table; path names it in errors.
function M.normalize(path, s)
  if type(s) ~= "table" then fail(path, "", "a spec returns a table (see 'glsandbox grade --help')") end
  check_keys(path, "", s, "spec")
  local spec = {title = s.title, words = s.words or {}, visibility = s.visibility}
  if spec.title ~= nil and type(spec.title) ~= "string" then fail(path, "", "title must be a string") end
  if type(spec.words) ~= "table" then fail(path, "", "words must be a table such as {reflection = \"reflected cube\"}") end
  if spec.visibility and not M.VISIBILITY[spec.visibility] then
    fail(path, "", "visibility must be visible, hidden, after_due_date or after_published")
  end
  spec.size = M.size(path, "", s.size, {M.DEFAULT_SIZE, M.DEFAULT_SIZE})
  if type(s.views) ~= "table" or #s.views == 0 then fail(path, "", "views must be a list of at least one view") end
  spec.views, spec.view_by_name = {}, {}
  local names = {}
  for i, v in ipairs(s.views) do
    local view = check_view(path, ("views[%d]"):format(i), v, spec.size)
    if spec.view_by_name[view.name] then fail(path, ("views[%d]"):format(i), "two views are named '%s'", view.name) end
    spec.views[i], spec.view_by_name[view.name], names[i] = view, view, view.name
  end
  spec.trace_view = s.trace_view or spec.views[1].name
  if not spec.view_by_name[spec.trace_view] then
    fail(path, "", "trace_view: no view named '%s' (views: %s)", tostring(spec.trace_view), table.concat(names, ", "))
  end
  if s.hints == nil or s.hints == "default" then spec.hints = "default"
  elseif s.hints == false then spec.hints = {}
  elseif type(s.hints) == "table" then
    spec.hints = {}
    for i, r in ipairs(s.hints) do spec.hints[i] = check_rule(path, ("hints[%d]"):format(i), r) end
  else
    fail(path, "", "hints must be \"default\", false, or a list of rules")
  end
  local groups = s.groups
  if groups == nil then
    if s.tests == nil then fail(path, "", "give the tests as groups = {{name =, tests = {...}}} or tests = {...}") end
    groups = {{name = spec.title or "Tests", tests = s.tests}}
  elseif s.tests ~= nil then
    fail(path, "", "give either groups or tests, not both")
  end
  if type(groups) ~= "table" or #groups == 0 then fail(path, "", "groups must be a list of at least one group") end
  spec.tests, spec.groups = {}, {}
  for gi, g in ipairs(groups) do
    local where = ("groups[%d]"):format(gi)
    if type(g) ~= "table" then fail(path, where, "a group is a table {name =, tests = {...}}") end
    check_keys(path, where, g, "group")
    if type(g.name) ~= "string" then fail(path, where, "a group needs a name") end
    if type(g.tests) ~= "table" or #g.tests == 0 then fail(path, where, "a group needs a list of tests") end
    spec.groups[gi] = g.name
    for ti, t in ipairs(g.tests) do
      spec.tests[#spec.tests + 1] = check_test(path, ("%s.tests[%d]"):format(where, ti), t, spec, names, g.name)
    end
  end
  name_tests(spec.tests)
  return spec
end

-- Loads SPEC.lua (trusted: the instructor wrote it).
function M.load(path)
  local chunk, err = loadfile(path, "t")
  if not chunk then error(setmetatable({message = err}, SpecError), 0) end
  local ok, value = xpcall(chunk, debug.traceback, M.helpers)
  if not ok then
    if M.is_spec_error(value) then error(value, 0) end
    fail(path, "", "the spec raised an error: %s", tostring(value))
  end
  return M.normalize(path, value)
end

-- The spec used without --spec: the default views (or, for a reference
-- without a host camera, its own view), a colour and a stencil compare of
-- each worth a point (no stencil compare when the reference has no stencil
-- buffer), the default hints.
--
-- picks, for a reference with a mouse callback: {from = a placed view (its
-- eye and target, or own), size = {w, h}, points = {{x =, y =}, ...},
-- nothing = {x =, y =} or nil}: one more view per point, a click there,
-- and one clicking the first point then nothing (views.click_points), each
-- from the first view's camera.
function M.default(with_stencil, own_view, picks)
  local s = {views = {}, tests = {}, hints = "default", title = own_view and "The script's own view" or "Default views"}
  local list = own_view and {views.OWN} or {table.unpack(views.DEFAULT)}
  if picks then
    local sets = {}
    for k, p in ipairs(picks.points) do sets[k] = {name = "click-" .. k, clicks = {p}} end
    if picks.nothing and picks.points[1] then
      sets[#sets + 1] = {name = "click-away", clicks = {picks.points[1], picks.nothing}}
    end
    for _, set in ipairs(sets) do
      list[#list + 1] = {name = set.name, own = picks.from.own or nil, eye = picks.from.eye, target = picks.from.target,
                         size = picks.size, clicks = set.clicks,
                         label = (picks.from.label or picks.from.name) .. clicks_words(set.clicks)}
    end
  end
  for _, v in ipairs(list) do
    s.views[#s.views + 1] = {name = v.name, label = v.label, elevation = v.elevation, azimuth = v.azimuth, own = v.own,
                             eye = v.eye, target = v.target, size = v.size, clicks = v.clicks}
    s.tests[#s.tests + 1] = {id = v.name .. "-color", name = "Colour " .. v.label, view = v.name, compare = "color",
                             points = 1}
    if with_stencil then
      s.tests[#s.tests + 1] = {id = v.name .. "-stencil", name = "Stencil " .. v.label, view = v.name,
                               compare = "stencil", points = 1}
    end
  end
  return M.normalize("(default spec)", s)
end

return M
