-- The state trace of one render (frame:trace()) seen the way grading rules
-- need it: which draws mirror, which write the stencil buffer, whether a
-- draw's stencil test confines it to the marked pixels, and where each draw
-- is in world space and in the student's code.
--
-- Rules judge what GL was asked to do, not how the code spelled it, so a
-- correct variant passes however it is written: another stencil reference
-- value, GL_ALWAYS instead of GL_GREATER in the marking pass, glMultMatrixf
-- instead of glScalef, state reset in another order.

local M = {}

local STENCIL_MAX = 255   -- glsandbox's stencil buffers have 8 bits

-- {====== stencil arithmetic, as the GL spec defines it

local COMPARE = {
  GL_NEVER = function() return false end,
  GL_LESS = function(ref, s) return ref < s end,
  GL_LEQUAL = function(ref, s) return ref <= s end,
  GL_GREATER = function(ref, s) return ref > s end,
  GL_GEQUAL = function(ref, s) return ref >= s end,
  GL_EQUAL = function(ref, s) return ref == s end,
  GL_NOTEQUAL = function(ref, s) return ref ~= s end,
  GL_ALWAYS = function() return true end,
}

-- Would a pixel holding `value` pass this draw's stencil test? (A disabled
-- test passes everything.)
function M.stencil_passes(state, value)
  if not state.GL_STENCIL_TEST then return true end
  local compare = COMPARE[state.GL_STENCIL_FUNC]
  if not compare then return true end
  local mask = state.GL_STENCIL_VALUE_MASK & STENCIL_MAX
  local ref = math.max(0, math.min(STENCIL_MAX, state.GL_STENCIL_REF))
  return compare(ref & mask, value & mask)
end

local function apply_op(op, value, ref)
  if op == "GL_ZERO" then return 0
  elseif op == "GL_REPLACE" then return ref
  elseif op == "GL_INCR" then return math.min(value + 1, STENCIL_MAX)
  elseif op == "GL_DECR" then return math.max(value - 1, 0)
  elseif op == "GL_INVERT" then return ~value & STENCIL_MAX
  elseif op == "GL_INCR_WRAP" then return (value + 1) & STENCIL_MAX
  elseif op == "GL_DECR_WRAP" then return (value - 1) & STENCIL_MAX
  end
  return value  -- GL_KEEP
end

-- The stencil value a pixel holding `value` has after this draw covers it,
-- the depth test passing (as it does for the first thing drawn after a
-- clear, or with the depth test off).
function M.stencil_after(state, value)
  if not state.GL_STENCIL_TEST then return value end
  local ref = math.max(0, math.min(STENCIL_MAX, state.GL_STENCIL_REF))
  local op = M.stencil_passes(state, value) and state.GL_STENCIL_PASS_DEPTH_PASS or state.GL_STENCIL_FAIL
  local written = apply_op(op, value, ref)
  local wm = state.GL_STENCIL_WRITEMASK & STENCIL_MAX
  return (value & ~wm & STENCIL_MAX) | (written & wm)
end

-- }======

-- {====== one draw's state in words

function M.mirrored(d)
  return (d.modelview_determinant or 0) < 0
end

function M.writes_color(d)
  local m = d.state.GL_COLOR_WRITEMASK
  return m[1] or m[2] or m[3]
end

-- Marks pixels of a cleared (zero) stencil buffer.
function M.marks_stencil(d)
  return M.stencil_after(d.state, 0) ~= 0
end

-- Is the side of a surface wound counter-clockwise in its own coordinates
-- (a floor's top, by the lab's convention) culled, kept, or both/neither?
-- Mirroring (a negative determinant) flips what the window sees.
function M.culling(d)
  local s = d.state
  if not s.GL_CULL_FACE then return "off" end
  local ccw_is_front = (s.GL_FRONT_FACE ~= "GL_CW") == not M.mirrored(d)
  local mode = s.GL_CULL_FACE_MODE
  if mode == "GL_FRONT_AND_BACK" then return "all" end
  local culls_ccw = (mode == "GL_FRONT") == ccw_is_front
  return culls_ccw and "top" or "bottom"
end

-- }======

-- {====== matrices: GL's column-major 4x4

local function transform(m, x, y, z)
  return m[1] * x + m[5] * y + m[9] * z + m[13],
         m[2] * x + m[6] * y + m[10] * z + m[14],
         m[3] * x + m[7] * y + m[11] * z + m[15]
end

local function sub(a, b) return {a[1] - b[1], a[2] - b[2], a[3] - b[3]} end
local function cross(a, b)
  return {a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1]}
end
local function normalize(a)
  local n = math.sqrt(a[1] ^ 2 + a[2] ^ 2 + a[3] ^ 2)
  if n == 0 or n ~= n then return nil end
  return {a[1] / n, a[2] / n, a[3] / n}
end
M.cross, M.normalize = cross, normalize

-- The inverse of gluLookAt(eye, target, up) as a column-major matrix: eye
-- coordinates back to world coordinates.
function M.inverse_look_at(eye, target, up)
  up = up or {0, 1, 0}
  local f = normalize(sub(target, eye))
  local s = f and normalize(cross(f, up))
  if not s then return nil end
  local u = cross(s, f)
  return {s[1], s[2], s[3], 0, u[1], u[2], u[3], 0, -f[1], -f[2], -f[3], 0, eye[1], eye[2], eye[3], 1}
end

-- A draw's box {min xyz, max xyz} after `to_world` (the inverse view),
-- or nil for a draw whose vertices the trace did not see (display lists,
-- GLUT shapes).
function M.box(d, to_world)
  if not d.bounds then return nil end
  local b, m = d.bounds, d.state.GL_MODELVIEW_MATRIX
  local lo, hi = {math.huge, math.huge, math.huge}, {-math.huge, -math.huge, -math.huge}
  for i = 0, 7 do
    local x = i & 1 == 0 and b[1] or b[4]
    local y = i & 2 == 0 and b[2] or b[5]
    local z = i & 4 == 0 and b[3] or b[6]
    local p = {transform(m, x, y, z)}
    -- A projective modelview (a shadow matrix squashing the draw onto a
    -- plane) leaves w ~= 1: the point is where x/w, y/w, z/w is.
    local w = m[4] * x + m[8] * y + m[12] * z + m[16]
    if w ~= 1 and w ~= 0 then p = {p[1] / w, p[2] / w, p[3] / w} end
    if to_world then p = {transform(to_world, p[1], p[2], p[3])} end
    for k = 1, 3 do
      lo[k] = math.min(lo[k], p[k])
      hi[k] = math.max(hi[k], p[k])
    end
  end
  return {lo[1], lo[2], lo[3], hi[1], hi[2], hi[3]}
end

-- A plane {a, b, c, d} as GL keeps it (in eye coordinates) in the world,
-- scaled to a unit normal: the world point x is on its kept side when
-- eye(x) is, so n_world = R n_eye and d_world = d_eye - n_world . t for the
-- inverse view's rotation R and the eye's position t. Without to_world it
-- is only scaled. nil for a plane with no normal.
function M.world_plane(eq, to_world)
  local m, n = to_world, {eq[1], eq[2], eq[3]}
  if m then
    n = {m[1] * eq[1] + m[5] * eq[2] + m[9] * eq[3],
         m[2] * eq[1] + m[6] * eq[2] + m[10] * eq[3],
         m[3] * eq[1] + m[7] * eq[2] + m[11] * eq[3]}
  end
  local len = math.sqrt(n[1] ^ 2 + n[2] ^ 2 + n[3] ^ 2)
  if len == 0 or len ~= len then return nil end
  local d = eq[4] - (m and (n[1] * m[13] + n[2] * m[14] + n[3] * m[15]) or 0)
  return {n[1] / len, n[2] / len, n[3] / len, d / len}
end

-- Are two unit planes the same (sign 1) or the same with the halves
-- swapped (sign -1)?
function M.same_plane(a, b, sign)
  for k = 1, 4 do
    if math.abs(a[k] - (sign or 1) * b[k]) > 0.01 then return false end
  end
  return true
end

-- "-0.58 x - 0.66 y + 0.48 z >= 0", "y >= 0": the kept half of a plane.
function M.describe_plane(p)
  local out = ""
  for k, name in ipairs({"x", "y", "z", ""}) do
    local size = math.abs(p[k])
    if size >= 0.005 then
      local text = (math.abs(size - 1) < 0.005 and name ~= "") and name
        or ("%.2f%s%s"):format(size, name ~= "" and " " or "", name)
      if out == "" then out = (p[k] < 0 and "-" or "") .. text
      else out = out .. (p[k] < 0 and " - " or " + ") .. text end
    end
  end
  return (out == "" and "0" or out) .. " >= 0"
end

-- Largest distance between corresponding faces of two boxes.
function M.box_distance(a, b)
  local d = 0
  for i = 1, 6 do d = math.max(d, math.abs(a[i] - b[i])) end
  return d
end

function M.box_size(b)
  return math.sqrt((b[4] - b[1]) ^ 2 + (b[5] - b[2]) ^ 2 + (b[6] - b[3]) ^ 2)
end

-- }======

-- {====== a whole trace

local Trace = {}
Trace.__index = Trace

-- trace: frame:trace(); view: {eye=, target=} it was rendered from (world
-- boxes need it); lines: the script's source lines, to name call sites.
function M.wrap(trace, view, lines)
  local t = setmetatable({draws = trace.draws or {}, clears = trace.clears or {}, truncated = trace.truncated,
                          lines = lines or {}}, Trace)
  if view and view.eye and view.target then t.to_world = M.inverse_look_at(view.eye, view.target) end
  return t
end

function Trace:select(pred, from)
  local out = {}
  for i = from or 1, #self.draws do
    if pred(self.draws[i]) then out[#out + 1] = self.draws[i] end
  end
  return out
end

function Trace:mirrored() return self:select(M.mirrored) end

-- The marking pass: draws that write non-zero stencil values into a cleared
-- buffer.
function Trace:stencil_pass() return self:select(M.marks_stencil) end

-- The value the marking pass leaves in the pixels it covers, or nil when
-- nothing marks.
function Trace:marked_value()
  local v = 0
  for _, d in ipairs(self.draws) do
    if M.marks_stencil(d) then v = M.stencil_after(d.state, v) end
  end
  return v ~= 0 and v or nil
end

-- Index of the last draw matching pred, or 0.
function Trace:last(pred)
  for i = #self.draws, 1, -1 do
    if pred(self.draws[i]) then return i end
  end
  return 0
end

-- Draws after the last marking draw and after the last mirrored draw.
function Trace:after_stencil_pass()
  local i = self:last(M.marks_stencil)
  if i == 0 then return {} end
  return self:select(function() return true end, i + 1)
end

function Trace:after_reflection()
  local i = self:last(M.mirrored)
  if i == 0 then return {} end
  return self:select(function(d) return not M.mirrored(d) end, i + 1)
end

-- The draws a spec test can render on their own (its `draws`): each
-- script's own, found in its own trace, so a correct variant drawing them
-- another way still has them.
M.ROLES = {
  mirrored = function(t) return t:mirrored() end,
  stencil_pass = function(t) return t:stencil_pass() end,
  after_reflection = function(t) return t:after_reflection() end,
  blended = function(t) return t:select(function(d) return d.state.GL_BLEND and not M.mirrored(d) end) end,
}

-- The frame's draw numbers of the draws in any of the roles, in order.
function Trace:role_indices(roles)
  local keep = {}
  for _, r in ipairs(roles) do
    for _, d in ipairs(M.ROLES[r](self)) do keep[d.index] = true end
  end
  local out = {}
  for i in pairs(keep) do out[#out + 1] = i end
  table.sort(out)
  return out
end

function Trace:box(d)
  return M.box(d, self.to_world)
end

-- The clip planes enabled for a draw: {number = i (GL_CLIP_PLANE0 + i),
-- world = its unit plane in world coordinates, eye = the same in eye
-- coordinates, as GL keeps it}, in GL's order.
function Trace:clip_planes(d)
  local out = {}
  for i, p in ipairs(d.state.clip_planes or {}) do
    local w = p.enabled and p.equation and M.world_plane(p.equation, self.to_world)
    if w then out[#out + 1] = {number = i - 1, world = w, eye = M.world_plane(p.equation)} end
  end
  return out
end

-- The world plane the reflection is clipped with (the first enabled for a
-- mirrored draw), or nil.
function Trace:reflection_clip()
  for _, d in ipairs(self:mirrored()) do
    local planes = self:clip_planes(d)
    if planes[1] then return planes[1].world end
  end
end

-- "drawCube() at line 86": the call in the outermost function (display())
-- that led to the draw, read from the script's own line.
function Trace:where(d)
  local lines = d.lines or {}
  local line = lines[#lines] or d.line
  if not line or line == 0 then return "a draw" end
  local text = self.lines[line]
  local call = text and text:match("^%s*([%a_][%w_%.:]*)%s*%(")
  if #lines > 1 and call and not call:match("^gl") then
    return ("%s() at line %d"):format(call, line)
  end
  return ("the draw at line %d"):format(line)
end

-- }======

-- {====== what the frame's glClear calls really clear

M.BUFFERS = {
  stencil = {bit = "GL_STENCIL_BUFFER_BIT", mask_off = function(c) return c.GL_STENCIL_WRITEMASK & STENCIL_MAX == 0 end},
  depth = {bit = "GL_DEPTH_BUFFER_BIT", mask_off = function(c) return not c.GL_DEPTH_WRITEMASK end},
  color = {bit = "GL_COLOR_BUFFER_BIT", mask_off = function(c)
    local m = c.GL_COLOR_WRITEMASK
    return not (m[1] or m[2] or m[3])
  end},
}

-- How the frame treats a buffer before its first draw: "cleared", "masked"
-- (a glClear asked for it, but the write mask in force kept it from being
-- written), "not_asked" (glClear calls, none with its bit) or "no_clear".
-- The second result is the glClear that matters (the one that tried, or
-- the first one).
function Trace:clear_of(buffer)
  local b = M.BUFFERS[buffer]
  local masked
  for _, c in ipairs(self.clears) do
    if c.draws_before == 0 or #self.draws == 0 then
      if c.bits[b.bit] then
        if not b.mask_off(c) then return "cleared", c end
        masked = masked or c
      end
    end
  end
  if masked then return "masked", masked end
  if #self.clears == 0 then return "no_clear" end
  return "not_asked", self.clears[1]
end

-- "the glClear at line 67", or "glClear in clearAll() at line 12".
function Trace:where_clear(c)
  local lines = c.lines or {}
  local line = lines[#lines] or c.line
  if not line or line == 0 then return "your glClear" end
  local text = self.lines[line]
  local call = text and text:match("^%s*([%a_][%w_%.:]*)%s*%(")
  if #lines > 1 and call and not call:match("^gl") then
    return ("the glClear in %s() at line %d"):format(call, line)
  end
  return ("your glClear at line %d"):format(line)
end

-- }======

-- Lines of a text, for Trace:where.
function M.split_lines(text)
  local lines = {}
  for l in ((text or "") .. "\n"):gmatch("([^\n]*)\n") do lines[#lines + 1] = l end
  return lines
end

M.describe_blend = function(state)
  local short = function(f) return tostring(f or "?") end
  return ("glBlendFunc(%s, %s)"):format(short(state.GL_BLEND_SRC), short(state.GL_BLEND_DST))
end

M.describe_stencil_func = function(state)
  return ("glStencilFunc(%s, %d, %d)"):format(tostring(state.GL_STENCIL_FUNC), state.GL_STENCIL_REF,
    state.GL_STENCIL_VALUE_MASK)
end

return M
