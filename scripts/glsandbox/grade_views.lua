-- Views placed around what the reference draws: the default spec's cameras,
-- and any spec view given as {elevation =, azimuth =} instead of an eye.
--
-- The reference is rendered once from a known camera with the trace on; the
-- trace holds each draw's object-space box and modelview, so the world box
-- of every draw (the reflected geometry under the floor included) is known
-- without reading a pixel. The mirror plane is the largest flat draw (the
-- floor), "up" is the side of it holding the unmirrored geometry.
--
-- The views move the host's camera, so they need a reference that asks
-- for it (camera{} with the default up of +y). With a reference that has
-- none, or whose display() loads its own modelview, measure() says so and
-- the grader grades the script's own view instead (M.OWN).

local gs = require "glsandbox"
local T = require "glsandbox.grade_trace"
local W = require "glsandbox.grade_world"

local M = {}

-- Above at two azimuths, one grazing the floor, one from below: degrees
-- above the mirror plane and around its normal (0 = towards +z).
M.DEFAULT = {
  {name = "above-1", elevation = 35, azimuth = 30, label = "from above (azimuth 30°, elevation 35°)"},
  {name = "above-2", elevation = 55, azimuth = 150, label = "from above (azimuth 150°, elevation 55°)"},
  {name = "grazing", elevation = 4, azimuth = 270, label = "grazing the floor (elevation 4°)"},
  {name = "below", elevation = -35, azimuth = 90, label = "from below the floor (elevation -35°)"},
}

-- The one view of a reference without a host camera: the script's own.
M.OWN = {name = "own", label = "the script's own view", own = true}

-- The camera of the measuring render: its inverse view is a translation.
local PROBE = {eye = {0, 0, 10}, target = {0, 0, 0}}
local FALLBACK_RADIUS = 2
local MARGIN = 1.1   -- room around the scene's box in a placed view

local function union(a, b)
  if not a then return {table.unpack(b)} end
  return {math.min(a[1], b[1]), math.min(a[2], b[2]), math.min(a[3], b[3]),
          math.max(a[4], b[4]), math.max(a[5], b[5]), math.max(a[6], b[6])}
end

-- The perspective in force: vertical field of view (degrees), near, far;
-- nil for an orthographic projection.
local function perspective(p)
  if not p or math.abs(p[16]) > 1e-9 or p[6] == 0 then return nil end
  local fovy = 2 * math.deg(math.atan(1 / p[6]))
  local near = p[15] / (p[11] - 1)
  local far = p[15] / (p[11] + 1)
  return {fovy = fovy, aspect = p[6] / p[1], near = near, far = far}
end

-- Measures the reference: returns {target, radius, axis, up_sign, box,
-- floor_box, lens, warnings} or nil, err.
function M.measure(reference, render_opts)
  local opts = {}
  for k, v in pairs(render_opts) do opts[k] = v end
  opts.eye, opts.target, opts.trace = PROBE.eye, PROBE.target, true
  local frame, _, extras = gs.render(reference, opts)
  if not frame or extras.camera ~= "script" then return M.measure_own(reference, render_opts) end
  local t = T.wrap(frame:trace(), PROBE)
  local info = {warnings = {}, stencil_bits = frame.stencil_bits, depth_bits = frame.depth_bits,
                mouse_callback = extras.mouse_callback}
  local scene, floor, floor_area, floor_axis
  local boxes = {}
  for _, d in ipairs(t.draws) do
    local b = t:box(d)
    if b then
      boxes[#boxes + 1] = {draw = d, box = b}
      scene = union(scene, b)
    end
  end
  if scene then
    local size = math.max(T.box_size(scene), 1e-9)
    for _, e in ipairs(boxes) do
      if not T.mirrored(e.draw) then
        local b = e.box
        local ext = {b[4] - b[1], b[5] - b[2], b[6] - b[3]}
        for axis = 1, 3 do
          local o1, o2 = ext[axis % 3 + 1], ext[(axis + 1) % 3 + 1]
          if ext[axis] <= 1e-4 * size and o1 > 0 and o2 > 0 and (not floor_area or o1 * o2 > floor_area) then
            floor, floor_area, floor_axis = b, o1 * o2, axis
          end
        end
      end
    end
  end
  if not scene then
    info.warnings[#info.warnings + 1] = reference .. ": the reference's draws have no glVertex geometry the " ..
      "trace can see (display lists or GLUT shapes), so the default views assume a scene of radius " ..
      FALLBACK_RADIUS .. " around the origin; give views in a spec to place them yourself"
    scene = {-FALLBACK_RADIUS, -FALLBACK_RADIUS, -FALLBACK_RADIUS, FALLBACK_RADIUS, FALLBACK_RADIUS, FALLBACK_RADIUS}
  end
  info.box = scene
  info.axis = floor_axis or 2
  local plane_box = floor or scene
  info.floor_box = floor
  info.target = {(plane_box[1] + plane_box[4]) / 2, (plane_box[2] + plane_box[5]) / 2, (plane_box[3] + plane_box[6]) / 2}
  -- Up is the side of the plane with the unmirrored, non-flat geometry.
  info.up_sign = 1
  local a = info.axis
  local above, below = 0, 0
  for _, e in ipairs(boxes) do
    if not T.mirrored(e.draw) and e.box ~= floor then
      local c = (e.box[a] + e.box[a + 3]) / 2 - info.target[a]
      if c > 0 then above = above + 1 elseif c < 0 then below = below + 1 end
    end
  end
  if below > above then info.up_sign = -1 end
  local r = 0
  for i = 0, 7 do
    local corner = {i & 1 == 0 and scene[1] or scene[4], i & 2 == 0 and scene[2] or scene[5], i & 4 == 0 and scene[3] or scene[6]}
    local d2 = 0
    for k = 1, 3 do d2 = d2 + (corner[k] - info.target[k]) ^ 2 end
    r = math.max(r, math.sqrt(d2))
  end
  info.radius = r > 0 and r or FALLBACK_RADIUS
  local first = t.draws[1]
  info.lens = first and perspective(first.state.GL_PROJECTION_MATRIX)
  info.probe_modelview = first and first.state.GL_MODELVIEW_MATRIX
  return info
end

-- A reference the host's camera can't move: its own view is graded.
function M.measure_own(reference, render_opts)
  local frame, err, extras = gs.render(reference, render_opts)
  if not frame then return nil, err end
  local why = extras.camera == "script"
    and "loads its own modelview in display(), which replaces the host's camera every frame"
    or "asks for no camera{}, so it draws with its own matrices (GL's identity where it sets none, as in C)"
  return {own_view = true, stencil_bits = frame.stencil_bits, depth_bits = frame.depth_bits,
          mouse_callback = extras.mouse_callback,
          warnings = {reference .. ": the reference " .. why .. "; views placed around the scene move that " ..
            "camera, so the grader grades the script's own view instead. Add camera{} to the reference for " ..
            "the default views, or give views with an eye in a spec"}}
end

-- Warns when the reference ignores the host camera: its first draw has the
-- same modelview from two different eyes.
function M.check_camera(info, trace, reference)
  local first = trace.draws[1]
  if not (first and info.probe_modelview) then return end
  local same = true
  for i = 1, 16 do
    if math.abs(first.state.GL_MODELVIEW_MATRIX[i] - info.probe_modelview[i]) > 1e-6 then same = false end
  end
  if same then
    info.warnings[#info.warnings + 1] = reference .. ": the reference loads its own modelview, so the views' " ..
      "eyes have no effect and every view shows the same picture; leave the camera to camera{}"
  end
end

-- The distance from the target at which every corner of the scene's box
-- is inside a view looking along -dir with half-angles tan_y, tan_x.
local function fit_distance(info, dir, tan_y, tan_x)
  local f = {-dir[1], -dir[2], -dir[3]}
  local s = T.normalize(T.cross(f, {0, 1, 0}))
  if not s then return nil end
  local u = T.cross(s, f)
  local b, c0 = info.box, info.target
  local d = 0
  for i = 0, 7 do
    local c = {(i & 1 == 0 and b[1] or b[4]) - c0[1], (i & 2 == 0 and b[2] or b[5]) - c0[2],
               (i & 4 == 0 and b[3] or b[6]) - c0[3]}
    local along = c[1] * dir[1] + c[2] * dir[2] + c[3] * dir[3]
    local x = math.abs(c[1] * s[1] + c[2] * s[2] + c[3] * s[3])
    local y = math.abs(c[1] * u[1] + c[2] * u[2] + c[3] * u[3])
    d = math.max(d, along + x / tan_x, along + y / tan_y)
  end
  return d
end

-- An eye for {elevation, azimuth[, distance]} around the measured scene:
-- as near as keeps the whole box in view (with a margin), and between the
-- near and far planes.
function M.place(view, info, width, height)
  local lens = info.lens
  local a = info.axis
  local u1, u2 = a % 3 + 1, (a + 1) % 3 + 1        -- the plane's two axes
  if a == 2 then u1, u2 = 1, 3 end                 -- azimuth 0 is +z, 90 is +x for a floor
  local el, az = math.rad(view.elevation or 30), math.rad(view.azimuth or 0)
  local dir = {0, 0, 0}
  dir[a] = math.sin(el) * info.up_sign
  dir[u1] = math.cos(el) * math.sin(az)
  dir[u2] = math.cos(el) * math.cos(az)
  -- A view straight along the camera's up (+y) has no defined "up":
  -- tip it a little.
  if math.abs(dir[2]) > 0.999 then
    dir = T.normalize({dir[1] + 0.05, dir[2], dir[3]})
  end
  local distance = view.distance
  if not distance then
    if lens then
      local tan_y = math.tan(math.rad(lens.fovy) / 2)
      distance = fit_distance(info, dir, tan_y, tan_y * width / height)
    end
    distance = (distance or 3 * info.radius) * MARGIN
    if lens then
      -- Keep the whole scene between the near and far planes.
      local far_room = lens.far * 0.98 - info.radius
      if distance > far_room and far_room > lens.near + info.radius then distance = far_room end
      if distance < lens.near + info.radius then distance = lens.near * 1.02 + info.radius end
    end
  end
  local eye = {}
  for k = 1, 3 do eye[k] = info.target[k] + distance * dir[k] end
  return eye, {table.unpack(info.target)}
end

-- The eye rotated by `degrees` about the vertical (+y) through the target:
-- another camera position for a spec with a single view.
local function orbit(eye, target, degrees)
  local a = math.rad(degrees)
  local x, z = eye[1] - target[1], eye[3] - target[3]
  return {target[1] + x * math.cos(a) + z * math.sin(a), eye[2], target[3] - x * math.sin(a) + z * math.cos(a)}
end

-- The cameras of the frames before view i is graded, when its spec gives
-- no path: the views listed before it (cyclically), as a student orbiting
-- in the window comes to a view from another one. A lone view comes from
-- itself turned a quarter around the vertical. Own views have no host
-- camera to move: their earlier frames are the same view (no path).
function M.path_before(placed, i)
  local v = placed[i]
  if v.own or (v.frames or 1) <= 1 then return nil end
  local n, path = #placed, {}
  local target = v.target or {0, 0, 0}   -- an eye without a target looks at the origin (camera{}'s default)
  for k = 1, v.frames - 1 do
    local back = v.frames - k             -- frames before the graded one
    local j = ((i - 1 - back) % n) + 1
    local from = placed[j]
    if j == i or from.own or not from.eye then
      path[k] = {eye = orbit(v.eye, target, 90 * back), target = {table.unpack(target)}}
    else
      path[k] = {eye = {table.unpack(from.eye)}, target = {table.unpack(from.target or {0, 0, 0})}}
    end
  end
  return path
end

-- {====== clicks for the default views of a reference that picks

M.MAX_CLICK_VIEWS = 4

-- Where each of the reference's draws is on screen: the window pixel (y
-- from the top, as GLUT gives it) of its object-space box's centre, through
-- its modelview and projection, over the whole window; only where the
-- frame shows something (its depth is not the cleared depth), moved, when
-- it is near an edge, to the nearest pixel well inside one surface (the
-- same colour and a smooth depth CLICK_MARGIN pixels around: a pick region
-- of a few pixels and a one-pixel read then agree), and at most
-- MAX_CLICK_VIEWS of them, each some pixels from the others. Then a pixel
-- showing nothing, for a click beside every object: a corner's, or nil.
M.CLICK_MARGIN = 3
local CLICK_SEARCH = 10

function M.click_points(frame, trace)
  local w, h = frame.width, frame.height
  local function shows(x, y)
    return frame.depth_bits == 0 or frame:depth(x, h - 1 - y) < 1
  end
  local function inside(x, y)
    local m = M.CLICK_MARGIN
    if x < m or y < m or x >= w - m or y >= h - m or not shows(x, y) then return false end
    local r0, g0, b0 = frame:pixel(x, h - 1 - y)
    local d0 = frame.depth_bits > 0 and frame:depth(x, h - 1 - y)
    for dy = -m, m do
      for dx = -m, m do
        local r, g, b = frame:pixel(x + dx, h - 1 - y - dy)
        if math.abs(r - r0) > 8 or math.abs(g - g0) > 8 or math.abs(b - b0) > 8 then return false end
        if d0 and math.abs(frame:depth(x + dx, h - 1 - y - dy) - d0) > 0.005 then return false end
      end
    end
    return true
  end
  local function settle(x, y)
    for r = 0, CLICK_SEARCH do
      for dy = -r, r do
        for dx = -r, r do
          if math.max(math.abs(dx), math.abs(dy)) == r and inside(x + dx, y + dy) then return x + dx, y + dy end
        end
      end
    end
    return nil
  end
  local points = {}
  for _, d in ipairs(trace.draws) do
    local b, st = d.bounds, d.state
    if b and d.vertices > 0 and #points < M.MAX_CLICK_VIEWS then
      local clip = {W.apply(W.mul(st.GL_PROJECTION_MATRIX, st.GL_MODELVIEW_MATRIX), (b[1] + b[4]) / 2,
                            (b[2] + b[5]) / 2, (b[3] + b[6]) / 2)}
      if clip[4] > 0 then
        local x, y = settle(math.floor((clip[1] / clip[4] + 1) / 2 * w), math.floor((1 - clip[2] / clip[4]) / 2 * h))
        local apart = x ~= nil
        for _, p in ipairs(apart and points or {}) do
          if math.abs(p.x - x) < 3 and math.abs(p.y - y) < 3 then apart = false end
        end
        if apart then points[#points + 1] = {x = x, y = y} end
      end
    end
  end
  local nothing
  if frame.depth_bits > 0 then
    for _, p in ipairs({{1, 1}, {w - 2, 1}, {1, h - 2}, {w - 2, h - 2}}) do
      if not nothing and not shows(p[1], p[2]) then nothing = {x = p[1], y = p[2]} end
    end
  end
  return points, nothing
end

-- }======

return M
