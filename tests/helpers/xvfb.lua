-- A private X server for a spec file that opens real windows.
--
--   local xvfb = require "helpers.xvfb"
--   local display, pid = xvfb.start(dir, "1024x768x24")
--
-- -displayfd makes Xvfb choose a free display number itself and report it,
-- so specs and parallel runs never race for one. The server's display
-- number, log and pid files live in dir, which the caller owns.

local gs = require "glsandbox"

local M = {}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local function read(path)
  local f = io.open(path, "rb")
  if not f then return "" end
  local text = f:read("a") or ""
  f:close()
  return text
end

-- Starts Xvfb with one screen of the given geometry; returns the display
-- number (a string) and the server's pid, or fails with Xvfb's own log.
function M.start(dir, screen)
  local started = os.execute(("Xvfb -displayfd 3 -screen 0 %s -nolisten tcp -noreset 3>%s 2>%s & echo $! >%s")
    :format(screen, q(dir .. "/display"), q(dir .. "/xvfb.log"), q(dir .. "/xvfb.pid")))
  assert(started == true, "could not start Xvfb")
  local pid = read(dir .. "/xvfb.pid"):match("%d+")
  local deadline = gs.clock() + 10
  local display
  repeat
    display = read(dir .. "/display"):match("^(%d+)\n")
    if not display then os.execute("sleep 0.05") end
  until display or gs.clock() > deadline
  assert(display, "Xvfb did not start: " .. read(dir .. "/xvfb.log"))
  return display, pid
end

return M
