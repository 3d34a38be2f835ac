-- Command-line options shared by render, watch, test and grade.
--
-- A spec maps each option to a parser; parse() returns the options and the
-- positional arguments, or raises a usage error that the CLI turns into
-- exit status 2 with a one-line hint.

local M = {}

local UsageError = {}
UsageError.__index = UsageError
UsageError.__tostring = function(e) return e.message end

function M.usage_error(fmt, ...)
  error(setmetatable({message = string.format(fmt, ...)}, UsageError), 0)
end

function M.is_usage_error(e)
  return getmetatable(e) == UsageError
end

local MAX_SIZE = 16384

function M.size(text, flag)
  local w, h = tostring(text):match("^(%-?%d+)[xX](%-?%d+)$")
  if not w then
    local n = tostring(text):match("^(%-?%d+)$")
    w, h = n, n
  end
  w, h = tonumber(w), tonumber(h)
  if not w then M.usage_error("%s: expected WIDTHxHEIGHT such as 512x512, got '%s'", flag, text) end
  if w < 1 or h < 1 or w > MAX_SIZE or h > MAX_SIZE then
    M.usage_error("%s: %dx%d is outside 1x1..%dx%d", flag, w, h, MAX_SIZE, MAX_SIZE)
  end
  return {w, h}
end

function M.vec3(text, flag)
  local parts = {}
  for p in (tostring(text) .. ","):gmatch("([^,]*),") do parts[#parts + 1] = p end
  if #parts ~= 3 then M.usage_error("%s: expected X,Y,Z such as 0,2.5,5, got '%s'", flag, text) end
  local v = {}
  for i = 1, 3 do
    v[i] = tonumber(parts[i])
    if not v[i] or v[i] ~= v[i] or v[i] == math.huge or v[i] == -math.huge then
      M.usage_error("%s: '%s' is not a finite number", flag, parts[i])
    end
  end
  return v
end

function M.int(lo, hi)
  return function(text, flag)
    local n = math.tointeger(tonumber(text))
    if not n or n < lo or n > hi then
      M.usage_error("%s: expected a whole number in %d..%d, got '%s'", flag, lo, hi, text)
    end
    return n
  end
end

function M.number(lo, hi)
  return function(text, flag)
    local n = tonumber(text)
    if not n or n ~= n or n < lo or n > hi then
      M.usage_error("%s: expected a number in %g..%g, got '%s'", flag, lo, hi, text)
    end
    return n
  end
end

function M.choice(list)
  return function(text, flag)
    for _, c in ipairs(list) do if c == text then return text end end
    M.usage_error("%s: expected one of %s, got '%s'", flag, table.concat(list, ", "), text)
  end
end

-- --click X,Y[,BUTTON]: a click at window pixels, y from the top as GLUT
-- gives it (gs.render's clicks).
function M.click(text, flag)
  local x, y, button = tostring(text):match("^(%d+),(%d+),?(%a*)$")
  if not x then
    M.usage_error("%s: expected X,Y or X,Y,BUTTON such as 35,25 or 35,25,right (window pixels, y from the top), " ..
      "got '%s'", flag, text)
  end
  if button ~= "" and button ~= "left" and button ~= "middle" and button ~= "right" then
    M.usage_error("%s: the button is left, middle or right, not '%s'", flag, button)
  end
  -- Digits past an integer's range read as a float: no pixel of any window.
  x, y = math.tointeger(tonumber(x)), math.tointeger(tonumber(y))
  if not (x and y) then M.usage_error("%s: '%s' is not a pixel of any window", flag, text) end
  return {x = x, y = y, button = button ~= "" and button or nil}
end

-- A flag that may be given again: its values are collected in order.
function M.many(parse) return {many = parse} end

function M.text(text) return text end
M.flag = true

-- The options every scene-running command takes.
M.scene = {
  ["--size"] = M.size,
  ["--eye"] = M.vec3,
  ["--target"] = M.vec3,
  ["--frames"] = M.int(1, 100000),
  ["--time"] = M.number(0, 1e9),
  ["--supersample"] = M.int(1, 16),
  ["--trusted"] = M.flag,
  ["--max-instructions"] = M.int(1000, 1 << 50),
  ["--max-memory"] = M.int(1, 65536),
  ["--max-seconds"] = M.number(0.001, 86400),
  ["--max-surface"] = M.int(1, 65536),
}

function M.merge(...)
  local out = {}
  for _, t in ipairs({...}) do for k, v in pairs(t) do out[k] = v end end
  return out
end

function M.parse(args, spec, command)
  local opts, positional = {}, {}
  local i = 1
  while i <= #args do
    local a = args[i]
    local flag, inline = a:match("^(%-%-[%w-]+)=(.*)$")
    flag = flag or a
    if flag == "-o" then flag = "--output" end
    if flag:sub(1, 1) == "-" and flag ~= "-" then
      local parse = spec[flag]
      if parse == nil then
        local best
        for k in pairs(spec) do
          if k:sub(1, 4) == flag:sub(1, 4) then best = k end
        end
        M.usage_error("%s: unknown option '%s'%s; see 'glsandbox %s --help'", command, flag,
          best and (" (did you mean " .. best .. "?)") or "", command)
      end
      local key = flag:gsub("^%-%-", ""):gsub("%-", "_")
      if parse == true then
        opts[key] = true
      else
        local value = inline
        if value == nil then
          i = i + 1
          value = args[i]
          if value == nil then M.usage_error("%s: %s needs a value", command, flag) end
        end
        if type(parse) == "table" then
          opts[key] = opts[key] or {}
          opts[key][#opts[key] + 1] = parse.many(value, flag)
        else
          opts[key] = parse(value, flag)
        end
      end
    else
      positional[#positional + 1] = a
    end
    i = i + 1
  end
  return opts, positional
end

-- The render options table gs.render takes, from parsed options.
function M.render_options(opts)
  return {
    size = opts.size, eye = opts.eye, target = opts.target,
    frames = opts.frames, time = opts.time, supersample = opts.supersample,
    trusted = opts.trusted, max_instructions = opts.max_instructions,
    max_memory = opts.max_memory, max_seconds = opts.max_seconds, max_surface = opts.max_surface,
  }
end

return M
