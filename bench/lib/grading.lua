-- Section 5: grading accuracy against run time, through the real
-- `glsandbox grade` over the corpus in tests/corpus/.
--
-- The corpus's file names say what each variant is: ok_* are correct
-- solutions written differently (they must get full marks), bug_* are
-- wrong in one way (they must lose marks: "caught"), err_* fail outright
-- (syntax, runtime error, endless loop, hang, memory bomb: they must score
-- 0). The size and view-count grid grades ok_* and bug_*; err_* cost the
-- time limit or a budget whatever the setting, so they are graded once.

local json = require "dkjson"
local measure = require "lib.measure"

local M = {}

M.SIZES = {64, 128, 256, 512}
M.VIEW_COUNTS = {2, 4, 8}
M.HEADLINE = {submissions = 300, size = 256}

-- The first four are grade's default views (scripts/glsandbox/grade_views.lua),
-- so the 4-view spec is the default spec; the rest add views around them.
M.VIEWS = {
  {name = "above-1", elevation = 35, azimuth = 30},
  {name = "below", elevation = -35, azimuth = 90},
  {name = "grazing", elevation = 4, azimuth = 270},
  {name = "above-2", elevation = 55, azimuth = 150},
  {name = "above-3", elevation = 20, azimuth = 210},
  {name = "below-2", elevation = -60, azimuth = 300},
  {name = "top", elevation = 75, azimuth = 0},
  {name = "low", elevation = 12, azimuth = 120},
}

local function exists(path)
  local f = io.open(path, "r")
  if f then f:close() end
  return f ~= nil
end

local function write(path, text)
  local f = assert(io.open(path, "w"))
  f:write(text)
  f:close()
end

local function corpus()
  local out = measure.run("ls tests/corpus")
  local c = {ok = {}, bug = {}, err = {}}
  for name in out:gmatch("[^\n]+") do
    local kind = name:match("^(%a+)_.*%.lua$")
    if c[kind] then table.insert(c[kind], "tests/corpus/" .. name) end
  end
  return c
end

-- A spec with the first n views, each with a colour and a stencil compare
-- worth a point: the default spec's tests, for n views.
local function write_spec(path, n)
  local lines = {"-- bench/run.lua: " .. n .. " views, colour and stencil compare each", "return {",
                 ("  title = %q,"):format(n .. " views"), "  hints = \"default\",", "  views = {"}
  for i = 1, n do
    local v = M.VIEWS[i]
    lines[#lines + 1] = ("    {name = %q, elevation = %g, azimuth = %g},"):format(v.name, v.elevation, v.azimuth)
  end
  lines[#lines + 1] = "  },"
  lines[#lines + 1] = "  tests = {"
  for i = 1, n do
    local v = M.VIEWS[i]
    lines[#lines + 1] = ("    {name = %q, view = %q, compare = \"color\", points = 1},"):format("Colour " .. v.name, v.name)
    lines[#lines + 1] = ("    {name = %q, view = %q, compare = \"stencil\", points = 1},"):format("Stencil " .. v.name, v.name)
  end
  lines[#lines + 1] = "  },"
  lines[#lines + 1] = "}"
  write(path, table.concat(lines, "\n") .. "\n")
end

local function read_result(dir, path)
  local name = path:match("([^/]+)%.lua$")
  local f = io.open(dir .. "/" .. name .. "/results.json", "r")
  if not f then return nil end
  local r = json.decode(f:read("a"))
  f:close()
  return r
end

-- One grade run: wall ms, and each submission's result.
local function grade(ctx, subs, out, extra)
  os.execute("rm -rf " .. measure.quote(out))
  local words = {ctx.glsandbox, "grade", "--reference", "examples/reflection/solution.lua", "--out", out, "--quiet"}
  for _, w in ipairs(extra) do words[#words + 1] = w end
  for _, s in ipairs(subs) do words[#words + 1] = s end
  local wall, rss, status = measure.process(ctx.proc_stat, nil, words, {[0] = true, [1] = true})
  local results = {}
  for i, s in ipairs(subs) do results[i] = read_result(out, s) end
  return {wall = wall, rss = rss, status = status, results = results}
end

-- Shares over the results: ok_* given full marks, bug_* (and err_*) caught.
local function accuracy(subs, results)
  local a = {ok = 0, ok_n = 0, caught = 0, bug_n = 0, missing = 0, seconds = {}, wrong = {}}
  for i, path in ipairs(subs) do
    local r = results[i]
    local kind = path:match("([%a]+)_[^/]*%.lua$")
    if not r then
      a.missing = a.missing + 1
      a.wrong[#a.wrong + 1] = path:match("([^/]+)%.lua$") .. " (no results.json)"
    else
      if r.seconds then a.seconds[#a.seconds + 1] = r.seconds end
      local full = r.max_score and r.max_score > 0 and r.score == r.max_score
      if kind == "ok" then
        a.ok_n = a.ok_n + 1
        if full then a.ok = a.ok + 1 else a.wrong[#a.wrong + 1] = path:match("([^/]+)%.lua$") .. " not given full marks" end
      else
        a.bug_n = a.bug_n + 1
        if not full then a.caught = a.caught + 1 else a.wrong[#a.wrong + 1] = path:match("([^/]+)%.lua$") .. " given full marks" end
      end
    end
  end
  a.exact = a.missing == 0 and a.ok == a.ok_n and a.caught == a.bug_n
  return a
end

local function pct(n, d) return d > 0 and ("%d/%d (%.0f %%)"):format(n, d, 100 * n / d) or "—" end

function M.run(ctx)
  local missing = {}
  if not exists("scripts/glsandbox/grade.lua") then missing[#missing + 1] = "scripts/glsandbox/grade.lua" end
  if not exists("tests/corpus") then missing[#missing + 1] = "tests/corpus/" end
  if #missing > 0 then
    local why = "`glsandbox grade` is not usable yet (missing: " .. table.concat(missing, ", ") .. ")"
    ctx.say("grading: %s", why)
    return {why = why, lines = {"Not measured: " .. why .. "."}}
  end
  local c = corpus()
  if #c.ok == 0 or #c.bug == 0 then
    local why = "tests/corpus/ holds no ok_*.lua or no bug_*.lua variants"
    return {why = why, lines = {"Not measured: " .. why .. "."}}
  end
  local normal = {}
  for _, p in ipairs(c.ok) do normal[#normal + 1] = p end
  for _, p in ipairs(c.bug) do normal[#normal + 1] = p end
  local dir = ctx.tmp .. "/grade"
  measure.run("mkdir -p " .. measure.quote(dir))

  -- The grid: one grade run per setting over ok_* and bug_*.
  local grid = {}
  for _, n in ipairs(M.VIEW_COUNTS) do write_spec(("%s/spec_%d.lua"):format(dir, n), n) end
  for _, size in ipairs(M.SIZES) do
    for _, n in ipairs(M.VIEW_COUNTS) do
      local g = grade(ctx, normal, dir .. "/out", {"--spec", ("%s/spec_%d.lua"):format(dir, n),
                                                   "--size", size .. "x" .. size})
      local a = accuracy(normal, g.results)
      local row = {size = size, views = n, wall = g.wall, per_sub = g.wall / 1000 / #normal, acc = a,
                   sub = #a.seconds > 0 and measure.summary(a.seconds) or nil}
      grid[#grid + 1] = row
      ctx.say("grade %3d² × %d views: %.2f s for %d (%.3f s each)  full marks %s  caught %s", size, n, g.wall / 1000,
              #normal, row.per_sub, pct(a.ok, a.ok_n), pct(a.caught, a.bug_n))
    end
  end
  -- Cheapest by the median time a submission takes in its worker (over
  -- the 21, robust to one slow moment), then by the run's wall time.
  local function cost(row) return row.sub and row.sub.median or row.per_sub end
  local cheapest
  for _, row in ipairs(grid) do
    if row.acc.exact and (not cheapest or cost(row) < cost(cheapest) or
                          (cost(row) == cost(cheapest) and row.per_sub < cheapest.per_sub)) then
      cheapest = row
    end
  end

  -- err_*: once, at the default setting, with a short time limit.
  local err_run
  if #c.err > 0 then
    local g = grade(ctx, c.err, dir .. "/out_err", {"--timeout", "2"})
    err_run = {wall = g.wall, acc = accuracy(c.err, g.results), results = g.results}
    ctx.say("grade err_*: %.2f s for %d, caught %s", g.wall / 1000, #c.err, pct(err_run.acc.caught, err_run.acc.bug_n))
  end

  -- The headline: 300 submissions (ok_* and bug_* copied round-robin) with
  -- the default spec at 256²: as many runs (up to 5) as the time left allows.
  local hdir = dir .. "/class"
  measure.run("rm -rf " .. measure.quote(hdir) .. " && mkdir -p " .. measure.quote(hdir))
  local class = {}
  local texts = {}
  for i, src in ipairs(normal) do
    local f = assert(io.open(src, "rb"))
    texts[i] = f:read("a")
    f:close()
  end
  for i = 1, M.HEADLINE.submissions do
    local k = (i - 1) % #normal + 1
    local dst = ("%s/s%03d_%s"):format(hdir, i, normal[k]:match("([^/]+)$"))
    write(dst, texts[k])
    class[i] = dst
  end
  -- Beside each headline run, in the same round, the floor: the C twin of
  -- the lab rendering the same 1,200 views (300 × grade's four default
  -- views) in one warm context, each frame's colour, depth and stencil read
  -- back (build/bench/reflection --grading), as the sum of its frame times
  -- on one core and that split evenly over the cores.
  local head_walls, head_acc, floor_one, ratios = {}, nil, {}, {}
  local views_n = M.HEADLINE.submissions * 4
  for run = 1, ctx.runs do
    local g = grade(ctx, class, dir .. "/out_class", {"--size", M.HEADLINE.size .. "x" .. M.HEADLINE.size})
    head_walls[run] = g.wall / 1000
    if run == 1 then head_acc = accuracy(class, g.results) end
    local floor_ok, frames = pcall(function()
      return measure.parse_frames(measure.run(measure.line({LP_NUM_THREADS = "0"}, {"build/bench/reflection", "--size",
        tostring(M.HEADLINE.size), "--frames", tostring(views_n), "--grading"})))
    end)
    if floor_ok then
      local sum = 0
      for _, ms in ipairs(frames) do sum = sum + ms end
      floor_one[run] = sum / 1000
      ratios[run] = head_walls[run] / (floor_one[run] / ctx.cores)
    end
    ctx.say("grade 300 × 4 views at 256²: run %d, %.2f s; the floor %s", run, g.wall / 1000,
      floor_one[run] and ("%.2f s on one core"):format(floor_one[run]) or "not measured")
    if ctx.deadline and ctx.clock() + g.wall / 1000 > ctx.deadline then break end
  end
  local headline = measure.summary(head_walls)
  local floor = #floor_one > 0 and measure.summary(floor_one) or nil
  local ratio = #ratios > 0 and measure.summary(ratios) or nil
  local profile = ctx.profile and ctx.profile(nil, {ctx.glsandbox, "grade", "--reference", "examples/reflection/solution.lua",
    "--out", dir .. "/out_profile", "--quiet", "--size", "256x256", table.unpack(normal)})

  -- The report section.
  local L = {}
  local function w(f, ...) L[#L + 1] = select("#", ...) > 0 and f:format(...) or f end
  w("`glsandbox grade --reference examples/reflection/solution.lua --spec SPEC --size N` over the corpus in")
  w("tests/corpus/: %d correct variants (ok_*) must get full marks, %d buggy ones (bug_*) must lose marks.", #c.ok, #c.bug)
  w("SPEC has the first N of these views, each with a colour and a stencil compare worth a point (with 4 views")
  w("it is grade's default spec): %s.", (function()
    local t = {}
    for _, v in ipairs(M.VIEWS) do t[#t + 1] = ("%s (elevation %g°, azimuth %g°)"):format(v.name, v.elevation, v.azimuth) end
    return table.concat(t, ", ")
  end)())
  w("One grade run per setting (%d submissions, --jobs = the CPUs): \"s per submission\" is the run's wall time", #normal)
  w("over the submissions; \"in its worker\" is the median (min–max) over the submissions of the time each took in")
  w("its worker (results.json `seconds`): the per-submission figure is a median over %d submissions rather than", #normal)
  w("over 5 runs, which would not fit in make bench's five minutes. Renders are deterministic, so accuracy does not")
  w("vary between runs.")
  w("")
  w("| size | views | s per submission | in its worker, s | correct given full marks | buggy caught | exact |")
  w("| --- | --- | --- | --- | --- | --- | --- |")
  for _, row in ipairs(grid) do
    local mark = row == cheapest and "**yes: cheapest exact**" or (row.acc.exact and "yes" or "no")
    w("| %d² | %d | %.3f | %s | %s | %s | %s |", row.size, row.views, row.per_sub, row.sub and measure.fmt(row.sub, 3) or "—",
      pct(row.acc.ok, row.acc.ok_n), pct(row.acc.caught, row.acc.bug_n), mark)
  end
  w("")
  local misses = {}
  for _, row in ipairs(grid) do
    if #row.acc.wrong > 0 then
      misses[#misses + 1] = ("%d² × %d views: %s"):format(row.size, row.views, table.concat(row.acc.wrong, ", "))
    end
  end
  if #misses > 0 then
    w("Wrong grades:")
    w("")
    for _, m in ipairs(misses) do w("- %s", m) end
    w("")
  end
  if cheapest then
    w("Cheapest setting that is still exact (by the median time in a worker): **%d² with %d views, %.3f s in its",
      cheapest.size, cheapest.views, cost(cheapest))
    w("worker, %.3f s per submission of the run's wall time**.", cheapest.per_sub)
  else
    w("No setting in the grid grades the corpus exactly.")
  end
  w("")
  if err_run then
    w("The %d failing variants (err_*), graded once at 256² × 4 views with --timeout 2: %s scored 0, in %.2f s", #c.err,
      pct(err_run.acc.caught, err_run.acc.bug_n), err_run.wall / 1000)
    w("(the hang costs its whole time limit).")
    w("")
  end
  w("Headline: %d submissions (the %d ok_* and bug_* files copied round-robin) × 4 views (the default spec) at",
    M.HEADLINE.submissions, #normal)
  w("%d²: **%s s** over %d run%s%s; correct given full marks %s, buggy caught %s.", M.HEADLINE.size,
    measure.fmt(headline, 2), headline.n, headline.n == 1 and "" or "s",
    headline.n < ctx.runs and (" (fewer than %d: more would pass make bench's five minutes)"):format(ctx.runs) or "",
    pct(head_acc.ok, head_acc.ok_n), pct(head_acc.caught, head_acc.bug_n))
  w("")
  if floor then
    w("The floor beside it, in the same rounds: the lab's C twin rendering the same %d views in one warm context", views_n)
    w("and reading each frame's colour, depth and stencil back (`build/bench/reflection --grading`): **%s s** on one",
      measure.fmt(floor, 2))
    w("core, %.2f s split over the %d cores. Grading takes **%s×** the split floor (the median of the per-round", floor.median / ctx.cores,
      ctx.cores, measure.fmt(ratio, 2))
    w("ratios). Above the floor, grading starts the script and its Lua state once a submission, draws the frame")
    w("each view comes from (n + 1 frames for n views), traces one view's draws for the hints, compares, writes a")
    w("picture for each failing test and the results, and forks a worker for each batch of up to 100 submissions.")
    w("")
  end
  if profile then
    w("Where grading's time goes: `perf record` of grading the %d ok_* and bug_* files at 256² × 4 views (the", #normal)
    w("parent and its forked workers), share of samples by library, and the largest symbols:")
    w("")
    w("| library | share | | symbol | share |")
    w("| --- | --- | --- | --- | --- |")
    for i = 1, math.max(#profile.dsos, #profile.symbols) do
      local d, s = profile.dsos[i], profile.symbols[i]
      w("| %s | %s | | %s | %s |", d and d.name or "", d and ("%.1f %%"):format(d.share) or "",
        s and s.name or "", s and ("%.1f %%"):format(s.share) or "")
    end
  end
  return {lines = L, headline = headline, headline_s = headline.median, floor = floor, floor_ratio = ratio,
          accuracy = head_acc, cheapest = cheapest, grid = grid, profile = profile,
          class_dir = hdir, normal = normal}
end

return M
