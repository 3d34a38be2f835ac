-- Temporary files and folders for specs, all under one folder per test run
-- that is removed when the run ends (the Lua state closes, pass or fail),
-- so `make test` leaves nothing in the temporary folder. os.tmpname is not
-- used: each call leaves an empty /tmp/lua_XXXXXX behind, even when the
-- spec then writes to NAME.png instead.
--
--   local temp = require "helpers.temp"
--   local png = temp.path("out.png")   -- a path in a fresh empty folder
--   local dir = temp.dir()             -- a fresh empty folder
--   local lua = temp.file("x.lua", "function display() end\n")

local lfs = require "lfs"

local M = {}

local root, count = nil, 0

local function quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function pid()
  local f = assert(io.open("/proc/self/stat", "r"))
  local id = f:read("n")
  f:close()
  return id
end

-- Removes path and everything under it; links are removed, never followed.
function M.remove_tree(path)
  if lfs.symlinkattributes(path, "mode") == "directory" then
    for entry in lfs.dir(path) do
      if entry ~= "." and entry ~= ".." then M.remove_tree(path .. "/" .. entry) end
    end
    assert(lfs.rmdir(path))
  elseif lfs.symlinkattributes(path, "mode") then
    assert(os.remove(path))
  end
end

-- The run's folder, made on first use.
function M.root()
  if root then return root end
  local base = os.getenv("TMPDIR") or "/tmp"
  local p = io.popen("mktemp -d " .. quote(base .. "/glsandbox-test.XXXXXX"))
  local made = p:read("l")
  p:close()
  assert(made and lfs.attributes(made, "mode") == "directory", "mktemp -d failed in " .. base)
  root = made
  local owner = pid()
  -- A forked worker that closes its own Lua state must not remove the
  -- folder its parent still uses.
  M._sweeper = setmetatable({}, {__gc = function()
    if root and pid() == owner then M.remove_tree(root) end
  end})
  return root
end

-- A fresh empty folder.
function M.dir()
  count = count + 1
  local d = M.root() .. "/" .. count
  assert(lfs.mkdir(d))
  return d
end

-- A path named name (default "file") in a fresh folder; nothing is created.
function M.path(name)
  return M.dir() .. "/" .. (name or "file")
end

-- A file holding text, in a fresh folder.
function M.file(name, text)
  local path = M.path(name)
  local f = assert(io.open(path, "wb"))
  assert(f:write(text))
  assert(f:close())
  return path
end

return M
