-- glsandbox grade, run as the instructor runs it, on the corpus of student
-- variants in tests/corpus (see its README.md): correct variants get full
-- marks, buggy ones lose points from the default views with the right hint,
-- broken ones get score 0 with the reason, and every format's results.json
-- has the keys and types its engine reads. Names from submissions never
-- write outside --out.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local json = require "dkjson"
local lfs = require "lfs"
local temp = require "helpers.temp"

local ROOT = (debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or ".")
if ROOT:sub(1, 1) ~= "/" then ROOT = lfs.currentdir() .. "/" .. ROOT end  -- some runs cd elsewhere
local EXE = ROOT .. "/build/glsandbox"
local SOLUTION = ROOT .. "/examples/reflection/solution.lua"
local LAB_SPEC = ROOT .. "/examples/reflection/grading.lua"
local CORPUS = ROOT .. "/tests/corpus"
local AUTOGRADER = ROOT .. "/examples/reflection/autograder"
local TIMEOUT = 3   -- seconds per submission: the hang in C costs two of them

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local read = require("glsandbox.report").read_file

local function write(path, text)
  local f = assert(io.open(path, "wb"))
  assert(f:write(text))
  assert(f:close())
end

-- Runs a shell command; returns its exit status, stdout and stderr.
local function sh(cmd, dir)
  local out, err = temp.path("stdout"), temp.path("stderr")
  local _, _, code = os.execute(("cd %s && %s >%s 2>%s"):format(q(dir or ROOT), cmd, q(out), q(err)))
  local o, e = read(out), read(err)
  os.remove(out)
  os.remove(err)
  return code, o, e
end

local function grade(args, dir)
  return sh(q(EXE) .. " grade " .. args, dir)
end

local tmpdir = temp.dir

local function rm_rf(p) os.execute("rm -rf " .. q(p)) end

local function results(dir, name)
  local text = read(dir .. "/" .. name .. "/results.json")
  assert(text, "no results.json for " .. name)
  local r = json.decode(text)
  assert(type(r) == "table", "results.json of " .. name .. " is not JSON")
  return r
end

-- Every file under dir, relative.
local function tree(dir, prefix, out)
  out = out or {}
  for e in lfs.dir(dir) do
    if e ~= "." and e ~= ".." then
      local p = dir .. "/" .. e
      local rel = (prefix and prefix .. "/" or "") .. e
      out[rel] = true
      if lfs.symlinkattributes(p, "mode") == "directory" then tree(p, rel, out) end
    end
  end
  return out
end

local function corpus_files()
  local list = {}
  for e in lfs.dir(CORPUS) do
    if e:match("%.lua$") then list[#list + 1] = e:gsub("%.lua$", "") end
  end
  table.sort(list)
  return list
end

-- What each corpus file must get. ok: full marks; a string: the text its
-- hint holds; err: the reason's text.
local EXPECT = {
  ok_stencil_ref = "ok", ok_always = "ok", ok_multmatrix = "ok", ok_scaled = "ok", ok_reset_order = "ok",
  ok_display_list = "ok", ok_triangles = "ok", ok_stencil_less = "ok", ok_front_face = "ok", ok_incr = "ok",
  bug_no_stencil_on_reflection = {step = 3, hint = "reflection_confined",
    text = "Your reflection (drawCube() at line 89) is drawn without the stencil test, so it shows outside the " ..
           "floor and from below: call glEnable(GL_STENCIL_TEST) and glStencilFunc(GL_EQUAL, 1, 3) before it.",
    lab = "Your reflected cube (drawCube() at line 89) is drawn without the stencil test, so it shows outside the floor"},
  bug_no_cull = {step = 3, hint = "marking_culls", text = "draws the floor with culling off"},
  bug_color_mask = {step = 3, hint = "color_mask_restored", text = "glColorMask is still off after your stencil pass"},
  bug_depth_test = {step = 3, hint = "depth_test_restored", text = "The depth test is off when drawCube() at line 89"},
  bug_wrong_axis = {step = 1, hint = "reflection_placed", text = "is not where the mirror image belongs: it spans y ="},
  bug_stencil_left_on = {step = 4, hint = "stencil_off_after_reflection", text = "The stencil test is still on when"},
  bug_no_blend = {step = 2, hint = "blend_over_reflection", text = "is drawn over your reflection without blending, so it hides",
                  lab = "is drawn over your reflected cube without blending, so it hides"},
  bug_blend_factors = {step = 2, hint = "blend_over_reflection",
    text = "blends with glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)"},
  bug_no_reflection = {hint = "has_reflection", text = "Your scene has no mirrored draw"},
  bug_marking_draws_color = {step = 3, hint = "marking_writes_no_color", text = "also draws into the colour buffer"},
  -- Bugs only a later frame shows: each view's first frame comes from another camera.
  bug_no_stencil_clear = {step = 3, hint = "stencil_cleared", text = "Your glClear at line 64 does not clear the stencil buffer " ..
    "(it has no GL_STENCIL_BUFFER_BIT), so each frame starts with the stencil marks of the frame before"},
  bug_no_depth_clear = {step = 1, hint = "depth_cleared", text = "Your glClear at line 64 does not clear the depth buffer " ..
    "(it has no GL_DEPTH_BUFFER_BIT), so each frame is depth-tested against the depths the frame before left"},
  bug_stencil_mask_left_off = {step = 3, hint = "stencil_cleared", text = "Your glClear at line 65 asks for the stencil buffer, " ..
    "but glStencilMask(0) is still in force from the frame before"},
  bug_floor_before_reflection = {step = 2, hint = "blend_over_reflection",
    text = "The floor is not drawn over your reflection after it", lab = "The floor is not drawn over your reflected cube"},
  err_syntax = {reason = "err_syntax.lua:62: ')' expected near ';'", graded = false, status = "ungradable"},
  err_runtime = {reason = "err_runtime.lua:94: attempt to call a nil value (global 'drawFlor'); did you mean drawFloor?",
                 status = "error"},
  -- The instruction budget or the time budget (half the timeout), whichever
  -- the machine's speed reaches first.
  err_endless_loop = {reason = "err_endless_loop.lua:63: ", also = "budget exceeded: display() ran", status = "error"},
  -- The memory budget, or the time budget on a loaded machine: each 1 MiB
  -- string faults in fresh pages, and the timer counts wall time.
  err_memory_bomb = {reason = "err_memory_bomb.lua:63: ", also = "budget exceeded", status = "error"},
  err_os_exit = {reason = "err_os_exit.lua:63: attempt to call a nil value (field 'exit')", status = "error"},
  -- Killed at the wall-time limit inside Mesa, or stopped by the time
  -- budget when Lua runs again between its two frames.
  err_hang_in_c = {reason = "", one_of = {
    {reason = "it ran past the " .. TIMEOUT .. " s time limit (a hang, or an endless loop inside a GL call)",
     status = "timeout"},
    {reason = "err_hang_in_c.lua:114: time budget exceeded: display() ran longer than", status = "error"}}},
}

local function find(s, text) return s:find(text, 1, true) ~= nil end

describe("the trace's boxes, which place the default views", function()
  it("gives each glBegin draw its vertex count and object-space box, and none to a display list", function()
    local gs = require "glsandbox"
    local frame = assert(gs.render(CORPUS .. "/ok_display_list.lua", {size = 32, trace = true}))
    local draws = frame:trace().draws
    assert.are.equal(4, #draws)
    assert.are.equal(256, draws[1].vertices)   -- the floor: 64 quads
    assert.are.same({-1.5, 0, -1.5, 1.5, 0, 1.5}, draws[1].bounds)
    assert.are.equal("glCallList", draws[2].call)
    assert.are.equal(0, draws[2].vertices)
    assert.is_nil(draws[2].bounds)
  end)
end)

describe("glsandbox grade on the corpus, default spec", function()
  local out, code, stdout, stderr, names

  setup(function()
    out = tmpdir()
    names = corpus_files()
    local args = {"--reference", q(SOLUTION), "--out", q(out), "--jobs 2", "--timeout", TIMEOUT}
    for _, n in ipairs(names) do args[#args + 1] = q(CORPUS .. "/" .. n .. ".lua") end
    code, stdout, stderr = grade(table.concat(args, " "))
  end)
  teardown(function() rm_rf(out) end)

  it("has an expectation for every corpus file", function()
    for _, n in ipairs(names) do assert.is_not_nil(EXPECT[n], n .. " has no expectation in grade_spec.lua") end
  end)

  it("exits 1 because one submission could not be graded (the syntax error), nothing else", function()
    assert.are.equal(1, code, stderr)
    assert.are.equal("", stderr)
  end)

  it("gives every correct variant full marks", function()
    for n, e in pairs(EXPECT) do
      if e == "ok" then
        local r = results(out, n)
        assert.are.equal(8, r.max_score, n)
        assert.are.equal(8, r.score, n .. ": " .. tostring(r.overview))
        assert.are.equal("passed", r.status, n)
        assert.are.same({}, r.hints, n)
      end
    end
  end)

  it("takes points from every buggy variant through at least one default view, with the right hint", function()
    for n, e in pairs(EXPECT) do
      if type(e) == "table" and e.hint then
        local r = results(out, n)
        assert.is_true(r.score < r.max_score, n .. " got full marks")
        local image_failed = false
        for _, t in ipairs(r.tests) do
          if t.kind ~= "rule" and not t.passed then image_failed = true end
        end
        assert.is_true(image_failed, n .. ": no default view shows the bug")
        assert.are.equal(1, #r.hints, n .. " hints: " .. json.encode(r.hints))
        assert.are.equal(e.hint, r.hints[1].id, n)
        assert.is_true(find(r.hints[1].message, e.text), n .. ": " .. r.hints[1].message)
      end
    end
  end)

  it("gives a failing compare its picture, counts, box and the hint in plain words", function()
    local r = results(out, "bug_no_stencil_on_reflection")
    local failing
    for _, t in ipairs(r.tests) do
      if t.id == "grazing-color" then failing = t end
    end
    assert.is_false(failing.passed)
    assert.is_true(failing.mismatched > 0 and failing.mismatched <= failing.compared)
    assert.are.equal(4, #failing.box)
    assert.are.equal("grazing-color.png", failing.image)
    local png = read(out .. "/bug_no_stencil_on_reflection/grazing-color.png")
    assert.are.equal("\137PNG", png:sub(1, 4))
    assert.is_true(find(failing.output, ("%d of %d pixels"):format(failing.mismatched, failing.compared)))
    assert.is_true(find(failing.output, "is drawn without the stencil test, so it shows outside the floor and from below"))
  end)

  it("gives broken scripts score 0 with the reason, file:line in the student's file name", function()
    for n, e in pairs(EXPECT) do
      if type(e) == "table" and e.reason then
        local r = results(out, n)
        for _, alt in ipairs(e.one_of or {}) do
          if find(r.reason or "", alt.reason) then e = alt end
        end
        assert.are.equal(0, r.score, n)
        assert.are.equal(8, r.max_score, n)
        assert.are.equal(e.status, r.status, n)
        assert.are.equal(e.graded ~= false, r.graded, n)
        assert.is_true(find(r.reason, e.reason), n .. ": " .. tostring(r.reason))
        assert.is_true(find(r.reason, e.also or ""), n .. ": " .. tostring(r.reason))
        for _, t in ipairs(r.tests) do assert.is_false(t.passed, n) end
      end
    end
    assert.are.equal(EXPECT.err_runtime.reason, results(out, "err_runtime").reason)
    assert.are.equal(EXPECT.err_syntax.reason, results(out, "err_syntax").reason)
  end)

  it("writes summary.csv with a row per submission, in the order given", function()
    local lines = {}
    for l in read(out .. "/summary.csv"):gmatch("[^\n]+") do lines[#lines + 1] = l end
    assert.are.equal("submission,name,student,email,score,max_score,status,above-1-color,above-1-stencil," ..
      "above-2-color,above-2-stencil,grazing-color,grazing-stencil,below-color,below-stencil,hints,reason", lines[1])
    assert.are.equal(#names + 1, #lines)
    for i, n in ipairs(names) do
      local r = results(out, n)
      assert.is_true(lines[i + 1]:sub(1, #n + #n + 6) == n .. ".lua," .. n .. ",", lines[i + 1])
      assert.is_true(find(lines[i + 1], (",%g,8,%s,"):format(r.score, r.status)), lines[i + 1])
    end
  end)

  it("prints a table ending with the count and time", function()
    assert.is_true(find(stdout, "ok_triangles"))
    assert.is_truthy(stdout:match("\n" .. #names .. " submissions graded in [%d.]+ s %([%d.]+ s each%); "))
  end)
end)

describe("glsandbox grade with the lab's spec", function()
  local out, code, stderr, _
  local subset = {}

  setup(function()
    out = tmpdir()
    for n, e in pairs(EXPECT) do
      if e == "ok" or e.hint then subset[#subset + 1] = n end
    end
    table.sort(subset)
    local args = {"--reference", q(SOLUTION), "--spec", q(LAB_SPEC), "--out", q(out), "--jobs 2", "--format gradescope",
                  "--quiet"}
    for _, n in ipairs(subset) do args[#args + 1] = q(CORPUS .. "/" .. n .. ".lua") end
    args[#args + 1] = q(ROOT .. "/examples/reflection/lab.lua")
    args[#args + 1] = q(ROOT .. "/examples/reflection/step3_stencil.lua")
    code, _, stderr = grade(table.concat(args, " "))
  end)
  teardown(function() rm_rf(out) end)

  it("exits 0 when everything could be graded", function()
    assert.are.equal(0, code, stderr)
  end)

  it("writes Gradescope's results.json: score, execution_time, output, tests with their keys", function()
    local status_seen = {}
    for _, n in ipairs(subset) do
      local r = results(out, n)
      assert.are.equal("number", type(r.score))
      assert.are.equal(19, r.max_score)
      assert.are.equal("number", type(r.execution_time))
      assert.are.equal("string", type(r.output))
      assert.are.equal(18, #r.tests)
      for _, t in ipairs(r.tests) do
        assert.are.equal("string", type(t.name))
        assert.are.equal("number", type(t.score))
        assert.are.equal("number", type(t.max_score))
        assert.is_true(t.status == "passed" or t.status == "failed")
        status_seen[t.status] = true
        assert.are.equal("string", type(t.output))
        assert.are.equal("html", t.output_format)
        assert.are.equal("visible", t.visibility)
        assert.are.equal(t.status == "passed" and t.max_score or 0, t.score)
      end
    end
    assert.is_true(status_seen.passed and status_seen.failed)
  end)

  it("gives correct variants 19/19 and takes points from every buggy one, step by step", function()
    for _, n in ipairs(subset) do
      local r = results(out, n)
      if EXPECT[n] == "ok" then
        assert.are.equal(19, r.score, n .. ": " .. r.output)
      else
        assert.is_true(r.score < 19, n)
        assert.is_true(find(r.output, EXPECT[n].lab or EXPECT[n].text), n .. ": " .. r.output)
      end
    end
    -- The lab as handed out scores least, the lab's step 3 more.
    assert.is_true(results(out, "reflection").score < results(out, "step3_stencil").score)
    assert.is_true(results(out, "step3_stencil").score < 19)
  end)

  it("takes from a one-mistake variant only the points of its own step, with that step's hint", function()
    local steps_seen = {}
    for _, n in ipairs(subset) do
      local e = EXPECT[n]
      if type(e) == "table" and e.step then
        local r = results(out, n)
        local group = "Step " .. e.step .. ":"
        local lost = 0
        for _, t in ipairs(r.tests) do
          if t.status == "failed" then
            lost = lost + t.max_score
            assert.are.equal(group, t.name:sub(1, #group), n .. " lost points in " .. t.name)
          end
        end
        assert.are.equal(19 - lost, r.score, n)
        assert.is_true(lost > 0, n)
        local said = r.output:match("What your code does:</p>\n(.*)")
        assert.is_true(said ~= nil and find(said, EXPECT[n].lab or EXPECT[n].text), n .. ": " .. r.output)
        steps_seen[e.step] = (steps_seen[e.step] or 0) + 1
      end
    end
    for step = 1, 4 do assert.is_true((steps_seen[step] or 0) > 0, "no one-mistake variant for step " .. step) end
  end)

  it("scores an unmet requirement as failed, not as a free pass", function()
    local r = results(out, "reflection")
    for _, t in ipairs(r.tests) do
      if t.name:match("The stencil pass culls") then
        assert.are.equal("failed", t.status)
        assert.is_true(find(t.output, "Nothing marks the stencil buffer, so there is no stencil pass to check yet"))
      end
    end
  end)
end)

describe("what the student reads on Gradescope", function()
  local out
  setup(function()
    out = tmpdir()
    grade(("--reference %s --out %s --size 64x64 --format gradescope --quiet %s %s"):format(q(SOLUTION), q(out),
      q(CORPUS .. "/bug_no_cull.lua"), q(CORPUS .. "/err_endless_loop.lua")))
  end)
  teardown(function() rm_rf(out) end)

  it("shows the failing compare's triptych inline in HTML, with its caption", function()
    local r = results(out, "bug_no_cull")
    assert.are.equal("html", r.output_format)
    local pictures = 0
    for _, t in ipairs(r.tests) do
      local b64 = t.output:match('<img src="data:image/png;base64,([%w+/=]+)"')
      if b64 then
        pictures = pictures + 1
        assert.are.equal("failed", t.status)
        local bytes = require("mime").unb64(b64)
        assert.is_true(bytes == read(out .. "/bug_no_cull/below-color.png") or
          bytes == read(out .. "/bug_no_cull/below-stencil.png"))
        assert.is_true(find(t.output, "<figcaption>Left to right: yours, the reference, the difference"))
        break
      end
    end
    assert.are.equal(1, pictures)
    assert.is_true(find(r.output, "<li>Your stencil pass (drawFloor() at line 75) draws the floor with culling off"))
  end)

  it("keeps the grader's flags out of the student's text and in the instructor's summary", function()
    local text = read(out .. "/err_endless_loop/results.json")
    assert.is_false(find(text, "--max-"), text)
    assert.is_true(find(text, "instruction budget exceeded"))
    assert.is_true(find(read(out .. "/summary.csv"), "; raise it with --max-instructions"))
  end)
end)

describe("glsandbox grade --format prairielearn", function()
  local out, code

  setup(function()
    out = tmpdir()
    code = grade(("--reference %s --out %s --format prairielearn --quiet %s %s %s"):format(q(SOLUTION), q(out),
      q(CORPUS .. "/bug_no_cull.lua"), q(CORPUS .. "/ok_scaled.lua"), q(CORPUS .. "/err_syntax.lua")))
  end)
  teardown(function() rm_rf(out) end)

  it("writes score in [0, 1], tests with points, max_points, message, and pictures as data URIs", function()
    assert.are.equal(1, code)
    local r = results(out, "bug_no_cull")
    assert.is_true(r.gradable)
    assert.are.equal(0.75, r.score)
    assert.are.equal("string", type(r.message))
    local saved = {}
    for e in lfs.dir(out .. "/bug_no_cull") do
      if e:match("%.png$") then saved[read(out .. "/bug_no_cull/" .. e)] = e end
    end
    local pictures = 0
    for _, t in ipairs(r.tests) do
      assert.are.equal("string", type(t.name))
      assert.are.equal("number", type(t.points))
      assert.are.equal(1, t.max_points)
      assert.are.equal("string", type(t.message))
      assert.are.equal("table", type(t.images))
      for _, img in ipairs(t.images) do
        pictures = pictures + 1
        local b64 = img.url:match("^data:image/png;base64,([%w+/=]+)$")
        assert.is_not_nil(b64, img.url:sub(1, 40))
        local bytes = require("mime").unb64(b64)
        assert.are.equal("\137PNG", bytes:sub(1, 4))
        assert.is_not_nil(saved[bytes], "the data URI is not one of the saved pictures")
      end
    end
    assert.are.equal(2, pictures)  -- the two compares from below
    assert.are.equal(1.0, results(out, "ok_scaled").score)
  end)

  it("marks a syntax error gradable false, with the reason", function()
    local r = results(out, "err_syntax")
    assert.is_false(r.gradable)
    assert.are.equal(0, r.score)
    assert.are.same({"err_syntax.lua:62: ')' expected near ';'"}, r.format_errors)
  end)
end)

describe("glsandbox grade with a spec's regions, ignored rectangles, depth, visibility and a rule that raises", function()
  local out, code, stderr, _
  local SPEC = [[
local grade = ...
return {
  size = 128,
  views = {{name = "above", elevation = 35, azimuth = 30}},
  hints = false,
  tests = {
    {name = "whole", view = "above", compare = "color"},
    {name = "corner", view = "above", compare = "color", region = {0, 0, 9, 9}},
    {name = "top half", view = "above", compare = "color", ignore = {{0, 0, 127, 63}},
     visibility = "after_published"},
    {name = "bottom half", view = "above", compare = "color", region = {0, 0, 127, 63}},
    {name = "depth", view = "above", compare = "depth", tolerance = 0.001, points = 2},
    {name = "raises", rule = function(s)
      if #s:mirrored() == 0 then error("no mirrored draw to look at") end
      return true
    end},
  },
}
]]

  setup(function()
    out = tmpdir()
    write(out .. "/spec.lua", SPEC)
    code, _, stderr = grade(("--reference %s --spec %s --out %s --quiet %s %s %s %s"):format(q(SOLUTION),
      q(out .. "/spec.lua"), q(out .. "/results"), q(CORPUS .. "/ok_scaled.lua"), q(CORPUS .. "/bug_color_mask.lua"),
      q(CORPUS .. "/bug_depth_test.lua"), q(CORPUS .. "/bug_no_reflection.lua")))
  end)
  teardown(function() rm_rf(out) end)

  local function by_name(r)
    local t = {}
    for _, x in ipairs(r.tests) do t[x.name] = x end
    return t
  end

  it("compares only inside a region, and leaves ignored rectangles out of the count", function()
    local t = by_name(results(out .. "/results", "bug_color_mask"))
    assert.is_false(t.whole.passed)
    assert.is_true(t.corner.passed)           -- white in both
    assert.are.equal(100, t.corner.compared)
    assert.are.equal(128 * 64, t["top half"].compared)
    assert.are.equal(128 * 64, t["bottom half"].compared)
    assert.are.equal(t.whole.mismatched, t["top half"].mismatched + t["bottom half"].mismatched)
    assert.is_true(t["top half"].mismatched > 0 and t["bottom half"].mismatched > 0)
    assert.is_true(t["top half"].box[2] >= 64)
    assert.are.equal("after_published", t["top half"].visibility)
  end)

  it("compares depth when asked: the depth test left off changes it, the colour mask does not", function()
    assert.is_true(by_name(results(out .. "/results", "ok_scaled")).depth.passed)
    assert.is_true(by_name(results(out .. "/results", "bug_color_mask")).depth.passed)
    local d = by_name(results(out .. "/results", "bug_depth_test")).depth
    assert.is_false(d.passed)
    assert.are.equal(0, d.points)
    assert.are.equal(2, d.max_points)
  end)

  it("fails a rule that raises on a submission and exits 3: the grader broke, not the student", function()
    assert.are.equal(3, code)
    local first = stderr:match("^[^\n]*")
    assert.is_truthy(first:match("^glsandbox grade: bug_no_reflection: the rule of the test 'raises' raised: .*" ..
      "spec%.lua:14: no mirrored draw to look at$"), first)
    assert.is_true(find(stderr, "\nglsandbox grade: the grader failed on 1 submission (see above); their results " ..
      "may be wrong\n"))
    local t = by_name(results(out .. "/results", "bug_no_reflection")).raises
    assert.is_false(t.passed)
    -- The spec's error is the instructor's: the student reads that the grader failed, not the spec's text.
    assert.is_true(find(t.output, "This check could not run on your submission, and it is the grader's fault"))
    assert.is_false(find(t.output, "no mirrored draw to look at"))
    assert.is_false(find(t.output, "spec.lua"))
  end)
end)

describe("glsandbox grade on awkward submissions", function()
  local root, out, code, stderr, before, _

  setup(function()
    root = tmpdir()
    out = root .. "/out"
    local solution = read(SOLUTION)
    local function folder(path, files)
      os.execute("mkdir -p " .. q(root .. "/" .. path))
      for name, text in pairs(files) do write(root .. "/" .. path .. "/" .. name, text) end
    end
    folder("subs/evil", {["lab.lua"] = solution})
    folder("subs/a/b", {["lab.lua"] = solution})
    folder("subs/...", {["lab.lua"] = solution})
    folder("subs/-rf", {["lab.lua"] = solution})
    folder("subs/summary.csv", {["lab.lua"] = solution})
    folder("subs/two/b", {["lab.lua"] = solution})
    folder("subs/several", {["lab.lua"] = solution, ["helper.lua"] = "return 1\n"})
    folder("subs/ambiguous", {["mine.lua"] = solution, ["other.lua"] = solution})
    folder("subs/empty", {["notes.txt"] = "nothing\n"})
    folder("subs/nested", {})
    folder("subs/nested/inner", {["mine.lua"] = solution})
    folder("subs/alice", {["lab.lua"] = "function display()\n  glClear(GL_COLOR_BUFFER_BIT)\n  nope()\nend\n"})
    write(root .. "/subs/we ird;$(touch pwned).lua", solution)
    before = tree(root)
    code, _, stderr = grade(table.concat({"--reference", q(SOLUTION), "--out", q(out), "--quiet",
      q(root .. "/subs/a/../evil"), q(root .. "/subs/a/b"), q(root .. "/subs/..."), q(root .. "/subs/-rf"),
      q(root .. "/subs/summary.csv"), q(root .. "/subs/two/b"), q(root .. "/subs/several"),
      q(root .. "/subs/ambiguous"), q(root .. "/subs/empty"), q(root .. "/subs/nested"), q(root .. "/subs/alice"),
      q(root .. "/subs/we ird;$(touch pwned).lua"), q(root .. "/subs/missing.lua"), q(root .. "/subs/a/b/..")}, " "),
      root .. "/subs")
  end)
  teardown(function() rm_rf(root) end)

  it("writes nothing outside --out", function()
    local after = tree(root)
    for p in pairs(after) do
      if not before[p] and p ~= "out" and p:sub(1, 4) ~= "out/" then error("written outside --out: " .. p) end
    end
  end)

  it("names each submission by its file-safe basename, distinct, never the summary's name", function()
    assert.are.equal("directory", lfs.attributes(out, "mode"), stderr)
    local made = {}
    for e in lfs.dir(out) do
      if e ~= "." and e ~= ".." then made[#made + 1] = e end
    end
    table.sort(made)
    assert.are.same({".grade-run.json", "___", "_rf", "a", "alice", "ambiguous", "b", "b-2", "empty", "evil",
                     "index.html", "missing",
                     "nested",
                     "several", "summary.csv", "summary.csv-2", "we_ird___touch_pwned_"}, made)
    assert.are.equal("file", lfs.attributes(out .. "/summary.csv", "mode"))
    assert.are.equal(8, results(out, "summary.csv-2").score)
    assert.are.equal(8, results(out, "evil").score)
    assert.are.equal(8, results(out, "a").score)  -- subs/a/b/.. is the folder a
  end)

  it("picks lab.lua among several, a lone script one level down, and says why others can't be graded", function()
    assert.are.equal("lab.lua", results(out, "several").script)
    assert.are.equal(8, results(out, "nested").score)
    assert.are.equal("inner/mine.lua", results(out, "nested").submission)
    local amb = results(out, "ambiguous")
    assert.is_false(amb.graded)
    assert.are.equal(root .. "/subs/ambiguous: the submission holds several .lua files (mine.lua, other.lua) and " ..
      "none is named solution.lua, lab.lua or main.lua; name the one to grade solution.lua", amb.reason)
    assert.are.equal(root .. "/subs/empty: the submission holds no .lua file", results(out, "empty").reason)
    assert.are.equal(root .. "/subs/missing.lua: no such file or folder", results(out, "missing").reason)
    assert.are.equal(1, code, stderr)
  end)

  it("shows a script error at file:line of the student's own file", function()
    assert.are.equal("lab.lua:3: attempt to call a nil value (global 'nope')", results(out, "alice").reason)
  end)
end)

describe("glsandbox grade's usage errors", function()
  local out
  setup(function() out = tmpdir() end)
  teardown(function() rm_rf(out) end)

  it("refuses --trusted", function()
    local code, _, err = grade(("--reference %s --out %s --trusted %s"):format(q(SOLUTION), q(out), q(SOLUTION)))
    assert.are.equal(2, code)
    assert.are.equal("glsandbox grade: --trusted is refused: submissions are student code and always run sandboxed\n", err)
  end)

  it("stops with status 2 when the reference fails", function()
    local code, _, err = grade(("--reference %s --out %s %s"):format(q(CORPUS .. "/err_runtime.lua"), q(out), q(SOLUTION)))
    assert.are.equal(2, code)
    assert.is_true(find(err, CORPUS .. "/err_runtime.lua:94: attempt to call a nil value (global 'drawFlor')"))
    assert.is_true(find(err, "glsandbox grade: the reference " .. CORPUS .. "/err_runtime.lua fails, so nothing can be " ..
      "graded against it\n"))
  end)

  it("names the spec's file and the field in a bad spec", function()
    local spec = out .. "/spec.lua"
    write(spec, "return {views = {{name = 'v', elevation = 30}}, tests = {{name = 't', view = 'v', poinst = 2}}}\n")
    local code, _, err = grade(("--reference %s --spec %s --out %s %s"):format(q(SOLUTION), q(spec), q(out), q(SOLUTION)))
    assert.are.equal(2, code)
    assert.are.equal("glsandbox grade: " .. spec .. ": groups[1].tests[1]: unknown field 'poinst' (did you mean points?)\n",
      err)
  end)
end)

describe("the Gradescope autograder folder", function()
  local root
  setup(function()
    root = tmpdir()
    os.execute("mkdir -p " .. q(root .. "/submission"))
    write(root .. "/submission/lab.lua", read(CORPUS .. "/bug_no_cull.lua"))
  end)
  teardown(function() rm_rf(root) end)

  it("reads the submission and writes results/results.json", function()
    local code, _, err = sh(("AUTOGRADER_ROOT=%s AUTOGRADER_SOURCE=%s GLSANDBOX=%s sh %s"):format(q(root), q(AUTOGRADER),
      q(EXE), q(AUTOGRADER .. "/run_autograder")))
    assert.are.equal(0, code, err)
    local r = json.decode(read(root .. "/results/results.json"))
    assert.are.equal(16, r.score)
    assert.are.equal(19, r.max_score)
    assert.are.equal(18, #r.tests)
    assert.is_true(find(r.output, "draws the floor with culling off"))
  end)

  it("still writes a results.json when glsandbox itself breaks", function()
    local code = sh(("AUTOGRADER_ROOT=%s AUTOGRADER_SOURCE=%s GLSANDBOX=/bin/false sh %s"):format(q(root), q(AUTOGRADER),
      q(AUTOGRADER .. "/run_autograder")))
    assert.are.equal(1, code)
    local r = json.decode(read(root .. "/results/results.json"))
    assert.are.equal(0, r.score)
    assert.are.equal("The autograder could not grade this submission (glsandbox exited with status 1). Your " ..
      "instructor can see the log; please tell them.", r.output)
  end)
end)

describe("frames after the first", function()
  local gs = require "glsandbox"
  local AWAY = {eye = {4, 3, 0}, target = {0, 0, 0}}
  local function view(path) return {size = 64, eye = {0, 3, 5}, target = {0, 0, 0}, path = path} end

  it("renders the camera path's frames first, in the same context, so stale buffers show", function()
    local plain = assert(gs.render(SOLUTION, view()))
    local after = assert(gs.render(SOLUTION, view({AWAY})))
    assert.is_true(gs.compare(plain, after, {buffer = "stencil", stencil = "mask"}).passed)
    assert.is_true(gs.compare(plain, after).passed)
    local stale = assert(gs.render(CORPUS .. "/bug_no_stencil_clear.lua", view({AWAY})))
    assert.is_true(gs.compare(assert(gs.render(CORPUS .. "/bug_no_stencil_clear.lua", view())), plain).passed)
    assert.is_false(gs.compare(stale, after, {buffer = "stencil", stencil = "mask"}).passed)
  end)

  it("records each glClear of the traced frame with its bits and the write masks in force", function()
    local o = view({AWAY})
    o.trace = true
    local clears = assert(gs.render(CORPUS .. "/bug_stencil_mask_left_off.lua", o)):trace().clears
    assert.are.equal(1, #clears)
    assert.are.equal(65, clears[1].line)
    assert.are.same({GL_COLOR_BUFFER_BIT = true, GL_DEPTH_BUFFER_BIT = true, GL_STENCIL_BUFFER_BIT = true},
      clears[1].bits)
    assert.are.equal(0, clears[1].draws_before)
    assert.are.equal(0, clears[1].GL_STENCIL_WRITEMASK)   -- left by the frame before
    assert.is_true(clears[1].GL_DEPTH_WRITEMASK)
  end)

  it("orbits through the views in their listed order, whichever view is traced, and takes more than a path holds", function()
    local dir = tmpdir()
    -- grade's four default views first (a stencil never cleared keeps what
    -- each left), then more around them.
    local places = {{35, 30}, {-35, 90}, {4, 270}, {55, 150}}
    local function spec(trace_view, n)
      local views, tests = {}, {}
      for i = 1, n do
        local p = places[i] or {i % 2 == 0 and -35 or 35, 20 * i}
        views[i] = ("{name = 'v%d', elevation = %d, azimuth = %d}"):format(i, p[1], p[2])
        tests[#tests + 1] = ("{name = 'c%d', view = 'v%d', compare = 'color'}"):format(i, i)
        tests[#tests + 1] = ("{name = 's%d', view = 'v%d', compare = 'stencil'}"):format(i, i)
      end
      return ("return {size = 128, hints = false, trace_view = '%s', views = {%s}, tests = {%s}}\n"):format(
        trace_view, table.concat(views, ", "), table.concat(tests, ", "))
    end
    local subs = q(CORPUS .. "/bug_no_stencil_clear.lua") .. " " .. q(CORPUS .. "/bug_stencil_mask_left_off.lua")
    local scores = {}
    for _, traced in ipairs({"v1", "v3"}) do
      write(dir .. "/" .. traced .. ".lua", spec(traced, 4))
      local code, _, err = grade(("--reference %s --spec %s --out %s --quiet %s"):format(q(SOLUTION),
        q(dir .. "/" .. traced .. ".lua"), q(dir .. "/out-" .. traced), subs))
      assert.are.equal(0, code, err)
      scores[traced] = {results(dir .. "/out-" .. traced, "bug_no_stencil_clear").score,
                        results(dir .. "/out-" .. traced, "bug_stencil_mask_left_off").score}
      assert.is_true(scores[traced][1] < 8 and scores[traced][2] < 8, traced)
    end
    assert.are.same(scores.v1, scores.v3)
    -- More views than gs.render's camera path holds: one render a view.
    write(dir .. "/many.lua", spec("v1", gs.RENDER_MAX_PATH + 1))
    write(dir .. "/copy.lua", read(SOLUTION))
    local code, _, err = grade(("--reference %s --spec %s --out %s --quiet %s"):format(q(SOLUTION),
      q(dir .. "/many.lua"), q(dir .. "/out-many"), q(dir .. "/copy.lua")))
    assert.are.equal(0, code, err)
    local full = results(dir .. "/out-many", "copy")
    assert.are.equal(2 * (gs.RENDER_MAX_PATH + 1), full.score)
    rm_rf(dir)
  end)

  it("says which camera of the path is degenerate", function()
    local _, err = gs.render(SOLUTION, view({{eye = {0, 0, 0}, target = {0, 0, 0}}}))
    assert.is_true(find(err.message, "the camera path's frame 1 is degenerate"), err.message)
  end)

  it("grades a script without a camera on two frames of its own view, and a spec's frames and path", function()
    local dir = tmpdir()
    local scene = [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)
function display()
  glClear(GL_COLOR_BUFFER_BIT%s)
  glEnable(GL_DEPTH_TEST)
  glColor3f(0, 0, 1)
  glBegin(GL_TRIANGLES)
  glVertex3f(-0.8, -0.8, 0) glVertex3f(0.8, -0.8, 0) glVertex3f(0, 0.8, 0)
  glEnd()
end
]]
    write(dir .. "/ref.lua", scene:format(" | GL_DEPTH_BUFFER_BIT"))
    write(dir .. "/good.lua", scene:format(" | GL_DEPTH_BUFFER_BIT"))
    write(dir .. "/stale.lua", scene:format(""))
    local code, _, err = grade(("--reference %s --out %s --size 64x64 --quiet %s %s"):format(q(dir .. "/ref.lua"),
      q(dir .. "/out"), q(dir .. "/good.lua"), q(dir .. "/stale.lua")))
    assert.are.equal(0, code, err)
    assert.are.equal(1, results(dir .. "/out", "good").score)
    local stale = results(dir .. "/out", "stale")
    assert.are.equal(0, stale.score)
    assert.are.equal("depth_cleared", stale.hints[1].id)
    assert.is_true(find(stale.hints[1].message, "does not clear the depth buffer"), stale.hints[1].message)
    -- frames = 1 grades the first frame only, where the bug can't show;
    -- frames and path must agree.
    write(dir .. "/one.lua", "return {views = {{name = 'v', own = true, frames = 1}}, hints = false, " ..
      "tests = {{name = 't', view = 'v'}}}\n")
    code, _, err = grade(("--reference %s --spec %s --out %s --size 64x64 --quiet %s"):format(q(dir .. "/ref.lua"),
      q(dir .. "/one.lua"), q(dir .. "/out1"), q(dir .. "/stale.lua")))
    assert.are.equal(0, code, err)
    assert.are.equal(1, results(dir .. "/out1", "stale").score)
    write(dir .. "/bad.lua", "return {views = {{name = 'v', elevation = 30, frames = 3, path = {{elevation = 60}}}}, " ..
      "tests = {{name = 't', view = 'v'}}}\n")
    code, _, err = grade(("--reference %s --spec %s --out %s %s"):format(q(SOLUTION), q(dir .. "/bad.lua"),
      q(dir .. "/out2"), q(SOLUTION)))
    assert.are.equal(2, code)
    assert.is_true(find(err, "views[1]: frames = 3, but the path has 1 cameras"), err)
    rm_rf(dir)
  end)
end)

describe("one step's draws on their own", function()
  local gs = require "glsandbox"
  local function o(extra)
    local t = {size = 64, eye = {0, 3, 5}, target = {0, 0, 0}, trace = true}
    for k, v in pairs(extra or {}) do t[k] = v end
    return t
  end
  local function blue(f) return (f:count{where = function(r, _, b) return b > 200 and r < 100 end}) end

  it("draws only the draws asked for, with the state forced for them and the script's in the trace", function()
    local draws = assert(gs.render(SOLUTION, o())):trace().draws
    assert.is_true(draws[2].modelview_determinant < 0)   -- the reflected cube
    local alone = assert(gs.render(SOLUTION, o{only = {2}}))
    assert.are.equal(0, blue(alone))                      -- nothing marked: the stencil test hides it
    local forced = assert(gs.render(SOLUTION, o{only = {2}, force = {GL_STENCIL_TEST = false}}))
    assert.is_true(blue(forced) > 0)
    assert.are.equal(1, #forced:trace().draws)
    assert.is_true(forced:trace().draws[1].state.GL_STENCIL_TEST)
    local _, err = pcall(gs.render, SOLUTION, o{only = {2}, force = {GL_FOG = false}})
    assert.is_true(find(tostring(err), "force takes GL_STENCIL_TEST"), tostring(err))
  end)

  it("compares within the pixels a frame's stencil marks, or off them", function()
    local ref = assert(gs.render(SOLUTION, {size = 64, eye = {5, 0.4, 0}, target = {0, 0, 0}}))
    local bug = assert(gs.render(CORPUS .. "/bug_no_stencil_on_reflection.lua",
      {size = 64, eye = {5, 0.4, 0}, target = {0, 0, 0}}))
    assert.is_false(gs.compare(bug, ref).passed)
    assert.is_true(gs.compare(bug, ref, {within = ref, within_stencil = "nonzero"}).passed)
    local off = gs.compare(bug, ref, {within = ref, within_stencil = "zero"})
    assert.is_false(off.passed)
    assert.are.equal(64 * 64 - ref:count{where = function(_, _, _, _, x, y) return ref:stencil(x, y) ~= 0 end},
      off.compared)
  end)

  it("names the field of a bad draws, force or within in a spec", function()
    local dir = tmpdir()
    for _, case in ipairs({
      {"draws = 'floor'", "draws: no draws called 'floor' (one of: after_reflection, blended, mirrored, stencil_pass)"},
      {"draws = 'mirrored', force = {GL_FOG = true}", "force takes GL_STENCIL_TEST"},
      {"force = {GL_BLEND = true}", "force is for a test that renders some draws on their own (draws =)"},
      {"within = 'floor'", "within must be 'marked' or 'unmarked', not 'floor'"},
    }) do
      write(dir .. "/spec.lua", "return {views = {{name = 'v', elevation = 30}}, tests = {{name = 't', view = 'v', " ..
        case[1] .. "}}}\n")
      local code, _, err = grade(("--reference %s --spec %s --out %s %s"):format(q(SOLUTION), q(dir .. "/spec.lua"),
        q(dir .. "/out"), q(SOLUTION)))
      assert.are.equal(2, code)
      assert.is_true(find(err, "spec.lua: tests[1]: " .. case[2]) or find(err, case[2]), err)
    end
    rm_rf(dir)
  end)
end)

describe("who is who: class folders, platform downloads and regrades", function()
  local root
  local function csv(dir)
    local formats = require "glsandbox.grade_formats"
    local rows = formats.csv_parse(read(dir .. "/summary.csv"))
    local head, out = rows[1], {}
    for r = 2, #rows do
      local rec = {}
      for c, h in ipairs(head) do rec[h] = rows[r][c] end
      out[#out + 1] = rec
    end
    return head, out
  end
  setup(function()
    root = tmpdir()
    local ok, bug = read(CORPUS .. "/ok_scaled.lua"), read(CORPUS .. "/bug_no_cull.lua")
    -- Gradescope's "Export Submissions", as its documentation lays it out.
    os.execute("mkdir -p " .. q(root .. "/gs/submission_101") .. " " .. q(root .. "/gs/submission_102"))
    write(root .. "/gs/submission_metadata.yml", [[
submission_101:
  :submitters:
  - :name: Alice Archer
    :email: alice@uni.edu
    :sid: '1001'
  :created_at: 2026-12-01 10:00:00.000000000 -08:00
  :score: 0.0
submission_102:
  :submitters:
  - :name: Bob Brown
    :email: bob@uni.edu
    :sid: '1002'
  :created_at: 2026-12-01 11:00:00.000000000 -08:00
  :score: 0.0
]])
    write(root .. "/gs/submission_101/lab.lua", ok)
    write(root .. "/gs/submission_102/lab.lua", bug)
    -- PrairieLearn's files download: <uid>_<instance>_<qid>_<variant>_<submission number>_<id>_<file>,
    -- and the manual-grading zip's <uid>_<qid>_<id>_<file>.
    os.execute("mkdir -p " .. q(root .. "/pl"))
    write(root .. "/pl/carol@uni.edu_1_reflection_1_1_501_lab.lua", bug)
    write(root .. "/pl/carol@uni.edu_1_reflection_1_2_502_lab.lua", ok)
    write(root .. "/pl/dave_smith@uni.edu_1_reflection_1_1_503_lab.lua", bug)
    write(root .. "/pl/erin@uni.edu_reflection_504_lab.lua", ok)
    -- A class folder of lab.lua files.
    os.execute("mkdir -p " .. q(root .. "/class/frank") .. " " .. q(root .. "/class/gina"))
    write(root .. "/class/frank/lab.lua", ok)
    write(root .. "/class/gina/lab.lua", bug)
  end)
  teardown(function() rm_rf(root) end)

  it("reads Gradescope's export with each student's name and e-mail", function()
    local code, _, err = grade(("--reference %s --out %s --size 64x64 --quiet %s"):format(q(SOLUTION),
      q(root .. "/out-gs"), q(root .. "/gs")))
    assert.are.equal(0, code, err)
    local _, rows = csv(root .. "/out-gs")
    assert.are.equal(2, #rows)
    assert.are.same({"submission_101/lab.lua", "alice_uni.edu", "Alice Archer", "alice@uni.edu", "8", "passed"},
      {rows[1].submission, rows[1].name, rows[1].student, rows[1].email, rows[1].score, rows[1].status})
    assert.are.same({"submission_102/lab.lua", "bob_uni.edu", "Bob Brown", "6"},
      {rows[2].submission, rows[2].name, rows[2].student, rows[2].score})
    assert.are.equal(8, results(root .. "/out-gs", "alice_uni.edu").score)
  end)

  it("reads PrairieLearn's download by uid, grading each student's last submission", function()
    local code, _, err = grade(("--reference %s --out %s --size 64x64 --quiet %s"):format(q(SOLUTION),
      q(root .. "/out-pl"), q(root .. "/pl")))
    assert.are.equal(0, code, err)
    local _, rows = csv(root .. "/out-pl")
    local by = {}
    for _, r in ipairs(rows) do by[r.email] = r end
    assert.are.equal(3, #rows)
    assert.are.equal("8", by["carol@uni.edu"].score)     -- submission 2 of 2
    assert.are.equal("carol@uni.edu_1_reflection_1_2_502_lab.lua", by["carol@uni.edu"].submission)
    assert.are.equal("6", by["dave_smith@uni.edu"].score)
    assert.are.equal("8", by["erin@uni.edu"].score)
    -- Messages name the uploaded file, not the download's long name.
    assert.are.equal("lab.lua", results(root .. "/out-pl", "dave_smith_uni.edu").script)
  end)

  it("names lab.lua files by their folders, columns by test id, and merges a regrade into the same DIR", function()
    local out = root .. "/out-class"
    local code, _, err = grade(("--reference %s --out %s --size 64x64 --quiet %s %s"):format(q(SOLUTION), q(out),
      q(root .. "/class/frank/lab.lua"), q(root .. "/class/gina/lab.lua")))
    assert.are.equal(0, code, err)
    local head, rows = csv(out)
    assert.are.same({"submission", "name", "student", "email", "score", "max_score", "status", "above-1-color",
      "above-1-stencil", "above-2-color", "above-2-stencil", "grazing-color", "grazing-stencil", "below-color",
      "below-stencil", "hints", "reason"}, head)
    assert.are.same({"frank/lab.lua", "frank"}, {rows[1].submission, rows[1].name})
    assert.are.same({"gina/lab.lua", "gina", "0", "0"}, {rows[2].submission, rows[2].name, rows[2]["below-color"],
      rows[2]["below-stencil"]})
    assert.is_true(find(rows[2].hints, "draws the floor with culling off"))
    -- Gina fixes her lab and is graded again alone: Frank's row stays.
    write(root .. "/class/gina/lab.lua", read(CORPUS .. "/ok_triangles.lua"))
    local stdout
    code, stdout, err = grade(("--reference %s --out %s --size 64x64 --quiet %s"):format(q(SOLUTION), q(out),
      q(root .. "/class/gina/lab.lua")))
    assert.are.equal(0, code, err)
    assert.is_true(find(stdout, "merged into the earlier " .. out .. "/summary.csv: 1 regraded (their rows " ..
      "replaced), 0 new, 1 kept as they were"), stdout)
    _, rows = csv(out)
    assert.are.equal(2, #rows)
    assert.are.same({"frank", "8"}, {rows[1].name, rows[1].score})
    assert.are.same({"gina", "8", ""}, {rows[2].name, rows[2].score, rows[2].hints})
    assert.are.equal(8, results(out, "frank").score)
  end)
end)

describe("the PrairieLearn question folder, run as PrairieLearn's external grader runs it", function()
  local QUESTION = ROOT .. "/examples/reflection/prairielearn"
  local root
  setup(function()
    -- The files where PrairieLearn puts them, under a root of our own.
    root = tmpdir()
    os.execute(("mkdir -p %s/grade/student %s/grade/results && cp -rL %s/tests %s/grade/tests"):format(q(root),
      q(root), q(QUESTION), q(root)))
    write(root .. "/grade/student/lab.lua", read(CORPUS .. "/bug_no_cull.lua"))
  end)
  teardown(function() rm_rf(root) end)

  it("declares an external grader whose entrypoint is in the tests folder", function()
    local info = json.decode(read(QUESTION .. "/info.json"))
    assert.are.equal("External", info.gradingMethod)
    assert.is_true(info.externalGradingOptions.enabled)
    assert.are.equal("/grade/tests/run.sh", info.externalGradingOptions.entrypoint)
    assert.is_true(find(read(QUESTION .. "/question.html"), '<pl-file-editor file-name="lab.lua"'))
    assert.is_true(find(read(QUESTION .. "/question.html"), "<pl-external-grader-results>"))
  end)

  it("writes /grade/results/results.json as PrairieLearn's schema has it", function()
    local code, _, err = sh(("GRADE_ROOT=%s GLSANDBOX=%s sh %s"):format(q(root .. "/grade"), q(EXE),
      q(root .. "/grade/tests/run.sh")))
    assert.are.equal(0, code, err)
    local r = json.decode(read(root .. "/grade/results/results.json"))
    assert.are.equal("boolean", type(r.gradable))
    assert.is_true(r.gradable)
    assert.is_true(math.abs(r.score - 16 / 19) < 1e-9, tostring(r.score))
    assert.are.equal("string", type(r.message))
    assert.are.equal(18, #r.tests)
    local images = 0
    for _, t in ipairs(r.tests) do
      assert.are.equal("string", type(t.name))
      assert.are.equal("number", type(t.points))
      assert.are.equal("number", type(t.max_points))
      assert.is_true(t.points >= 0 and t.points <= t.max_points)
      assert.are.equal("string", type(t.message))
      for _, img in ipairs(t.images or {}) do
        images = images + 1
        assert.are.equal("string", type(img.label))
        assert.is_truthy(img.url:match("^data:image/png;base64,"))
      end
    end
    assert.is_true(images > 0)
    assert.is_true(find(r.message, "draws the floor with culling off"))
  end)
end)
