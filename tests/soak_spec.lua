-- A short soak of glsandbox watch in the suite: 120 mixed saves (good,
-- broken, truncated, deleted, endless loops, memory bombs, Mesa crashes,
-- renderers killed mid-render) at 32x32, each checked as it comes, with the
-- watch alive at the end and its memory flat. `make soak` runs 1000.

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local soak = dofile(here .. "helpers/soak.lua")

describe("glsandbox watch soak", function()
  it("comes through 120 mixed saves, each reloaded as it should be, alive and with flat memory", function()
    local p = assert(io.popen("mktemp -d /tmp/glsandbox-soak.XXXXXX", "r"))
    local dir = p:read("l")
    p:close()
    assert(dir and dir:match("^/tmp/glsandbox%-soak%."), "mktemp failed")
    finally(function() os.execute("rm -rf '" .. dir .. "'") end)
    local r = soak.run{saves = 120, size = 32, dir = dir, exit_after = 300}
    for kind in pairs(soak.KINDS) do
      assert(r.counts[kind] and r.counts[kind] > 0, "the 120 saves had no " .. kind .. " save")
    end
    assert.are.same({}, r.failures)
    assert.is_true(r.figures.alive)
    assert.are.equal(120, r.figures.renders + r.figures.errors)
  end)
end)
