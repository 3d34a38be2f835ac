-- The live window (glsandbox run) for real: freeglut on a private Xvfb
-- server, driven with xdotool and seen through ImageMagick's import.
--
-- Each window is a real process started the way a student starts it, on a
-- copy of the script in a temporary folder that the spec then edits the way
-- an editor saves. Nothing sleeps for a fixed time: every check polls the
-- screen (or the window's output) until it holds or its deadline passes.
-- Colour against the headless render: threshold 6 levels and 1 px slack.
-- Both are llvmpipe (through GLX here, OSMesa headless) and were measured
-- identical, but llvmpipe's colour can move 2-3 levels between CPUs.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local xvfb = require "helpers.xvfb"

local ROOT = scene.ROOT
local BIN = ROOT .. "/build/glsandbox"
local LAB = ROOT .. "/examples/reflection/solution.lua"
local DEADLINE = 15          -- seconds for any one thing to show: a loaded CI machine is slow
local COMPARE = {threshold = 6, slack = 1}
local YELLOW = {255, 225, 25}  -- stencil value 1 in the stencil view (scripts/glsandbox/run_help.lua)

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
local function sh(cmd) return os.execute(cmd) == true end
local function have(cmd) return sh("command -v " .. cmd .. " >/dev/null 2>&1") end

local function read(path) return scene.read(path) or "" end
local function write(path, text)
  local f = assert(io.open(path, "wb"))
  f:write(text)
  f:close()
end

local function pause(s) sh("sleep " .. s) end

-- Calls fn until it returns a true first value or the deadline passes;
-- returns fn's last results either way, so the assertion after it can
-- say what was seen.
local function poll(fn, timeout)
  local deadline = gs.clock() + (timeout or DEADLINE)
  while true do
    local r = table.pack(fn())
    if r[1] or gs.clock() > deadline then return table.unpack(r, 1, r.n) end
    pause(0.05)
  end
end

local function count(text, pattern)
  local n = 0
  for _ in text:gmatch(pattern) do n = n + 1 end
  return n
end

local function escape(s) return (s:gsub("%p", "%%%0")) end

local tmp, display, xvfb_pid

-- One X server for the file (helpers/xvfb.lua).
local function start_xvfb()
  tmp = temp.dir()
  display, xvfb_pid = xvfb.start(tmp, "1024x768x24")
end

local function x(cmd) return "DISPLAY=:" .. display .. " " .. cmd end

-- A window process on a copy of a script; returns its handle.
-- prefix, if given, goes before the command: it runs the window as
-- `PREFIX BIN run ...`.
local function open_window(name, text, args, prefix)
  local dir = tmp .. "/" .. name
  assert(sh("mkdir -p " .. q(dir)))
  local w = {path = dir .. "/" .. name .. ".lua", out = dir .. "/out.txt", err = dir .. "/err.txt", name = name,
             dir = dir}
  write(w.path, text)
  assert(sh(x(("%s%s run %s --timing %s >%s 2>%s & echo $! >%s"):format(prefix or "", q(BIN), q(w.path), args or "",
    q(w.out), q(w.err), q(dir .. "/pid")))))
  w.pid = read(dir .. "/pid"):match("%d+")
  w.id = poll(function()
    local p = io.popen(x("xdotool search --name " .. q("^glsandbox: " .. name .. "[.]lua") .. " 2>/dev/null"))
    local id = p:read("l")
    p:close()
    return id
  end)
  assert(w.id, "the window did not open; its stderr: " .. read(w.err))
  return w
end

local function close_window(w)
  if w and w.pid then sh("kill " .. w.pid .. " 2>/dev/null") end
end

local function alive(w) return sh("kill -0 " .. w.pid .. " 2>/dev/null") end

local function screenshot(w)
  local file = tmp .. "/shot.png"
  os.remove(file)
  if not sh(x(("import -window %s png:%s 2>/dev/null"):format(w.id, q(file)))) then return nil end
  return gs.load_png(file)
end

local function title(w)
  local p = io.popen(x("xdotool getwindowname " .. w.id .. " 2>/dev/null"))
  local t = p:read("l") or ""
  p:close()
  return t
end

-- Keys go to the window under the pointer (no window manager: focus
-- follows the pointer), so the pointer goes there first.
local function keys(...)
  assert(sh(x("xdotool mousemove 100 100 key " .. table.concat({...}, " "))))
end

local function view(w) return title(w):match("| (%a+) view") end

-- Tests share the lab's window; each starts from the colour view.
local function colour_view(w)
  for _ = 1, 3 do
    local was = view(w)
    if was == "colour" then return end
    keys("Tab")
    poll(function() return view(w) ~= was end, 5)
  end
end

local function headless(w, opts)
  local o = {size = 512}
  for k, v in pairs(opts or {}) do o[k] = v end
  local frame, err = gs.render(w.path, o)
  assert(frame, err and err.message)
  return frame
end

-- Polls the window until it shows what the headless render of its current
-- file shows.
local function shows(w, ref)
  local shot, result = poll(function()
    local s = screenshot(w)
    if not s or s.width ~= ref.width then return nil end
    local r = gs.compare(ref, s, COMPARE)
    return r.passed and s, r
  end)
  return shot, result
end

local function describe_result(r)
  if not r then return "no screenshot" end
  return ("%d of %d pixels differ by more than %d (max difference %d)"):format(r.mismatched, r.compared,
    COMPARE.threshold, r.max_diff)
end

local function reloads(w) return count(read(w.err), "glsandbox: reload shown") end

-- The text over the scene, as run --print-overlay prints it.
-- The last overlay block printed, parsed: {width, height, boxes = {kind = {x0, y0, x1, y1, lines}}}.
local function overlay(w)
  local out = read(w.out)
  local last
  for block in out:gmatch("overlay [^\n]*\n.-end\n") do last = block end
  if not last then return nil end
  local o = {boxes = {}}
  o.width, o.height = last:match("^overlay (%d+)x(%d+)")
  o.width, o.height = tonumber(o.width), tonumber(o.height)
  local box
  for line in last:gmatch("[^\n]+") do
    local kind, x0, y0, x1, y1 = line:match("^box (%a+) (%d+) (%d+) (%d+) (%d+)$")
    if kind then
      box = {x0 = tonumber(x0), y0 = tonumber(y0), x1 = tonumber(x1), y1 = tonumber(y1), lines = {}}
      o.boxes[kind] = box
    end
    local baseline, text = line:match("^line (%d+) (.*)$")
    if baseline then box.lines[#box.lines + 1] = {baseline = tonumber(baseline), text = text} end
  end
  return o
end

local function joined(box)
  local parts = {}
  for _, l in ipairs(box.lines) do parts[#parts + 1] = l.text:gsub("^%s+", "") end
  return table.concat(parts, " ")
end

local function wait_box(w, kind, want)
  return poll(function()
    local o = overlay(w)
    local b = o and o.boxes[kind]
    return b and (not want or joined(b):find(want, 1, true)) and b, o
  end)
end


describe("glsandbox run under Xvfb", function()
  if not have("Xvfb") then
    pending("Xvfb is not installed, so the window can't be tested here: sudo apt-get install xvfb xdotool imagemagick")
    return
  end

  lazy_setup(function()
    -- With Xvfb there must be the rest: .ci/run installs them together.
    for _, tool in ipairs{"xdotool", "import"} do
      assert(have(tool), tool .. " is missing: sudo apt-get install xdotool imagemagick")
    end
    start_xvfb()
  end)
  lazy_teardown(function()
    if xvfb_pid then sh("kill " .. xvfb_pid .. " 2>/dev/null") end
    if tmp then sh("rm -rf " .. q(tmp)) end
  end)

  describe("the lab's window", function()
    local lab, text
    local GOOD = read(LAB)

    lazy_setup(function()
      text = GOOD
      -- A small budget, so the endless-loop test is stopped quickly; the
      -- lab's display() runs a few thousand instructions.
      lab = open_window("solution", text, "--max-instructions 20000000")
    end)

    lazy_teardown(function() close_window(lab) end)

    it("shows the scene as the headless render of the same script does", function()
      local ref = headless(lab)
      local shot, r = shows(lab, ref)
      assert.is_truthy(shot, "the window never matched the headless render: " .. describe_result(r))
      assert.matches("^glsandbox: solution%.lua | colour view", title(lab))
    end)

    it("shows a saved edit in the same process and the same window", function()
      colour_view(lab)
      local before = reloads(lab)
      text = GOOD:gsub("glClearColor%(1%.0, 1%.0, 1%.0, 1%.0%)", "glClearColor(0.2, 0.4, 0.8, 1.0)", 1)
      assert.are_not.equal(GOOD, text)
      write(lab.path, text)
      local shot = poll(function()
        local s = screenshot(lab)
        return s and s:count{color = {51, 102, 204}, tolerance = 2, region = {0, 0, 20, 20}} == 21 * 21 and s
      end)
      assert.is_truthy(shot, "the new clear colour never showed in the corner")
      local r = gs.compare(headless(lab), shot, COMPARE)
      assert.is_true(r.passed, describe_result(r))
      assert.is_true(alive(lab), "the window process ended")
      assert.are.equal(before + 1, reloads(lab))
      local p = io.popen(x("xdotool search --name '^glsandbox: solution' 2>/dev/null"))
      local ids = p:read("a")
      p:close()
      assert.are.equal(lab.id .. "\n", ids, "the reload made another top-level window")
    end)

    it("shows the stencil buffer in false colour, then depth, after Tab", function()
      colour_view(lab)
      local ref = headless(lab)
      keys("Tab")
      -- Every pixel where the headless render holds stencil 1 (the floor's
      -- top) is yellow, and every pixel holding 0 is black, outside the
      -- legend in the bottom-left corner.
      local function wrong(s)
        return s:count{where = function(r, g, b, _, px, py)
          if px < 220 and py < 60 then return false end
          local v = ref:stencil(px, py)
          if v == 1 then return r ~= YELLOW[1] or g ~= YELLOW[2] or b ~= YELLOW[3] end
          return r ~= 0 or g ~= 0 or b ~= 0
        end}
      end
      local shot, bad = poll(function()
        local s = screenshot(lab)
        if not s then return nil end
        local n = wrong(s)
        return n <= 8 and s, n
      end)
      assert.is_truthy(shot, ("%s pixels are not in the stencil view's colours"):format(tostring(bad)))
      assert.is_true(ref:count{stencil = 1} > 10000, "the floor's top should tag many pixels")
      -- The legend is painted as render --buffer stencil paints it: its
      -- title row and its swatches, pixel for pixel (the counts beside the
      -- swatches may differ by the few pixels the two renders differ by).
      local png = temp.path("stencil-view.png")
      ref:save_view(png, "stencil")
      local view = assert(gs.load_png(png))
      for _, region in ipairs({{0, 34, 207, 50}, {0, 0, 21, 33}}) do
        local r = gs.compare(shot, view, {threshold = 0, slack = 0, allowed = 0, region = region})
        assert.is_true(r.passed, "legend region " .. table.concat(region, " ") .. ": " .. describe_result(r))
      end
      assert.matches("| stencil view", title(lab), 1, true)

      keys("Tab")
      -- The drawn pixels span the whole grey ramp, nearest white to farthest
      -- dark grey; the background, where nothing was drawn, is black.
      local function grey(shot, lo, hi)
        return shot:count{where = function(r, g, b, _, px, py)
          return r == g and g == b and r >= lo and r <= hi and not (px <= 330 and py <= 50)  -- the legend
        end}
      end
      -- The title changes with the key; the picture with the next frame.
      local depth = poll(function()
        if not title(lab):find("| depth view", 1, true) then return nil end
        local s = screenshot(lab)
        return s and grey(s, 250, 255) > 50 and s
      end)
      assert.is_truthy(depth, "the title never said depth view, or no pixels at the near end of the ramp")
      assert.is_true(grey(depth, 55, 70) > 50, "no pixels at the far end of the ramp")
      local bg = {depth:pixel(256, 480)}
      assert.are.same({0, 0, 0}, {bg[1], bg[2], bg[3]})
      keys("Tab")
      assert.is_truthy(shows(lab, ref), "Tab from depth should return to the colour view")
    end)

    it("lays a syntax error over the last good frame, prints it, stays open, and recovers on the fix", function()
      colour_view(lab)
      local good_ref = headless(lab)
      local good_shot = assert(shows(lab, good_ref))
      local broken = text:gsub("function display%(%)", "function display(", 1)
      write(lab.path, broken)
      local _, err = gs.render(lab.path, {size = 512})
      assert.are.equal("syntax", err.kind)
      assert.matches("^" .. escape(lab.path) .. ":%d+: ", err.message)
      -- The box: opaque dark red across the top rows, with white text in it;
      -- the frame under it is the last good one.
      local shot = poll(function()
        local s = screenshot(lab)
        if not s then return nil end
        local box = s:count{color = {115, 0, 0}, tolerance = 3, region = {0, 482, 511, 511}}
        local text_px = s:count{color = {255, 255, 255}, tolerance = 0, region = {0, 482, 511, 511}}
        return box > 512 * 30 * 0.6 and text_px > 100 and s
      end)
      assert.is_truthy(shot, "no error box at the top of the window")
      local under = gs.compare(good_shot, shot, {threshold = 0, slack = 0, region = {0, 0, 511, 440}})
      assert.is_true(under.passed, "the last good frame should stay under the box: " .. under.mismatched .. " px differ")
      assert.is_true(alive(lab), "the window process ended on a syntax error")
      local log = poll(function()
        local e = read(lab.err)
        return e:find("\n" .. err.message .. "\n", 1, true) and e
      end)
      assert.is_truthy(log, "stderr should carry the message '" .. err.message .. "', got:\n" .. read(lab.err))

      write(lab.path, text)
      local back, r = shows(lab, good_ref)
      assert.is_truthy(back, "saving the fix should bring the scene back: " .. describe_result(r))
    end)

    it("stops an endless loop in display() with the instruction budget, and recovers", function()
      colour_view(lab)
      local ref = headless(lab)
      local looping = text:gsub("function display%(%)\n", "function display()\n  while true do end\n", 1)
      write(lab.path, looping)
      local _, err = gs.render(lab.path, {size = 512, max_instructions = 20000000})
      assert.matches("^" .. escape(lab.path) .. ":%d+: instruction budget exceeded: display%(%) ran more than "
        .. "20000000 Lua instructions %(an endless loop%?%); raise it with %-%-max%-instructions$", err.message)
      local log = poll(function() return read(lab.err):find("\n" .. err.message .. "\n", 1, true) end)
      assert.is_truthy(log, "stderr should carry '" .. err.message .. "', got:\n" .. read(lab.err))
      local boxed = poll(function()
        local s = screenshot(lab)
        return s and s:count{color = {115, 0, 0}, tolerance = 3, region = {0, 482, 511, 511}} > 512 * 30 * 0.6
      end)
      assert.is_truthy(boxed, "no error box over the frame")
      assert.is_true(alive(lab))
      write(lab.path, text)
      assert.is_truthy(shows(lab, ref), "the fix should bring the scene back")
    end)

    -- Each save is rendered first in the check process's renderer (the
    -- window's child's child), so one that crashes there never reaches the
    -- window's own GL context.
    local function children(pid)
      local t = read(("/proc/%s/task/%s/children"):format(pid, pid))
      return t:match("(%d+)")
    end

    local function crash_message(path, line, signal)
      return ("%s:%d: the renderer crashed (%s inside Mesa) in this line's call; the last good frame stays, and the "
              .. "next save renders in a new renderer. A display list that calls a list which was never compiled, or "
              .. "one that sets a colour after its first vertex, can crash Mesa: check the GL calls here"):format(
              path, line, signal)
    end

    local function shows_error_box()
      return poll(function()
        local s = screenshot(lab)
        return s and s:count{color = {115, 0, 0}, tolerance = 3, region = {0, 482, 511, 511}} > 512 * 30 * 0.6
      end)
    end

    it("keeps a save whose display list crashes Mesa out of its GL context: the error over the last good frame, "
       .. "and the fix reloads", function()
      colour_view(lab)
      local ref = headless(lab)
      assert.is_truthy(shows(lab, ref))
      local crashing = text:gsub("function display%(%)\n", "function display()\n  glNewList(1, GL_COMPILE)\n" ..
        "  glCallList(99)\n  glBegin(GL_TRIANGLES)\n  glVertex2f(0, 0)\n  glColor3f(1, 0, 0)\n  glVertex2f(1, 0)\n" ..
        "  glVertex2f(0, 1)\n  glEnd()\n  glEndList()\n", 1)
      local display_line = select(2, crashing:sub(1, crashing:find("function display()", 1, true)):gsub("\n", "")) + 1
      -- This process renders the lab headless too: it must never read the
      -- crashing text, whatever fails here.
      finally(function() write(lab.path, text) end)
      write(lab.path, crashing)
      local log = poll(function()
        local e = read(lab.err)
        return e:find("the renderer crashed", 1, true) or e:find(lab.path .. ":" .. (display_line + 2) .. ": ", 1, true)
      end)
      assert.is_truthy(log, "no error for the crashing save on stderr:\n" .. read(lab.err))
      if read(lab.err):find("the renderer crashed", 1, true) then
        -- Mesa crashed in the check's renderer, in glEndList.
        assert.are.equal(1, count(read(lab.err), "\n" .. escape(crash_message(lab.path, display_line + 9, "SIGSEGV")) .. "\n"))
      end
      -- Otherwise the bindings refused the list at its glCallList, an
      -- ordinary error; either way the window is alive and boxed.
      assert.is_truthy(shows_error_box(), "no error box over the frame")
      assert.is_true(alive(lab), "the window process ended on a save that crashes Mesa")
      write(lab.path, text)
      assert.is_truthy(shows(lab, ref), "the fix should bring the scene back")
    end)

    it("survives the check's renderer dying of SIGSEGV mid-render: the error names the line, and the fix reloads",
       function()
      colour_view(lab)
      local ref = headless(lab)
      assert.is_truthy(shows(lab, ref))
      local checker = assert(children(lab.pid), "the window has no check process")
      local renderer = assert(children(checker), "the check process has no renderer")
      local function cpu_ticks(pid)
        local stat = read(("/proc/%s/stat"):format(pid))
        local utime, stime = stat:match("^%d+ %b() %a (.*)$"):match("^" .. ("%S+ "):rep(10) .. "(%d+) (%d+)")
        return tonumber(utime) + tonumber(stime)
      end
      -- Few Lua instructions around long C calls: only the 10 s time budget
      -- would end this display(), long after the signal.
      local busy = text:gsub("function display%(%)\n", "function display()\n  while true do glutSolidSphere(1, 64, 64) end\n", 1)
      local busy_line = select(2, busy:sub(1, busy:find("while true do glutSolidSphere", 1, true)):gsub("\n", "")) + 1
      local before = cpu_ticks(renderer)
      finally(function() write(lab.path, text) end)
      write(lab.path, busy)
      -- The renderer is in the loop once it has spent a fifth of a second
      -- of CPU since the save: nothing else it does takes that long.
      assert.is_truthy(poll(function() return cpu_ticks(renderer) - before >= 20 end), "the renderer never got busy")
      assert(sh("kill -SEGV " .. renderer))
      local log = poll(function()
        local e = read(lab.err)
        return e:find("\n" .. crash_message(lab.path, busy_line, "SIGSEGV") .. "\n", 1, true) and e
      end)
      assert.is_truthy(log, "stderr should carry '" .. crash_message(lab.path, busy_line, "SIGSEGV") .. "', got:\n" .. read(lab.err))
      assert.is_truthy(shows_error_box(), "no error box over the frame")
      assert.is_true(alive(lab), "the window process ended")
      write(lab.path, text)
      assert.is_truthy(shows(lab, ref), "the fix should bring the scene back")
      assert.are_not.equal(renderer, children(checker), "the check process should have a new renderer")
    end)

    it("steps through the frame's draws with F2 and n, naming each draw's line", function()
      colour_view(lab)
      keys("F2")
      -- solution.lua's four draws are glBegin/glEnd pairs: the floor into
      -- the stencil, the reflected cube, the blended floor, the cube. A
      -- draw is named by the line of its glBegin.
      local ends, n = {}, 1
      for l in GOOD:gmatch("([^\n]*)\n") do
        if l:find("^  glBegin%(") then ends[#ends + 1] = n end
        n = n + 1
      end
      assert.are.equal(2, #ends, "drawFloor and drawCube each end one glBegin")
      local t1 = poll(function()
        local t = title(lab)
        return t:find("| step 1 of 4 at solution.lua:" .. ends[1], 1, true) and t
      end)
      assert.is_truthy(t1, "title after F2: " .. title(lab))
      keys("n")
      local t2 = poll(function()
        return title(lab):find("| step 2 of 4 at solution.lua:" .. ends[2], 1, true)
      end)
      assert.is_truthy(t2, "title after n: " .. title(lab))
      -- After the first draw only the stencil was written: the colour view
      -- shows the cleared frame below the step box.
      keys("p")
      local cleared = poll(function()
        local s = screenshot(lab)
        return s and title(lab):find("step 1 of 4", 1, true)
          and s:count{color = {51, 102, 204}, tolerance = 2, region = {0, 0, 511, 300}} == 512 * 301
      end)
      assert.is_truthy(cleared, "step 1 should show only the clear colour below the step box")
      keys("F2")
      assert.is_truthy(shows(lab, headless(lab)), "F2 again should leave step mode")
    end)

    it("orbits on a drag, prints the camera on c, keeps it across a reload, and resets on F3", function()
      colour_view(lab)
      assert(sh(x("xdotool mousemove 256 256 mousedown 1 mousemove 270 250 mousemove 300 240 "
        .. "mousemove 330 230 mouseup 1")))
      keys("c")
      local eye, target = poll(function()
        return read(lab.out):match("%-%-eye (%S+) %-%-target (%S+)\n")
      end)
      assert.is_truthy(eye, "c printed no camera: " .. read(lab.out))
      local function vec(s)
        local v = {}
        for n in s:gmatch("[^,]+") do v[#v + 1] = tonumber(n) end
        return v
      end
      assert.are_not.same({0, 2.5, 5}, vec(eye), "the drag did not move the camera")
      local orbit = headless(lab, {eye = vec(eye), target = vec(target)})
      local shot, r = shows(lab, orbit)
      assert.is_truthy(shot, "the orbited view should match a render with the printed camera: " .. describe_result(r))

      local before = reloads(lab)
      text = text .. "\n-- a saved comment still reloads\n"
      write(lab.path, text)
      assert.is_truthy(poll(function() return reloads(lab) == before + 1 end), "no reload")
      assert.is_truthy(shows(lab, orbit), "the camera should survive the reload")

      keys("F3")
      assert.is_truthy(shows(lab, headless(lab)), "F3 should return to the script's camera")
    end)
  end)

  -- The text over the scene, read back through run --print-overlay (each
  -- box's place and lines as drawn) and checked on the screen: the box's
  -- 1-pixel frame lies whole inside the window, and its last line is drawn.
  describe("the window's text at 256x256 and 512x512", function()
    local GOOD = read(LAB)
    local EDGE = {153, 153, 153}   -- the box's frame (core/window_views.c)
    local floor_calls = {}
    local n = 1
    for l in GOOD:gmatch("([^\n]*)\n") do
      if l:find("^  drawFloor%(%)") then floor_calls[#floor_calls + 1] = n end
      n = n + 1
    end

    -- Whole: inside the window, every line within its width, its frame on
    -- all four sides on screen and its last line's pixels drawn.
    local function assert_whole(w, size, b, what)
      assert.is_true(b.x0 >= 0 and b.y0 >= 0 and b.x1 <= size and b.y1 <= size,
        ("%s box %d %d %d %d is not inside the %dx%d window"):format(what, b.x0, b.y0, b.x1, b.y1, size, size))
      local columns = (size - 12) // 8
      for _, l in ipairs(b.lines) do
        assert.is_true(#l.text <= columns, what .. ": line wider than the window: " .. l.text)
        assert.is_nil(l.text:find("more lines", 1, true), what .. " had lines left out at " .. size)
      end
      local shot = poll(function()
        local s = screenshot(w)
        if not s or s.width ~= size then return nil end
        local x1, y1 = b.x1 - 1, b.y1 - 1
        local sides = {{b.x0, b.y0, x1, b.y0}, {b.x0, y1, x1, y1}, {b.x0, b.y0, b.x0, y1}, {x1, b.y0, x1, y1}}
        for _, r in ipairs(sides) do
          local len = (r[3] - r[1] + 1) * (r[4] - r[2] + 1)
          if s:count{color = EDGE, tolerance = 2, region = r} < len - 2 then return nil end
        end
        local last = b.lines[#b.lines].baseline
        local text_px = s:count{color = {255, 255, 255}, tolerance = 0, region = {b.x0 + 1, last - 2, x1 - 1, last + 10}}
        return text_px > 20 and s
      end)
      assert.is_truthy(shot, what .. ": the box's frame or its last line is not on the screen at " .. size)
    end

    for _, size in ipairs{256, 512} do
      it(("shows the whole step box with the draw's state, and the whole help, at %dx%d"):format(size, size), function()
        local w = open_window("text" .. size, GOOD, ("--size %dx%d --print-overlay"):format(size, size))
        local ok, e = pcall(function()
          assert.is_truthy(poll(function() return overlay(w) end), "no overlay printed: " .. read(w.err))
          keys("F2")
          -- The lab's two floor draws, told apart by the line that called drawFloor().
          local first = wait_box(w, "step", "step 1 of 4")
          assert.is_truthy(first, "no step box: " .. read(w.out))
          local text = joined(first)
          assert.is_truthy(text:find("(called from line " .. floor_calls[1] .. ")", 1, true), text)
          for _, want in ipairs{"stencil GL_GREATER ref 1 mask 0x3", "op GL_REPLACE GL_REPLACE GL_REPLACE",
                                "stencil mask 0xff", "colour mask ----", "depth mask on", "depth test off",
                                "blend off", "cull GL_BACK front GL_CCW", "matrix GL_MODELVIEW", "F2/Esc leave"} do
            assert.is_truthy(text:find(want, 1, true), ("step 1 lacks %q: %s"):format(want, text))
          end
          assert_whole(w, size, first, "step 1")
          keys("n", "n")
          local third = wait_box(w, "step", "step 3 of 4")
          assert.is_truthy(third, "no step 3: " .. read(w.out))
          text = joined(third)
          assert.is_truthy(text:find("(called from line " .. floor_calls[2] .. ")", 1, true), text)
          assert.is_truthy(text:find("blend GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA", 1, true), text)
          assert.is_truthy(text:find("stencil test off", 1, true), text)
          assert_whole(w, size, third, "step 3")
          -- s hides the state and shows it again.
          keys("s")
          local bare = poll(function()
            local b = wait_box(w, "step", "step 3 of 4")
            return b and not joined(b):find("matrix GL_", 1, true) and b
          end)
          assert.is_truthy(bare, "s should hide the state: " .. read(w.out))
          assert_whole(w, size, bare, "step 3 without state")
          keys("s")
          assert.is_truthy(wait_box(w, "step", "matrix GL_MODELVIEW"), "s again should show the state")
          keys("F2", "F1")
          local help = wait_box(w, "help", "keyboard())")
          assert.is_truthy(help, "no help box: " .. read(w.out))
          assert.is_truthy(joined(help):find("glsandbox keys (F1 hides this)", 1, true), joined(help))
          assert_whole(w, size, help, "help")
          keys("F1")
        end)
        close_window(w)
        assert(ok, e)
      end)
    end
  end)

  describe("F5, the screenshot key", function()
    local GOOD = read(LAB)

    local function listing(dir)
      local p = io.popen("ls -A " .. q(dir))
      local t = p:read("a")
      p:close()
      return t
    end

    it("saves what the window shows beside the script, noting its view, never over another file", function()
      local w = open_window("shots", GOOD, "--print-overlay")
      local ok, e = pcall(function()
        local ref = headless(w)
        assert.is_truthy(shows(w, ref), "the window never showed the scene")
        local first = w.dir .. "/shots-shot-001.png"
        keys("F5")
        local saved = poll(function()
          return read(w.err):find("glsandbox: saved " .. first .. " (colour view, --eye 0,2.5,5 --target 0,0,0)\n", 1,
            true) and gs.load_png(first)
        end)
        assert.is_truthy(saved, "no screenshot saved: " .. read(w.err))
        -- The scene as on screen (the note of the save lies over the bottom
        -- rows of the screen only, drawn after the picture was taken).
        local r = gs.compare(ref, saved, COMPARE)
        assert.is_true(r.passed, "the saved PNG is not the scene: " .. describe_result(r))
        local note = wait_box(w, "note", "saved " .. first)
        assert.is_truthy(note, "no note on screen: " .. read(w.out))
        local shot = assert(screenshot(w))
        r = gs.compare(shot, saved, {threshold = 2, slack = 0, region = {0, note.y1, 511, 511}})
        assert.is_true(r.passed, "the PNG differs from the screen above the note: " .. describe_result(r))
        local bytes = read(first)
        assert.is_truthy(bytes:find("tEXtglsandbox camera\0--eye 0,2.5,5 --target 0,0,0", 1, true), "no camera noted")
        assert.is_truthy(bytes:find("tEXtglsandbox view\0colour", 1, true), "no view noted")

        -- A file already at the next name is passed over, and kept.
        local taken = w.dir .. "/shots-shot-002.png"
        write(taken, "the student's own file\n")
        keys("Tab")
        poll(function() return view(w) == "stencil" end, 5)
        keys("F5")
        local third = w.dir .. "/shots-shot-003.png"
        assert.is_truthy(poll(function()
          return read(w.err):find("glsandbox: saved " .. third .. " (stencil view,", 1, true)
        end), "no third screenshot: " .. read(w.err))
        assert.are.equal("the student's own file\n", read(taken))
        assert.are.equal(bytes, read(first), "the first screenshot changed")
        assert.is_truthy(read(third):find("tEXtglsandbox view\0stencil", 1, true))
        assert.are.equal("err.txt\nout.txt\npid\nshots-shot-001.png\nshots-shot-002.png\nshots-shot-003.png\n"
          .. "shots.lua\n", listing(w.dir), "no temporary file is left behind")
        keys("Tab", "Tab")
      end)
      close_window(w)
      assert(ok, e)
    end)

    it("says on screen and in the terminal why it can't save in a read-only folder, and keeps running", function()
      -- As root the permission bits don't stop a write: a read-only bind
      -- mount in a mount namespace of the window's own does.
      local prefix, reason
      local dir = tmp .. "/readonly"
      if sh("[ \"$(id -u)\" = 0 ]") then
        if not sh("unshare -m true 2>/dev/null") then return pending("needs unshare -m as root") end
        prefix = "unshare -m sh -c " .. q(("mount --bind %s %s && mount -o remount,bind,ro %s %s && exec \"$0\" \"$@\"")
          :format(q(dir), q(dir), q(dir), q(dir))) .. " "
        reason = "Read-only file system"
      else
        prefix = "sh -c " .. q(("chmod 555 %s && exec \"$0\" \"$@\""):format(q(dir))) .. " "
        reason = "Permission denied"
      end
      local w = open_window("readonly", GOOD, "--print-overlay", prefix)
      local ok, e = pcall(function()
        assert.is_truthy(shows(w, headless(w)), "the window never showed the scene")
        local before = listing(w.dir)
        keys("F5")
        local message = "glsandbox: cannot save a screenshot: cannot write " .. w.dir .. "/readonly-shot-001.png: "
          .. reason .. "; copy the script into a folder you can write to, or render it headless with -o\n"
        assert.is_truthy(poll(function() return read(w.err):find(message, 1, true) end), read(w.err))
        local box = wait_box(w, "failed", "cannot save a screenshot")
        assert.is_truthy(box, "no message on screen: " .. read(w.out))
        assert.is_truthy(joined(box):find(reason, 1, true), joined(box))
        assert.is_true(box.x1 <= 512 and box.y0 >= 0, "the message runs out of the window")
        assert.are.equal(before, listing(w.dir), "nothing may be left in the folder")
        assert.is_true(alive(w))
      end)
      close_window(w)
      sh("chmod 755 " .. q(dir))
      assert(ok, e)
    end)
  end)

  describe("a reload", function()
    local function dump_blocks(out)
      local blocks, current = {}, {}
      for line in out:gmatch("[^\n]*\n") do
        current[#current + 1] = line
        if line:match("^lists\t") then
          blocks[#blocks + 1] = table.concat(current)
          current = {}
        end
      end
      return blocks
    end

    it("starts the script from OpenGL's default state, as a fresh window did", function()
      local dump = read(ROOT .. "/tests/data/state_dump.lua")
      local w = open_window("state", dump)
      local ok, e = pcall(function()
        assert.is_truthy(poll(function() return #dump_blocks(read(w.out)) == 1 end), "no state dump printed")
        -- A script that changes every piece of state and leaves it so, then
        -- the dump again: the same buffers, so the reload reuses the context.
        write(w.path, read(ROOT .. "/tests/data/state_dirty.lua"))
        assert.is_truthy(poll(function() return reloads(w) == 1 end), "the dirty script never ran")
        write(w.path, dump)
        assert.is_truthy(poll(function() return #dump_blocks(read(w.out)) == 2 end), "no second dump")
        local blocks = dump_blocks(read(w.out))
        assert.is_true(count(blocks[1], "\n") > 150)
        local fresh, reused = {}, {}
        for l in blocks[1]:gmatch("[^\n]+") do fresh[#fresh + 1] = l end
        for l in blocks[2]:gmatch("[^\n]+") do reused[#reused + 1] = l end
        local differ = {}
        for i = 1, math.max(#fresh, #reused) do
          if fresh[i] ~= reused[i] then differ[#differ + 1] = ("fresh %s | reloaded %s"):format(fresh[i], reused[i]) end
        end
        assert.are.equal(0, #differ, table.concat(differ, "\n"))
        assert.is_true(alive(w))
      end)
      close_window(w)
      assert(ok, e)
    end)

    it("gives each buffer request its own surface, with exactly the bits asked for", function()
      local function source(mode)
        return ("glutInitDisplayMode(%s)\nglutInitWindowSize(32, 32)\nfunction init()\n"
          .. "  print('bits', glGetIntegerv(GL_STENCIL_BITS), glGetIntegerv(GL_DEPTH_BITS) > 0)\nend\n"
          .. "function display() glClear(GL_COLOR_BUFFER_BIT) end\n"):format(mode)
      end
      local w = open_window("modes", source("GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL"))
      local ok, e = pcall(function()
        assert.is_truthy(poll(function() return read(w.out):find("bits\t8\ttrue\n", 1, true) end))
        write(w.path, source("GLUT_RGBA | GLUT_DOUBLE"))
        assert.is_truthy(poll(function() return read(w.out):find("bits\t0\tfalse\n", 1, true) end),
          "without GLUT_STENCIL and GLUT_DEPTH the reloaded scene has neither: " .. read(w.out))
        write(w.path, source("GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL") .. "-- again\n")
        assert.is_truthy(poll(function() return count(read(w.out), "bits\t8\ttrue\n") == 2 end))
      end)
      close_window(w)
      assert(ok, e)
    end)

    it("has an alpha buffer only with GLUT_ALPHA, as headless", function()
      local function source(mode)
        -- The bits, and the alpha mask as the script set it, read back.
        return ("glutInitDisplayMode(%s)\nglutInitWindowSize(32, 32)\nfunction init()\n"
          .. "  glColorMask(true, true, true, false)\n"
          .. "  print('alpha', glGetIntegerv(GL_ALPHA_BITS), glGetBooleanv(GL_COLOR_WRITEMASK)[4])\n"
          .. "  glColorMask(true, true, true, true)\nend\n"
          .. "function display() glClear(GL_COLOR_BUFFER_BIT) end\n"):format(mode)
      end
      local w = open_window("alpha", source("GLUT_RGB | GLUT_DOUBLE"))
      local ok, e = pcall(function()
        assert.is_truthy(poll(function() return read(w.out):find("alpha\t0\tfalse\n", 1, true) end),
          "without GLUT_ALPHA the window has no alpha bits: " .. read(w.out))
        assert.equal("alpha\t0\tfalse\n", (assert(gs.render(w.path, {size = 8}))).output, "headless")
        write(w.path, source("GLUT_RGB | GLUT_ALPHA | GLUT_DOUBLE"))
        assert.is_truthy(poll(function() return read(w.out):find("alpha\t8\tfalse\n", 1, true) end),
          "with GLUT_ALPHA the window has 8: " .. read(w.out))
        assert.equal("alpha\t8\tfalse\n", (assert(gs.render(w.path, {size = 8}))).output, "headless")
      end)
      close_window(w)
      assert(ok, e)
    end)

    it("carries keep's plain data into the new Lua state and says what it left behind", function()
      local src = [[
glutInitWindowSize(32, 32)
keep.n = (keep.n or 0) + 1
keep.t = keep.t or {s = "x", list = {1, 2.5, true}}
keep.f = print
function init()
  print("keep", keep.n, keep.t.s, keep.t.list[2], keep.t.list[3], type(keep.f))
  keep.t.s = keep.t.s .. "+"
end
function display() end
      ]]
      local w = open_window("keeper", src)
      local ok, e = pcall(function()
        assert.is_truthy(poll(function() return read(w.out):find("keep\t1\tx\t2.5\ttrue\tfunction\n", 1, true) end))
        write(w.path, src .. "-- saved again\n")
        assert.is_truthy(poll(function() return read(w.out):find("keep\t2\tx+\t2.5\ttrue\tfunction\n", 1, true) end),
          "keep.n should count the reloads: " .. read(w.out))
        assert.is_truthy(read(w.err):find(w.path .. ": keep.f is a function: only numbers, strings, booleans "
          .. "and tables of them survive a reload\n", 1, true), read(w.err))
      end)
      close_window(w)
      assert(ok, e)
    end)
  end)

  describe("a student's mistakes", function()
    it("a silent mistake warns once in the window's terminal over many frames; a C habit gets its Lua form", function()
      local src = "glutInitWindowSize(32, 32)\nlocal frames = 0\nfunction display()\n  glColor3f(255, 0, 0)\n"
        .. "  frames = frames + 1\n  if frames <= 5 then print('frame ' .. frames) end\n  glutPostRedisplay()\nend\n"
      local w = open_window("silent", src)
      local ok, e = pcall(function()
        assert.is_truthy(poll(function() return read(w.out):find("frame 5\n", 1, true) end), read(w.err))
        local warning = w.path .. ":4: warning: glColor3f(255, 0, 0): the float colour calls take components in "
          .. "[0, 1] and GL clamps the rest, so this colour is (1, 0, 0); did you mean glColor3ub(255, 0, 0), which "
          .. "takes 0 to 255?\n"
        assert.are.equal(1, count(read(w.err), escape(warning)), read(w.err))
        write(w.path, src:gsub("frames = frames %+ 1", "frames++", 1))
        assert.is_truthy(poll(function()
          return read(w.err):find(w.path .. ":5: syntax error near '+': `frames++` is C; Lua writes "
            .. "`frames = frames + 1`\n", 1, true)
        end), read(w.err))
      end)
      close_window(w)
      assert(ok, e)
    end)
  end)

  describe("a hostile script", function()
    it("can't make the window's own look-ups of idle and keyboard raise: they read the globals raw", function()
      -- Trusted, so it can reach _G's metatable; a sandboxed script can't.
      local src = "debug.getmetatable(_G).__index = function(_, k) error('read ' .. tostring(k)) end\n"
        .. "function display() end\nfunction keyboard(key) print('key ' .. key) end\n"
      local w = open_window("hostile_meta", src, "--trusted")
      local ok, e = pcall(function()
        keys("a")
        assert.is_truthy(poll(function() return read(w.out):find("key a\n", 1, true) end), read(w.err))
        assert.is_true(alive(w), "the window process ended: " .. read(w.err))
      end)
      close_window(w)
      assert(ok, e)
    end)
  end)
end)
