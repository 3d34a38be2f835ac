-- The structured display-list fuzzer (tests/helpers/fuzz_lists.lua), a short
-- run: `make fuzz` runs it long (tests/fuzz_lists_run.lua). It found the
-- glEndList crashes and the false GL_INVALID_OPERATION of
-- GL_COMPILE_AND_EXECUTE lists (issue #12, items 1 and 9) in its first
-- sixteen seeds; this run keeps them found-and-fixed.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local fuzz = require "helpers.fuzz_lists"

local EXE = scene.ROOT .. "/build/glsandbox"
local SEEDS = 16

local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local DIR
setup(function() DIR = temp.dir() end)

describe("the structured display-list fuzzer", function()
  it("renders " .. SEEDS .. " seeds with no crash, hang, false GL error or message without file:line", function()
    local failures = {}
    for seed = 1, SEEDS do failures[#failures + 1] = fuzz.check(EXE, DIR, seed) end
    assert.are.same({}, failures)
  end)

  it("makes the same script from the same seed, and a different one from another", function()
    assert.are.equal(fuzz.generate(7), fuzz.generate(7))
    assert.are_not.equal(fuzz.generate(7), fuzz.generate(8))
  end)

  it("builds the crash's ingredients in its short run: calls inside lists, deletes, late attributes", function()
    local seen = {}
    for seed = 1, SEEDS do
      local open = false
      for line in fuzz.generate(seed):gmatch("[^\n]+") do
        if line:find("glNewList(", 1, true) then open = true seen.list = true end
        if line:find("GL_COMPILE_AND_EXECUTE", 1, true) then seen.compile_and_execute = true end
        if line:find("glEndList()", 1, true) then open = false end
        if open and line:find("glCallList", 1, true) then seen.call_inside = true end
        if open and line:find("glDeleteLists", 1, true) then seen.delete_inside = true end
        if line:find("pcall(glCallList", 1, true) then seen.caught_call = true end
      end
      if fuzz.generate(seed):find("glVertex3f%([^\n]*%)\n%s*glColor") then seen.late_colour = true end
    end
    assert.are.same({list = true, compile_and_execute = true, call_inside = true, delete_inside = true,
                     caught_call = true, late_colour = true}, seen)
  end)

  -- The judge, against stand-ins for glsandbox that end each bad way.
  local function stand_in(name, body)
    local path = DIR .. "/" .. name
    local f = assert(io.open(path, "w"))
    f:write("#!/bin/sh\n" .. body .. "\n")
    f:close()
    assert(os.execute("chmod +x " .. q(path)))
    return path
  end

  it("reports a crash, a hang, a bad exit, an unplaced error and a GL error; passes a placed error", function()
    local script = DIR .. "/seed3.lua"
    local cases = {
      {stand_in("segv", "kill -SEGV $$"), "seed 3 died of signal 11 (script kept: " .. script .. ")"},
      {stand_in("hang", "sleep 30"), "seed 3 hung (script kept: " .. script .. ")"},
      {stand_in("exit3", "exit 3"), "seed 3 exited 3 (script kept: " .. script .. ")"},
      {stand_in("unplaced", "echo 'lost: something failed' >&2; exit 1"),
       "seed 3 error without the script's file:line: lost: something failed (script kept: " .. script .. ")"},
      {stand_in("glerror", "echo \"$2:9: glEndList: GL_INVALID_OPERATION: no\" >&2; exit 1"),
       "seed 3 a GL error on a valid call sequence: " .. script .. ":9: glEndList: GL_INVALID_OPERATION: no "
       .. "(script kept: " .. script .. ")"},
    }
    for _, c in ipairs(cases) do assert.are.equal(c[2], fuzz.check(c[1], DIR, 3, 1)) end
    local placed = stand_in("placed",
      "echo \"$2:1: warning: w\" >&2; echo \"$2:4: glCallList(9) inside glNewList(1): no\" >&2; exit 1")
    assert.is_nil(fuzz.check(placed, DIR, 3, 1))
  end)
end)
