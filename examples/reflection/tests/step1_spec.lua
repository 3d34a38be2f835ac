-- Reflection lab, step 1: "draw a version of our original cube that is
-- scaled by (1,-1,1) ... be sure to push/pop the modelview matrix".
-- Checked on the step's script and on the later ones, which keep it.

local checks = dofile((debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or ".") .. "/checks.lua")

local function passes(id, path)
  local ok, message = checks.run(id, path)
  assert(ok, message)
end

for step = 1, 4 do
  local path = checks.scripts[step]
  describe("step 1 in " .. path:match("[^/]*$"), function()
    it("the reflected cube is drawn mirrored (a draw with a negative modelview determinant exists)", function()
      passes("mirrored", path)
    end)
    it("the real cube is not mirrored: the scale is pushed and popped around the reflection", function()
      passes("push_pop", path)
    end)
  end)
end
