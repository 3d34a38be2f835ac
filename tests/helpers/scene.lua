-- Small helpers for specs that run inline scenes.
--
--   local scene = require "helpers.scene"
--   local R = scene.state [[ emit("blend", glIsEnabled(GL_BLEND)) ]]
--   assert.is_false(R.blend)
--
-- A scene's display() (or init()) runs the body, and emit(key, value)
-- prints the value as a Lua expression; the spec reads those lines back
-- into a table, so numbers keep their exact value and type (17 digits) and
-- booleans stay booleans. emit is defined after the script's own text, so
-- the line numbers of the text the spec wrote are the ones errors name.

local gs = require "glsandbox"

local M = {}

M.CHUNK = "inline.lua"
M.ALL_BUFFERS = "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)\n"

-- Appended to every scene that emits: one "R[key] = value" line per call.
local EMIT = [[

function emit(key, value)
  local function ser(v)
    local t = type(v)
    if t == "number" then
      if math.type(v) == "integer" then return string.format("%d", v) end
      if v ~= v then return "(0/0)" end
      if v == math.huge then return "(1/0)" end
      if v == -math.huge then return "(-1/0)" end
      return string.format("%.17g", v)
    elseif t == "table" then
      local parts = {}
      for i = 1, #v do parts[#parts + 1] = ser(v[i]) end
      for k, x in pairs(v) do
        if math.type(k) ~= "integer" or k < 1 or k > #v then
          parts[#parts + 1] = "[" .. ser(k) .. "] = " .. ser(x)
        end
      end
      return "{" .. table.concat(parts, ", ") .. "}"
    elseif t == "string" then
      return string.format("%q", v)
    else
      return tostring(v)
    end
  end
  print("R[" .. ser(key) .. "] = " .. ser(value))
end
]]

-- Reads the emit() lines of a scene's printed output into a table.
function M.parse(output)
  local lines = {}
  for line in output:gmatch("[^\n]+") do
    if line:match("^R%[") then lines[#lines + 1] = line end
  end
  local chunk = assert(load("local R = {}\n" .. table.concat(lines, "\n") .. "\nreturn R", "=emitted", "t", {}))
  return chunk()
end

-- gs.render of inline source at 16x16 unless opts says otherwise.
function M.render(source, opts)
  local o = {}
  for k, v in pairs(opts or {}) do o[k] = v end
  o.source = source
  o.size = o.size or 16
  local name = o.name or M.CHUNK
  o.name = nil
  return gs.render(name, o)
end

-- The scene text with emit() defined after it.
function M.with_emit(source)
  return source .. EMIT
end

-- A scene whose callback (display unless opts.callback says "init") runs
-- body. opts.header is its top level (default: all buffers).
function M.source(body, opts)
  opts = opts or {}
  local header = opts.header or M.ALL_BUFFERS
  local callback = opts.callback or "display"
  local others = callback == "display" and "" or "function display() end\n"
  return header .. "function " .. callback .. "()\n" .. body .. "\nend\n" .. others
end

-- Runs body and returns the emitted values, the frame and the extras;
-- a script error fails the calling test with the script's message.
function M.state(body, opts)
  local frame, err, extras = M.render(M.with_emit(M.source(body, opts)), opts and opts.render)
  if not frame then error(err.message .. "\n" .. (err.traceback or ""), 2) end
  return M.parse(extras.output), frame, extras
end

-- Renders source that must fail; returns the error table and the extras.
function M.fail(source, opts)
  local frame, err, extras = M.render(source, opts)
  if frame then error("the scene was expected to fail but rendered", 2) end
  return err, extras
end

-- The tests folder and the repository's root, from this file's own path,
-- so specs find their data wherever `glsandbox test` is started.
M.TESTS = (debug.getinfo(1, "S").source:match("^@(.*)/helpers/[^/]*$") or "tests")
M.ROOT = M.TESTS:match("^(.*)/[^/]*$") or "."

M.read = require("glsandbox.report").read_file

-- Matrices: column-major tables of 16, as GL stores them.
M.mat = {}

function M.mat.identity()
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}
end

function M.mat.mul(a, b)
  local c = {}
  for col = 0, 3 do
    for row = 0, 3 do
      local s = 0
      for k = 0, 3 do s = s + a[k * 4 + row + 1] * b[col * 4 + k + 1] end
      c[col * 4 + row + 1] = s
    end
  end
  return c
end

-- a 4-vector times a matrix: m * v
function M.mat.apply(m, v)
  local out = {}
  for row = 0, 3 do
    local s = 0
    for k = 0, 3 do s = s + m[k * 4 + row + 1] * v[k + 1] end
    out[row + 1] = s
  end
  return out
end

-- The largest |a[i] - b[i]| relative to max(1, |b[i]|).
function M.mat.max_error(a, b)
  assert(#a == #b, "matrices of different sizes")
  local worst = 0
  for i = 1, #b do
    local e = math.abs(a[i] - b[i]) / math.max(1, math.abs(b[i]))
    if e > worst then worst = e end
  end
  return worst
end

-- Window coordinates of a world point under a projection, a modelview and
-- a viewport {x, y, w, h}: what GL computes, y = 0 the bottom row.
function M.project(point, projection, modelview, viewport)
  local clip = M.mat.apply(M.mat.mul(projection, modelview), {point[1], point[2], point[3], 1})
  local nx, ny, nz = clip[1] / clip[4], clip[2] / clip[4], clip[3] / clip[4]
  return viewport[1] + (nx + 1) / 2 * viewport[3], viewport[2] + (ny + 1) / 2 * viewport[4], (nz + 1) / 2
end

return M
