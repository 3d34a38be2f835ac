-- Each course lab's solution in the live window (freeglut on a private
-- Xvfb server) against its headless render: the same picture, to the
-- pixel. The window runs the solution where it lies, as a student runs it;
-- the spec polls the screen until the window shows a frame of the lab's
-- size, then compares exactly (no threshold, no slack). The picking lab is
-- also clicked, with xdotool, on its red cube: the window's next frame
-- shows the cube picked, and equals the headless render of the same click
-- (gs.render's clicks), to the pixel.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"
local xvfb = require "helpers.xvfb"

local ROOT = scene.ROOT
local BIN = ROOT .. "/build/glsandbox"
local DEADLINE = 15   -- seconds for a window to show: a loaded machine is slow
local EXACT = {threshold = 0, slack = 0, allowed = 0}

local LABS = {"transforms", "lighting", "blending", "shadows", "textures", "clipplane", "picking"}
-- Where the picking lab's red cube is in its 512x512 window (y from the top).
local CUBE_CLICK = {x = 140, y = 100}
local YELLOW = {255, 230, 26}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
local function sh(cmd) return os.execute(cmd) == true end
-- What the shell commands say on the side goes to a log in the spec's own
-- temporary folder, never to /dev/null.
local LOG = temp.path("shell.log")
local function quiet(cmd) return cmd .. " >>" .. q(LOG) .. " 2>&1" end
local function have(cmd) return sh(quiet("command -v " .. cmd)) end
local function read(path) return scene.read(path) or "" end

local function poll(fn)
  local deadline = gs.clock() + DEADLINE
  while true do
    local r = table.pack(fn())
    if r[1] or gs.clock() > deadline then return table.unpack(r, 1, r.n) end
    sh("sleep 0.1")
  end
end

describe("the course labs' solutions in the window", function()
  if not (have("Xvfb") and have("xdotool") and have("import")) then
    pending("Xvfb, xdotool or ImageMagick is not installed: sudo apt-get install xvfb xdotool imagemagick")
    return
  end

  local tmp, display, xvfb_pid

  lazy_setup(function()
    tmp = temp.dir()
    display, xvfb_pid = xvfb.start(tmp, "1024x768x24")
  end)

  lazy_teardown(function()
    if xvfb_pid then sh(quiet("kill " .. xvfb_pid)) end
  end)

  local function x(cmd) return "DISPLAY=:" .. display .. " " .. cmd end

  -- The lab's solution in the window; click (optional) is made with
  -- xdotool once the window shows its first frame. The window's picture
  -- must come to equal the headless render with the same click.
  local function window_matches(lab, click)
    local path = ROOT .. "/examples/" .. lab .. "/solution.lua"
    local ref = assert(gs.render(path, {size = 512, clicks = click and {click}}))
    local dir = tmp .. "/" .. lab .. (click and "-click" or "")
    assert(sh("mkdir -p " .. q(dir)))
    assert(sh(x(("%s run %s >%s 2>%s & echo $! >%s"):format(q(BIN), q(path), q(dir .. "/out.txt"),
      q(dir .. "/err.txt"), q(dir .. "/pid")))))
    local pid = read(dir .. "/pid"):match("%d+")
    local ok, err = pcall(function()
      local id = poll(function()
        local p = io.popen(x("xdotool search --name '^glsandbox: solution[.]lua' 2>>" .. q(LOG)))
        local found = p:read("l")
        p:close()
        return found
      end)
      assert(id, "the window did not open; its stderr: " .. read(dir .. "/err.txt"))
      local shot_path = dir .. "/shot.png"
      local result
      if click then
        -- The first frame first (a click before it would reach no scene).
        local shown = poll(function()
          os.remove(shot_path)
          if not sh(x(("import -window %s png:%s 2>>%s"):format(id, q(shot_path), q(LOG)))) then return nil end
          local s = gs.load_png(shot_path)
          return s and s.width == ref.width and s:count{color = {235, 235, 224}, tolerance = 2} > 0
        end)
        assert(shown, "the window showed no frame of the lab before the click")
        assert(sh(x(("xdotool mousemove --window %s %d %d click 1"):format(id, click.x, click.y))))
      end
      local shot = poll(function()
        os.remove(shot_path)
        if not sh(x(("import -window %s png:%s 2>>%s"):format(id, q(shot_path), q(LOG)))) then return nil end
        local s = gs.load_png(shot_path)
        if not s or s.width ~= ref.width or s.height ~= ref.height then return nil end
        result = gs.compare(ref, s, EXACT)
        return result.mismatched == 0 and s
      end)
      assert(result, "no screenshot of the window's size came")
      assert.are.equal(0, result.mismatched, ("%d of %d pixels differ (max difference %s)"):format(
        result.mismatched, result.compared, tostring(result.max_diff)))
      assert.is_truthy(shot)
    end)
    if pid then sh(quiet("kill " .. pid)) end
    -- The next lab's window has the same title: wait until this one is gone.
    poll(function() return not sh(quiet("kill -0 " .. (pid or "0"))) end)
    assert(ok, err)
    return ref
  end

  for _, lab in ipairs(LABS) do
    it(lab .. ": the window shows exactly the headless render, 0 pixels differ", function()
      window_matches(lab)
    end)
  end

  it("picking: a click on the cube in the window highlights it, as the headless render of the click shows", function()
    local ref = window_matches("picking", CUBE_CLICK)
    -- The highlight is there, where the click was (frame rows count from the bottom).
    local n, box = ref:count{color = YELLOW, tolerance = 2}
    assert.is_true(n > 1000, "the clicked cube is not drawn yellow: " .. n .. " yellow pixels")
    assert.is_true(box[1] <= CUBE_CLICK.x and CUBE_CLICK.x <= box[3] and box[2] <= 511 - CUBE_CLICK.y and
      511 - CUBE_CLICK.y <= box[4], "the yellow is not under the click")
  end)
end)
