-- The picking lab's grading spec: one group of tests per step of the lab
-- text, and one for the picture. Use it with
--
--   glsandbox grade --reference examples/picking/solution.lua \
--     --spec examples/picking/grading.lua SUBMISSION... --out DIR
--
-- Each view clicks the scene before its graded frame (clicks, window
-- coordinates with y from the top, as GLUT gives them): on the red cube
-- pushed through the wall, on the green box before the wall, and on the
-- cube then beside everything. The rules read what each click's
-- glRenderMode(GL_RENDER) returned (the hit records, and the projection
-- the GL_SELECT pass drew with) and which object the next frame draws in
-- the highlight colour:
--
-- Step 1 judges the selection pass: the hit records must be the
-- reference's (the same objects at the same depths, each under a name of
-- its own). A projection that is the scene's alone (glLoadIdentity after
-- gluPickMatrix), a pick matrix around the click's unflipped y, one
-- multiplied after the projection, or GL left in GL_SELECT each get their
-- own hint. A pick made another way (a colour-ID pass) has no records:
-- it passes when it highlights what the reference does.
-- Step 2 judges the choice among the student's own records (only where
-- they are right, so a wrong selection costs step 1 alone): the object
-- highlighted must be the reference's, and a wrong choice is named by how
-- it matches the first record or the smallest zmax.
-- Step 3: after a click on nothing, nothing is highlighted.

local P = require "glsandbox.grade_pick"

-- The lab's highlight colour, and its views' clicks and size.
local HIGHLIGHT = {1, 0.9, 0.1}
local SIZE = {128, 128}
local CHOICE_VIEWS = {"cube", "box"}

local function view(s, name) return s.views and s.views[name] or {} end

-- The selection of the view's first click, or nil.
local function first_pick(s, name)
  local sels = view(s, name).selections or {}
  return sels[1]
end

local function highlight_right(s, r, name)
  return (P.same_highlight(view(s, name).trace, view(r, name).trace, HIGHLIGHT, SIZE))
end

local function left_in_select(s, name)
  for _, d in ipairs(view(s, name).trace and view(s, name).trace.draws or {}) do
    if d.state.GL_RENDER_MODE == "GL_SELECT" then return true end
  end
  return false
end

local function selected_right(s, r, name)
  return P.same_hits(first_pick(s, name), first_pick(r, name))
end

local select_around_click = {id = "select_around_click", check = function(s, r)
  for _, name in ipairs(CHOICE_VIEWS) do
    local sel, want = first_pick(s, name), first_pick(r, name)
    local click = view(s, name).clicks[1]
    if left_in_select(s, name) then
      return false, "your pick never calls glRenderMode(GL_RENDER) after drawing in GL_SELECT mode, so GL stays in " ..
        "selection mode: the next frames draw nothing on screen and the hit records are never read; call " ..
        "local hits, records = glRenderMode(GL_RENDER) once the objects are drawn"
    end
    if not sel then
      if highlight_right(s, r, name) then goto next_view end   -- picked another way (a colour-ID pass)
      return false, ("a click at (%d, %d) draws nothing in GL_SELECT mode, so nothing is picked: in pick(x, y) " ..
        "call glSelectBuffer(64), glRenderMode(GL_SELECT), glInitNames() and glPushName(0), draw the scene through " ..
        "gluPickMatrix, and read the hits with glRenderMode(GL_RENDER)"):format(click.x, click.y)
    end
    local how = P.pick_kind(sel, P.scene_projection(view(s, name).trace))
    local gl_y = SIZE[2] - click.y
    if how.kind == "identity" then
      return false, "your GL_SELECT pass draws with the scene's projection alone, so every object in view is hit " ..
        "wherever the click is: glLoadIdentity() after gluPickMatrix throws the pick matrix away; call " ..
        "glLoadIdentity(), then gluPickMatrix, then the projection (setProjection), in that order"
    elseif how.kind == "reversed" then
      return false, "gluPickMatrix comes after the projection in your GL_SELECT pass, so it narrows the wrong space " ..
        "and the pick misses the click: call glLoadIdentity(), then gluPickMatrix, and only then setProjection, " ..
        "which multiplies the projection after the pick matrix"
    elseif how.kind == "pick_only" then
      return false, "your GL_SELECT pass draws through gluPickMatrix with no projection after it, so nothing lands " ..
        "in the pick region: call setProjection(viewport[3], viewport[4]) after gluPickMatrix"
    elseif how.kind == "pick" then
      if math.abs(how.x - click.x) <= 1.5 and math.abs(how.y - click.y) <= 1.5 and math.abs(how.y - gl_y) > 1.5 then
        return false, ("your pick region is around (%g, %g) in GL's window coordinates, the click's y as GLUT " ..
          "gave it: GLUT counts y from the top of the window and GL from the bottom, so the pick looks at the " ..
          "mirrored point; give gluPickMatrix viewport[4] - y"):format(how.x, how.y)
      elseif math.abs(how.x - click.x) > 1.5 or math.abs(how.y - gl_y) > 1.5 then
        return false, ("your pick region is around (%g, %g) in GL's window coordinates, not the click's (%d, %d): " ..
          "give gluPickMatrix x and viewport[4] - y"):format(how.x, how.y, click.x, gl_y)
      end
    end
    if sel.hits >= 1 and (not P.named_apart(sel) or P.merged(sel, want)) then
      return false, ("the %d hit record%s of a click at (%d, %d) do%s not name the objects apart (names %s), so the " ..
        "pick can't tell which object was hit: call glLoadName(WALL), glLoadName(CUBE) ... before drawing each " ..
        "object in GL_SELECT mode (drawScene(true))"):format(sel.hits, sel.hits == 1 and "" or "s", click.x, click.y,
        sel.hits == 1 and "es" or "", (function()
          local out = {}
          for i, rec in ipairs(sel.records) do out[i] = "{" .. table.concat(rec.names, ", ") .. "}" end
          return table.concat(out, " ")
        end)())
    end
    if not P.same_hits(sel, want) then
      return false, ("a click at (%d, %d) gives %d hit records where the reference has %d at other depths: draw " ..
        "the whole scene, as display() does, through gluPickMatrix(x, viewport[4] - y, 5, 5, viewport) and the " ..
        "projection"):format(click.x, click.y, sel.hits, want.hits)
    end
    ::next_view::
  end
  return true
end}

-- The first of the ways of choosing whose right and wrong views match the
-- student's (P.CHOICES), judged on the reference's records.
local WRONG_CHOICE = {
  {"first", "you highlight the object of the first hit record, but the records come in the order the objects were " ..
    "drawn, not nearest first (the wall is drawn before the box and the cube): keep the record with the smallest " ..
    "zmin, its second value"},
  {"zmax", "you choose the hit by its zmax, the farthest depth the object reaches: the cube pushed through the " ..
    "wall reaches behind it, so the wall wins; compare zmin, the nearest depth, the second value of each record"},
  {"last", "you highlight the object of the last hit record, but the records come in the order the objects were " ..
    "drawn, not by depth: keep the record with the smallest zmin, its second value"},
  {"farthest", "you highlight the farthest hit (the largest zmin): keep the record with the smallest zmin"},
}

local nearest_hit = {id = "nearest_hit", check = function(s, r)
  local right, judged = {}, 0
  for _, name in ipairs(CHOICE_VIEWS) do
    local sel = first_pick(s, name)
    if not sel and highlight_right(s, r, name) then
      right[name] = true
    elseif sel and not selected_right(s, r, name) then
      right[name] = nil   -- step 1 judges a wrong selection
    else
      judged = judged + 1
      local ok, lit = P.same_highlight(view(s, name).trace, view(r, name).trace, HIGHLIGHT, SIZE)
      if not ok and #lit == 0 then
        return false, ("after a click at (%d, %d) nothing is drawn in the highlight colour {1, 0.9, 0.1}: set " ..
          "picked to the name of the nearest hit, the record with the smallest zmin, so drawScene draws it " ..
          "yellow"):format(view(s, name).clicks[1].x, view(s, name).clicks[1].y)
      end
      right[name] = ok or false
    end
  end
  local wrong = false
  for _, name in ipairs(CHOICE_VIEWS) do wrong = wrong or right[name] == false end
  if not wrong then return true end
  for _, c in ipairs(WRONG_CHOICE) do
    local fits = true
    for _, name in ipairs(CHOICE_VIEWS) do
      local recs = first_pick(r, name).records
      local predicted_right = P.CHOICES[c[1]](recs) == P.CHOICES.nearest(recs)
      if right[name] ~= nil and predicted_right ~= right[name] then fits = false end
    end
    if fits then return false, c[2] end
  end
  return false, "the object you highlight is not the nearest one under the click: keep the hit record with the " ..
    "smallest zmin, its second value, and set picked to its name"
end}

-- Step 3 needs a pick at all; a student who never picks has lost step 1.
local lets_go = {id = "lets_go", requires = function(s, r)
  return first_pick(s, "away") ~= nil or highlight_right(s, r, "cube")
end, check = function(s, r)
  local sels = view(s, "away").selections
  if #sels > 0 then
    local want = view(r, "away").selections
    if #sels ~= #want then return true end
    for i = 1, #want do
      if not P.same_hits(sels[i], want[i]) then return true end   -- step 1 judges a wrong selection
    end
  end
  if #P.highlighted(view(s, "away").trace, HIGHLIGHT) > 0 then
    return false, "a click on nothing leaves the last pick highlighted: when glRenderMode returns 0 hits, set " ..
      "picked = nil, so a click beside every object lets go"
  end
  return true
end}

local CUBE, BOX, NOTHING = {x = 35, y = 25}, {x = 66, y = 52}, {x = 5, y = 120}

return {
  title = "Picking lab",
  size = SIZE,
  views = {
    {name = "cube", own = true, clicks = {CUBE}, label = "after a click on the red cube"},
    {name = "box", own = true, clicks = {BOX}, label = "after a click on the green box"},
    {name = "away", own = true, clicks = {CUBE, NOTHING}, label = "after a click on the cube, then beside everything"},
  },
  trace_view = "cube",
  hints = false,
  groups = {
    {name = "Step 1: the scene drawn in GL_SELECT around the click", tests = {
      {name = "The hit records of each click are the reference's", rule = select_around_click, points = 2},
    }},
    {name = "Step 2: the nearest hit", tests = {
      {name = "The nearest object under the click is highlighted", rule = nearest_hit, points = 2},
    }},
    {name = "Step 3: a click on nothing lets go", tests = {
      {name = "Nothing is highlighted after a click beside every object", rule = lets_go, points = 1},
    }},
    {name = "The picture", tests = {
      {name = "The cube picked", view = "cube", compare = "color", points = 1,
       message = "The red cube, not the wall behind it, drawn yellow."},
      {name = "The box picked", view = "box", compare = "color", points = 1,
       message = "The green box drawn yellow."},
      {name = "Nothing picked after a click beside everything", view = "away", compare = "color", points = 1,
       message = "No object drawn yellow."},
    }},
  },
}
