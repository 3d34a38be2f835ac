-- Section 5: grading accuracy against run time, through the real
-- `glsandbox grade` over the corpus in tests/corpus/.

local M = {}

local function exists(path)
  local f = io.open(path, "r")
  if f then f:close() end
  return f ~= nil
end

function M.run(ctx)
  local missing = {}
  if not exists("scripts/glsandbox/grade.lua") then missing[#missing + 1] = "scripts/glsandbox/grade.lua" end
  if not exists("tests/corpus/README.md") then missing[#missing + 1] = "tests/corpus/README.md" end
  if #missing > 0 then
    local why = "`glsandbox grade` is not usable yet (missing: " .. table.concat(missing, ", ") .. ")"
    ctx.say("grading: %s", why)
    return {why = why, lines = {"Not measured: " .. why .. "."}}
  end
  return {why = "not written", lines = {"Not measured."}}
end

return M
