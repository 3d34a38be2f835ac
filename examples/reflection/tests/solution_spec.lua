-- Reflection lab, the last step: "disable stencil tests after drawing the
-- 'reflected' cube ... The 'reflected' cube under the floor should no
-- longer be visible." The solution passes every check of every step.

local checks = dofile((debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or ".") .. "/checks.lua")

local function passes(id, path)
  local ok, message = checks.run(id, path)
  assert(ok, message)
end

local solution = checks.scripts[4]

describe("the lab's solution", function()
  it("draws the mirrored cube with the stencil test on, GL_STENCIL_FUNC GL_EQUAL", function()
    passes("reflection_stencil_equal", solution)
  end)
  it("from below the floor, no pixel of the reflected cube shows", function()
    passes("below_hidden", solution)
  end)
  it("the stencil test is off for the real cube", function()
    passes("real_cube_no_stencil", solution)
  end)
  it("passes every check of the lab", function()
    local failed = {}
    for _, c in ipairs(checks.list) do
      local ok, message = c.run(solution)
      if not ok then failed[#failed + 1] = c.id .. ": " .. message end
    end
    assert(#failed == 0, table.concat(failed, "\n"))
  end)
end)
