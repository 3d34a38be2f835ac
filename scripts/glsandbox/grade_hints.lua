-- Trace rules for planar reflection through the stencil buffer and a clip
-- plane at the floor, each turned into a message a student can act on: what
-- their code asked GL to do, what that does to the picture, and the call
-- that fixes it.
--
-- A rule is {id, applies = function(ref), check = function(s, r, ctx)}:
--   applies(r)  is the technique there in the reference's trace at all (a
--               rule about the stencil pass means nothing for a lab without
--               one);
--   check(s, r, ctx) -> true | false, message  over the student's trace s
--               and the reference's r (both from grade_trace.wrap, rendered
--               from the same view); ctx.words names the lab's things;
--   requires(s, r, ctx) -> true | false, message  (optional) what the check
--               needs to mean anything, e.g. a stencil pass. As a graded
--               test, a rule whose requirement is missing fails with that
--               message (no points for a pass that isn't there); as a hint
--               it stays quiet, since another hint names what is missing.
-- The default spec keeps the rules that apply to the reference and that the
-- reference itself passes, so a rule can never fail every submission.

local T = require "glsandbox.grade_trace"

local M = {}

M.WORDS = {reflection = "reflection", floor = "floor"}

local function fill(text, ctx, extra)
  local words = setmetatable(extra or {}, {__index = function(_, k)
    return (ctx.words or {})[k] or M.WORDS[k] or k
  end})
  return (text:gsub("{(%w+)}", function(k) return tostring(words[k]) end))
end

local function all(list, pred)
  for _, d in ipairs(list) do
    if not pred(d) then return false, d end
  end
  return true
end

local function confined(d, marked)
  return T.stencil_passes(d.state, marked) and not T.stencil_passes(d.state, 0)
end

local function everywhere(d, marked)
  return T.stencil_passes(d.state, 0) and T.stencil_passes(d.state, marked)
end

local AXES = {"x", "y", "z"}

local function needs_reflection(s, _, ctx)
  if #s:mirrored() > 0 then return true end
  return false, fill("there is no mirrored draw, so there is no {reflection} to check yet", ctx)
end

local function needs_stencil_pass(s, _, ctx)
  if #s:stencil_pass() > 0 then return true end
  return false, fill("nothing marks the stencil buffer, so there is no stencil pass to check yet: draw the " ..
    "{floor} with the stencil test on and glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)", ctx)
end

-- The stencil test used at all (a stencil mask left off can stop the
-- marking, yet the test is there to be left on).
local function needs_stencil_use(s, r, ctx)
  local ok, message = needs_reflection(s, r, ctx)
  if not ok then return ok, message end
  for _, d in ipairs(s.draws) do
    if d.state.GL_STENCIL_TEST then return true end
  end
  return needs_stencil_pass(s, r, ctx)
end

M.rules = {}

local function rule(r)
  M.rules[#M.rules + 1] = r
  M[r.id] = r
  return r
end

-- What a buffer left uncleared does to the next frame, seen from a camera
-- that moved.
local STALE = {
  stencil = "each frame starts with the stencil marks of the frame before: once the camera moves, the " ..
    "{reflection} also shows where the {floor} used to be",
  depth = "each frame is depth-tested against the depths the frame before left: once the camera moves, parts " ..
    "of the scene hide behind things no longer there",
}
local MASK_CALL = {stencil = "glStencilMask(0xFF)", depth = "glDepthMask(GL_TRUE)"}
local MASK_OFF = {stencil = "glStencilMask(0)", depth = "glDepthMask(GL_FALSE)"}

-- A buffer no draw of the frame reads can stay stale harmlessly (the lab
-- before its stencil step).
local READS = {
  stencil = function(d) return d.state.GL_STENCIL_TEST end,
  depth = function(d) return d.state.GL_DEPTH_TEST end,
}

-- Does the frame clear `buffer` before it draws, as the reference does? A
-- buffer left uncleared shows only from the second frame on.
local function cleared_rule(buffer)
  local bit = T.BUFFERS[buffer].bit
  return rule {
    id = buffer .. "_cleared",
    applies = function(r) return r:clear_of(buffer) == "cleared" end,
    check = function(s, _, ctx)
      local how, c = s:clear_of(buffer)
      if how == "cleared" or #s:select(READS[buffer]) == 0 then return true end
      if how == "no_clear" then
        return false, fill(("display() calls no glClear before it draws, so the %s buffer is never cleared and " ..
          "%s. Start display() with glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)")
          :format(buffer, STALE[buffer]), ctx)
      elseif how == "not_asked" then
        return false, fill(("%s does not clear the %s buffer (it has no %s), so %s. Add %s to it")
          :format(s:where_clear(c), buffer, bit, STALE[buffer], bit), ctx)
      end
      return false, fill(("%s asks for the %s buffer, but %s is still in force from the frame before and " ..
        "glClear writes only what the mask lets through, so %s. Call %s again before the glClear (or at the " ..
        "end of display())"):format(s:where_clear(c), buffer, MASK_OFF[buffer], STALE[buffer], MASK_CALL[buffer]), ctx)
    end,
  }
end
cleared_rule("depth")
cleared_rule("stencil")

rule {
  id = "has_reflection",
  applies = function(r) return #r:mirrored() > 0 end,
  check = function(s, _, ctx)
    if #s:mirrored() > 0 then return true end
    return false, fill("your scene has no mirrored draw, so there is no {reflection}: draw it a second time " ..
      "between glPushMatrix() and glPopMatrix(), after glScalef(1, -1, 1)", ctx)
  end,
}

rule {
  id = "reflection_placed",
  requires = needs_reflection,
  applies = function(r)
    for _, d in ipairs(r:mirrored()) do
      if r:box(d) then return true end
    end
    return false
  end,
  check = function(s, r, ctx)
    local mine = s:mirrored()
    if #mine == 0 then return true end
    for _, d in ipairs(mine) do
      if not s:box(d) then return true end  -- a display list: its vertices are not traced
    end
    for _, want in ipairs(r:mirrored()) do
      local wb = r:box(want)
      if wb then
        local tolerance = 0.02 * math.max(T.box_size(wb), 1e-6)
        local best, best_d
        for _, d in ipairs(mine) do
          local dist = T.box_distance(s:box(d), wb)
          if not best or dist < best then best, best_d = dist, d end
        end
        if best > tolerance then
          local got = s:box(best_d)
          local axis, worst = 1, -1
          for k = 1, 3 do
            local e = math.max(math.abs(got[k] - wb[k]), math.abs(got[k + 3] - wb[k + 3]))
            if e > worst then axis, worst = k, e end
          end
          local a = AXES[axis]
          return false, fill(("your {reflection} (%s) is not where the mirror image belongs: it spans " ..
            "%s = %.2f..%.2f, the mirror image through the {floor} spans %s = %.2f..%.2f. Mirror through the " ..
            "{floor}'s plane: with the {floor} at y = 0 that is glScalef(1, -1, 1)"):format(s:where(best_d), a,
            got[axis], got[axis + 3], a, wb[axis], wb[axis + 3]), ctx)
        end
      end
    end
    return true
  end,
}

rule {
  id = "reflection_confined",
  requires = needs_reflection,
  applies = function(r)
    local marked = r:marked_value()
    if not marked or #r:mirrored() == 0 then return false end
    return (all(r:mirrored(), function(d) return confined(d, marked) end))
  end,
  check = function(s, _, ctx)
    local marked = s:marked_value()
    for _, d in ipairs(s:mirrored()) do
      if T.writes_color(d) then
        local where = s:where(d)
        if not marked then
          -- A stencil mask left off from the frame before stops the marking
          -- too: stencil_cleared names that cause.
          if s:clear_of("stencil") == "masked" then return true end
          return false, fill(("nothing marks the stencil buffer before your {reflection} (%s), so no stencil " ..
            "test can keep it on the {floor}: draw the {floor} first with the stencil test on and " ..
            "glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)"):format(where), ctx)
        elseif not d.state.GL_STENCIL_TEST then
          return false, fill(("your {reflection} (%s) is drawn without the stencil test, so it shows outside " ..
            "the {floor} and from below: call glEnable(GL_STENCIL_TEST) and glStencilFunc(GL_EQUAL, %d, 3) " ..
            "before it"):format(where, marked), ctx)
        elseif T.stencil_passes(d.state, 0) then
          return false, fill(("the stencil test of your {reflection} (%s, %s) also passes where the {floor} " ..
            "is not marked, so it shows outside the {floor}: let it pass only where the stencil holds %d, " ..
            "glStencilFunc(GL_EQUAL, %d, 3)"):format(where, T.describe_stencil_func(d.state), marked, marked), ctx)
        elseif not T.stencil_passes(d.state, marked) then
          return false, fill(("the stencil test of your {reflection} (%s, %s) fails on the {floor}'s marked " ..
            "pixels, which hold %d, so the {reflection} is never drawn: glStencilFunc(GL_EQUAL, %d, 3)")
            :format(where, T.describe_stencil_func(d.state), marked, marked), ctx)
        end
      end
    end
    return true
  end,
}

rule {
  id = "marking_culls",
  requires = needs_stencil_pass,
  applies = function(r)
    local pass = r:stencil_pass()
    return #pass > 0 and (all(pass, function(d) return T.culling(d) == "bottom" end))
  end,
  check = function(s, _, ctx)
    for _, d in ipairs(s:stencil_pass()) do
      local c = T.culling(d)
      local where = s:where(d)
      if c == "off" then
        return false, fill(("your stencil pass (%s) draws the {floor} with culling off, so the {floor} seen " ..
          "from below is marked too and the {reflection} shows through it from below: call " ..
          "glEnable(GL_CULL_FACE) and glCullFace(GL_BACK) before it"):format(where), ctx)
      elseif c == "top" then
        return false, fill(("your stencil pass (%s) culls the {floor}'s top instead of its underside, so the " ..
          "{floor} is marked only when seen from below: glCullFace(GL_BACK) with glFrontFace(GL_CCW)")
          :format(where), ctx)
      elseif c == "all" then
        return false, fill(("your stencil pass (%s) culls both sides (GL_FRONT_AND_BACK), so nothing is " ..
          "marked and the {reflection} never shows: glCullFace(GL_BACK)"):format(where), ctx)
      end
    end
    return true
  end,
}

rule {
  id = "marking_writes_no_color",
  requires = needs_stencil_pass,
  applies = function(r)
    local pass = r:stencil_pass()
    return #pass > 0 and (all(pass, function(d) return not T.writes_color(d) end))
  end,
  check = function(s, _, ctx)
    for _, d in ipairs(s:stencil_pass()) do
      if T.writes_color(d) then
        return false, fill(("your stencil pass (%s) also draws into the colour buffer, so the {floor} is " ..
          "painted before the {reflection}: call glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE) " ..
          "before it"):format(s:where(d)), ctx)
      end
    end
    return true
  end,
}

rule {
  id = "color_mask_restored",
  requires = needs_stencil_pass,
  applies = function(r)
    local after = r:after_stencil_pass()
    return #after > 0 and (all(after, T.writes_color))
  end,
  check = function(s, _, ctx)
    local ok, d = all(s:after_stencil_pass(), T.writes_color)
    if ok then return true end
    return false, fill(("glColorMask is still off after your stencil pass, so %s and everything after it " ..
      "never reach the screen: call glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE) after the stencil pass")
      :format(s:where(d)), ctx)
  end,
}

rule {
  id = "depth_test_restored",
  requires = needs_stencil_pass,
  applies = function(r)
    local after = r:after_stencil_pass()
    return #after > 0 and (all(after, function(d) return d.state.GL_DEPTH_TEST end))
  end,
  check = function(s, _, ctx)
    local ok, d = all(s:after_stencil_pass(), function(x) return x.state.GL_DEPTH_TEST end)
    if ok then return true end
    return false, fill(("the depth test is off when %s is drawn after your stencil pass, so faces that " ..
      "should be hidden are drawn over nearer ones: call glEnable(GL_DEPTH_TEST) after the stencil pass")
      :format(s:where(d)), ctx)
  end,
}

rule {
  id = "stencil_off_after_reflection",
  requires = needs_stencil_use,
  applies = function(r)
    local after, marked = r:after_reflection(), r:marked_value() or 1
    return #after > 0 and (all(after, function(d) return everywhere(d, marked) end))
  end,
  check = function(s, _, ctx)
    local marked = s:marked_value() or 1
    local ok, d = all(s:after_reflection(), function(x) return everywhere(x, marked) end)
    if ok then return true end
    return false, fill(("the stencil test is still on when %s is drawn after your {reflection}, so it shows " ..
      "only where the {floor} was marked: call glDisable(GL_STENCIL_TEST) after the {reflection}")
      :format(s:where(d)), ctx)
  end,
}

-- {====== a reflection cut at the floor's plane (glClipPlane)

-- A unit plane as glClipPlane's table: "{0, -1, 0, 0}".
local function plane_call(p)
  local parts = {}
  for k = 1, 4 do
    local v = math.floor(p[k] * 100 + 0.5) / 100
    parts[k] = ("%g"):format(v == 0 and 0 or v)
  end
  return "{" .. table.concat(parts, ", ") .. "}"
end

local function parallel(a, b)
  local dot = a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
  return math.abs(math.abs(dot) - 1) < 1e-4
end

rule {
  id = "reflection_clipped",
  requires = needs_reflection,
  applies = function(r) return r:reflection_clip() ~= nil end,
  check = function(s, r, ctx)
    local want = r:reflection_clip()
    local call = plane_call(want)
    for _, d in ipairs(s:mirrored()) do
      local planes = T.writes_color(d) and s:clip_planes(d) or {}
      local kept = not T.writes_color(d)
      for _, p in ipairs(planes) do kept = kept or T.same_plane(p.world, want, 1) end
      if not kept then
        local where = s:where(d)
        if #planes == 0 then
          return false, fill(("your {reflection} (%s) is drawn with no clip plane enabled, so what is under the " ..
            "{floor} comes out above it in the mirror (the stencil cannot stop that: it stands over the " ..
            "{floor}'s own pixels). Give the plane with glClipPlane(GL_CLIP_PLANE0, %s) before the mirror's " ..
            "glScalef, and turn it on with glEnable(GL_CLIP_PLANE0): glClipPlane alone only sets it")
            :format(where, call), ctx)
        end
        local p = planes[1]
        if T.same_plane(p.world, want, -1) then
          return false, fill(("the clip plane of your {reflection} (%s) keeps the wrong half: in the world it " ..
            "keeps %s, the {floor}'s other side, so what is under the {floor} comes out above it and the " ..
            "{reflection} itself is cut away. GL transforms glClipPlane's equation by the modelview in force " ..
            "when you call it: before the mirror's glScalef the half to keep is %s; after the mirror the same " ..
            "numbers mean the other half"):format(where, T.describe_plane(p.world), call), ctx)
        elseif T.same_plane(p.eye, want, 1) then
          return false, fill(("the clip plane of your {reflection} (%s) is not the {floor}'s plane: in the world " ..
            "it keeps %s, and it turns with the camera. It was given where the modelview is the identity (in " ..
            "init(), before the camera's view is loaded, or after glLoadIdentity), so GL keeps %s in the eye's " ..
            "coordinates: call glClipPlane(GL_CLIP_PLANE0, %s) in display(), before the mirror's glScalef")
            :format(where, T.describe_plane(p.world), call, call), ctx)
        elseif parallel(p.world, want) then
          return false, fill(("the clip plane of your {reflection} (%s) keeps %s in the world: parallel to the " ..
            "{floor} but not through it, so the {reflection} is cut at the wrong height. The plane through the " ..
            "{floor} is %s, given before the mirror's glScalef"):format(where, T.describe_plane(p.world), call), ctx)
        end
        return false, fill(("the clip plane of your {reflection} (%s) is not the {floor}'s plane: in the world it " ..
          "keeps %s. Give glClipPlane(GL_CLIP_PLANE0, %s) in display(), before the mirror's glScalef, where " ..
          "GL reads it in world coordinates"):format(where, T.describe_plane(p.world), call), ctx)
      end
    end
    return true
  end,
}

rule {
  id = "clip_only_reflection",
  requires = needs_reflection,
  applies = function(r)
    if not r:reflection_clip() then return false end
    return #r:select(function(d) return not T.mirrored(d) and #r:clip_planes(d) > 0 end) == 0
  end,
  check = function(s, _, ctx)
    for _, d in ipairs(s.draws) do
      local planes = T.mirrored(d) and {} or s:clip_planes(d)
      if planes[1] then
        return false, fill(("a clip plane is still enabled when %s is drawn, so it is cut by the plane too: " ..
          "whatever of it lies on the plane's other side vanishes, and the {floor}, lying in the plane, comes " ..
          "and goes with rounding. Call glDisable(GL_CLIP_PLANE%d) right after the {reflection}'s " ..
          "glPopMatrix()"):format(s:where(d), planes[1].number), ctx)
      end
    end
    return true
  end,
}

-- }======

-- The student's draw that plays the part of the reference's draw `want`
-- among `candidates`: the one in the same place when the trace saw the
-- draws' vertices (nil when none is), else the one at the same position.
local function counterpart(s, r, want, wanted_list, candidates)
  local wb = r:box(want)
  if wb then
    local seen = false
    for _, d in ipairs(candidates) do
      local b = s:box(d)
      if b then
        seen = true
        if T.box_distance(b, wb) <= 0.05 * T.box_size(wb) then return d end
      end
    end
    if seen then return nil end
  end
  for i, d in ipairs(wanted_list) do
    if d == want then return candidates[i] end
  end
end

rule {
  id = "blend_over_reflection",
  requires = needs_reflection,
  applies = function(r)
    for _, d in ipairs(r:after_reflection()) do
      if d.state.GL_BLEND then return true end
    end
    return false
  end,
  check = function(s, r, ctx)
    if #s:mirrored() == 0 then return true end
    local theirs, mine = r:after_reflection(), s:after_reflection()
    for _, want in ipairs(theirs) do
      if want.state.GL_BLEND then
        local d = counterpart(s, r, want, theirs, mine)
        local func = T.describe_blend(want.state)
        if not d then
          return false, fill(("the {floor} is not drawn over your {reflection} after it, so the {reflection} " ..
            "is not seen through the {floor}: draw the {floor} after the {reflection}, with glEnable(GL_BLEND) " ..
            "and %s"):format(func), ctx)
        elseif not d.state.GL_BLEND then
          return false, fill(("%s is drawn over your {reflection} without blending, so it hides the " ..
            "{reflection}: call glEnable(GL_BLEND) and %s before it"):format(s:where(d), func), ctx)
        elseif d.state.GL_BLEND_SRC ~= want.state.GL_BLEND_SRC or d.state.GL_BLEND_DST ~= want.state.GL_BLEND_DST then
          return false, fill(("%s blends with %s, so the {floor} and the {reflection} mix in the wrong " ..
            "proportions: blend with %s, which weighs the {floor} by its alpha")
            :format(s:where(d), T.describe_blend(d.state), func), ctx)
        end
      end
    end
    return true
  end,
}

-- Silent mistakes: GL accepts the call and draws a wrong picture with no
-- error. The sandbox warns of each at its line (bindings/silent.c and
-- core/c_habits.c); each warning is a hint of its own here, in the
-- sandbox's words: "lab.lua:12: glColor3f(255, 0, 0): ...".
M.SILENT = {
  {id = "color_out_of_range", text = "the float colour calls take components in [0, 1]"},
  {id = "lighting_without_light", text = "with GL_LIGHTING on but no light enabled"},
  {id = "light_without_normals", text = "but the script has given no normal"},
  {id = "material_overridden", text = "has no effect: GL_COLOR_MATERIAL is enabled"},
  {id = "boolean_compared_with_number", text = "in Lua true == 1 is false"},
}

-- The hints {id, message} for the warnings (as gs.render returns them,
-- "path:line: warning: message") that name a silent mistake.
function M.from_warnings(warnings)
  local hints = {}
  for _, w in ipairs(warnings or {}) do
    for _, kind in ipairs(M.SILENT) do
      if w:find(kind.text, 1, true) then
        local where, said = w:match("^(.-): warning: (.*)$")
        hints[#hints + 1] = {id = kind.id, message = where and (where .. ": " .. said) or w}
        break
      end
    end
  end
  return hints
end

-- The rules worth running for this reference: those whose technique it
-- uses and that it passes itself.
function M.for_reference(r, ctx)
  local kept = {}
  for _, x in ipairs(M.rules) do
    if x.applies(r) then
      local ok = x.check(r, r, ctx)
      if ok then kept[#kept + 1] = x end
    end
  end
  return kept
end

return M
