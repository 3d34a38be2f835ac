-- The watch soak: one real `glsandbox watch` through many saves of mixed
-- kinds, good, broken, truncated, deleted and hostile (an endless loop, a
-- memory bomb, a display list that crashes Mesa, a renderer killed with
-- SIGSEGV mid-render), each saved the way an editor saves. After every save
-- it waits for that save's reload and checks it came out as it should (a
-- frame with the saved colour, or an error that keeps the last good PNG).
-- It records the resident memory of the watch and its renderer as it goes.
--
--   local soak = dofile("tests/helpers/soak.lua")
--   local r = soak.run{saves = 120, size = 32, dir = tmp}
--   r.failures (a list of what went wrong), r.figures (for printing)
--
-- tests/soak_spec.lua runs a short one in `make test`; `make soak` runs
-- tests/soak.lua, 1000 saves.

local gs = require "glsandbox"

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local saves = dofile(here .. "saves.lua")
local W = dofile(here .. "watch_process.lua")

local M = {}

M.WARM_SAVES = 20          -- RSS growth is measured from here, once the renderer is warm
M.MAX_GROWTH_KIB = 16 * 1024

local function shell_output(cmd)
  local p = assert(io.popen(cmd, "r"))
  local out = p:read("a")
  p:close()
  return out
end

M.ROOT = shell_output("cd " .. W.quote(here .. "../..") .. " && pwd"):gsub("\n$", "")

local function good(c, i)
  return ("function display()\n  glClearColor(%.4f, %.4f, %.4f, 1.0)\n  glClear(GL_COLOR_BUFFER_BIT)\n" ..
          "  glBegin(GL_TRIANGLES)\n  glColor3f(1, 1, 1)\n  glVertex2f(0, 0)\n  glVertex2f(0.5, 0)\n" ..
          "  glVertex2f(0, 0.5)\n  glEnd()\nend\n-- save %d\n"):format(c[1] / 255, c[2] / 255, c[3] / 255, i)
end

-- Each kind: how its text is made, and whether its reload should render.
M.KINDS = {
  good = {weight = 36, renders = true},
  deleted = {weight = 6, renders = true},
  syntax = {weight = 10, text = function(i) return ("function display(\n  glClear(GL_COLOR_BUFFER_BIT)\nend\n-- %d\n"):format(i) end},
  runtime = {weight = 6, text = function(i) return ("function display()\n  glClearColour(1, 1, 1, 1)\nend\n-- %d\n"):format(i) end},
  truncated = {weight = 10, text = function(i, c) local t = good(c, i) return t:sub(1, t:find("glClear(", 1, true) + 8) end},
  endless_loop = {weight = 8, text = function(i) return ("function display()\n  while true do end\nend\n-- %d\n"):format(i) end},
  memory_bomb = {weight = 8, text = function(i)
    return ("function display()\n  local t = {}\n  while true do t[#t + 1] = string.rep('x', 100000) .. #t end\nend\n-- %d\n"):format(i)
  end},
  mesa_crash = {weight = 10, text = function(i)
    return ("function display()\n  glClear(GL_COLOR_BUFFER_BIT)\n  glNewList(1, GL_COMPILE)\n  glCallList(99)\n" ..
            "  glBegin(GL_TRIANGLES)\n  glVertex2f(0, 0)\n  glColor3f(1, 0, 0)\n  glVertex2f(1, 0)\n" ..
            "  glVertex2f(0, 1)\n  glEnd()\n  glEndList()\nend\n-- %d\n"):format(i)
  end},
  killed = {weight = 6, kill = true, text = function(i)
    -- Few instructions, long C calls: only the time budget (10 s) would
    -- end it, long after the kill.
    return ("function display()\n  print('busy %d')\n  while true do glutSolidSphere(1, 64, 64) end\nend\n"):format(i)
  end},
}
M.ORDER = {"good", "deleted", "syntax", "runtime", "truncated", "endless_loop", "memory_bomb", "mesa_crash", "killed"}
M.PATTERNS = {"inplace", "vim", "vscode", "emacs"}

-- A fixed sequence (a small LCG), so a failing run can be repeated.
local function chooser(seed)
  local state = seed
  local total = 0
  for _, k in ipairs(M.ORDER) do total = total + M.KINDS[k].weight end
  return function()
    state = (state * 1103515245 + 12345) % 2147483648
    local r = state % total
    for _, k in ipairs(M.ORDER) do
      r = r - M.KINDS[k].weight
      if r < 0 then return k end
    end
  end
end

local function colour(i)
  local k = i % 4096
  return {(k % 16) * 17, (k // 16 % 16) * 17, 255 - (k // 256) * 17}
end

local function corner_is(png, want)
  local ok, frame = pcall(gs.load_png, png)
  if not ok or not frame then return false end
  local r, g, b = frame:pixel(0, frame.height - 1)
  return math.abs(r - want[1]) <= 3 and math.abs(g - want[2]) <= 3 and math.abs(b - want[3]) <= 3
end

-- opts: saves, size, dir (a folder the run owns), seed.
function M.run(opts)
  local n = opts.saves
  local script, png = opts.dir .. "/soak.lua", opts.dir .. "/soak.png"
  local last_good = {255, 255, 255}
  saves.write(script, good(last_good, 0))
  local w = W.start{exe = M.ROOT .. "/build/glsandbox", script = script, output = png, dir = opts.dir, name = "soak",
                    args = {"--size", tostring(opts.size), "--max-instructions", "1000000", "--max-memory", "16",
                            "--quiet", "--exit-after", tostring(opts.exit_after or 3600)}}
  local r = {failures = {}, counts = {}, figures = {}}
  local function fail(i, kind, what)
    r.failures[#r.failures + 1] = ("save %d (%s): %s"):format(i, kind, what)
  end
  local ok_run, err = pcall(function()
    w:wait_ready()
    local next_kind = chooser(opts.seed or 12345)
    local start_rss, warm_rss, peak_rss = w:total_rss_kib(), nil, 0
    local parent_warm
    local t0 = gs.clock()
    for i = 1, n do
      local kind = next_kind()
      local spec = M.KINDS[kind]
      r.counts[kind] = (r.counts[kind] or 0) + 1
      local c = colour(i)
      local text = spec.text and spec.text(i, c) or good(c, i)
      if kind == "deleted" then
        saves.delete_recreate(script, text, {pause = 0.02})
      else
        saves.save(M.PATTERNS[i % #M.PATTERNS + 1], script, text)
      end
      if spec.kill then
        local marker = ("\nbusy %d\n"):format(i)
        local pid = w:wait_for(function(log) return log:find(marker, 1, true) and w:renderer_pid() end,
                               "save " .. i .. "'s marker")
        os.execute(("kill -SEGV %d"):format(pid))
      end
      local log = w:wait_for(function(text_) return W.count(text_, "^reload %d+:") >= i and text_ end,
                             ("save %d (%s)'s reload"):format(i, kind))
      local line = log:match("\nreload " .. i .. ": ([^\n]*)")
      if not line then
        fail(i, kind, "no reload line")
      elseif spec.renders then
        if not line:match(" written [%d.]+ ms after") then fail(i, kind, "did not render: " .. line) end
        if not corner_is(png, c) then fail(i, kind, "the PNG does not show the saved colour") end
        last_good = c
      else
        if not line:match("error %(above%)") then fail(i, kind, "rendered, but should have failed: " .. line) end
        if not corner_is(png, last_good) then fail(i, kind, "the PNG lost the last good frame") end
      end
      if w:status() ~= nil then
        fail(i, kind, "the watch ended")
        break
      end
      local rss = w:total_rss_kib()
      if rss > peak_rss then peak_rss = rss end
      if i == math.min(M.WARM_SAVES, n) then
        warm_rss = rss
        parent_warm = W.rss_kib(w.pid)
      end
    end
    local log = w:log()
    r.figures = {
      saves = n, seconds = gs.clock() - t0,
      start_rss_kib = start_rss, warm_rss_kib = warm_rss, end_rss_kib = w:total_rss_kib(), peak_rss_kib = peak_rss,
      watch_rss_warm_kib = parent_warm, watch_rss_end_kib = W.rss_kib(w.pid),
      crashes_reported = W.count(log, "the renderer crashed"),
      renders = W.count(log, "^reload %d+: .* written "), errors = W.count(log, "^reload %d+: .* error %(above%)"),
      alive = w:status() == nil,
    }
    local f = r.figures
    if not f.alive then fail(n, "end", "the watch is not running") end
    if f.end_rss_kib - f.warm_rss_kib > M.MAX_GROWTH_KIB then
      fail(n, "end", ("resident memory grew by %d KiB from save %d to the end (limit %d KiB)"):format(
        f.end_rss_kib - f.warm_rss_kib, M.WARM_SAVES, M.MAX_GROWTH_KIB))
    end
  end)
  w:stop()
  if not ok_run then r.failures[#r.failures + 1] = tostring(err) end
  return r
end

function M.print(r)
  local f = r.figures
  if f.saves then
    print(("soak: %d saves in %.1f s (%.1f ms a save); %d rendered, %d errors, %d renderer crashes reported"):format(
      f.saves, f.seconds, f.seconds * 1000 / f.saves, f.renders, f.errors, f.crashes_reported))
    print(("soak: resident memory, watch + renderer: start %.1f MiB, after %d saves %.1f MiB, end %.1f MiB, peak %.1f MiB; "
           .. "watch alone %.1f -> %.1f MiB; watch %s"):format(
      f.start_rss_kib / 1024, M.WARM_SAVES, f.warm_rss_kib / 1024, f.end_rss_kib / 1024, f.peak_rss_kib / 1024,
      f.watch_rss_warm_kib / 1024, f.watch_rss_end_kib / 1024, f.alive and "still running" or "ENDED"))
  end
  local kinds = {}
  for _, k in ipairs(M.ORDER) do kinds[#kinds + 1] = ("%s %d"):format(k, r.counts[k] or 0) end
  print("soak: kinds: " .. table.concat(kinds, ", "))
  for _, what in ipairs(r.failures) do print("soak: FAILED " .. what) end
end

return M
