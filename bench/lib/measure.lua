-- Running the benchmark's programs and summarising what they print.
--
-- Every timed program runs in its own process, so environment settings
-- (LP_NUM_THREADS, GALLIUM_DRIVER, GLIBC_TUNABLES) apply to it as they
-- would to a user's run, and the driver's own process stays out of the
-- figures.

local M = {}

-- Quotes one word for sh.
function M.quote(s)
  s = tostring(s)
  if s:match("^[%w%./_=,:+-]+$") then return s end
  return "'" .. s:gsub("'", "'\\''") .. "'"
end

function M.command(words)
  local out = {}
  for i, w in ipairs(words) do out[i] = M.quote(w) end
  return table.concat(out, " ")
end

local function sleep(seconds)
  os.execute("sleep " .. seconds)
end

-- Runs a shell command line; returns its stdout, or raises with its stderr.
-- Exit status 126/127 (the program can't be run) is retried a few times:
-- other work on this machine may be relinking build/glsandbox right then.
function M.run(cmdline, attempt)
  attempt = attempt or 1
  local errfile = os.tmpname()
  local p = assert(io.popen(cmdline .. " 2>" .. errfile, "r"))
  local out = p:read("a")
  local ok, how, code = p:close()
  local ef = io.open(errfile, "r")
  local err = ef and ef:read("a") or ""
  if ef then ef:close() end
  os.remove(errfile)
  if not ok and (code == 126 or code == 127) and attempt < 5 then
    sleep(2)
    return M.run(cmdline, attempt + 1)
  end
  if not ok then
    error(("command failed (%s %s): %s\n%s"):format(tostring(how), tostring(code), cmdline, err), 0)
  end
  return out, err
end

-- env: {NAME = value} or nil; words: the program and its arguments.
function M.line(env, words)
  local parts = {}
  if env then
    local names = {}
    for k in pairs(env) do names[#names + 1] = k end
    table.sort(names)
    for _, k in ipairs(names) do parts[#parts + 1] = k .. "=" .. M.quote(env[k]) end
  end
  parts[#parts + 1] = M.command(words)
  return table.concat(parts, " ")
end

-- Parses "frame_ms t1 t2 ..." (and "render_s S" if present).
function M.parse_frames(out)
  local list = out:match("frame_ms ([^\n]*)")
  if not list then error("no frame_ms line in:\n" .. out, 0) end
  local ms = {}
  for v in list:gmatch("%S+") do ms[#ms + 1] = tonumber(v) end
  return ms, tonumber(out:match("render_s (%S+)"))
end

function M.median(list)
  local t = {}
  for i, v in ipairs(list) do t[i] = v end
  table.sort(t)
  local n = #t
  if n == 0 then return nil end
  if n % 2 == 1 then return t[(n + 1) // 2] end
  return (t[n // 2] + t[n // 2 + 1]) / 2
end

function M.range(list)
  local lo, hi = math.huge, -math.huge
  for _, v in ipairs(list) do
    if v < lo then lo = v end
    if v > hi then hi = v end
  end
  return lo, hi
end

-- {median, min, max, n, runs} of a list of per-run figures.
function M.summary(list)
  local lo, hi = M.range(list)
  return {median = M.median(list), min = lo, max = hi, n = #list, runs = list}
end

-- The steady frame time of one run: the median of its frames after the
-- first `warmup` (the first frame pays llvmpipe's shader compilation).
function M.steady(ms, warmup)
  local rest = {}
  for i = warmup + 1, #ms do rest[#rest + 1] = ms[i] end
  return M.median(rest)
end

-- One timed process through build/bench/proc_stat: wall ms, peak RSS KiB
-- and exit status. allowed: the statuses that are not a failure ({[0] =
-- true} unless given).
function M.process(proc_stat, env, words, allowed)
  allowed = allowed or {[0] = true}
  for attempt = 1, 5 do
    local out = M.run(M.line(env, {proc_stat, table.unpack(words)}))
    local wall, rss, status = out:match("wall_ms=(%S+) maxrss_kb=(%S+) status=(%S+)")
    if not wall then error("proc_stat printed: " .. out, 0) end
    status = tonumber(status)
    if (status == 126 or status == 127) and attempt < 5 then
      sleep(2)
    elseif not allowed[status] then
      error(("exit status %d from: %s"):format(status, M.command(words)), 0)
    else
      return tonumber(wall), tonumber(rss), status
    end
  end
end

-- Formats a summary as "median (min–max)".
function M.fmt(s, digits)
  if not s or not s.median then return "n/a" end
  local f = "%." .. (digits or 2) .. "f"
  return (f .. " (" .. f .. "–" .. f .. ")"):format(s.median, s.min, s.max)
end

return M
