-- glsandbox grade-merge DIR... [--out OUT]: joins the results of a class
-- graded in shards (grade --shard K/N, one DIR each, on one machine or many)
-- into one summary.csv and index.html, the same as one run would write.
-- Each DIR's student folders are copied into OUT (default: the first DIR);
-- a student graded in two DIRs keeps the later DIR's result.

local json = require "dkjson"
local lfs = require "lfs"
local options = require "glsandbox.options"
local report = require "glsandbox.report"
local files = require "glsandbox.grade_files"
local formats = require "glsandbox.grade_formats"
local class_report = require "glsandbox.grade_report"
local utf8_text = require "glsandbox.utf8_text"

local M = {}

M.HELP = [[
usage: glsandbox grade-merge DIR... [--out OUT]

Joins folders that glsandbox grade --shard K/N wrote (one per shard) into
OUT (default: the first DIR): every student's folder, one summary.csv and
one index.html, as a single grade run of the whole class writes them.
]]

M.spec = {["--out"] = options.text, ["--help"] = options.flag, ["--quiet"] = options.flag}

local function fail(fmt, ...)
  io.stderr:write("glsandbox grade-merge: ", fmt:format(...), "\n")
  return 2
end

local function copy_tree(from, to)
  local ok, err = files.make_dirs(to)
  if not ok then return nil, err end
  for e in lfs.dir(from) do
    if e ~= "." and e ~= ".." then
      local a, b = from .. "/" .. e, to .. "/" .. e
      local mode = lfs.symlinkattributes(a, "mode")
      if mode == "directory" then
        local done, cerr = copy_tree(a, b)
        if not done then return nil, cerr end
      elseif mode == "file" then
        local text = report.read_file(a)
        if not text then return nil, "cannot read " .. a end
        local written, werr = report.write_file(b, text)
        if not written then return nil, werr end
      end
    end
  end
  return true
end

function M.main(args)
  local opts, dirs = options.parse(args, M.spec, "grade-merge")
  if opts.help then io.write(M.HELP) return 0 end
  if #dirs == 0 then options.usage_error("grade-merge: give the folders the shards were graded into") end
  for _, d in ipairs(dirs) do
    if lfs.attributes(d, "mode") ~= "directory" then return fail("%s: no such folder", d) end
  end
  local out = opts.out or dirs[1]
  local made, merr = files.make_dirs(out)
  if not made then return fail("--out: %s", merr) end
  local out_real = files.real_dir(out)
  local title
  for _, d in ipairs(dirs) do
    local info = json.decode(report.read_file(d .. "/.grade-run.json") or "null")
    title = title or (type(info) == "table" and info.title)
    if files.real_dir(d) ~= out_real then
      for _, r in ipairs(class_report.load(d)) do
        local ok, err = copy_tree(d .. "/" .. r.name, out .. "/" .. r.name)
        if not ok then return fail("%s", err) end
      end
    end
  end
  local results = class_report.load(out)
  if #results == 0 then return fail("no graded submissions in %s", table.concat(dirs, ", ")) end
  table.sort(results, function(a, b)
    if (a.order or 0) ~= (b.order or 0) then return (a.order or 0) < (b.order or 0) end
    return a.name < b.name
  end)
  -- The test columns, in the spec's order as the results list them.
  local tests, seen = {}, {}
  for _, r in ipairs(results) do
    for _, t in ipairs(r.tests or {}) do
      if not seen[t.id] then
        seen[t.id] = true
        tests[#tests + 1] = {id = t.id}
      end
    end
  end
  local text = formats.summary(results, {tests = tests}, nil)
  local ok, err = report.write_file(out .. "/summary.csv", utf8_text.repair(text))
  if not ok then return fail("%s", err) end
  report.write_json(out .. "/.grade-run.json", {title = title or "Class report"})
  ok, err = class_report.write(out, title)
  if not ok then return fail("%s", err) end
  if not opts.quiet then
    io.write(("%d submission%s from %d folder%s: %s/summary.csv, %s/index.html\n"):format(#results,
      #results == 1 and "" or "s", #dirs, #dirs == 1 and "" or "s", out, out))
  end
  return 0
end

return M
