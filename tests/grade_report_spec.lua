-- The class report, DIR/index.html, checked in a real browser: Debian's
-- chromium, headless, with no network, dumps the DOM after the page's
-- script ran and takes a screenshot. Also the lexer that finds submissions
-- that are the same once comments, whitespace and local names are set aside.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local lfs = require "lfs"
local temp = require "helpers.temp"
local read = require("glsandbox.report").read_file
local lexer = require "glsandbox.grade_lexer"

local ROOT = (debug.getinfo(1, "S").source:match("^@(.*)/tests/[^/]*$") or ".")
if ROOT:sub(1, 1) ~= "/" then ROOT = lfs.currentdir() .. "/" .. ROOT end
local EXE = ROOT .. "/build/glsandbox"
local SOLUTION = ROOT .. "/examples/reflection/solution.lua"
local CORPUS = ROOT .. "/tests/corpus"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
local function find(s, text) return s:find(text, 1, true) ~= nil end
local function write(path, text)
  local f = assert(io.open(path, "wb"))
  assert(f:write(text))
  assert(f:close())
end

-- The solution rewritten as a student copying it might: locals renamed,
-- comments changed, lines re-indented.
local function disguise(text)
  text = text:gsub("%f[%w_]half%f[^%w_]", "size"):gsub("%f[%w_]faces%f[^%w_]", "sides")
  text = text:gsub("%-%- [^\n]*", "-- my own comment"):gsub("\n  ", "\n    ")
  return text
end

describe("the lexer's normal form", function()
  it("is the same for a copy with locals renamed, comments and spacing changed, and not for other code", function()
    local sol = read(SOLUTION)
    assert.are.equal(lexer.normalize(sol), lexer.normalize(disguise(sol)))
    assert.are_not.equal(lexer.normalize(sol), lexer.normalize(read(CORPUS .. "/ok_scaled.lua")))
    -- A global is not a local: renaming drawFloor changes the program.
    assert.are_not.equal(lexer.normalize(sol), lexer.normalize((sol:gsub("drawFloor", "drawGround"))))
  end)

  it("reads long strings and comments of any level, escapes and numerals", function()
    local a = "local x = [==[a ]] b]==] --[[ c ]] print(x, 'it''s', \"q\\\"\", 0x1p4, 1e-3)"
    local b = "local y = [==[a ]] b]==]\nprint(y, 'it''s', \"q\\\"\", 0x1p4, 1e-3) -- other"
    assert.are.equal(lexer.normalize(a), lexer.normalize(b))
    assert.is_nil(lexer.normalize("print('unfinished)"))
  end)
end)

describe("DIR/index.html in headless chromium", function()
  local dir, dom, sorted, shot

  local function chromium(args, out)
    local profile = temp.dir()
    local cmd = ("chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run " ..
      "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=%s %s >%s 2>%s")
      :format(q(profile), args, q(out), q(profile .. "/stderr"))
    local ok = os.execute(cmd)
    os.execute("rm -rf " .. q(profile))
    return ok
  end

  setup(function()
    dir = temp.dir()
    local sol = read(SOLUTION)
    os.execute("mkdir -p " .. q(dir .. "/class"))
    write(dir .. "/class/amy.lua", sol)
    write(dir .. "/class/ben.lua", sol)                     -- byte for byte Amy's
    write(dir .. "/class/cat.lua", disguise(sol))           -- Amy's in disguise
    write(dir .. "/class/dan.lua", read(CORPUS .. "/bug_no_cull.lua"))
    write(dir .. "/class/eve.lua", read(CORPUS .. "/err_runtime.lua"))
    local args = {}
    for _, n in ipairs({"amy", "ben", "cat", "dan", "eve"}) do args[#args + 1] = q(dir .. "/class/" .. n .. ".lua") end
    assert(os.execute(("%s grade --reference %s --out %s --size 64x64 --quiet %s"):format(q(EXE), q(SOLUTION),
      q(dir .. "/out"), table.concat(args, " "))))
    local page = "file://" .. dir .. "/out/index.html"
    -- One DOM, sorted by the page's own script on load (#sort=-2: score, descending).
    assert(chromium("--dump-dom " .. q(page .. "#sort=-2"), dir .. "/sorted.html"))
    assert(chromium("--window-size=1000,800 --screenshot=" .. q(dir .. "/shot.png") .. " " .. q(page),
      dir .. "/shot.log"))
    sorted = read(dir .. "/sorted.html")
    dom = sorted
    shot = require("glsandbox").load_png(dir .. "/shot.png")
  end)
  teardown(function() os.execute("rm -rf " .. q(dir)) end)

  it("is one file that needs nothing else: styles, script and pictures inline", function()
    local page = read(dir .. "/out/index.html")
    assert.is_nil(page:match('src="[^d#][^"]*"'))   -- every src is a data: URI
    assert.is_nil(page:match('href="http'))
    assert.is_true(find(page, '<img src="data:image/png;base64,'))
  end)

  it("lists every student in a table the browser sorts by score", function()
    local rows = {}
    for name in dom:match('<table class="sortable" id="students">(.-)</table>'):gmatch('<tr><td data%-v="([^"]+)"') do
      rows[#rows + 1] = name
    end
    table.sort(rows)
    assert.are.same({"amy", "ben", "cat", "dan", "eve"}, rows)
    local by_score = {}
    for score in sorted:match('id="students">(.-)</table>'):gmatch('<td data%-v="([%d.]+)">') do
      by_score[#by_score + 1] = tonumber(score)
    end
    assert.are.same({8, 8, 8, 6, 0}, by_score)
    assert.is_true(find(sorted, 'class="sorted-desc"'))
  end)

  it("draws the histogram, the pass rates and the most frequent hint", function()
    local bars = 0
    for _ in dom:match('<svg id="histogram".-</svg>'):gmatch('<rect class="bar"') do bars = bars + 1 end
    assert.are.equal(9, bars)                            -- scores 0..8
    assert.is_true(find(dom, "<td>Default views</td><td>60 % (3 of 5)</td>"))
    assert.is_truthy(dom:match('<table id="hints">.-<td>1</td><td><code>marking_culls</code></td>'))
  end)

  it("groups identical submissions: byte for byte, and once normalised", function()
    assert.is_truthy(dom:match('<ul id="identical%-bytes"><li><a href="#s%-amy">amy</a>, <a href="#s%-ben">ben</a></li></ul>'))
    assert.is_truthy(dom:match('<ul id="identical%-normalised"><li><a href="#s%-amy">amy</a>, <a href="#s%-ben">ben</a>, ' ..
      '<a href="#s%-cat">cat</a></li></ul>'))
  end)

  it("gives each student a section with labelled triptychs, hints and output", function()
    local dan = dom:match('<section class="student" id="s%-dan">(.-)</section>')
    assert.is_truthy(dan)
    assert.is_true(find(dan, "<span>yours</span><span>reference</span><span>difference</span>"))
    assert.is_true(find(dan, "draws the floor with culling off"))
    local eve = dom:match('<section class="student" id="s%-eve">(.-)</section>')
    assert.is_true(find(eve, "attempt to call a nil value (global 'drawFlor')"))
  end)

  it("shows on screen: the screenshot is mostly page, with the green bars", function()
    assert.are.equal(1000, shot.width)
    local green = shot:count{where = function(r, g, b) return g > 150 and r < 120 and b < 150 end}
    local ink = shot:count{where = function(r, g, b) return r + g + b < 200 end}
    assert.is_true(green > 200, "green pixels: " .. green)
    assert.is_true(ink > 1000, "dark pixels: " .. ink)
  end)
end)

describe("a class graded in shards with GNU parallel", function()
  local dir
  setup(function() dir = temp.dir() end)
  teardown(function() os.execute("rm -rf " .. q(dir)) end)

  it("merges 4 shards into the same summary.csv and index.html as one run", function()
    local subs = {}
    for i, n in ipairs({"ok_scaled", "ok_always", "bug_no_cull", "bug_no_blend", "bug_wrong_axis", "err_runtime",
                        "ok_incr"}) do
      subs[i] = q(CORPUS .. "/" .. n .. ".lua")
    end
    local common = ("%s grade --reference %s --size 64x64 --jobs 1 --quiet"):format(q(EXE), q(SOLUTION))
    -- A script that errs is graded (score 0), so every run exits 0.
    assert(os.execute(("%s --out %s %s"):format(common, q(dir .. "/one"), table.concat(subs, " "))))
    local ok = os.execute(("cd %s && parallel --halt now,fail=1 -j 2 %s --shard {}/4 --out shard{} %s ::: 1 2 3 4 " ..
      ">%s 2>&1"):format(q(dir), common, table.concat(subs, " "), q(dir .. "/parallel.log")))
    assert.is_true(ok == true or ok == 0, read(dir .. "/parallel.log"))
    local shard_rows = 0
    for k = 1, 4 do
      for _ in read(dir .. "/shard" .. k .. "/summary.csv"):gmatch("\n") do shard_rows = shard_rows + 1 end
      shard_rows = shard_rows - 1
    end
    assert.are.equal(7, shard_rows)
    assert(os.execute(("%s grade-merge %s/shard1 %s/shard2 %s/shard3 %s/shard4 --out %s/merged --quiet"):format(q(EXE),
      q(dir), q(dir), q(dir), q(dir), q(dir))))
    assert.are.equal(read(dir .. "/one/summary.csv"), read(dir .. "/merged/summary.csv"))
    assert.are.equal(read(dir .. "/one/index.html"), read(dir .. "/merged/index.html"))
  end)
end)
