-- Lua 5.4's tokens, for telling apart submissions that differ only in how
-- they are written: normalize(text) drops comments and whitespace and
-- renames local names (locals, parameters, for variables) to L1, L2, ...
-- in order of first declaration, so copies with renamed variables and
-- rewritten comments compare equal, while globals (the GL calls, display,
-- drawFloor) and every literal stay as they are.
--
-- It follows the Lua 5.4 manual's lexical rules (long brackets of any
-- level, short strings with escapes, numerals with exponents and hex
-- floats); a text it can't tokenize (an unfinished string) gives nil.

local M = {}

local KEYWORDS = {}
for w in ([[and break do else elseif end false for function goto if in local nil not or repeat return then true
  until while]]):gmatch("%a+") do KEYWORDS[w] = true end

-- Longest operators first.
local OPERATORS = {"...", "..", "==", "~=", "<=", ">=", "<<", ">>", "//", "::"}

local function long_bracket(text, i)
  local eq = text:match("^%[(=*)%[", i)
  if not eq then return nil end
  local close = "]" .. eq .. "]"
  local s = text:find(close, i + #eq + 2, true)
  if not s then return false end
  return s + #close - 1
end

-- The tokens {kind, text, at}: kinds name, keyword, number, string, op;
-- at is the byte of the text where the token starts.
-- (Runs of spaces, names and numbers are taken whole with string.find and
-- string.match: the class page lexes every submission.)
local find, match, sub, byte = string.find, string.match, string.sub, string.byte
-- First characters of the operators longer than one character.
local LONG_OP_START = {}
for _, o in ipairs(OPERATORS) do LONG_OP_START[byte(o)] = true end

function M.tokens(text)
  local out, i, n = {}, 1, #text
  if sub(text, 1, 1) == "#" then i = (find(text, "\n", 1, true) or n) + 1 end  -- a #! line
  while i <= n do
    local _, space_end = find(text, "^%s+", i)
    if space_end then i = space_end + 1 end
    if i > n then break end
    local c = sub(text, i, i)
    if c == "-" and sub(text, i + 1, i + 1) == "-" then
      local e = long_bracket(text, i + 2)
      if e == false then return nil end
      if e then i = e + 1 else i = (find(text, "\n", i, true) or n) + 1 end
    elseif find(c, "^[%a_]") then
      local w = match(text, "^[%w_]+", i)
      out[#out + 1] = {KEYWORDS[w] and "keyword" or "name", w, i}
      i = i + #w
    elseif find(c, "^%d") or (c == "." and find(sub(text, i + 1, i + 1), "^%d")) then
      local num = match(text, "^0[xX][%x%.]*[pP][+-]?%d+", i) or match(text, "^0[xX][%x%.]*", i) or
        match(text, "^[%d%.]*[eE][+-]?%d+", i) or match(text, "^[%d%.]+", i)
      out[#out + 1] = {"number", num, i}
      i = i + #num
    elseif c == '"' or c == "'" then
      local j = i + 1
      while true do
        local d = sub(text, j, j)
        if d == "" or d == "\n" then return nil end
        if d == "\\" then j = j + 2
        elseif d == c then break
        else j = j + 1 end
      end
      out[#out + 1] = {"string", sub(text, i, j), i}
      i = j + 1
    elseif c == "[" and find(text, "^%[=*%[", i) then
      local e = long_bracket(text, i)
      if not e then return nil end
      out[#out + 1] = {"string", sub(text, i, e), i}
      i = e + 1
    else
      local op = c
      if LONG_OP_START[byte(c)] then
        for _, o in ipairs(OPERATORS) do
          if sub(text, i, i + #o - 1) == o then
            op = o
            break
          end
        end
      end
      out[#out + 1] = {"op", op, i}
      i = i + #op
    end
  end
  return out
end

-- Names declared local anywhere in the chunk: after `local` (and `local
-- function`), in a function's parameter list, and in a for's variables.
local function local_names(toks)
  local set = {}
  local function names_from(k, stop)
    while toks[k] and toks[k][1] == "name" do
      set[toks[k][2]] = true
      k = k + 1
      if toks[k] and toks[k][2] == "<" then k = k + 3 end  -- <const> / <close>
      if not (toks[k] and toks[k][2] == ",") then break end
      k = k + 1
    end
    return k, stop
  end
  for k, t in ipairs(toks) do
    if t[1] == "keyword" and t[2] == "local" then
      if toks[k + 1] and toks[k + 1][2] == "function" then
        if toks[k + 2] then set[toks[k + 2][2]] = true end
      else
        names_from(k + 1)
      end
    elseif t[1] == "keyword" and t[2] == "for" then
      names_from(k + 1)
    elseif t[1] == "keyword" and t[2] == "function" then
      local j = k + 1
      while toks[j] and toks[j][2] ~= "(" do j = j + 1 end
      names_from(j + 1)
    end
  end
  return set
end

function M.normalize(text)
  local toks = M.tokens(text or "")
  if not toks then return nil end
  local locals, renamed, count = local_names(toks), {}, 0
  local out = {}
  for k, t in ipairs(toks) do
    local s = t[2]
    -- A name after "." or ":" is a field, not a variable.
    local field = k > 1 and (toks[k - 1][2] == "." or toks[k - 1][2] == ":")
    if t[1] == "name" and locals[s] and not field then
      if not renamed[s] then
        count = count + 1
        renamed[s] = "L" .. count
      end
      s = renamed[s]
    end
    out[#out + 1] = s
  end
  return table.concat(out, " ")
end

return M
