-- Each course lab's solution in the live window (freeglut on a private
-- Xvfb server) against its headless render: the same picture, to the
-- pixel. The window runs the solution where it lies, as a student runs it;
-- the spec polls the screen until the window shows a frame of the lab's
-- size, then compares exactly (no threshold, no slack).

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

local LABS = {"transforms", "lighting", "blending", "shadows", "textures", "clipplane"}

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

  for _, lab in ipairs(LABS) do
    it(lab .. ": the window shows exactly the headless render, 0 pixels differ", function()
      local path = ROOT .. "/examples/" .. lab .. "/solution.lua"
      local ref = assert(gs.render(path, {size = 512}))
      local dir = tmp .. "/" .. lab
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
    end)
  end
end)
