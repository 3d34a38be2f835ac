-- A class's submissions as the grading platforms hand them out, read
-- directly, each with the student it belongs to:
--
--   Gradescope's "Export Submissions": a folder holding
--   submission_metadata.yml and one folder submission_<id>/ per submission;
--   the YAML maps "submission_<id>" to {":submitters": [{":name", ":email",
--   ":sid"}, ...], ...}.
--
--   PrairieLearn's assessment downloads (the files zip, unzipped): files
--   named <uid>_<assessment_instance_number>_<qid>_<variant_number>_
--   <submission_number>_<submission_id>_<uploaded_filename> (all and final
--   submissions) or <uid>_<qid>_<submission_id>_<uploaded_filename>
--   (manual grading). The uid is the student's (an e-mail address); the
--   student's last submission of a .lua file is graded.
--
-- Anything else is a plain SUBMISSION (a .lua file or a folder holding one).

local lfs = require "lfs"

local M = {}

M.GRADESCOPE_METADATA = "submission_metadata.yml"

local function read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local text = f:read("a")
  f:close()
  return text
end

local function entries(dir)
  local list = {}
  local ok, iter, state = pcall(lfs.dir, dir)
  if not ok then return list end
  for e in iter, state do
    if e ~= "." and e ~= ".." then list[#list + 1] = e end
  end
  table.sort(list)
  return list
end

-- {student, email, sid} of each "submission_<id>" in Gradescope's metadata,
-- or nil, why.
function M.gradescope_metadata(path)
  local text = read(path)
  if not text then return nil, "cannot read " .. path end
  local ok, lyaml = pcall(require, "lyaml")
  if not ok then return nil, "reading " .. path .. " needs lyaml (Debian: lua-yaml)" end
  local loaded, data = pcall(lyaml.load, text)
  if not loaded or type(data) ~= "table" then
    return nil, ("%s is not the YAML Gradescope writes: %s"):format(path, tostring(data))
  end
  local out = {}
  for key, sub in pairs(data) do
    if type(key) == "string" and type(sub) == "table" then
      local names, emails, sids = {}, {}, {}
      local submitters = sub[":submitters"] or sub.submitters
      for _, who in ipairs(type(submitters) == "table" and submitters or {}) do
        if type(who) == "table" then
          local name, email, sid = who[":name"] or who.name, who[":email"] or who.email, who[":sid"] or who.sid
          if name then names[#names + 1] = tostring(name) end
          if email then emails[#emails + 1] = tostring(email) end
          if sid then sids[#sids + 1] = tostring(sid) end
        end
      end
      out[key] = {student = table.concat(names, " & "), email = table.concat(emails, " "),
                  sid = table.concat(sids, " ")}
    end
  end
  return out
end

-- A PrairieLearn download's file name: uid, submission order key and the
-- uploaded file name, or nil. A uid is an e-mail address (its domain has no
-- "_"), or a plain word.
function M.prairielearn_name(name)
  local uid, rest = name:match("^(.-@[^_]+)_(.+)$")
  if not uid then uid, rest = name:match("^([^_@]+)_(.+)$") end
  if not uid then return nil end
  local inst, qid, variant, number, id, file = rest:match("^(%d+)_(.+)_(%d+)_(%d+)_(%d+)_(.+)$")
  if inst then
    return {uid = uid, qid = qid, order = {tonumber(inst), tonumber(variant), tonumber(number), tonumber(id)},
            file = file}
  end
  local qid2, id2, file2 = rest:match("^(.+)_(%d+)_(.+)$")
  if qid2 then return {uid = uid, qid = qid2, order = {0, 0, 0, tonumber(id2)}, file = file2} end
  return nil
end

local function later(a, b)
  for i = 1, 4 do
    if a[i] ~= b[i] then return a[i] > b[i] end
  end
  return false
end

-- The .lua files of a folder that are PrairieLearn download names, the
-- last submission of each uid.
local function prairielearn_files(dir)
  local by_uid, count = {}, 0
  for _, e in ipairs(entries(dir)) do
    local p = e:match("%.lua$") and lfs.attributes(dir .. "/" .. e, "mode") == "file" and M.prairielearn_name(e)
    if p then
      count = count + 1
      local have = by_uid[p.uid]
      if not have or later(p.order, have.order) then
        p.path = dir .. "/" .. e
        p.entry = e
        by_uid[p.uid] = p
      end
    end
  end
  return count > 0 and by_uid or nil
end

local function copy_file(from, to)
  local text = read(from)
  if not text then return nil, "cannot read " .. from end
  local f, err = io.open(to, "wb")
  if not f then return nil, err end
  local ok, werr = f:write(text)
  f:close()
  if not ok then return nil, werr end
  return true
end

-- The submissions of the command line: {path, origin, raw_name, student,
-- email} each, in a stable order. stage(uid) gives a folder in which a
-- PrairieLearn file is graded under its uploaded name, so messages read
-- "lab.lua:12", not the download's long name.
function M.expand(args, stage)
  local out = {}
  for _, arg in ipairs(args) do
    local bare = arg:gsub("(.)/+$", "%1")
    local meta = bare .. "/" .. M.GRADESCOPE_METADATA
    if lfs.attributes(bare, "mode") == "directory" and lfs.attributes(meta, "mode") == "file" then
      local students, err = M.gradescope_metadata(meta)
      if not students then error({class_error = err}, 0) end
      for _, e in ipairs(entries(bare)) do
        local p = bare .. "/" .. e
        if lfs.attributes(p, "mode") == "directory" and e:match("^submission_") then
          local who = students[e] or {}
          local email = who.email ~= "" and who.email or nil
          out[#out + 1] = {path = p, origin = p, student = who.student ~= "" and who.student or nil, email = email,
                           raw_name = (email and email:match("^%S+")) or e}
        end
      end
    else
      local pl = lfs.attributes(bare, "mode") == "directory" and prairielearn_files(bare)
      if pl then
        local uids = {}
        for uid in pairs(pl) do uids[#uids + 1] = uid end
        table.sort(uids)
        for _, uid in ipairs(uids) do
          local p = pl[uid]
          local dir, serr = stage(uid)
          if not dir then error({class_error = serr}, 0) end
          local staged = dir .. "/" .. p.file
          local ok, cerr = copy_file(p.path, staged)
          if not ok then error({class_error = ("cannot stage %s: %s"):format(p.path, tostring(cerr))}, 0) end
          out[#out + 1] = {path = staged, origin = p.path, raw_name = uid, email = uid:find("@") and uid or nil,
                           student = uid}
        end
      else
        out[#out + 1] = {path = arg, origin = arg}
      end
    end
  end
  return out
end

-- The folder all origins are in (absolute), so each submission is shown
-- by its path inside the class folder.
function M.class_root(origins, absolute)
  local root
  for _, o in ipairs(origins) do
    local dir = absolute(o):gsub("/+$", ""):match("^(.*)/[^/]*$") or ""
    if not root then
      root = dir
    else
      while root ~= "" and dir:sub(1, #root + 1) ~= root .. "/" and dir ~= root do
        root = root:match("^(.*)/[^/]*$") or ""
      end
    end
  end
  return root or ""
end

function M.relative(path, root, absolute)
  local a = absolute(path):gsub("/+$", "")
  if root ~= "" and a:sub(1, #root + 1) == root .. "/" then return a:sub(#root + 2) end
  return a
end

return M
