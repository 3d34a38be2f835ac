-- What the course labs' tests share: each lab's tests/ grades the lab's
-- own scripts and its corpus of student variants with `glsandbox grade`,
-- once with the lab's grading.lua and once with the default views, and
-- asserts what each must get:
--
--   local checks = assert(loadfile(LAB .. "/../lab_checks.lua", "t", _ENV))()
--   checks.describe_lab {
--     dir = LAB,                                   -- the lab's folder
--     steps = {"lab.lua", "step1_x.lua", ..., "solution.lua"},  -- step k completes group k
--     ok = {"ok_a", ...},                          -- corpus/ok_a.lua: full marks
--     bugs = {bug_b = {step = 2, hint = "text the hint holds"}, ...},
--     errors = {err_c = "text of the reason"},     -- score 0 with the reason
--     unseen = {bug_d = true},                     -- mistakes no picture shows
--     default_hints = true,                        -- the default views' hints name each bug too
--   }
--
-- A bug loses the points of its step's group and of the picture group
-- (unless unseen: then only its step's), keeps every other group's, and
-- gets one hint, its own. The default views give every ok variant full
-- marks and take points from every bug that is not unseen; with
-- default_hints, the default views' hint rules (glsandbox.grade_hints) give
-- each bug exactly the spec's hint and the correct variants none.

local LABS = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "examples"
local ROOT = LABS .. "/.."
package.path = ROOT .. "/tests/?.lua;" .. package.path
local temp = require "helpers.temp"
local json = require "dkjson"
local read = require("glsandbox.report").read_file

-- The grader runs as its own process, as an instructor runs it: it forks
-- workers after rendering the reference, which a test process that has
-- rendered already cannot do safely.
local EXE = ROOT .. "/build/glsandbox"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local M = {}

M.PICTURE = "The picture"

-- Grades files with the lab's solution as the reference (spec: a path or
-- nil for the default views); returns results by name and the seconds.
function M.grade(dir, spec, files)
  local out = temp.dir()
  local args = {q(EXE), "grade", "--reference", q(dir .. "/solution.lua"), "--out", q(out), "--jobs 2 --quiet",
                "--timeout 5"}
  -- The default views at the labs' own size: what they show does not need more pixels.
  args[#args + 1] = spec and ("--spec " .. q(spec)) or "--size 128x128"
  for _, f in ipairs(files) do args[#args + 1] = q(f) end
  local log = temp.path("grade.log")
  local started = require("glsandbox").clock()
  local _, _, code = os.execute(table.concat(args, " ") .. " >" .. q(log) .. " 2>&1")
  local seconds = require("glsandbox").clock() - started
  assert(code == 0, "glsandbox grade exited " .. tostring(code) .. ": " .. tostring(read(log)))
  -- summary.csv has a row per submission in the order given; its name
  -- column names the submission's folder of results (the grader names a
  -- lab.lua by the folder it is in).
  local rows, column = {}, nil
  for line in assert(read(out .. "/summary.csv")):gmatch("[^\n]+") do
    local fields = {}
    for field in (line .. ","):gmatch("([^,]*),") do fields[#fields + 1] = field end
    if not column then
      for i, field in ipairs(fields) do
        if field == "name" then column = i end
      end
      assert(column, "summary.csv has no name column: " .. line)
    end
    rows[#rows + 1] = fields[column]
  end
  local results = {}
  for i, f in ipairs(files) do
    local name = f:match("([^/]*)%.lua$")
    local text = read(out .. "/" .. rows[i + 1] .. "/results.json")
    assert(text, "no results.json for " .. f)
    results[name] = assert(json.decode(text))
  end
  temp.remove_tree(out)
  return results, code, seconds
end

-- Group name -> passed (every test of it passed).
function M.groups(r)
  local out, order = {}, {}
  for _, t in ipairs(r.tests) do
    if out[t.group] == nil then order[#order + 1] = t.group end
    out[t.group] = (out[t.group] ~= false) and t.passed
  end
  return out, order
end

local function failing_groups(r)
  local g, order = M.groups(r)
  local out = {}
  for _, name in ipairs(order) do
    if not g[name] then out[#out + 1] = name end
  end
  return out
end

local function summary(r)
  local hints = {}
  for _, h in ipairs(r.hints or {}) do hints[#hints + 1] = h.id .. ": " .. h.message end
  return ("%s/%s, failing groups: %s; hints: %s; reason: %s"):format(r.score, r.max_score,
    table.concat(failing_groups(r), " | "), table.concat(hints, " / "), tostring(r.reason))
end

function M.describe_lab(lab)
  local corpus = lab.dir .. "/corpus/"
  local spec = lab.dir .. "/grading.lua"
  local with_spec, by_default, step_groups

  describe(lab.dir:match("[^/]*$") .. " lab", function()
  setup(function()
    local files = {}
    for _, s in ipairs(lab.steps) do files[#files + 1] = lab.dir .. "/" .. s end
    for _, n in ipairs(lab.ok) do files[#files + 1] = corpus .. n .. ".lua" end
    for n in pairs(lab.bugs) do files[#files + 1] = corpus .. n .. ".lua" end
    for n in pairs(lab.errors or {}) do files[#files + 1] = corpus .. n .. ".lua" end
    with_spec = M.grade(lab.dir, spec, files)
    local plain = {}
    for _, n in ipairs(lab.ok) do plain[#plain + 1] = corpus .. n .. ".lua" end
    for n in pairs(lab.bugs) do plain[#plain + 1] = corpus .. n .. ".lua" end
    by_default = M.grade(lab.dir, nil, plain)
    local _, order = M.groups(with_spec.solution)
    step_groups = {}
    for _, g in ipairs(order) do
      if g ~= M.PICTURE then step_groups[#step_groups + 1] = g end
    end
  end)

  describe("the lab's scripts graded with its grading.lua", function()
    it("gives the solution full marks, with no hint", function()
      local r = with_spec.solution
      assert.are.equal(r.max_score, r.score, summary(r))
      assert.are.same({}, r.hints)
    end)

    it("has one group per step, and the picture", function()
      assert.are.equal(#lab.steps - 1, #step_groups)
      assert.is_not_nil(M.groups(with_spec.solution)[M.PICTURE])
    end)

    it("passes each step's groups with the script that completes it, and not the next step's", function()
      for k, s in ipairs(lab.steps) do
        local r = with_spec[s:match("^(.*)%.lua$")]
        local g = M.groups(r)
        for i, name in ipairs(step_groups) do
          if i < k then
            assert.is_true(g[name], s .. " should pass '" .. name .. "': " .. summary(r))
          elseif i == k then
            assert.is_false(g[name], s .. " should not pass '" .. name .. "' yet: " .. summary(r))
          end
        end
        assert.are.equal(k == #lab.steps, g[M.PICTURE], s .. ": " .. summary(r))
      end
    end)
  end)

  describe("the corpus graded with the lab's grading.lua", function()
    it("gives every correct variant full marks, with no hint", function()
      for _, n in ipairs(lab.ok) do
        local r = with_spec[n]
        assert.are.equal(r.max_score, r.score, n .. ": " .. summary(r))
        assert.are.same({}, r.hints, n)
      end
    end)

    it("takes the points of each mistake's step, and only those, with the hint that names it", function()
      for n, e in pairs(lab.bugs) do
        local r = with_spec[n]
        local want = {step_groups[e.step]}
        if not (lab.unseen or {})[n] then want[#want + 1] = M.PICTURE end
        assert.are.same(want, failing_groups(r), n .. ": " .. summary(r))
        assert.are.equal(1, #r.hints, n .. ": " .. summary(r))
        assert.is_truthy(r.hints[1].message:find(e.hint, 1, true), n .. ": " .. r.hints[1].message)
      end
    end)

    it("gives a script that stops with an error score 0 and the reason", function()
      for n, reason in pairs(lab.errors or {}) do
        local r = with_spec[n]
        assert.are.equal(0, r.score, n)
        assert.are.equal("error", r.status, n)
        assert.is_truthy(r.reason:find(reason, 1, true), n .. ": " .. tostring(r.reason))
      end
    end)
  end)

  describe("the corpus graded with the default views (no spec)", function()
    it("gives every correct variant full marks", function()
      for _, n in ipairs(lab.ok) do
        local r = by_default[n]
        assert.are.equal(r.max_score, r.score, n .. ": " .. summary(r))
      end
    end)

    it("takes points from every mistake a picture shows, through a compare", function()
      for n in pairs(lab.bugs) do
        local r = by_default[n]
        local compare_failed = false
        for _, t in ipairs(r.tests) do
          if t.kind ~= "rule" and not t.passed then compare_failed = true end
        end
        assert.are.equal(not (lab.unseen or {})[n], compare_failed, n .. ": " .. summary(r))
      end
    end)

    if lab.default_hints then
      it("names each mistake in its one hint, as the spec does, and gives the correct variants none", function()
        for _, n in ipairs(lab.ok) do assert.are.same({}, by_default[n].hints, n) end
        for n, e in pairs(lab.bugs) do
          local r = by_default[n]
          assert.are.equal(1, #r.hints, n .. ": " .. summary(r))
          assert.is_truthy(r.hints[1].message:find(e.hint, 1, true), n .. ": " .. r.hints[1].message)
        end
      end)
    end
  end)
  end)
end

return M
