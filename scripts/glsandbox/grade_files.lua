-- Submissions on disk: which script of a submission is graded, and the name
-- its results go under. Names come from students' files and folders, so
-- they are cut to a file-safe basename that can never leave the output
-- folder (no "/", no leading dot, nothing but [A-Za-z0-9_.-]).

local lfs = require "lfs"

local M = {}

-- Names the grader writes beside the submissions' folders.
M.RESERVED = {["summary.csv"] = true, ["index.html"] = true}

-- Preferred scripts when a folder holds several, after the reference's own
-- file name.
M.PREFERRED = {"lab.lua", "solution.lua", "main.lua"}

local MAX_NAME = 100

function M.basename(path)
  local p = path:gsub("/+$", "")
  return p:match("([^/]*)$")
end

function M.dirname(path)
  local d = path:match("^(.*)/[^/]*$")
  if d == nil then return "." end
  if d == "" then return "/" end
  return d
end

function M.absolute(path)
  if path:sub(1, 1) == "/" then return path end
  local joined = (lfs.currentdir() .. "/" .. path):gsub("/%./", "/"):gsub("/%.$", "")
  return joined
end

-- The real path of a folder, "." and ".." resolved.
function M.real_dir(path)
  local here = lfs.currentdir()
  if not lfs.chdir(path) then return nil end
  local real = lfs.currentdir()
  lfs.chdir(here)
  return real
end

function M.sanitize(raw)
  local s = tostring(raw or ""):gsub("[^%w_.-]", "_"):gsub("^[.-]+", function(m) return ("_"):rep(#m) end)
  if #s > MAX_NAME then s = s:sub(1, MAX_NAME) end
  if s == "" then s = "submission" end
  return s
end

-- A name not used yet (case-insensitively, for file systems that fold case).
function M.unique(name, used)
  local base, n = name, 1
  while used[name:lower()] or M.RESERVED[name:lower()] do
    n = n + 1
    name = base .. "-" .. n
  end
  used[name:lower()] = true
  return name
end

local function is_hidden(entry)
  return entry:sub(1, 1) == "." or entry == "__MACOSX"
end

-- The .lua files of a folder at the shallowest depth holding any, however
-- deep, and which of them are symbolic links. A folder is entered once,
-- known by its device and inode, so a link or a bind mount that leads back
-- up the tree ends the search instead of looping. Links are followed only
-- with follow_links; without it a folder link is not entered (the third
-- result lists them) and a .lua link is returned marked, to be refused.
local function find_scripts(dir, follow_links)
  local seen = {}
  local function first_visit(d)
    local a = lfs.attributes(d)
    if not a or a.mode ~= "directory" then return false end
    local key = a.dev .. ":" .. a.ino
    if seen[key] then return false end
    seen[key] = true
    return true
  end
  local level = first_visit(dir) and {dir} or {}
  local folder_links = {}
  while #level > 0 do
    local found, links, next_level = {}, {}, {}
    for _, d in ipairs(level) do
      local ok, iter, state = pcall(lfs.dir, d)
      if ok then
        for entry in iter, state do
          if not is_hidden(entry) then
            local full = d .. "/" .. entry
            local mode = lfs.symlinkattributes(full, "mode")
            local is_link = mode == "link"
            if is_link and follow_links then mode = lfs.attributes(full, "mode") end
            if is_link and not follow_links then
              if entry:match("%.lua$") then
                found[#found + 1] = full
                links[full] = true
              elseif lfs.attributes(full, "mode") == "directory" then
                folder_links[#folder_links + 1] = full:sub(#dir + 2)
              end
            elseif mode == "file" and entry:match("%.lua$") then
              found[#found + 1] = full
            elseif mode == "directory" and first_visit(full) then
              next_level[#next_level + 1] = full
            end
          end
        end
      end
    end
    if #found > 0 then
      table.sort(found)
      return found, links
    end
    level = next_level
    table.sort(level)
  end
  table.sort(folder_links)
  return {}, {}, folder_links
end

local function link_refused(shown, target)
  return ("%s is a symbolic link (to %s): links are not graded, since one can point at any file on the " ..
    "grader's machine; submit the file itself (the instructor can grade links with --follow-links)"):format(shown,
    target or "?")
end

-- What to grade for one SUBMISSION argument: {dir, script, shown, raw_name}
-- or {raw_name, error = "why it can't be graded"}. A SUBMISSION that is a
-- symbolic link, or a script in it that is one, is refused unless
-- follow_links.
function M.resolve(path, reference, follow_links)
  local mode = lfs.attributes(path, "mode")
  local raw = M.basename(path):gsub("%.lua$", "")
  local bare = path:gsub("(.)/+$", "%1")
  if not follow_links and lfs.symlinkattributes(bare, "mode") == "link" then
    return {raw_name = raw, shown = path, error = link_refused(path, lfs.symlinkattributes(bare, "target"))}
  end
  if mode == nil then
    return {raw_name = raw, shown = path, error = ("%s: no such file or folder"):format(path)}
  end
  if mode == "file" then
    if not path:match("%.lua$") then
      return {raw_name = raw, shown = path, error = ("%s: not a .lua file; submit the lab's .lua script"):format(path)}
    end
    local dir = M.real_dir(M.dirname(path))
    if not dir then return {raw_name = raw, shown = path, error = ("%s: its folder cannot be entered"):format(path)} end
    return {dir = dir, script = M.basename(path), shown = M.basename(path), raw_name = raw}
  end
  if mode ~= "directory" then
    return {raw_name = raw, shown = path, error = ("%s: neither a .lua file nor a folder"):format(path)}
  end
  local real = M.real_dir(path)
  if not real then return {raw_name = raw, shown = path, error = ("%s: the folder cannot be entered"):format(path)} end
  raw = M.basename(real)
  local scripts, links, folder_links = find_scripts(real, follow_links)
  if #scripts == 0 then
    local why = ("%s: the submission holds no .lua file"):format(path)
    if folder_links and #folder_links > 0 then
      why = why .. (" (the symbolic links to folders in it were not followed: %s; the instructor can follow them " ..
        "with --follow-links)"):format(table.concat(folder_links, ", "))
    end
    return {raw_name = raw, shown = path, error = why}
  end
  local pick
  if #scripts == 1 then
    pick = scripts[1]
  else
    local wanted = {M.basename(reference)}
    for _, p in ipairs(M.PREFERRED) do
      if p ~= wanted[1] then wanted[#wanted + 1] = p end
    end
    for _, w in ipairs(wanted) do
      for _, s in ipairs(scripts) do
        if not pick and M.basename(s) == w then pick = s end
      end
    end
    if not pick then
      local names = {}
      for i, s in ipairs(scripts) do names[i] = s:sub(#real + 2) end
      return {raw_name = raw, shown = path, error = ("%s: the submission holds several .lua files (%s) and none " ..
        "is named %s or %s; name the one to grade %s"):format(path, table.concat(names, ", "),
        table.concat(wanted, ", ", 1, #wanted - 1), wanted[#wanted], wanted[1])}
    end
  end
  local shown = pick:sub(#real + 2)
  if links[pick] then
    local why = link_refused(path .. "/" .. shown, lfs.symlinkattributes(pick, "target"))
    return {raw_name = raw, shown = path, error = why}
  end
  return {dir = M.dirname(pick), script = M.basename(pick), shown = shown, raw_name = raw}
end

-- A script name that says nothing about whose it is: the reference's own
-- name or one of PREFERRED, as every student of a class may call it.
function M.generic(raw_name, reference)
  local name = raw_name .. ".lua"
  if name == M.basename(reference) then return true end
  for _, p in ipairs(M.PREFERRED) do
    if p == name then return true end
  end
  return false
end

-- mkdir -p.
function M.make_dirs(path)
  local sofar = path:sub(1, 1) == "/" and "" or "."
  for part in path:gmatch("[^/]+") do
    sofar = sofar .. "/" .. part
    local mode = lfs.attributes(sofar, "mode")
    if mode == nil then
      local ok, err = lfs.mkdir(sofar)
      if not ok and lfs.attributes(sofar, "mode") ~= "directory" then
        return nil, ("cannot create %s: %s"):format(sofar, err)
      end
    elseif mode ~= "directory" then
      return nil, ("%s exists and is not a folder"):format(sofar)
    end
  end
  return true
end

-- Removes what an earlier run wrote into a submission's folder.
function M.clear_results(dir)
  local ok, iter, state = pcall(lfs.dir, dir)
  if not ok then return end
  for entry in iter, state do
    if entry == "results.json" or entry == "glsandbox.json" or entry == ".grade-answer.json" or
       entry == ".grade-normalized.txt" or
       entry:match("%.png$") then
      os.remove(dir .. "/" .. entry)
    end
  end
end

return M
