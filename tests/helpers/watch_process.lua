-- A real `glsandbox watch` process in the background, for the reload tests
-- and the reload benchmark: started through the shell with its output in a
-- log file, read back line by line, waited on with deadlines, and stopped
-- by its pid.
--
--   local W = dofile("tests/helpers/watch_process.lua")
--   local w = W.start{exe = "build/glsandbox", script = s, output = png, dir = tmp, args = {"--size", "64"}}
--   w:wait_ready()
--   w:wait_for(function(log) return W.count(log, "^reload %d+:") >= 1 end, "a reload")
--   w:stop()    --> the exit status, once the process has ended

local gs = require "glsandbox"
local system = require "system"  -- lua-system, which busted depends on

local M = {}
M.__index = M

M.POLL = 0.002          -- seconds between looks at the log
M.TIMEOUT = 15          -- seconds any one wait may take on a loaded machine

local function quote(s)
  return "'" .. tostring(s):gsub("'", "'\\''") .. "'"
end
M.quote = quote

local read = require("glsandbox.report").read_file
M.read = read

-- The top-left pixel of a PNG watch wrote, as {r, g, b}: the scenes the
-- reload tests save clear the whole frame to one colour.
function M.corner(png)
  local frame = assert(gs.load_png(png))
  local r, g, b = frame:pixel(0, frame.height - 1)
  return {r, g, b}
end

-- Fails unless the PNG's top-left pixel is want within tolerance levels.
function M.assert_corner(png, want, tolerance)
  local got = M.corner(png)
  for i = 1, 3 do
    assert(math.abs(got[i] - want[i]) <= tolerance,
      ("%s: the top-left pixel is %d,%d,%d; the scene cleared to %d,%d,%d"):format(png, got[1], got[2], got[3],
        want[1], want[2], want[3]))
  end
end

-- Lines of text matching pattern.
function M.count(text, pattern)
  local n = 0
  for line in (text or ""):gmatch("[^\n]*") do
    if line:match(pattern) then n = n + 1 end
  end
  return n
end

function M.lines(text, pattern)
  local out = {}
  for line in (text or ""):gmatch("[^\n]+") do
    if not pattern or line:match(pattern) then out[#out + 1] = line end
  end
  return out
end

-- opts: exe, script, output, dir (for the log, pid and status files),
-- args (more options), name (distinguishes several processes in one dir).
function M.start(opts)
  local self = setmetatable({}, M)
  local name = opts.name or "watch"
  self.log_path = ("%s/%s.log"):format(opts.dir, name)
  self.pid_path = ("%s/%s.pid"):format(opts.dir, name)
  self.status_path = ("%s/%s.status"):format(opts.dir, name)
  -- What the shell and kill say goes here, in the caller's folder, never to
  -- a path it doesn't own.
  self.shell_path = ("%s/%s.shell"):format(opts.dir, name)
  for _, p in ipairs({self.log_path, self.pid_path, self.status_path}) do os.remove(p) end
  local words = {quote(opts.exe), "watch", quote(opts.script), "-o", quote(opts.output)}
  for _, a in ipairs(opts.args or {}) do words[#words + 1] = quote(a) end
  -- The subshell records the watch's pid, then its exit status when it ends.
  local cmd = ("( %s > %s 2>&1 & echo $! > %s; wait $!; echo $? > %s ) >> %s 2>&1 &"):format(
    table.concat(words, " "), quote(self.log_path), quote(self.pid_path), quote(self.status_path), quote(self.shell_path))
  assert(os.execute(cmd), "cannot start the shell for: " .. cmd)
  self.pid = self:wait_for(function()
    local text = read(self.pid_path)
    return text and text:match("^(%d+)\n")
  end, "the watch process's pid")
  return self
end

function M:log()
  return read(self.log_path) or ""
end

-- Polls until pred(log) returns a true value, and returns it; raises with
-- the log when the deadline passes, so a failure says what did happen.
function M:wait_for(pred, what, timeout)
  local deadline = gs.clock() + (timeout or M.TIMEOUT)
  repeat
    local log = self.log_path and self:log() or ""
    local v = pred(log)
    if v then return v end
    system.sleep(M.POLL)
  until gs.clock() > deadline
  error(("waited %g s for %s; the watch log says:\n%s"):format(timeout or M.TIMEOUT, what, self:log()), 2)
end

function M:wait_ready()
  return self:wait_for(function(log) return log:match("\nwatching [^\n]*\n") or log:match("^watching [^\n]*\n") end,
                       "the line 'watching ...'")
end

-- The watch's renderer process (its one child), or nil between renderers.
function M:renderer_pid()
  local text = read(("/proc/%d/task/%d/children"):format(self.pid, self.pid))
  return text and tonumber(text:match("(%d+)"))
end

-- Resident memory of a process in KiB, from /proc/PID/status; nil once it
-- has ended.
function M.rss_kib(pid)
  local text = pid and read(("/proc/%d/status"):format(pid))
  return text and tonumber(text:match("\nVmRSS:%s*(%d+) kB"))
end

-- The watch and its renderer together: what the session costs the machine.
function M:total_rss_kib()
  return (M.rss_kib(self.pid) or 0) + (M.rss_kib(self:renderer_pid()) or 0)
end

function M:reloads()
  return M.count(self:log(), "^reload %d+:")
end

function M:status()
  local text = read(self.status_path)
  return text and tonumber(text:match("^(%d+)"))
end

-- Waits for the process to end by itself; returns its exit status.
function M:wait_exit(timeout)
  return self:wait_for(function() return self:status() end, "the watch process to end", timeout)
end

-- Ends the process (SIGTERM, as a terminal's Ctrl-C would with SIGINT) and
-- waits for it; SIGKILL if it has not ended within timeout. Returns the
-- exit status. Safe to call twice.
function M:stop(signal, timeout)
  if not self.pid then return nil end
  if self:status() == nil then
    os.execute(("kill -%s %s 2>> %s"):format(signal or "TERM", self.pid, quote(self.shell_path)))
    local deadline = gs.clock() + (timeout or 5)
    while self:status() == nil and gs.clock() < deadline do system.sleep(M.POLL) end
    if self:status() == nil then
      os.execute(("kill -KILL %s 2>> %s"):format(self.pid, quote(self.shell_path)))
      deadline = gs.clock() + 5
      while self:status() == nil and gs.clock() < deadline do system.sleep(M.POLL) end
    end
  end
  return self:status()
end

return M
