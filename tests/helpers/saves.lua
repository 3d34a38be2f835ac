-- How editors really save a file, as the file system sees it: the same
-- sequence of creates, renames, truncations and writes, in the same order.
-- The reload tests (tests/watch_spec.lua) and the reload benchmark
-- (bench/reload.lua) put `glsandbox watch` through each of them.
--
--   local saves = dofile("tests/helpers/saves.lua")
--   saves.save("vim", "lab.lua", new_text)
--   saves.expected.vim   --> {reloads = 1, errors = 0}
--
-- Every pattern takes (path, text, opts). opts.during, where a pattern
-- pauses (truncated, delete_recreate), is called at the pause instead of
-- sleeping opts.pause seconds, so a test can wait for the watcher to react
-- to the half-done save rather than guess how long that takes.

local system = require "system"  -- lua-system, which busted depends on

local M = {}

M.DEFAULT_PAUSE = 0.15   -- seconds: well past the watcher's quiet time (12 ms) and its poll (4 ms)
M.BURST_WRITES = 5

local function write(path, text, mode)
  local f = assert(io.open(path, mode or "wb"))
  assert(f:write(text))
  assert(f:close())
end

local function read(path)
  local f = assert(io.open(path, "rb"))
  local text = f:read("a")
  f:close()
  return text
end

local function pause(opts)
  if opts and opts.during then opts.during() else system.sleep(opts and opts.pause or M.DEFAULT_PAUSE) end
end

local function dir_of(path)
  return path:match("^(.*)/[^/]*$") or "."
end

local function base_of(path)
  return path:match("([^/]*)$")
end

-- Rewrites the file where it is: open with O_TRUNC, write, close. Nano,
-- gedit without backups, `echo > file`, and most scripts.
function M.inplace(path, text)
  write(path, text)
end

-- Vim with its defaults on Linux (backupcopy=auto chooses "no" for an
-- ordinary file): it checks that it can create files in the folder (the
-- file "4913"), renames the original to file~, writes the new text to a new
-- file under the name, then deletes file~ (writebackup without backup).
function M.vim(path, text)
  local probe = dir_of(path) .. "/4913"
  write(probe, "")
  assert(os.remove(probe))
  assert(os.rename(path, path .. "~"))
  write(path, text)
  assert(os.remove(path .. "~"))
end

-- Vim with backupcopy=yes (and what it chooses for a file with hard links
-- or a symlink): copies the original to file~, overwrites the file in
-- place, then deletes file~.
function M.vim_copy(path, text)
  write(path .. "~", read(path))
  write(path, text)
  assert(os.remove(path .. "~"))
end

-- VS Code's atomic save: the text goes to a temporary file in the same
-- folder, which is then renamed over the file.
function M.vscode(path, text)
  local tmp = ("%s/.%s.%d.tmp"):format(dir_of(path), base_of(path), math.random(1e6))
  write(tmp, text)
  assert(os.rename(tmp, path))
end

-- Emacs's first save in a session (backup-by-copying nil): the original is
-- renamed to file~, which stays as the backup, and the text is written to
-- a new file under the name.
function M.emacs(path, text)
  assert(os.rename(path, path .. "~"))
  write(path, text)
end

-- A burst: BURST_WRITES whole-file writes in a row (a formatter rewriting
-- the file on save, an editor's autosave racing a manual save). Each write
-- is a complete, different script; only the last is the text. A watcher
-- should reload once, with the last.
function M.burst(path, text, opts)
  local n = opts and opts.writes or M.BURST_WRITES
  for i = 1, n - 1 do write(path, text .. ("\n-- burst write %d of %d\n"):format(i, n)) end
  write(path, text)
end

-- A save caught halfway: truncated and partly written, a pause, then the
-- rest. opts.cut is how many bytes come before the pause (default: half).
-- A watcher sees the half-file, reports its error, and recovers when the
-- write completes.
function M.truncated(path, text, opts)
  local cut = opts and opts.cut or #text // 2
  local f = assert(io.open(path, "wb"))
  assert(f:write(text:sub(1, cut)))
  assert(f:flush())
  pause(opts)
  assert(f:write(text:sub(cut + 1)))
  assert(f:close())
end

-- The file deleted, a pause, then written again (a `git checkout`, a
-- student who deleted the file and pasted it back).
function M.delete_recreate(path, text, opts)
  assert(os.remove(path))
  pause(opts)
  write(path, text)
end

-- Saved without a change: the content written is the content there.
-- The text argument is ignored; a watcher should not reload.
function M.unchanged(path)
  write(path, read(path))
end

M.patterns = {"inplace", "vim", "vim_copy", "vscode", "emacs", "burst", "truncated", "delete_recreate", "unchanged"}

-- What `glsandbox watch` should print for each pattern, given a text that
-- renders: how many reloads, and how many of them fail. The truncated
-- save's first reload sees the half-file (an error), its second the whole.
M.expected = {
  inplace = {reloads = 1, errors = 0},
  vim = {reloads = 1, errors = 0},
  vim_copy = {reloads = 1, errors = 0},
  vscode = {reloads = 1, errors = 0},
  emacs = {reloads = 1, errors = 0},
  burst = {reloads = 1, errors = 0},
  truncated = {reloads = 2, errors = 1},
  delete_recreate = {reloads = 1, errors = 0},
  unchanged = {reloads = 0, errors = 0},
}

function M.save(pattern, path, text, opts)
  local fn = M[pattern]
  if type(fn) ~= "function" or not M.expected[pattern] then
    error(("saves: no pattern '%s'; the patterns are %s"):format(tostring(pattern), table.concat(M.patterns, ", ")), 2)
  end
  return fn(path, text, opts)
end

M.read = read
M.write = write
M.sleep = system.sleep

-- A --patterns argument ("vim,emacs") as a list of pattern names, or nil
-- and the message naming the unknown one and the patterns there are.
function M.pattern_list(text)
  local list = {}
  for p in (text or ""):gmatch("[^,]+") do
    if not M.expected[p] then
      return nil, ("no pattern '%s'; the patterns are %s"):format(p, table.concat(M.patterns, ", "))
    end
    list[#list + 1] = p
  end
  return list
end

return M
