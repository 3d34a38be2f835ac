-- A structured fuzzer: each seed makes a valid sequence of GL calls as a
-- lab script (display lists above all: nested lists, calls of lists that
-- are missing, deleted or the list being compiled, deletes while a list
-- compiles, GL_COMPILE_AND_EXECUTE, colours, normals and texture
-- coordinates that first come after a vertex, glBegin/glEnd, matrix and
-- attribute pushes, state calls and GLUT shapes), renders it with
-- `glsandbox render` in a process of its own, and judges how it ended.
--
-- A random-call fuzzer (tests/fuzz_spec.lua) rarely builds the nested
-- lists Mesa trips on; this one does in a few dozen seeds. The sequences
-- are valid GL, so a GL_INVALID_* error is a false one, and the refusals
-- the sandbox makes must still name the script's file:line.
--
--   local fuzz = require "helpers.fuzz_lists"
--   local text = fuzz.generate(seed)
--   local bad = fuzz.check(exe, dir, seed)   -- nil, or why the seed failed

local M = {}

-- A small generator of its own, so a seed makes the same script on every
-- Lua and every machine.
local function rng(seed)
  local state = (seed * 2654435761 + 12345) % 4294967296
  local function next_int()
    state = (state * 1103515245 + 12345) % 2147483648
    return state
  end
  local r = {}
  function r.int(lo, hi) return lo + next_int() % (hi - lo + 1) end
  function r.chance(p) return next_int() % 1000 < p * 1000 end
  function r.pick(t) return t[r.int(1, #t)] end
  function r.num() return (r.int(0, 400) - 200) / 100 end
  return r
end

local PRIMITIVES = {"GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
                    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"}
local CAPS = {"GL_DEPTH_TEST", "GL_CULL_FACE", "GL_BLEND", "GL_LIGHTING", "GL_LIGHT0", "GL_STENCIL_TEST",
              "GL_COLOR_MATERIAL", "GL_NORMALIZE"}
local NAMES = 6   -- list names 1..NAMES, so calls, deletes and redefinitions meet

local function attribute(r)
  return r.pick{
    function() return ("glColor3f(%g, %g, %g)"):format(r.int(0, 10) / 10, r.int(0, 10) / 10, r.int(0, 10) / 10) end,
    function() return ("glColor4f(%g, %g, %g, 1)"):format(r.int(0, 10) / 10, r.int(0, 10) / 10, r.int(0, 10) / 10) end,
    function() return ("glColor3ub(%d, %d, %d)"):format(r.int(0, 255), r.int(0, 255), r.int(0, 255)) end,
    function() return ("glNormal3f(%g, %g, %g)"):format(r.num(), r.num(), 1) end,
    function() return ("glTexCoord2f(%g, %g)"):format(r.num(), r.num()) end,
  }()
end

-- A glBegin/glEnd; often an attribute first comes after a vertex.
local function draw(r, out, indent)
  out[#out + 1] = indent .. "glBegin(" .. r.pick(PRIMITIVES) .. ")"
  local late = r.chance(0.6)
  if not late and r.chance(0.7) then out[#out + 1] = indent .. "  " .. attribute(r) end
  for i = 1, r.int(1, 8) do
    out[#out + 1] = indent .. ("  glVertex3f(%g, %g, %g)"):format(r.num(), r.num(), r.num() / 2)
    if (late and i == 1) or r.chance(0.25) then out[#out + 1] = indent .. "  " .. attribute(r) end
  end
  out[#out + 1] = indent .. "glEnd()"
end

local function state_call(r)
  return r.pick{
    function() return (r.chance(0.5) and "glEnable(" or "glDisable(") .. r.pick(CAPS) .. ")" end,
    function() return ("glTranslatef(%g, %g, %g)"):format(r.num() / 4, r.num() / 4, r.num() / 4) end,
    function() return ("glRotatef(%d, 0, 0, 1)"):format(r.int(0, 360)) end,
    function() return ("glScalef(%g, %g, 1)"):format(r.int(5, 15) / 10, r.int(5, 15) / 10) end,
    function() return attribute(r) end,
    function() return "glShadeModel(" .. r.pick{"GL_FLAT", "GL_SMOOTH"} .. ")" end,
    function() return ("glLineWidth(%d)"):format(r.int(1, 4)) end,
    function() return ("glPointSize(%d)"):format(r.int(1, 4)) end,
    function() return "glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)" end,
    function() return "glStencilFunc(GL_ALWAYS, 1, 255)" end,
    function() return "glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)" end,
    function() return "glutSolidCube(" .. r.int(1, 9) / 10 .. ")" end,
    function() return "glutWireSphere(0.4, " .. r.int(3, 8) .. ", " .. r.int(2, 6) .. ")" end,
  }()
end

-- A list name to call: one that exists, or not, or the list being compiled.
local function call_target(r, open)
  if open and r.chance(0.1) then return tostring(open) end
  if r.chance(0.08) then return tostring(r.int(NAMES + 1, 1000)) end
  return tostring(r.int(1, NAMES))
end

-- A call that the sandbox may refuse runs in a pcall half of the time, so
-- the script goes on to build what would have crashed.
local function guarded(r, call)
  if r.chance(0.5) then
    local fn, args = call:match("^([%w_]+)%((.*)%)$")
    return "pcall(" .. fn .. (args ~= "" and ", " .. args or "") .. ")"
  end
  return call
end

local item

local function block(r, out, indent, n, ctx)
  for _ = 1, n do item(r, out, indent, ctx) end
end

function item(r, out, indent, ctx)
  local choice = r.int(1, 100)
  if choice <= 18 and not ctx.open and ctx.depth < 2 then
    local name = r.int(1, NAMES)
    local mode = r.chance(0.4) and "GL_COMPILE_AND_EXECUTE" or "GL_COMPILE"
    out[#out + 1] = indent .. ("glNewList(%d, %s)"):format(name, mode)
    block(r, out, indent .. "  ", r.int(1, 6), {open = name, depth = ctx.depth + 1})
    out[#out + 1] = indent .. "glEndList()"
  elseif choice <= 38 then
    out[#out + 1] = indent .. guarded(r, "glCallList(" .. call_target(r, ctx.open) .. ")")
  elseif choice <= 46 then
    local first = r.int(0, NAMES)
    out[#out + 1] = indent .. guarded(r, ("glDeleteLists(%d, %d)"):format(first, r.int(0, 3)))
  elseif choice <= 49 and not ctx.open then
    out[#out + 1] = indent .. ("glGenLists(%d)"):format(r.int(1, 3))
  elseif choice <= 70 then
    draw(r, out, indent)
  elseif choice <= 78 and ctx.depth < 3 then
    out[#out + 1] = indent .. "glPushMatrix()"
    block(r, out, indent .. "  ", r.int(1, 4), {open = ctx.open, depth = ctx.depth + 1})
    out[#out + 1] = indent .. "glPopMatrix()"
  elseif choice <= 83 and ctx.depth < 3 then
    out[#out + 1] = indent .. "glPushAttrib(" .. r.pick{"GL_ALL_ATTRIB_BITS", "GL_CURRENT_BIT", "GL_ENABLE_BIT",
      "GL_TRANSFORM_BIT"} .. ")"
    block(r, out, indent .. "  ", r.int(1, 4), {open = ctx.open, depth = ctx.depth + 1})
    out[#out + 1] = indent .. "glPopAttrib()"
  else
    out[#out + 1] = indent .. state_call(r)
  end
end

function M.generate(seed)
  local r = rng(seed)
  local out = {
    ("-- fuzz_lists seed %d"):format(seed),
    "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)",
    "function init()",
  }
  block(r, out, "  ", r.int(2, 10), {depth = 0})
  out[#out + 1] = "end"
  out[#out + 1] = "function display()"
  out[#out + 1] = "  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)"
  block(r, out, "  ", r.int(2, 12), {depth = 0})
  out[#out + 1] = "end"
  return table.concat(out, "\n") .. "\n"
end

local function q(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function slurp(path)
  local f = io.open(path, "rb")
  if not f then return "" end
  local s = f:read("a")
  f:close()
  return s
end

-- Each seed renders one way of four: plain, two frames, traced, in step mode.
local MODES = {{}, {"--frames", "2"}, {"--trace", "TRACE"}, {"--draws", "3"}}

-- Renders seed's script with exe in dir (which it owns); returns nil when it
-- ended well (a frame, or an error at the script's file:line that is not a
-- GL error), else a description of what went wrong.
function M.check(exe, dir, seed, limit)
  local script = ("%s/seed%d.lua"):format(dir, seed)
  local f = assert(io.open(script, "w"))
  f:write(M.generate(seed))
  f:close()
  local png, trace, out, err = script .. ".png", script .. ".json", script .. ".out", script .. ".err"
  local parts = {"LP_NUM_THREADS=0", "timeout", tostring(limit or 20), q(exe), "render", q(script),
                 "-o", q(png), "--size", "24"}
  for _, a in ipairs(MODES[seed % #MODES + 1]) do parts[#parts + 1] = q(a == "TRACE" and trace or a) end
  local _, how, code = os.execute(table.concat(parts, " ") .. " >" .. q(out) .. " 2>" .. q(err))
  local stderr = slurp(err)
  for _, p in ipairs({png, trace, out, err}) do os.remove(p) end
  local verdict
  if how == "exit" and code == 124 then
    verdict = "hung"
  elseif how == "signal" or code > 128 then
    verdict = ("died of signal %d"):format(how == "signal" and code or code - 128)
  elseif code ~= 0 and code ~= 1 then
    verdict = ("exited %d"):format(code)
  elseif code == 1 then
    local first
    for line in stderr:gmatch("[^\n]+") do
      if not line:find(": warning: ", 1, true) then first = line break end
    end
    first = first or ""
    if first:sub(1, #script + 1) ~= script .. ":" or not first:sub(#script + 2):match("^%d+: ") then
      verdict = "error without the script's file:line: " .. first
    elseif first:find("GL_INVALID_", 1, true) then
      verdict = "a GL error on a valid call sequence: " .. first
    end
  end
  if verdict then return ("seed %d %s (script kept: %s)"):format(seed, verdict, script) end
  os.remove(script)
  return nil
end

return M
