-- Renders for a reload loop (watch, the window's check of each save) in a
-- renderer process of their own, so that no save can end the loop: a
-- SIGSEGV inside Mesa, an abort, or a C call stuck past its time budget
-- ends the renderer, and the save gets an error at the best position known.
--
--   local renderer = require("glsandbox.renderer")
--   local r = renderer.new(script, ropts, {isolated = true, outputs = fn})
--   local outcome = r:render([overrides])  --> {err =, warnings =, files =, ...}
--   r:close()
--
-- One renderer lives across reloads and keeps its GL context, so a reload
-- costs what an in-process one does plus one request and reply over a
-- pipe; only after a crash does the next save pay for a new process and
-- context. outputs(frame) runs in the renderer with the frame (write the
-- PNG there: the pixels never cross the pipe) and returns a table of plain
-- values merged into the outcome. The frame is freed as soon as it is done.

local gs = require "glsandbox"
local wire = require "glsandbox.wire"

local M = {}
M.__index = M

-- Seconds the parent waits beyond the budgets before it ends a renderer
-- that neither answered nor died: the renderer's own watchdog should have
-- ended it 2 s after the budget.
M.GRACE_SECONDS = 5

local function plain_error(err)
  if not err then return nil end
  return {message = err.message, source = err.source, line = err.line, traceback = err.traceback, kind = err.kind}
end

-- The render itself, wherever it runs.
local function render_once(script, ropts, outputs)
  local frame, err, extras = gs.render(script, ropts)
  local outcome = {err = plain_error(err), warnings = extras and extras.warnings, files = extras and extras.files}
  if frame then
    if outputs then
      for k, v in pairs(outputs(frame) or {}) do outcome[k] = v end
    end
    frame:free()
  end
  return outcome
end

function M.new(script, ropts, opts)
  local self = setmetatable({script = script, ropts = ropts, outputs = opts and opts.outputs,
                             isolated = not (opts and opts.isolated == false)}, M)
  local max_seconds = ropts.max_seconds or 10
  -- Every callback of a render has the time budget: the top level, init,
  -- reshape and each frame's display.
  self.timeout = max_seconds * ((ropts.frames or 1) + 3) + M.GRACE_SECONDS
  return self
end

local function crash_error(script, reason, position)
  local source, line = (position or ""):match("^(.*):(%d+)$")
  source = source or script
  line = tonumber(line) or 0
  local where = line > 0 and ("%s:%d"):format(source, line) or source
  local message
  local signal = reason:match("^crashed %((SIG%u+)")
  local next_save = "the last good frame stays, and the next save renders in a new renderer"
  if signal then
    local what = (signal == "SIGSEGV" or signal == "SIGBUS") and " inside Mesa" or ""
    message = ("%s: the renderer crashed (%s%s) %s; %s. A display list that calls a list which was never "
               .. "compiled, or one that sets a colour after its first vertex, can crash Mesa: check the GL calls "
               .. "here"):format(where, signal, what, line > 0 and "in this line's call" or "during the render",
               next_save)
  elseif reason:match("^exited with status") then
    message = ("%s: the renderer stopped (it %s; its message is above); %s"):format(where, reason, next_save)
  else
    message = ("%s: the renderer was %s; %s"):format(where, reason, next_save)
  end
  return {message = message, source = source, line = line, traceback = "", kind = "crash"}
end

-- A renderer that died while idle (killed from outside, out of memory)
-- says nothing about the save: it is replaced before the request, quietly.
function M:ensure()
  if self.worker and not self.worker:alive() then
    self.worker = nil
    self.restarts = (self.restarts or 0) + 1
  end
  if not self.worker then
    local script, ropts, outputs = self.script, self.ropts, self.outputs
    local armed = false
    self.worker = gs.worker(function(request)
      if not armed then
        -- The renderer owns its process: a callback stuck inside one C
        -- call past its budget ends it, with a message, not the session.
        gs.watchdog(true)
        armed = true
      end
      local ro = ropts
      local overrides = wire.decode(request)
      if next(overrides) then
        ro = {}
        for k, v in pairs(ropts) do ro[k] = v end
        for k, v in pairs(overrides) do ro[k] = v end
      end
      return wire.encode(render_once(script, ro, outputs))
    end)
  end
  return self.worker
end

-- overrides: plain values that replace fields of ropts for this render.
function M:render(overrides)
  if not self.isolated then
    local ro = self.ropts
    if overrides and next(overrides) then
      ro = {}
      for k, v in pairs(self.ropts) do ro[k] = v end
      for k, v in pairs(overrides) do ro[k] = v end
    end
    return render_once(self.script, ro, self.outputs)
  end
  local request = wire.encode(overrides or {})
  local ok, reply, position
  -- A renderer killed by a signal with no script position was not running
  -- the script: it was killed while idle, just before this request reached
  -- it. That says nothing about the save, which gets one more try.
  for _ = 1, 2 do
    local worker = self:ensure()
    ok, reply, position = worker:call(request, self.timeout)
    if ok then return wire.decode(reply) end
    if worker:alive() then
      -- The renderer raised outside the script (a bug of glsandbox's own):
      -- report it as it is, and keep the renderer.
      return {err = {message = "glsandbox: internal error in the renderer: " .. tostring(reply),
                     source = self.script, line = 0, traceback = "", kind = "internal"}}
    end
    self.worker = nil
    if position or not tostring(reply):match("^crashed") then break end
    self.restarts = (self.restarts or 0) + 1
  end
  self.crashes = (self.crashes or 0) + 1
  return {err = crash_error(self.script, reply, position), crashed = true}
end

function M:pid()
  return self.worker and self.worker:pid()
end

function M:close()
  if self.worker then self.worker:close() end
  self.worker = nil
end

return M
