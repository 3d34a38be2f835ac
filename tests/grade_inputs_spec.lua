-- What the grader accepts as a submission and what it writes back from it:
-- a symbolic link is refused with its reason unless --follow-links; a
-- submission folder is searched to any depth, each folder entered once
-- (links leading back up end there); and every results.json, summary.csv
-- and trace is valid UTF-8, whatever bytes the student's file names,
-- output and errors hold (python3's json module, after a strict UTF-8
-- decode, is the judge).

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local json = require "dkjson"
local lfs = require "lfs"
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local utf8_text = require "glsandbox.utf8_text"

-- Absolute, since links made here point at these.
local ROOT = scene.ROOT:sub(1, 1) == "/" and scene.ROOT or lfs.currentdir() .. "/" .. scene.ROOT
local EXE = ROOT .. "/build/glsandbox"
local SOLUTION = ROOT .. "/examples/reflection/solution.lua"
local GOOD = ROOT .. "/tests/corpus/ok_scaled.lua"
local FFFD = "\u{FFFD}"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local function sh(cmd)
  local out, err = temp.path("stdout"), temp.path("stderr")
  local _, _, code = os.execute("( " .. cmd .. " ) >" .. q(out) .. " 2>" .. q(err))
  return code, scene.read(out) or "", scene.read(err) or ""
end

local function write(path, text)
  local f = assert(io.open(path, "wb"))
  assert(f:write(text))
  assert(f:close())
end

local function mkdirs(path)
  assert.are.equal(0, (sh("mkdir -p " .. q(path))))
end

local function grade(out, subs, more)
  local parts = {"LP_NUM_THREADS=0", q(EXE), "grade", "--quiet", "--jobs", "2", "--timeout", "5",
                 "--reference", q(SOLUTION), "--out", q(out)}
  for _, a in ipairs(more or {}) do parts[#parts + 1] = a end
  for _, s in ipairs(subs) do parts[#parts + 1] = q(s) end
  return sh(table.concat(parts, " "))
end

-- grade's exit code and stderr.
local function code_and_errors(code, _, err) return code, err end

local function results(out, name)
  local text = assert(scene.read(out .. "/" .. name .. "/results.json"), "no results.json for " .. name)
  return assert(json.decode(text), "results.json of " .. name .. " is not JSON")
end

-- The files python3 reads as strict UTF-8 JSON; returns its verdict line.
local STRICT_JSON = [[
import json, sys
for path in sys.argv[1:]:
    with open(path, "rb") as f:
        json.loads(f.read().decode("utf-8", errors="strict"))
print("%d parsed" % (len(sys.argv) - 1))
]]
local function strict_json(paths)
  local script = temp.file("strict.py", STRICT_JSON)
  local args = {}
  for i, p in ipairs(paths) do args[i] = q(p) end
  return sh("python3 " .. q(script) .. " " .. table.concat(args, " "))
end

local function results_files(out)
  local list = {}
  for entry in lfs.dir(out) do
    local p = out .. "/" .. entry .. "/results.json"
    if entry:sub(1, 1) ~= "." and lfs.attributes(p, "mode") == "file" then list[#list + 1] = p end
  end
  table.sort(list)
  return list
end

describe("utf8_text.repair", function()
  it("keeps valid UTF-8 as it is, NUL and 4-byte forms included", function()
    local s = "plain, caf\u{E9}, \0, \u{1F600}, \u{10FFFF}"
    assert.are.equal(s, utf8_text.repair(s))
  end)

  it("replaces each byte that is not part of a well-formed sequence by U+FFFD", function()
    assert.are.equal("a" .. FFFD .. "b", utf8_text.repair("a\255b"))
    assert.are.equal("caf" .. FFFD, utf8_text.repair("caf\233"))                       -- Latin-1
    assert.are.equal(FFFD .. FFFD, utf8_text.repair("\192\128"))                       -- overlong NUL
    assert.are.equal(FFFD .. FFFD .. FFFD, utf8_text.repair("\237\160\128"))           -- a surrogate
    assert.are.equal(FFFD:rep(4), utf8_text.repair("\244\144\128\128"))                -- past U+10FFFF
    assert.are.equal("x" .. FFFD .. FFFD, utf8_text.repair("x\226\130"))               -- cut short
    assert.are.equal(FFFD .. "\u{20AC}", utf8_text.repair("\128\226\130\172"))         -- stray continuation
  end)
end)

describe("grade with bytes that are not UTF-8 in names, output and errors", function()
  local out, code, stderr, dir
  local BAD_NAME = "caf\233"         -- Latin-1 é, as an old editor saves it
  local SCRIPT = table.concat({
    'print("printed \\255\\254 bytes")',
    'print(select(2, load("x(", "=chunk\\192\\128")))',
    'function display()',
    '  error("a message with \\233 in it")',
    'end',
  }, "\n") .. "\n"

  setup(function()
    dir = temp.dir()
    write(dir .. "/" .. BAD_NAME .. ".lua", SCRIPT)
    mkdirs(dir .. "/folder\255")
    write(dir .. "/folder\255/lab.lua", SCRIPT)
    out = temp.dir()
    code, stderr = code_and_errors(grade(out, {dir .. "/" .. BAD_NAME .. ".lua", dir .. "/folder\255"}))
  end)

  it("grades both (score 0, the script errs) and exits 0", function()
    assert.are.same({0, ""}, {code, stderr})
    assert.are.same({"caf_", "folder_"}, (function()
      local names = {}
      for _, p in ipairs(results_files(out)) do names[#names + 1] = p:match("([^/]+)/results.json$") end
      return names
    end)())
  end)

  it("writes results.json that python3 parses as strict UTF-8 JSON, with U+FFFD for each bad byte", function()
    assert.are.same({0, "2 parsed\n", ""}, {strict_json(results_files(out))})
    local r = results(out, "caf_")
    assert.are.equal("printed " .. FFFD .. FFFD .. " bytes\n", r.output:match("^[^\n]*\n"))
    assert.truthy(r.output:find("chunk" .. FFFD .. FFFD, 1, true), r.output)
    assert.are.equal("caf" .. FFFD .. ".lua:4: a message with " .. FFFD .. " in it", r.error.message)
    assert.are.equal("caf" .. FFFD .. ".lua", r.submission)
  end)

  it("writes summary.csv as valid UTF-8", function()
    local csv = assert(scene.read(out .. "/summary.csv"))
    assert.is_not_nil(utf8.len(csv))
    assert.truthy(csv:find("caf" .. FFFD, 1, true), csv)
  end)

  it("writes Gradescope's and PrairieLearn's results.json as strict UTF-8 JSON too", function()
    for _, format in ipairs({"gradescope", "prairielearn"}) do
      local other = temp.dir()
      local c, _, e = grade(other, {dir .. "/" .. BAD_NAME .. ".lua", dir .. "/folder\255"}, {"--format", format})
      assert.are.same({0, ""}, {c, e}, format)
      assert.are.same({0, "2 parsed\n", ""}, {strict_json(results_files(other))}, format)
    end
  end)

  it("render --trace of a script whose name is not UTF-8 writes a strict UTF-8 trace", function()
    local script = dir .. "/trace\255.lua"
    write(script, "function display()\n  glBegin(GL_TRIANGLES)\n" ..
      "  glVertex2f(0, 0) glVertex2f(1, 0) glVertex2f(0, 1)\n  glEnd()\nend\n")
    local trace = temp.path("trace.json")
    local c, _, e = sh("LP_NUM_THREADS=0 " .. q(EXE) .. " render " .. q(script) .. " -o " .. q(temp.path("t.png")) ..
      " --size 8 --trace " .. q(trace))
    assert.are.same({0, ""}, {c, e})
    assert.are.same({0, "1 parsed\n", ""}, {strict_json({trace})})
    assert.are.equal(utf8_text.repair(script), json.decode(scene.read(trace)).draws[1].source)
    assert.are.equal(dir .. "/trace" .. FFFD .. ".lua", utf8_text.repair(script))
  end)
end)

describe("grade and symbolic links", function()
  local dir, out, code, stderr

  setup(function()
    dir = temp.dir()
    assert(lfs.link(GOOD, dir .. "/linked.lua", true))
    mkdirs(dir .. "/inner_link")
    assert(lfs.link(GOOD, dir .. "/inner_link/lab.lua", true))
    mkdirs(dir .. "/folder_link")
    mkdirs(dir .. "/elsewhere/work")
    write(dir .. "/elsewhere/work/lab.lua", scene.read(GOOD))
    assert(lfs.link("../elsewhere/work", dir .. "/folder_link/work", true))
    out = temp.dir()
    code, stderr = code_and_errors(grade(out, {dir .. "/linked.lua", dir .. "/inner_link", dir .. "/folder_link"}))
  end)

  it("exits 1: none of the three could be graded", function()
    assert.are.same({1, ""}, {code, stderr})
  end)

  it("refuses a SUBMISSION that is a link, naming its target, in its results.json", function()
    local r = results(out, "linked")
    assert.is_false(r.graded)
    assert.are.equal(dir .. "/linked.lua is a symbolic link (to " .. GOOD .. "): links are not graded, since one " ..
      "can point at any file on the grader's machine; submit the file itself (the instructor can grade links with " ..
      "--follow-links)", r.reason)
  end)

  it("refuses a folder whose script is a link", function()
    assert.are.equal(dir .. "/inner_link/lab.lua is a symbolic link (to " .. GOOD .. "): links are not graded, " ..
      "since one can point at any file on the grader's machine; submit the file itself (the instructor can grade " ..
      "links with --follow-links)", results(out, "inner_link").reason)
  end)

  it("doesn't enter a link to a folder, and says so", function()
    assert.are.equal(dir .. "/folder_link: the submission holds no .lua file (the symbolic links to folders in it " ..
      "were not followed: work; the instructor can follow them with --follow-links)",
      results(out, "folder_link").reason)
  end)

  it("grades all three with --follow-links", function()
    local followed = temp.dir()
    local c, _, e = grade(followed, {dir .. "/linked.lua", dir .. "/inner_link", dir .. "/folder_link"},
      {"--follow-links"})
    assert.are.same({0, ""}, {c, e})
    for _, name in ipairs({"linked", "inner_link", "folder_link"}) do
      local r = results(followed, name)
      assert.are.same({true, 8, 8}, {r.graded, r.score, r.max_score}, name)
    end
  end)

  it("lists --follow-links in grade --help", function()
    local c, help = sh(q(EXE) .. " grade --help")
    assert.are.equal(0, c)
    assert.truthy(help:find("\n  --follow-links           grade a SUBMISSION that is a symbolic link", 1, true))
  end)
end)

describe("the folder search", function()
  it("finds a script however deep, and a link back up the tree doesn't loop, followed or not", function()
    local dir = temp.dir()
    local deep = dir .. "/zip/a/b/c/d/e/f"
    mkdirs(deep)
    write(deep .. "/lab.lua", scene.read(GOOD))
    assert(lfs.link("../../..", dir .. "/zip/a/b/up", true))      -- back to zip/
    assert(lfs.link(".", deep .. "/here", true))
    mkdirs(dir .. "/empty/x/y")
    assert(lfs.link("../..", dir .. "/empty/x/y/loop", true))
    for _, more in ipairs({{"--follow-links"}, {}}) do
      local out = temp.dir()
      local code, _, err = grade(out, {dir .. "/zip", dir .. "/empty"}, more)
      assert.are.same({1, ""}, {code, err})
      local r = results(out, "zip")
      assert.are.same({true, 8, "a/b/c/d/e/f/lab.lua"}, {r.graded, r.score, r.submission})
      local unfollowed = #more == 0 and " (the symbolic links to folders in it were not followed: x/y/loop; the " ..
        "instructor can follow them with --follow-links)" or ""
      assert.are.equal(dir .. "/empty: the submission holds no .lua file" .. unfollowed, results(out, "empty").reason)
    end
  end)
end)
