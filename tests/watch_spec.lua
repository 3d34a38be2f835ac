-- glsandbox watch: the headless hot-reload loop, run for real. Each test
-- starts `build/glsandbox watch` in the background on a copy of the
-- reflection lab's solution in a temporary folder, saves the file the way
-- an editor does (tests/helpers/saves.lua), and reads what the process
-- printed and the PNG it wrote. The clear colour is what changes between
-- saves, read back at the top-left corner of the PNG.
--
-- No test sleeps for a fixed time to let something happen: each waits for
-- the log line or the PNG with a deadline. Every process is stopped when its
-- test ends, passed or failed, and is started with --exit-after as well so
-- that none can outlive the run.

local gs = require "glsandbox"

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local saves = dofile(here .. "helpers/saves.lua")
local W = dofile(here .. "helpers/watch_process.lua")

local function shell_output(cmd)
  local p = assert(io.popen(cmd, "r"))
  local out = p:read("a")
  p:close()
  return out
end

local ROOT = shell_output("cd " .. W.quote(here .. "..") .. " && pwd"):gsub("\n$", "")
local EXE = ROOT .. "/build/glsandbox"
local SIZE = 64
local SAFETY_SECONDS = "60"   -- --exit-after: no watch outlives its test by more
local TOLERANCE = 3

local SOLUTION = saves.read(ROOT .. "/examples/reflection/solution.lua")
local CLEAR_LINE = "glClearColor(1.0, 1.0, 1.0, 1.0)"

-- The solution with another clear colour; extra text goes at the end.
local function scene(r, g, b, extra)
  local at = assert(SOLUTION:find(CLEAR_LINE, 1, true), "solution.lua no longer clears with " .. CLEAR_LINE)
  return SOLUTION:sub(1, at - 1) .. ("glClearColor(%.1f, %.1f, %.1f, 1.0)"):format(r, g, b) ..
         SOLUTION:sub(at + #CLEAR_LINE) .. (extra or "")
end

local WHITE = {255, 255, 255}
local BLUEISH = {0.2, 0.4, 0.6}    -- 51, 102, 153
local SENTINEL = {0.8, 0.6, 0.4}   -- 204, 153, 102

local function bytes(c)
  return {math.floor(c[1] * 255 + 0.5), math.floor(c[2] * 255 + 0.5), math.floor(c[3] * 255 + 0.5)}
end

local function escape(s)
  return (s:gsub("[%^%$%(%)%%%.%[%]%*%+%-%?]", "%%%0"))
end

local function assert_corner(png, want) W.assert_corner(png, want, TOLERANCE) end

package.path = here .. "?.lua;" .. package.path
local temp = require "helpers.temp"

describe("glsandbox watch", function()
  local dir, script, png

  before_each(function()
    dir = temp.dir()
    script = dir .. "/lab.lua"
    png = dir .. "/lab.png"
    saves.write(script, scene(1, 1, 1))
  end)

  after_each(function()
    temp.remove_tree(dir)
  end)

  -- A watch on the lab, stopped when the test ends however it ends.
  local function start(mode, more)
    local args = {"--size", tostring(SIZE), "--exit-after", SAFETY_SECONDS}
    if mode == "polling" then args[#args + 1] = "--polling" end
    for _, a in ipairs(more or {}) do args[#args + 1] = a end
    local w = W.start{exe = EXE, script = script, output = png, dir = dir, args = args}
    finally(function() w:stop() end)
    return w
  end

  local function ready(mode, more)
    local w = start(mode, more)
    local line = w:wait_ready()
    assert.are.equal(("watching %s (%s): every save re-renders %s; Ctrl-C stops"):format(script, mode, png),
                     line:match("watching [^\n]*"))
    return w
  end

  local function wait_reloads(w, n)
    return w:wait_for(function(log) return W.count(log, "^reload %d+:") >= n and log end, n .. " reload(s)")
  end

  local function ok_line(n)
    return "^reload " .. n .. ": " .. escape(script) .. " changed; " .. escape(png) ..
           " written [%d.]+ ms after the change was seen, [%d.]+ ms after the save$"
  end

  local function error_line(n)
    return "^reload " .. n .. ": " .. escape(script) .. " changed; error %(above%), " .. escape(png) ..
           " keeps the last good frame$"
  end

  -- Proves no reload is still to come from the save under test: one more
  -- save, and the count goes up by exactly one, to `total`.
  local function settle(w, total)
    saves.inplace(script, scene(table.unpack(SENTINEL)))
    local log = wait_reloads(w, total)
    assert_corner(png, bytes(SENTINEL))
    assert.are.equal(total, W.count(log, "^reload %d+:"), "reloads counted in:\n" .. log)
    return log
  end

  describe("renders once at start", function()
    it("writes the PNG before printing its ready line", function()
      local w = ready("inotify")
      assert_corner(png, WHITE)
      assert.are.equal(1, W.count(w:log(), "^rendered " .. escape(script) .. " %-> " .. escape(png) ..
                                            " in [%d.]+ ms$"))
    end)
  end)

  for _, mode in ipairs({"inotify", "polling"}) do
    describe("(" .. mode .. ")", function()
      for _, pattern in ipairs({"inplace", "vim", "vim_copy", "vscode", "emacs", "delete_recreate"}) do
        it("reloads exactly once on a " .. pattern .. " save, and the PNG shows the new frame", function()
          local w = ready(mode)
          assert_corner(png, WHITE)
          saves.save(pattern, script, scene(table.unpack(BLUEISH)))
          local log = wait_reloads(w, 1)
          assert.are.equal(1, W.count(log, ok_line(1)), log)
          assert_corner(png, bytes(BLUEISH))
          log = settle(w, 2)
          assert.are.equal(0, W.count(log, error_line("%d+")), log)
        end)
      end

      it("reloads once for a burst of " .. saves.BURST_WRITES .. " writes, with the last", function()
        local w = ready(mode)
        saves.burst(script, scene(table.unpack(BLUEISH)))
        local log = wait_reloads(w, 1)
        assert.are.equal(1, W.count(log, ok_line(1)), log)
        assert_corner(png, bytes(BLUEISH))
        settle(w, 2)
      end)

      it("does not reload a save whose content is unchanged, and says so", function()
        local w = ready(mode)
        local before = saves.read(png)
        saves.unchanged(script)
        local log = w:wait_for(function(text) return text:match("\nunchanged: [^\n]*\n") and text end, "the unchanged line")
        assert.are.equal(1, W.count(log, "^unchanged: " .. escape(script) ..
                                          " saved with the same content; not reloaded$"), log)
        assert.are.equal(0, W.count(log, "^reload %d+:"), log)
        assert.are.equal(before, saves.read(png))
        settle(w, 1)
      end)

      it("reports a file truncated mid-write at its line, keeps the PNG, and recovers when the write ends", function()
        local w = ready(mode)
        local before = saves.read(png)
        local text = scene(table.unpack(BLUEISH))
        local cut = assert(text:find("glClearColor(0.2, ", 1, true)) + #"glClearColor(0.2, " - 1
        local _, newlines = text:sub(1, cut):gsub("\n", "")
        local message = "^" .. escape(script) .. ":" .. (newlines + 1) .. ": unexpected symbol near <eof>$"
        saves.truncated(script, text, {cut = cut, during = function()
          local log = wait_reloads(w, 1)
          assert.are.equal(1, W.count(log, message), log)
          assert.are.equal(1, W.count(log, error_line(1)), log)
          assert.are.equal(before, saves.read(png))
        end})
        local log = wait_reloads(w, 2)
        assert.are.equal(1, W.count(log, ok_line(2)), log)
        assert_corner(png, bytes(BLUEISH))
        settle(w, 3)
      end)
    end)
  end

  describe("errors", function()
    it("keeps the last good PNG through a syntax error, and renders again on the fix", function()
      local w = ready("inotify")
      saves.vscode(script, scene(table.unpack(BLUEISH)))
      wait_reloads(w, 1)
      local good = saves.read(png)
      local broken = scene(0.2, 0.4, 0.6):gsub("glClearColor%(0%.2, 0%.4, 0%.6", "glClearColor(0.2, 0.4 0.6")
      local line = select(2, broken:sub(1, broken:find("0.4 0.6", 1, true)):gsub("\n", "")) + 1
      saves.vim(script, broken)
      local log = wait_reloads(w, 2)
      assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":" .. line .. ": '%)' expected near '0%.6'$"), log)
      assert.are.equal(1, W.count(log, error_line(2)), log)
      assert.are.equal(good, saves.read(png))
      assert_corner(png, bytes(BLUEISH))
      saves.vim(script, scene(table.unpack(SENTINEL)))
      log = wait_reloads(w, 3)
      assert.are.equal(1, W.count(log, ok_line(3)), log)
      assert_corner(png, bytes(SENTINEL))
    end)

    it("reports a runtime error in display() with file:line and its traceback, then recovers", function()
      local w = ready("inotify")
      local text = scene(1, 1, 1):gsub("function display%(%)\n", "function display()\n  glStencilFunk(GL_EQUAL, 1, 3)\n")
      local line = select(2, text:sub(1, text:find("glStencilFunk", 1, true)):gsub("\n", "")) + 1
      saves.inplace(script, text)
      local log = wait_reloads(w, 1)
      assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":" .. line ..
                                        ": glStencilFunk is not defined; did you mean glStencilFunc%?$"), log)
      assert.are.equal(1, W.count(log, "^\t" .. escape(script) .. ":" .. line .. ": in function 'display'$"), log)
      assert_corner(png, WHITE)
      saves.inplace(script, scene(table.unpack(BLUEISH)))
      log = wait_reloads(w, 2)
      assert.are.equal(1, W.count(log, ok_line(2)), log)
      assert_corner(png, bytes(BLUEISH))
    end)

    it("keeps watching when the first render fails, and writes the PNG once fixed", function()
      saves.write(script, scene(1, 1, 1, "\nlocal x = = 1\n"))
      local line = select(2, scene(1, 1, 1, "\nlocal x = = 1\n"):gsub("\n", ""))
      local w = ready("inotify")
      local log = w:log()
      assert.are.equal(1, W.count(log, "^" .. escape(script) .. ":" .. line .. ": unexpected symbol near '='$"), log)
      assert.are.equal(1, W.count(log, "^no frame yet: " .. escape(png) .. " stays as it was until a save renders$"), log)
      assert.is_nil(io.open(png, "rb"))
      saves.vim(script, scene(table.unpack(BLUEISH)))
      log = wait_reloads(w, 1)
      assert.are.equal(1, W.count(log, ok_line(1)), log)
      assert_corner(png, bytes(BLUEISH))
    end)
  end)

  describe("required modules", function()
    local function with_palette(palette_text)
      saves.write(dir .. "/palette.lua", palette_text)
      saves.write(script, (scene(1, 1, 1):gsub("glClearColor%(1%.0, 1%.0, 1%.0, 1%.0%)",
        "local palette = require 'palette'\n  glClearColor(palette[1], palette[2], palette[3], 1.0)")))
    end

    it("reloads when a module the script required is saved", function()
      with_palette("return {1.0, 1.0, 1.0}\n")
      local w = ready("inotify")
      assert_corner(png, WHITE)
      saves.vim(dir .. "/palette.lua", "return {0.2, 0.4, 0.6}\n")
      local log = wait_reloads(w, 1)
      assert.are.equal(1, W.count(log, "^reload 1: " .. escape(dir .. "/palette.lua") .. " changed; "), log)
      assert_corner(png, bytes(BLUEISH))
    end)

    it("watches a module whose syntax error stopped the first render, and recovers on its fix", function()
      with_palette("return {0.2, 0.4,, 0.6}\n")
      local w = ready("inotify")
      local log = w:log()
      assert.are.equal(1, W.count(log, "^" .. escape(dir .. "/palette.lua") .. ":1: unexpected symbol near ','$"), log)
      saves.vscode(dir .. "/palette.lua", "return {0.2, 0.4, 0.6}\n")
      log = wait_reloads(w, 1)
      assert.are.equal(1, W.count(log, "^reload 1: " .. escape(dir .. "/palette.lua") .. " changed; " ..
                                        escape(png) .. " written "), log)
      assert_corner(png, bytes(BLUEISH))
    end)
  end)

  describe("a save during a reload", function()
    for _, mode in ipairs({"inotify", "polling"}) do
      it("is reloaded after the reload it interrupted (" .. mode .. ")", function()
        local w = ready(mode)
        -- The first save prints when its render starts and then renders for
        -- 0.3 s; the second save lands inside that render.
        local slow = scene(0.2, 0.4, 0.6, "\nprint('slow render starts')\n"):gsub("function display%(%)\n",
          "function display()\n  local t0 = os.clock()\n  while os.clock() - t0 < 0.3 do end\n")
        saves.inplace(script, slow)
        w:wait_for(function(log) return log:match("slow render starts") end, "the slow render to start")
        saves.vscode(script, scene(table.unpack(SENTINEL)))
        local log = wait_reloads(w, 2)
        assert.are.equal(1, W.count(log, ok_line(1)), log)
        assert.are.equal(1, W.count(log, ok_line(2)), log)
        assert_corner(png, bytes(SENTINEL))
      end)
    end
  end)

  describe("the PNG", function()
    it("is never seen half-written by a reader polling it through 10 reloads", function()
      local w = ready("inotify")
      local reads = 0
      for i = 1, 10 do
        saves.inplace(script, scene(i / 10, 0.5, 0.5))
        w:wait_for(function(log)
          local frame = gs.load_png(png)  -- raises on a truncated or corrupt file
          assert(frame and frame.width == SIZE, "the PNG did not load as a 64x64 image")
          reads = reads + 1
          return W.count(log, "^reload %d+:") >= i
        end, "reload " .. i)
      end
      assert(reads >= 10, "the PNG was read " .. reads .. " times")
      assert_corner(png, bytes({1.0, 0.5, 0.5}))
    end)
  end)

  describe("ending", function()
    it("stops cleanly with exit status 0 on SIGINT (Ctrl-C)", function()
      local w = ready("inotify")
      assert.are.equal(0, w:stop("INT"))
      assert.are.equal(1, W.count(w:log(), "^stopped$"))
    end)

    it("ends by itself after --max-reloads reloads", function()
      local w = ready("polling", {"--max-reloads", "2"})
      saves.inplace(script, scene(table.unpack(BLUEISH)))
      wait_reloads(w, 1)
      assert.is_nil(w:status())
      saves.inplace(script, scene(table.unpack(SENTINEL)))
      assert.are.equal(0, w:wait_exit())
      assert.are.equal(2, W.count(w:log(), "^reload %d+:"))
    end)

    it("ends by itself after --exit-after seconds", function()
      local w = start("inotify", {"--exit-after", "0.3"})
      assert.are.equal(0, w:wait_exit())
      assert.are.equal(1, W.count(w:log(), "^watching "))
    end)
  end)

  describe("usage", function()
    local function run(args)
      local out = shell_output(W.quote(EXE) .. " watch " .. args .. " 2>&1; echo \"exit $?\"")
      return out
    end

    it("needs an output file", function()
      assert.are.equal("glsandbox watch: give the output file with -o OUT.png\nexit 2\n", run(W.quote(script)))
    end)

    it("needs a script that exists", function()
      assert.are.equal("glsandbox watch: cannot read the script: " .. dir .. "/nope.lua: No such file or directory\nexit 2\n",
                       run(W.quote(dir .. "/nope.lua") .. " -o " .. W.quote(png)))
    end)

    it("stops when the output cannot be written", function()
      assert.are.equal("glsandbox watch: cannot write " .. dir .. "/no/such/dir/x.png: No such file or directory\nexit 2\n",
                       run(W.quote(script) .. " -o " .. W.quote(dir .. "/no/such/dir/x.png") .. " --exit-after 5"))
    end)
  end)
end)

-- The watcher itself (gs.watch, core/watch.c): what a save's events say of
-- it, with inotify and with the polling fallback. Every save here is
-- complete (or stopped halfway) before the look, so its events are all
-- queued and its stat is what a poll sees: the tests need no clock. A save
-- of the text already loaded, reported unchanged, proves what the watcher
-- took as loaded was the last text written.
for _, mode in ipairs({"inotify", "polling"}) do
describe("gs.watch (" .. mode .. ")", function()
  local path, w

  before_each(function()
    path = temp.path("lab.lua")
    saves.write(path, scene(1, 1, 1))
    w = gs.watch({path}, {polling = mode == "polling"})
    assert.are.equal(mode, w:mode())
  end)

  local function assert_loaded_last()
    saves.unchanged(path)
    local seen, event = w:wait(0, {unchanged = true})
    assert.are.equal(path, seen, "the save of the same text was not seen")
    assert.is_false(event.changed, "the watcher had not loaded the last text written")
  end

  it("takes a rename onto the file as a finished save: a look that does not wait sees it", function()
    saves.vscode(path, scene(0.2, 0.4, 0.6))
    local seen, event = w:wait(0)
    assert.are.equal(path, seen)
    assert.is_true(event.changed)
    assert.is_nil(w:wait(0), "one save, one change")
    assert_loaded_last()
  end)

  it("sees every editor's save from a look that does not wait, each once, none lost", function()
    for i, pattern in ipairs(saves.patterns) do
      if saves.expected[pattern].reloads > 0 then
        saves.save(pattern, path, scene(0.1, 0.2, 0.3, ("-- %s, save %d\n"):format(pattern, i)), {pause = 0})
        assert.are.equal(path, (w:wait(0)), pattern)
        assert.is_nil(w:wait(0), pattern .. ": one save, one change")
        assert_loaded_last()
      end
    end
  end)

  it("gives a burst of writes one change, with the last text", function()
    saves.burst(path, scene(0.5, 0.5, 0.5))
    assert.are.equal(path, (w:wait(0)))
    assert.is_nil(w:wait(0.05), "the burst's earlier writes gave another change")
    assert_loaded_last()
  end)

  it("gives each of ten bursts in a row one change, with its last text", function()
    for i = 1, 10 do
      saves.burst(path, scene(0.5, 0.5, 0.5, ("-- burst %d\n"):format(i)))
      assert.are.equal(path, (w:wait(0)), "burst " .. i)
      assert.is_nil(w:wait(0), "burst " .. i .. ": its earlier writes gave another change")
      assert_loaded_last()
    end
  end)

  it("reports nothing for a save caught halfway, with the file renamed away or emptied, then its end", function()
    -- Emacs's and Vim's first step: the file renamed to file~, the name empty.
    assert(os.rename(path, path .. "~"))
    assert.is_nil(w:wait(0), "a missing file was taken as a change")
    saves.write(path, scene(0.3, 0.3, 0.3))
    assert.are.equal(path, (w:wait(0)), "the new file written under the name")
    assert.is_nil(w:wait(0))
    -- An in-place save's first step: truncated, nothing written yet.
    local f = assert(io.open(path, "wb"))
    assert.is_nil(w:wait(0), "an empty file was taken as a change")
    assert(f:write(scene(0.6, 0.6, 0.6)))
    assert(f:close())
    assert.are.equal(path, (w:wait(0)), "the text written into the emptied file")
    assert.is_nil(w:wait(0))
    assert_loaded_last()
  end)

  it("reports a save of the same text as unchanged, and a look with nothing saved as nothing", function()
    assert.is_nil(w:wait(0))
    saves.unchanged(path)
    local seen, event = w:wait(0, {unchanged = true})
    assert.are.equal(path, seen)
    assert.is_false(event.changed)
  end)
end)
end
