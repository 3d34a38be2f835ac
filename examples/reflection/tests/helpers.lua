-- What the reflection lab's checks share: rendering a lab script with its
-- trace, and naming the draws of the trace by their role in the lab.
--
-- The lab draws two things, each with a function the student doesn't edit:
-- drawFloor() (red, alpha 0.6) and drawCube() (shades of blue). A draw's
-- GL_CURRENT_COLOR is the colour last set when it ended, so it tells the
-- two apart whatever lines the student's edits moved them to: red is the
-- floor, blue is the cube. A cube drawn with a negative modelview
-- determinant is the reflected one (glScalef(1, -1, 1) mirrors it).

local gs = require "glsandbox"

local M = {}

M.SIZE = 128
-- The lab's own camera, above the floor, and the same distance below it.
M.ABOVE = {eye = {0, 2.5, 5}, target = {0, 0, 0}}
M.BELOW = {eye = {0, -2.5, 5}, target = {0, 0, 0}}

-- Folder of the lab (this file is in its tests/ folder).
M.LAB = (debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or "examples/reflection")

-- Renders a lab script with its trace from a view; frames > 1 traces the
-- last frame. Returns frame, trace, or nil and a message for the check.
function M.render(path, view, frames)
  view = view or M.ABOVE
  local frame, err = gs.render(path, {size = M.SIZE, eye = view.eye, target = view.target,
                                      trace = true, frames = frames or 1})
  if not frame then return nil, "the script fails before its frame is drawn: " .. err.message end
  return frame, frame:trace()
end

local function is_floor(d)
  local c = d.state.GL_CURRENT_COLOR
  return c[1] > 0.5 and c[3] < 0.5
end

local function is_cube(d)
  local c = d.state.GL_CURRENT_COLOR
  return c[3] > c[1] and c[3] > 0.2
end

-- The draws of a trace by role, each list in draw order:
-- floors, cubes, reflected (cubes with a negative determinant), real
-- (cubes with a positive one).
function M.roles(trace)
  local r = {floors = {}, cubes = {}, reflected = {}, real = {}}
  for _, d in ipairs(trace.draws) do
    if is_floor(d) then
      r.floors[#r.floors + 1] = d
    elseif is_cube(d) then
      r.cubes[#r.cubes + 1] = d
      local list = d.modelview_determinant < 0 and r.reflected or r.real
      list[#list + 1] = d
    end
  end
  return r
end

-- Where a draw is in the student's display(): the outermost line of its
-- call chain (drawFloor() is called at that line), else its own line.
function M.line(d)
  return d.lines[#d.lines] or d.line
end

-- "the reflected cube (line 94)"
function M.describe(d, roles)
  local what = "a draw"
  if is_floor(d) then what = "the floor"
  elseif is_cube(d) then what = d.modelview_determinant < 0 and "the reflected cube" or "the real cube" end
  return ("%s (line %d)"):format(what, M.line(d))
end

-- The stencil pass: the floor draws before the first reflected cube that
-- write the stencil buffer or draw no colour (a floor blended before the
-- reflection is not part of it); failing those, the first floor draw.
function M.stencil_pass(roles)
  local first = roles.reflected[1]
  local out = {}
  for _, d in ipairs(roles.floors) do
    if (not first or d.index < first.index) and (d.changed_stencil > 0 or M.color_writes_off(d)) then
      out[#out + 1] = d
    end
  end
  if #out == 0 and roles.floors[1] and (not first or roles.floors[1].index < first.index) then
    out[1] = roles.floors[1]
  end
  return out
end

function M.color_writes_off(d)
  local m = d.state.GL_COLOR_WRITEMASK
  return not (m[1] or m[2] or m[3] or m[4])
end

function M.color_writes_on(d)
  local m = d.state.GL_COLOR_WRITEMASK
  return m[1] and m[2] and m[3] and m[4]
end

-- A pixel where the floor's red is blended over the cube's blue: red and
-- blue both clearly there and little green (the floor over the white
-- background is (255, 102, 102): its green gives it away).
function M.is_floor_over_cube(r, g, b)
  return r > 110 and r < 215 and b > 35 and g < 70
end

-- The floor's top in the stencil buffer, drawn as one quad with the lab's
-- floor size: what "the floor's top" means for the stencil checks.
M.FLOOR_FOOTPRINT = [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)
function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST)
  glStencilFunc(GL_ALWAYS, 1, 255)
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
  glEnable(GL_CULL_FACE)
  glBegin(GL_QUADS)
  glVertex3f(-1.5, 0, -1.5)
  glVertex3f(-1.5, 0, 1.5)
  glVertex3f(1.5, 0, 1.5)
  glVertex3f(1.5, 0, -1.5)
  glEnd()
end
]]

function M.floor_footprint(view)
  view = view or M.ABOVE
  local frame, err = gs.render("floor_footprint.lua", {source = M.FLOOR_FOOTPRINT, size = M.SIZE,
                                                       eye = view.eye, target = view.target})
  assert(frame, err and err.message)
  return frame
end

return M
