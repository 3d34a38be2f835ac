-- DIR/index.html: the class report, one self-contained page that works
-- offline (styles, script and pictures inline): a sortable table of the
-- students, a histogram of the scores, the pass rate of each test and each
-- step, the most frequent hints, groups of identical submissions, and a
-- section per student with their triptychs (labelled yours, reference,
-- difference), hints and output.
--
-- It is built from every DIR/<name>/glsandbox.json, so a regrade merged
-- into DIR and shards merged by grade-merge show the whole class.

local json = require "dkjson"
local lfs = require "lfs"
-- LuaSocket's mime module: base64 in C. The class page embeds every
-- failing test's picture, and a pure-Lua encoder cost seconds a class.
local mime = require "mime"
local report = require "glsandbox.report"
local lexer = require "glsandbox.grade_lexer"
local utf8_text = require "glsandbox.utf8_text"

local M = {}

M.RESULT = "glsandbox.json"

-- Repaired to UTF-8 here too: a result graded in this run comes from
-- memory, where the student's output may still hold stray bytes.
local function esc(s)
  return (utf8_text.repair(tostring(s == nil and "" or s)):gsub("[&<>\"']", {["&"] = "&amp;", ["<"] = "&lt;", [">"] = "&gt;",
    ['"'] = "&quot;", ["'"] = "&#39;"}))
end

local function anchor(name) return "s-" .. tostring(name):gsub("[^%w_-]", "_") end

-- Every student's rich result in dir, by name. known (optional) holds
-- results already in memory by name, which are not read again.
function M.load(dir, known)
  local list = {}
  local ok, iter, state = pcall(lfs.dir, dir)
  if not ok then return list end
  for e in iter, state do
    if e:sub(1, 1) ~= "." then
      local r = known and known[e]
      if not r then
        local text = report.read_file(dir .. "/" .. e .. "/" .. M.RESULT)
        r = text and json.decode(text)
      end
      if type(r) == "table" and r.name then list[#list + 1] = r end
    end
  end
  table.sort(list, function(a, b) return a.name:lower() < b.name:lower() end)
  return list
end

-- Submissions that are the same: byte for byte, and once comments,
-- whitespace and local names are normalised (glsandbox.grade_lexer).
function M.identical(results)
  local exact, same = {}, {}
  for _, r in ipairs(results) do
    if r.source then
      local k = r.source
      exact[k] = exact[k] or {}
      table.insert(exact[k], r.name)
      local n = r.normalized
      if n == nil then n = lexer.normalize(r.source) end
      if n then
        same[n] = same[n] or {}
        table.insert(same[n], r.name)
      end
    end
  end
  local function groups(by)
    local out = {}
    for _, names in pairs(by) do
      if #names > 1 then
        table.sort(names)
        out[#out + 1] = names
      end
    end
    table.sort(out, function(a, b)
      if #a ~= #b then return #a > #b end
      return a[1] < b[1]
    end)
    return out
  end
  local byte_groups = groups(exact)
  -- Normalised groups that are just a byte-identical group add nothing.
  local byte_key = {}
  for _, g in ipairs(byte_groups) do byte_key[table.concat(g, "\0")] = true end
  local norm = {}
  for _, g in ipairs(groups(same)) do
    if not byte_key[table.concat(g, "\0")] then norm[#norm + 1] = g end
  end
  return byte_groups, norm
end

local function data_uri(path)
  local bytes = report.read_file(path)
  if not bytes then return nil end
  return "data:image/png;base64," .. (mime.b64(bytes) or "")
end

local CSS = [[
body{font:14px/1.4 sans-serif;margin:1.5em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.6em}
table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:2px 6px;text-align:left}
th{background:#eee;cursor:pointer;user-select:none}th.sorted-asc:after{content:" \25B2"}th.sorted-desc:after{content:" \25BC"}
td.pass{background:#dfd}td.fail{background:#fdd}.bar{fill:#4a7}.axis{font-size:11px}
figure{display:inline-block;margin:6px}figcaption{font-size:12px}
.labels{display:flex;font-size:12px}.labels span{flex:1;text-align:center}
.student{border-top:2px solid #888;margin-top:2em}pre{background:#f6f6f6;padding:6px;white-space:pre-wrap}
]]

local SORT_JS = [==[
document.querySelectorAll("table.sortable").forEach(function (table) {
  table.querySelectorAll("th").forEach(function (th, col) {
    th.addEventListener("click", function () {
      var body = table.tBodies[0], rows = Array.prototype.slice.call(body.rows);
      var asc = !th.classList.contains("sorted-asc");
      table.querySelectorAll("th").forEach(function (h) { h.classList.remove("sorted-asc", "sorted-desc"); });
      th.classList.add(asc ? "sorted-asc" : "sorted-desc");
      rows.sort(function (a, b) {
        var x = a.cells[col].getAttribute("data-v") || a.cells[col].textContent;
        var y = b.cells[col].getAttribute("data-v") || b.cells[col].textContent;
        var nx = parseFloat(x), ny = parseFloat(y);
        var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
        return asc ? c : -c;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
  });
});
// #sort=N (a column, from 0) sorts on load, #sort=-N descending: a link can
// open the class sorted.
(function () {
  var m = /^#sort=(-?)(\d+)$/.exec(location.hash);
  var th = m && document.querySelectorAll("#students th")[+m[2]];
  if (th) { th.click(); if (m[1]) th.click(); }
})();
]==]

local function histogram(results)
  local max_score = 0
  for _, r in ipairs(results) do max_score = math.max(max_score, r.max_score or 0) end
  local bins = math.max(1, math.min(20, math.floor(max_score + 0.5) + 1))
  local counts = {}
  for i = 1, bins do counts[i] = 0 end
  for _, r in ipairs(results) do
    local f = (max_score > 0) and (r.score or 0) / max_score or 0
    local b = math.min(bins, math.floor(f * (bins - 1) + 0.5) + 1)
    counts[b] = counts[b] + 1
  end
  local top = 1
  for _, c in ipairs(counts) do top = math.max(top, c) end
  local w, h, bw = 40 + bins * 28, 160, 24
  local top_room = 16   -- for the count over the tallest bar
  local out = {('<svg id="histogram" width="%d" height="%d" role="img" aria-label="histogram of scores">')
    :format(w, h + 30 + top_room)}
  for i, c in ipairs(counts) do
    local bh = math.floor(c / top * h + 0.5)
    local x = 30 + (i - 1) * 28
    local score = max_score * (i - 1) / math.max(bins - 1, 1)
    out[#out + 1] = ('<rect class="bar" x="%d" y="%d" width="%d" height="%d"><title>%g: %d</title></rect>')
      :format(x, top_room + h - bh, bw, bh, score, c)
    out[#out + 1] = ('<text class="axis" x="%d" y="%d">%g</text>'):format(x + 4, top_room + h + 14,
      math.floor(score * 10 + 0.5) / 10)
    if c > 0 then
      out[#out + 1] = ('<text class="axis count" x="%d" y="%d">%d</text>'):format(x + 8, top_room + h - bh - 3, c)
    end
  end
  out[#out + 1] = ('<text class="axis" x="30" y="%d">score (of %g)</text></svg>'):format(top_room + h + 28, max_score)
  return table.concat(out)
end

local function pass_rates(results)
  local tests, order, groups, gorder = {}, {}, {}, {}
  for _, r in ipairs(results) do
    for _, t in ipairs(r.tests or {}) do
      if not tests[t.id] then
        tests[t.id] = {id = t.id, name = t.name, group = t.group, passed = 0, n = 0}
        order[#order + 1] = t.id
      end
      local e = tests[t.id]
      e.n = e.n + 1
      if t.passed then e.passed = e.passed + 1 end
    end
  end
  for _, id in ipairs(order) do
    local e = tests[id]
    local g = e.group or ""
    if not groups[g] then
      groups[g] = {name = g, passed = 0, n = 0}
      gorder[#gorder + 1] = g
    end
  end
  -- A step passes for a student when all its tests do.
  for _, r in ipairs(results) do
    local ok = {}
    for _, t in ipairs(r.tests or {}) do
      local g = t.group or ""
      if ok[g] == nil then ok[g] = true end
      ok[g] = ok[g] and t.passed and true or false
    end
    for g, v in pairs(ok) do
      if groups[g] then
        groups[g].n = groups[g].n + 1
        if v then groups[g].passed = groups[g].passed + 1 end
      end
    end
  end
  local t_list, g_list = {}, {}
  for _, id in ipairs(order) do t_list[#t_list + 1] = tests[id] end
  for _, g in ipairs(gorder) do g_list[#g_list + 1] = groups[g] end
  return t_list, g_list
end

local function pct(a, n) return n > 0 and ("%.0f %%"):format(100 * a / n) or "—" end

local function frequent_hints(results)
  local by, order = {}, {}
  for _, r in ipairs(results) do
    local seen = {}
    for _, h in ipairs(r.hints or {}) do
      if not seen[h.id] then
        seen[h.id] = true
        if not by[h.id] then
          by[h.id] = {id = h.id, count = 0, example = h.message, names = {}}
          order[#order + 1] = h.id
        end
        by[h.id].count = by[h.id].count + 1
        table.insert(by[h.id].names, r.name)
      end
    end
  end
  local list = {}
  for _, id in ipairs(order) do list[#list + 1] = by[id] end
  table.sort(list, function(a, b)
    if a.count ~= b.count then return a.count > b.count end
    return a.id < b.id
  end)
  return list
end

local function student_section(dir, r)
  local out = {('<section class="student" id="%s"><h2>%s</h2>'):format(anchor(r.name), esc(r.student or r.name))}
  out[#out + 1] = ('<p>%s%s — <b>%g / %g</b>, %s. Submission: <code>%s</code></p>'):format(esc(r.name),
    r.email and (" &lt;" .. esc(r.email) .. "&gt;") or "", r.score or 0, r.max_score or 0, esc(r.status),
    esc(r.path or r.submission))
  if r.reason then out[#out + 1] = "<pre>" .. esc(r.reason) .. "</pre>" end
  if r.hints and #r.hints > 0 then
    out[#out + 1] = "<h3>Hints</h3><ul class=\"hints\">"
    for _, h in ipairs(r.hints) do out[#out + 1] = "<li>" .. esc(h.message) .. "</li>" end
    out[#out + 1] = "</ul>"
  end
  local pics = {}
  for _, t in ipairs(r.tests or {}) do
    if t.image then
      local uri = data_uri(dir .. "/" .. r.name .. "/" .. t.image)
      if uri then
        pics[#pics + 1] = ('<figure class="triptych"><div class="labels"><span>yours</span><span>reference</span>' ..
          '<span>difference</span></div><img src="%s" alt="%s: yours, the reference, the difference">' ..
          '<figcaption>%s</figcaption></figure>'):format(uri, esc(t.name), esc(t.name))
      end
    end
  end
  if #pics > 0 then out[#out + 1] = "<h3>Pictures</h3>" .. table.concat(pics) end
  out[#out + 1] = "<h3>Tests</h3><ul>"
  for _, t in ipairs(r.tests or {}) do
    out[#out + 1] = ('<li>%s %s (%g/%g)</li>'):format(t.passed and "✔" or "✘", esc(t.name), t.points or 0,
      t.max_points or 0)
  end
  out[#out + 1] = "</ul>"
  if r.output and r.output ~= "" then out[#out + 1] = "<h3>Output</h3><pre>" .. esc(r.output) .. "</pre>" end
  out[#out + 1] = '<p><a href="#top">back to the class</a></p></section>'
  return table.concat(out, "\n")
end

function M.html(dir, title, known)
  local results = M.load(dir, known)
  local tests, groups = pass_rates(results)
  local out = {"<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
               "<title>" .. esc(title or "Class report") .. "</title><style>" .. CSS .. "</style></head>",
               '<body><h1 id="top">' .. esc(title or "Class report") .. "</h1>",
               ("<p>%d submission%s.</p>"):format(#results, #results == 1 and "" or "s")}
  -- The table.
  out[#out + 1] = '<h2>Students</h2><table class="sortable" id="students"><thead><tr><th>name</th><th>student</th>' ..
    '<th>score</th><th>status</th>'
  for _, t in ipairs(tests) do out[#out + 1] = ('<th title="%s">%s</th>'):format(esc(t.name), esc(t.id)) end
  out[#out + 1] = "</tr></thead><tbody>"
  for _, r in ipairs(results) do
    local row = {('<tr><td data-v="%s"><a href="#%s">%s</a></td><td>%s</td><td data-v="%g">%g / %g</td><td>%s</td>')
      :format(esc(r.name), anchor(r.name), esc(r.name), esc(r.student or r.email or ""), r.score or 0, r.score or 0,
        r.max_score or 0, esc(r.status))}
    local by = {}
    for _, t in ipairs(r.tests or {}) do by[t.id] = t end
    for _, t in ipairs(tests) do
      local x = by[t.id]
      row[#row + 1] = x and ('<td class="%s" data-v="%d">%s</td>'):format(x.passed and "pass" or "fail",
        x.passed and 1 or 0, x.passed and "✔" or "✘") or "<td></td>"
    end
    out[#out + 1] = table.concat(row) .. "</tr>"
  end
  out[#out + 1] = "</tbody></table>"
  out[#out + 1] = "<h2>Scores</h2>" .. histogram(results)
  -- Pass rates.
  out[#out + 1] = '<h2>Pass rate by step</h2><table id="steps"><tr><th>step</th><th>students passing all its tests</th></tr>'
  for _, g in ipairs(groups) do
    out[#out + 1] = ("<tr><td>%s</td><td>%s (%d of %d)</td></tr>"):format(esc(g.name), pct(g.passed, g.n), g.passed, g.n)
  end
  out[#out + 1] = '</table><h2>Pass rate by test</h2><table id="tests"><tr><th>test</th><th>step</th><th>passed</th></tr>'
  for _, t in ipairs(tests) do
    out[#out + 1] = ("<tr><td>%s</td><td>%s</td><td>%s (%d of %d)</td></tr>"):format(esc(t.name), esc(t.group),
      pct(t.passed, t.n), t.passed, t.n)
  end
  out[#out + 1] = "</table>"
  -- Hints.
  out[#out + 1] = '<h2>Most frequent hints</h2><table id="hints"><tr><th>students</th><th>hint</th><th>for example</th></tr>'
  for _, h in ipairs(frequent_hints(results)) do
    out[#out + 1] = ("<tr><td>%d</td><td><code>%s</code></td><td>%s</td></tr>"):format(h.count, esc(h.id), esc(h.example))
  end
  out[#out + 1] = "</table>"
  -- Identical submissions.
  local exact, norm = M.identical(results)
  local function group_list(id, groups_of, empty)
    local l = {('<ul id="%s">'):format(id)}
    for _, g in ipairs(groups_of) do
      local links = {}
      for i, n in ipairs(g) do links[i] = ('<a href="#%s">%s</a>'):format(anchor(n), esc(n)) end
      l[#l + 1] = "<li>" .. table.concat(links, ", ") .. "</li>"
    end
    if #groups_of == 0 then l[#l + 1] = "<li>" .. empty .. "</li>" end
    return table.concat(l) .. "</ul>"
  end
  out[#out + 1] = "<h2>Identical submissions</h2><h3>Byte for byte</h3>" .. group_list("identical-bytes", exact, "none")
  out[#out + 1] = "<h3>The same once comments, whitespace and local names are set aside</h3>" ..
    group_list("identical-normalised", norm, "none")
  -- Each student.
  out[#out + 1] = "<h2>Each student</h2>"
  for _, r in ipairs(results) do out[#out + 1] = student_section(dir, r) end
  out[#out + 1] = "<script>" .. SORT_JS .. "</script></body></html>"
  return table.concat(out, "\n") .. "\n"
end

function M.write(dir, title, known)
  return report.write_file(dir .. "/index.html", M.html(dir, title, known))
end

return M
