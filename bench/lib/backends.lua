-- Section 9: the headless backends side by side, OSMesa and EGL, in one
-- run: the lab's frame time at 512², start-up to PNG at 256² (the user's
-- path: `glsandbox render --backend NAME`, the launcher's exec included) and the 300 × 4-view grading run at 256², each
-- beside its pixel difference from the other backend. Rounds interleave
-- the backends (ABBA), so a noisy neighbour hits both alike.
--
-- On its own: build/glsandbox exec bench/backends.lua [GRADE_ROUNDS]

local gs = require "glsandbox"
local measure = require "lib.measure"

local M = {}

M.FRAME_ROUNDS, M.STARTUP_ROUNDS, M.GRADE_ROUNDS = 5, 7, 1
M.LAB = "examples/reflection/solution.lua"
M.CLASS = 300

local function order(list, round)
  if round % 2 == 1 then return list end
  local r = {}
  for i = #list, 1, -1 do r[#r + 1] = list[i] end
  return r
end

local function png_diff(a_path, b_path)
  local a, ea = gs.load_png(a_path)
  local b, eb = gs.load_png(b_path)
  if not a or not b then return {error = ea or eb} end
  local r = gs.compare(a, b, {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false})
  return {mismatched = r.mismatched, compared = r.compared}
end

-- Every PNG a grade run wrote, compared with the other run's: files whose
-- bytes match have the same pixels (one encoder); the others are counted.
local function grade_diff(dir_a, dir_b)
  local files, pixels, differ = 0, 0, 0
  local p = assert(io.popen("cd " .. measure.quote(dir_a) .. " && find . -name '*.png' | sort"))
  for rel in p:lines() do
    files = files + 1
    local a, b = dir_a .. "/" .. rel, dir_b .. "/" .. rel
    if not os.execute("cmp -s " .. measure.quote(a) .. " " .. measure.quote(b)) then
      local d = png_diff(a, b)
      differ = differ + 1
      pixels = pixels + (d.mismatched or 0)
    end
  end
  p:close()
  local same_csv = measure.run("cmp -s " .. measure.quote(dir_a .. "/summary.csv") .. " " ..
                               measure.quote(dir_b .. "/summary.csv") .. " && echo same || echo differ")
  return {files = files, differ = differ, pixels = pixels, summary = same_csv:match("%a+")}
end

local function make_class(dir)
  measure.run("rm -rf " .. measure.quote(dir) .. " && mkdir -p " .. measure.quote(dir))
  local sources = {}
  for name in measure.run("ls tests/corpus"):gmatch("[^\n]+") do
    if name:match("^ok_.*%.lua$") or name:match("^bug_.*%.lua$") then
      sources[#sources + 1] = "tests/corpus/" .. name
    end
  end
  local class = {}
  for i = 1, M.CLASS do
    local src = sources[(i - 1) % #sources + 1]
    local dst = ("%s/s%03d_%s"):format(dir, i, src:match("([^/]+)$"))
    measure.run("cp " .. measure.quote(src) .. " " .. measure.quote(dst))
    class[i] = dst
  end
  return class
end

function M.run(ctx)
  local names = gs.backends()
  if #names < 2 then
    local why = "one headless backend built in (" .. table.concat(names, ", ") .. ")"
    ctx.say("backends: not compared: %s", why)
    return {lines = {"Not measured: " .. why .. "."}}
  end
  local tmp = ctx.tmp .. "/backends"
  measure.run("mkdir -p " .. measure.quote(tmp))
  local res = {}
  for _, b in ipairs(names) do res[b] = {frame = {}, startup = {}, grade = {}} end
  -- The second backend's own executable, started directly: what the
  -- launcher's exec costs.
  local direct = {}

  for round = 1, M.FRAME_ROUNDS do
    for _, b in ipairs(order(names, round)) do
      local out = measure.run(measure.command({ctx.glsandbox, "exec", "--backend", b, "bench/frames.lua", M.LAB,
                                               512, 60, ("%s/frame_%s.png"):format(tmp, b)}))
      res[b].frame[round] = measure.steady(measure.parse_frames(out), 5)
    end
  end
  local second_exe = ctx.glsandbox .. "-" .. names[2]
  for round = 1, M.STARTUP_ROUNDS do
    for _, b in ipairs(order({names[1], names[2], "direct"}, round)) do
      local words = {ctx.glsandbox, "render", "--backend", b, M.LAB, "-o", ("%s/startup_%s.png"):format(tmp, b),
                     "--size", "256x256", "--quiet"}
      if b == "direct" then
        words = {"env", "-u", "GLSANDBOX_BACKEND", second_exe, "render", M.LAB, "-o", tmp .. "/startup_direct.png",
                 "--size", "256x256", "--quiet"}
        direct[round] = measure.process(ctx.proc_stat, nil, words)
      else
        res[b].startup[round] = measure.process(ctx.proc_stat, nil, words)
      end
    end
  end
  local class = make_class(tmp .. "/class")
  for round = 1, M.GRADE_ROUNDS do
    for _, b in ipairs(order(names, round)) do
      local out = ("%s/grade_%s"):format(tmp, b)
      measure.run("rm -rf " .. measure.quote(out))
      local words = {ctx.glsandbox, "grade", "--backend", b, "--reference", M.LAB, "--out", out, "--quiet",
                     "--size", "256x256"}
      for _, s in ipairs(class) do words[#words + 1] = s end
      res[b].grade[round] = measure.process(ctx.proc_stat, nil, words, {[0] = true, [1] = true}) / 1000
    end
  end

  local a, b = names[1], names[2]
  local d_frame = png_diff(("%s/frame_%s.png"):format(tmp, a), ("%s/frame_%s.png"):format(tmp, b))
  local d_start = png_diff(("%s/startup_%s.png"):format(tmp, a), ("%s/startup_%s.png"):format(tmp, b))
  local d_grade = grade_diff(("%s/grade_%s"):format(tmp, a), ("%s/grade_%s"):format(tmp, b))
  local s = {direct = measure.summary(direct)}
  for _, n in ipairs(names) do
    s[n] = {frame = measure.summary(res[n].frame), startup = measure.summary(res[n].startup),
            grade = measure.summary(res[n].grade)}
  end
  local function px(d) return d.error and ("error: " .. d.error) or ("%d of %d"):format(d.mismatched, d.compared) end
  ctx.say("backends: lab frame 512² %s %s ms, %s %s ms (pixels differing %s)", a, measure.fmt(s[a].frame, 3), b,
          measure.fmt(s[b].frame, 3), px(d_frame))
  ctx.say("backends: start-up to PNG 256² %s %s ms, %s %s ms (pixels differing %s)", a, measure.fmt(s[a].startup, 1),
          b, measure.fmt(s[b].startup, 1), px(d_start))
  ctx.say("backends: start-up to PNG 256² %s run directly %s ms", second_exe, measure.fmt(s.direct, 1))
  ctx.say("backends: grade %d × 4 views 256² %s %s s, %s %s s (%d of %d PNGs differ, %d pixels; summary.csv %s)",
          M.CLASS, a, measure.fmt(s[a].grade, 2), b, measure.fmt(s[b].grade, 2), d_grade.differ, d_grade.files,
          d_grade.pixels, d_grade.summary)

  local L = {}
  local function w(f, ...) L[#L + 1] = select("#", ...) > 0 and f:format(...) or f end
  w("The same build's two headless executables, rounds interleaved: the lab's steady frame (frames 6–60, median")
  w("of %d runs), start-up to PNG (`glsandbox render --backend NAME`, wall, %d runs, with build/glsandbox's exec",
    M.FRAME_ROUNDS, M.STARTUP_ROUNDS)
  w("into build/glsandbox-NAME) and grading %d submissions with the default 4 views (%d run%s",
    M.CLASS, M.GRADE_ROUNDS, M.GRADE_ROUNDS == 1 and "" or "s")
  w("each, to keep make bench short). \"Pixels differing\" compares the two backends' outputs exactly.")
  w("")
  w("| figure | %s | %s | %s / %s | pixels differing |", a, b, b, a)
  w("| --- | --- | --- | --- | --- |")
  w("| lab frame, 512², ms | %s | %s | %.2f | %s |", measure.fmt(s[a].frame, 3), measure.fmt(s[b].frame, 3),
    s[b].frame.median / s[a].frame.median, px(d_frame))
  w("| start-up to PNG, 256², ms | %s | %s | %.2f | %s |", measure.fmt(s[a].startup, 1), measure.fmt(s[b].startup, 1),
    s[b].startup.median / s[a].startup.median, px(d_start))
  w("| start-up, %s started directly, ms | | %s | %.2f | |", second_exe, measure.fmt(s.direct, 1),
    s.direct.median / s[a].startup.median)
  w("| grade %d × 4 views, 256², s | %s | %s | %.2f | %d in %d of %d PNGs; summary.csv %s |", M.CLASS,
    measure.fmt(s[a].grade, 2), measure.fmt(s[b].grade, 2), s[b].grade.median / s[a].grade.median, d_grade.pixels,
    d_grade.differ, d_grade.files, d_grade.summary)
  return {lines = L, summary = s, diffs = {frame = d_frame, startup = d_start, grade = d_grade}}
end

return M
