-- Reads the OpenGL registry (gl.xml, Debian's khronos-api) into plain tables:
--   enums[name]    = {name, value (integer), groups = {set}, order = n}
--   features       = list of {name, number, enums = {names}, commands = {names}}
--   extensions[name] = {enums = {names}, supported = "gl|glcore|..."}
--   commands[name] = {name, params = {{name, type, group, len}}}
-- Only the API "gl" is read: GLES-only enums, features and commands are
-- left out, so a name here is one desktop GL has.
local lxp = require "lxp"

local M = {}

local function group_set(attr)
  local set = {}
  for g in (attr or ""):gmatch("[^,]+") do set[g] = true end
  return set
end

local function parse_value(text)
  local hex = text:match("^0[xX](%x+)[uU]?[lL]*$")
  if hex then return tonumber(hex, 16) end
  local dec = text:match("^(%-?%d+)[uU]?$")
  if dec then return math.tointeger(tonumber(dec)) end
  error("gl.xml: enum value '" .. text .. "' is not an integer")
end

function M.read(path)
  local f = assert(io.open(path, "rb"))
  local xml = f:read("a")
  f:close()

  local reg = {enums = {}, features = {}, extensions = {}, commands = {}}
  local order = 0
  local stack = {}          -- element names from the root
  local block               -- the <enums> block being read
  local feature, ext, require_ok
  local cmd, param, text_target, text_buf

  local callbacks = {}
  function callbacks.StartElement(_, tag, a)
    stack[#stack + 1] = tag
    local parent = stack[#stack - 1]
    if tag == "enums" then
      block = {group = a.group, bitmask = a.type == "bitmask"}
    elseif tag == "enum" and parent == "enums" then
      if a.api == nil or a.api == "gl" then
        order = order + 1
        local groups = group_set(a.group)
        if block.group then groups[block.group] = true end
        reg.enums[a.name] = {name = a.name, value = parse_value(a.value),
                             groups = groups, bitmask = block.bitmask, order = order}
      end
    elseif tag == "feature" then
      feature = a.api == "gl" and {name = a.name, number = a.number, enums = {}, commands = {}} or nil
      if feature then reg.features[#reg.features + 1] = feature end
    elseif tag == "extension" then
      ext = {name = a.name, supported = a.supported or "", enums = {}, commands = {}}
      reg.extensions[a.name] = ext
    elseif tag == "require" then
      require_ok = a.api == nil or a.api == "gl"
    elseif tag == "enum" and parent == "require" and require_ok then
      local into = feature or ext
      if into then into.enums[#into.enums + 1] = a.name end
    elseif tag == "command" and parent == "require" and require_ok then
      local into = feature or ext
      if into then into.commands[#into.commands + 1] = a.name end
    elseif tag == "command" and parent == "commands" then
      cmd = {params = {}}
    elseif cmd and tag == "proto" then
      text_target, text_buf = "proto", {}
    elseif cmd and tag == "param" then
      param = {group = a.group, len = a.len}
      text_target, text_buf = "param", {}
    elseif cmd and tag == "name" and (param or text_target == "proto") then
      text_buf.in_name = true
    end
  end
  function callbacks.CharacterData(_, s)
    if text_buf then
      if text_buf.in_name then text_buf.name = (text_buf.name or "") .. s
      else text_buf[#text_buf + 1] = s end
    end
  end
  function callbacks.EndElement(_, tag)
    stack[#stack] = nil
    if tag == "name" and text_buf then
      text_buf.in_name = nil
    elseif tag == "proto" and cmd then
      cmd.name = text_buf.name
      cmd.result = (table.concat(text_buf):gsub("^%s+", ""):gsub("%s+$", ""))
      text_target, text_buf = nil, nil
    elseif tag == "param" and cmd then
      param.name = text_buf.name
      param.type = (table.concat(text_buf):gsub("%s+", " "):gsub("^ ", ""):gsub(" $", ""))
      cmd.params[#cmd.params + 1] = param
      param, text_target, text_buf = nil, nil, nil
    elseif tag == "command" and cmd and stack[#stack] == "commands" then
      reg.commands[cmd.name] = cmd
      cmd = nil
    elseif tag == "feature" then
      feature = nil
    elseif tag == "extension" then
      ext = nil
    elseif tag == "enums" then
      block = nil
    end
  end

  local p = lxp.new(callbacks)
  local ok, err, line = p:parse(xml)
  if ok then ok, err, line = p:parse() end
  p:close()
  if not ok then error(path .. ":" .. tostring(line) .. ": " .. tostring(err)) end
  return reg
end

return M
