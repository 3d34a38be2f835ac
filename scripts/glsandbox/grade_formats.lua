-- One submission's result in the forms the grading engines read:
--   json          glsandbox's own, the richest (what grade_run.lua returns);
--   gradescope    Gradescope's autograder results.json (score, execution_time,
--                 output, tests[] with name, score, max_score, status,
--                 output, output_format "html" with the triptych inline as
--                 a data URI, visibility);
--   prairielearn  PrairieLearn's external-grading results.json (gradable,
--                 score in [0, 1], message, tests[] with points, max_points,
--                 message and images as data URIs);
-- and its row of summary.csv.

local report = require "glsandbox.report"

local M = {}

M.NAMES = {"json", "gradescope", "prairielearn"}

local function status_line(res)
  if not res.graded then return "Not graded: " .. tostring(res.reason) end
  local line = ("Score: %g of %g."):format(res.score, res.max_score)
  if res.reason then line = line .. " Your script did not run to the end, so no test could pass." end
  return line
end

local function indent(text)
  return "    " .. tostring(text):gsub("\n", "\n    ")
end

-- The whole-submission text: the score, the error, the hints, the
-- warnings the sandbox raised and what the script printed.
function M.overview(res)
  local parts = {status_line(res)}
  if res.error then
    parts[#parts + 1] = "Your script stopped with an error:\n\n" .. indent(res.error.message)
    if res.error.traceback and res.error.traceback ~= "" and res.error.kind ~= "syntax" then
      parts[#parts + 1] = indent(res.error.traceback)
    end
  elseif res.reason and res.graded then
    parts[#parts + 1] = "Your script did not finish: " .. res.reason
  end
  if res.hints and #res.hints > 0 then
    local l = {"What your code does:"}
    for _, h in ipairs(res.hints) do l[#l + 1] = "- " .. h.message end
    parts[#parts + 1] = table.concat(l, "\n")
  end
  if res.warnings and #res.warnings > 0 then
    local l = {"Warnings:"}
    for _, w in ipairs(res.warnings) do l[#l + 1] = "- " .. w end
    parts[#parts + 1] = table.concat(l, "\n")
  end
  if res.output and res.output ~= "" then
    parts[#parts + 1] = "What your script printed:\n\n" .. indent(res.output)
  end
  return table.concat(parts, "\n\n")
end

local function test_name(t)
  if t.group and t.group ~= "" and t.group ~= "Default views" then return t.group .. ": " .. t.name end
  return t.name
end

function M.json(res)
  local out = {}
  for k, v in pairs(res) do out[k] = v end
  out.format = "glsandbox-grade/1"
  out.overview = M.overview(res)
  report.array(out.tests)
  report.array(out.hints)
  report.array(out.warnings)
  return out
end

-- {====== Gradescope's richest output: HTML, with the pictures inline

local function escape(text)
  return (tostring(text):gsub("[&<>\"]", {["&"] = "&amp;", ["<"] = "&lt;", [">"] = "&gt;", ['"'] = "&quot;"}))
end

-- The plain text our messages are written in (paragraphs, "- " lists,
-- indented blocks) as HTML.
function M.html(text)
  local out = {}
  for para in (tostring(text or "") .. "\n\n"):gmatch("(.-)\n\n+") do
    if para:match("^    ") then
      out[#out + 1] = "<pre>" .. escape((para:gsub("\n    ", "\n"):gsub("^    ", ""))) .. "</pre>"
    elseif para:match("\n%- ") or para:match("^%- ") then
      local head, items = {}, {}
      for line in (para .. "\n"):gmatch("(.-)\n") do
        local item = line:match("^%- (.*)")
        if item then items[#items + 1] = "<li>" .. escape(item) .. "</li>"
        elseif #items > 0 then items[#items] = items[#items]:gsub("</li>$", " " .. escape(line) .. "</li>")
        else head[#head + 1] = escape(line) end
      end
      if #head > 0 then out[#out + 1] = "<p>" .. table.concat(head, "<br>") .. "</p>" end
      out[#out + 1] = "<ul>" .. table.concat(items) .. "</ul>"
    elseif para ~= "" then
      out[#out + 1] = "<p>" .. escape(para):gsub("\n", "<br>") .. "</p>"
    end
  end
  return table.concat(out, "\n")
end

M.TRIPTYCH_CAPTION = "Left to right: yours, the reference, the difference (red: differs; yellow: matches only " ..
  "within the 1-pixel slack)."

local function picture_html(t)
  if not t.image_data then return "" end
  return ('\n<figure><img src="%s" alt="%s" style="max-width:100%%;image-rendering:pixelated">' ..
    '<figcaption>%s</figcaption></figure>'):format(t.image_data, escape("Yours, the reference and the difference: " ..
    t.name), escape(M.TRIPTYCH_CAPTION))
end

function M.gradescope(res)
  local tests = report.array({})
  for _, t in ipairs(res.tests) do
    tests[#tests + 1] = {
      name = test_name(t), score = t.points, max_score = t.max_points,
      status = t.passed and "passed" or "failed",
      output = M.html(t.output or "") .. picture_html(t), output_format = "html",
      visibility = t.visibility or "visible",
    }
  end
  return {
    score = res.score, max_score = res.max_score,
    execution_time = res.seconds or 0,
    output = M.html(M.overview(res)), output_format = "html",
    tests = tests,
  }
end

-- }======

function M.prairielearn(res)
  local tests = report.array({})
  for _, t in ipairs(res.tests) do
    local images = report.array({})
    if t.image_data then images[1] = {label = t.name, url = t.image_data} end
    tests[#tests + 1] = {
      name = test_name(t), points = t.points, max_points = t.max_points,
      message = t.output or "", images = images,
    }
  end
  local out = {
    gradable = res.graded and true or false,
    score = (res.max_score or 0) > 0 and res.score / res.max_score or 0,
    message = M.overview(res),
    output = res.output or "",
    tests = tests,
  }
  if not res.graded then out.format_errors = report.array({tostring(res.reason)}) end
  return out
end

-- summary.csv: one row per submission, one column per test named by its
-- id (never its position), so rows from another run of the same spec line
-- up.
M.HEADER = {"submission", "name", "student", "email", "score", "max_score", "status"}
M.TAIL = {"hints", "reason"}

local function csv_field(v)
  local s = tostring(v == nil and "" or v)
  if s:find('[",\r\n]') then s = '"' .. s:gsub('"', '""') .. '"' end
  return s
end

function M.csv_line(fields)
  local out = {}
  for i, f in ipairs(fields) do out[i] = csv_field(f) end
  return table.concat(out, ",") .. "\n"
end

-- The rows of a CSV text (RFC 4180 quoting), each a list of fields.
function M.csv_parse(text)
  local rows, row, field, i, n = {}, {}, {}, 1, #text
  local quoted = false
  while i <= n do
    local c = text:sub(i, i)
    if quoted then
      if c == '"' then
        if text:sub(i + 1, i + 1) == '"' then
          field[#field + 1] = '"'
          i = i + 1
        else
          quoted = false
        end
      else
        field[#field + 1] = c
      end
    elseif c == '"' then
      quoted = true
    elseif c == "," then
      row[#row + 1] = table.concat(field)
      field = {}
    elseif c == "\n" or c == "\r" then
      if c == "\r" and text:sub(i + 1, i + 1) == "\n" then i = i + 1 end
      row[#row + 1] = table.concat(field)
      rows[#rows + 1] = row
      row, field = {}, {}
    else
      field[#field + 1] = c
    end
    i = i + 1
  end
  if #field > 0 or #row > 0 then
    row[#row + 1] = table.concat(field)
    rows[#rows + 1] = row
  end
  return rows
end

function M.columns(spec)
  local cols = {table.unpack(M.HEADER)}
  for _, t in ipairs(spec.tests) do cols[#cols + 1] = t.id end
  for _, c in ipairs(M.TAIL) do cols[#cols + 1] = c end
  return cols
end

function M.csv_record(res)
  local rec = {submission = res.path or res.submission, name = res.name, student = res.student, email = res.email,
               score = ("%g"):format(res.score or 0), max_score = ("%g"):format(res.max_score or 0),
               status = res.status, reason = ((res.instructor_reason or res.reason or ""):gsub("\n.*", ""))}
  local hints = {}
  for _, h in ipairs(res.hints or {}) do hints[#hints + 1] = h.message end
  rec.hints = table.concat(hints, " | ")
  for _, t in ipairs(res.tests or {}) do rec[t.id] = ("%g"):format(t.points or 0) end
  return rec
end

-- Records of an earlier summary.csv (by column name), or {}.
function M.read_summary(text)
  if not text or text == "" then return {} end
  local rows = M.csv_parse(text)
  local head = rows[1] or {}
  local has_name = false
  for _, h in ipairs(head) do has_name = has_name or h == "name" end
  if not has_name then return {} end
  local out = {}
  for r = 2, #rows do
    local rec = {}
    for c, h in ipairs(head) do rec[h] = rows[r][c] end
    if rec.name and rec.name ~= "" then out[#out + 1] = rec end
  end
  return out
end

-- The summary.csv text for the results graded now, merged into the rows
-- of an earlier one (old_text): a submission graded again replaces its row
-- in place, new ones follow, the rest stay. Returns text, rows kept, rows
-- replaced.
function M.summary(results, spec, old_text)
  local cols = M.columns(spec)
  local now, by_name = {}, {}
  for i, res in ipairs(results) do
    now[i] = M.csv_record(res)
    by_name[res.name] = now[i]
  end
  local records, kept, replaced, placed = {}, 0, 0, {}
  for _, old in ipairs(M.read_summary(old_text)) do
    local fresh = by_name[old.name]
    if fresh and not placed[old.name] then
      records[#records + 1] = fresh
      placed[old.name] = true
      replaced = replaced + 1
    elseif not fresh then
      records[#records + 1] = old
      kept = kept + 1
    end
  end
  for _, rec in ipairs(now) do
    if not placed[rec.name] then records[#records + 1] = rec end
  end
  local lines = {M.csv_line(cols)}
  for _, rec in ipairs(records) do
    local fields = {}
    for c, h in ipairs(cols) do fields[c] = rec[h] or "" end
    lines[#lines + 1] = M.csv_line(fields)
  end
  return table.concat(lines), kept, replaced
end

return M
