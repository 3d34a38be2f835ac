-- One submission's result in the forms the grading engines read:
--   json          glsandbox's own, the richest (what grade_run.lua returns);
--   gradescope    Gradescope's autograder results.json (score, execution_time,
--                 output, tests[] with name, score, max_score, status,
--                 output, output_format "md", visibility);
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

function M.gradescope(res)
  local tests = report.array({})
  for _, t in ipairs(res.tests) do
    tests[#tests + 1] = {
      name = test_name(t), score = t.points, max_score = t.max_points,
      status = t.passed and "passed" or "failed",
      output = t.output or "", output_format = "md", visibility = t.visibility or "visible",
    }
  end
  return {
    score = res.score, max_score = res.max_score,
    execution_time = res.seconds or 0,
    output = M.overview(res), output_format = "md",
    tests = tests,
  }
end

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

M.HEADER = {"name", "submission", "score", "max_score", "status", "failed_tests", "reason"}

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

function M.csv_row(res)
  local failed = {}
  for _, t in ipairs(res.tests or {}) do
    if not t.passed then failed[#failed + 1] = t.id end
  end
  return M.csv_line({res.name, res.submission, ("%g"):format(res.score or 0), ("%g"):format(res.max_score or 0),
                     res.status, table.concat(failed, " "), ((res.reason or ""):gsub("\n.*", ""))})
end

return M
