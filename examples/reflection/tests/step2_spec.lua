-- Reflection lab, step 2: "blend the floor with the 'reflected' cube ...
-- You should now see the 'reflected' cube on the floor."
-- Checked on the step's script and on the later ones, which keep it.

local checks = dofile((debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or ".") .. "/checks.lua")

local function passes(id, path)
  local ok, message = checks.run(id, path)
  assert(ok, message)
end

for step = 2, 4 do
  local path = checks.scripts[step]
  describe("step 2 in " .. path:match("[^/]*$"), function()
    it("the floor is blended over the reflected cube (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)", function()
      passes("blended", path)
    end)
    it("from above, the reflected cube shows through the floor", function()
      passes("shows_through", path)
    end)
  end)
end
