-- Text from students' files and programs (their output, error messages,
-- chunk and file names) made valid UTF-8, so every JSON the grader writes
-- parses under a strict reader: each byte that is not part of a well-formed
-- UTF-8 sequence becomes U+FFFD. Lua's utf8.len, strict by default, rejects
-- overlong forms, surrogates and code points past U+10FFFF as well.

local M = {}

M.REPLACEMENT = "\u{FFFD}"

function M.repair(s)
  if utf8.len(s) then return s end
  local parts, pos = {}, 1
  while true do
    local valid, bad = utf8.len(s, pos)
    if valid then
      parts[#parts + 1] = s:sub(pos)
      return table.concat(parts)
    end
    parts[#parts + 1] = s:sub(pos, bad - 1)
    parts[#parts + 1] = M.REPLACEMENT
    pos = bad + 1
  end
end

return M
