-- Reflection lab, step 3: the stencil buffer tags "the pixels that
-- correspond to the top of the floor", and the reflected cube is drawn
-- only there. Checked on the step's script and on the solution.

local checks = dofile((debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or ".") .. "/checks.lua")

local function passes(id, path)
  local ok, message = checks.run(id, path)
  assert(ok, message)
end

for step = 3, 4 do
  local path = checks.scripts[step]
  describe("step 3 in " .. path:match("[^/]*$"), function()
    it("the stencil buffer is cleared every frame", function()
      passes("stencil_cleared", path)
    end)
    it("the stencil pass draws no colour and no depth", function()
      passes("stencil_pass_no_color", path)
      passes("stencil_pass_no_depth", path)
    end)
    it("the stencil buffer is 1 exactly where the floor's top is", function()
      passes("stencil_is_floor", path)
    end)
    it("seen from below, nothing is tagged: back faces are culled in the stencil pass", function()
      passes("stencil_top_only", path)
    end)
    it("colour writes are turned back on after the stencil pass", function()
      passes("color_mask_restored", path)
    end)
    it("the mirrored cube is drawn with the stencil test on, GL_STENCIL_FUNC GL_EQUAL, reference 1", function()
      passes("reflection_stencil_equal", path)
    end)
    it("from below the floor, no pixel of the reflected cube shows", function()
      passes("below_hidden", path)
    end)
  end)
end
