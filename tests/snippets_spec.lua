-- Every C snippet of the lab text runs as Lua unchanged once its `//`
-- comments become `--`.
--
-- The snippets are taken from the text itself when it is there
-- (../shared/reflection-lab.txt beside the repository, or
-- /work/shared/reflection-lab.txt), and always from tests/data/lab_snippets.txt,
-- a verbatim copy of the text's lines that hold them, so the suite runs
-- where the text is absent.
--
-- The text is C code flattened into prose: a snippet's line breaks are
-- gone, so "// initialize stencil clear value glClearStencil(0.0);In display,
-- ..." is a comment, a call and the next sentence on one line. A line holds
-- a snippet when it starts with `//` or a GL call. A comment runs up to the
-- next call (a gl* name or the lab's own draw* functions followed by "("),
-- a call ends at its closing parenthesis and optional `;`, and the snippet
-- ends where the prose begins. Each comment becomes a `--` line and each
-- call a line of its own, as they were in the C source; the calls are not
-- touched.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

local DATA = scene.TESTS .. "/data/lab_snippets.txt"
local TEXT_PLACES = {scene.ROOT .. "/../shared/reflection-lab.txt", "/work/shared/reflection-lab.txt"}

local CALL = "^([%a_][%w_]*)%s*%("
local function is_callable(name)
  return name:match("^gl%u") or name:match("^glu%u") or name:match("^glut%u") or name:match("^draw%u")
end

-- The lines of text that hold a snippet.
local function snippet_lines(text)
  local lines = {}
  for line in text:gmatch("[^\r\n]+") do
    local name = line:match("^%s*([%a_][%w_]*)%s*%(")
    if line:match("^%s*//") or (name and is_callable(name)) then lines[#lines + 1] = line end
  end
  return lines
end

-- The snippet at the start of line, as Lua: a list of lines.
local function snippet_of(line)
  local out, i = {}, 1
  while true do
    i = line:find("%S", i)
    if not i then break end
    if line:sub(i, i + 1) == "//" then
      -- the comment ends where the next call starts
      local j, stop = i + 2, nil
      while true do
        local s, e, name = line:find("([%a_][%w_]*)%s*%(", j)
        if not s then break end
        if is_callable(name) then stop = s break end
        j = e + 1
      end
      local comment = line:sub(i + 2, (stop or #line + 1) - 1):gsub("%s+$", "")
      out[#out + 1] = "--" .. comment
      if not stop then break end
      i = stop
    elseif line:sub(i):match(CALL) and is_callable(line:sub(i):match(CALL)) then
      -- the call up to its balanced closing parenthesis, then an optional ';'
      local open = line:find("(", i, true)
      local depth, k = 0, open
      repeat
        local c = line:sub(k, k)
        if c == "(" then depth = depth + 1 elseif c == ")" then depth = depth - 1 end
        k = k + 1
      until depth == 0 or k > #line
      assert(depth == 0, "unbalanced parentheses in: " .. line)
      if line:sub(k, k) == ";" then k = k + 1 end
      out[#out + 1] = line:sub(i, k - 1)
      i = k
    else
      break  -- prose
    end
  end
  return out
end

local function snippets_from(text)
  local list = {}
  for _, line in ipairs(snippet_lines(text)) do list[#list + 1] = {line = line, lua = snippet_of(line)} end
  return list
end

-- Runs lua lines inside display() of the lab's starting point, which asks
-- for a stencil buffer and defines drawFloor and drawCube.
local LAB = assert(scene.read(scene.ROOT .. "/examples/reflection/lab.lua"), "examples/reflection/lab.lua")
local function run_in_display(lua_lines, after)
  local source = LAB .. "\nfunction display()\n" .. table.concat(lua_lines, "\n") .. "\n" .. (after or "") .. "\nend\n"
  return scene.render(scene.with_emit(source), {name = "snippet.lua", size = 32})
end

local function read_text()
  for _, path in ipairs(TEXT_PLACES) do
    local text = scene.read(path)
    if text then return text, path end
  end
end

local sources = {{"tests/data/lab_snippets.txt", assert(scene.read(DATA), DATA)}}
local text, text_path = read_text()
if text then sources[#sources + 1] = {text_path, text} end

describe("the snippet extraction", function()
  it("turns a flattened line into its comment and calls, leaving the calls as written", function()
    assert.are.same({"-- define stencil test", "glStencilFunc(GL_GREATER , 1, 3);",
                     "-- define stencil operations", "glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);"},
      snippet_of("// define stencil test glStencilFunc(GL_GREATER , 1, 3); // define stencil operations "
                 .. "glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);We'll come back to these functions."))
    assert.are.same({"-- draw the floor", "drawFloor()"}, snippet_of("// draw the floor drawFloor()OpenGL processes each polygon"))
    assert.are.same({"glDisable(GL_STENCIL_TEST);"}, snippet_of("glDisable(GL_STENCIL_TEST);Recompile the program."))
  end)

  if text then
    it("finds in the lab text exactly the lines kept in tests/data/lab_snippets.txt", function()
      local kept = {}
      for line in sources[1][2]:gmatch("[^\r\n]+") do kept[#kept + 1] = line end
      assert.are.same(kept, snippet_lines(text))
    end)
  else
    pending("the lab text is not here; the kept copy of its snippet lines is tested below")
  end
end)

for _, src in ipairs(sources) do
  local name, body = src[1], src[2]
  describe("the snippets of " .. name, function()
    local snippets = snippets_from(body)

    it("are the ten the lab text walks through, each with at least one call", function()
      assert.are.equal(10, #snippets)
      for _, s in ipairs(snippets) do
        local calls = 0
        for _, l in ipairs(s.lua) do if not l:match("^%-%-") then calls = calls + 1 end end
        assert.is_true(calls >= 1, "no call found in: " .. s.line)
        assert.is_nil(table.concat(s.lua, "\n"):find("//", 1, true), "a // comment is left in: " .. s.line)
      end
    end)

    for i, s in ipairs(snippets) do
      it(("snippet %d runs in display() of a stencil-enabled scene: %s"):format(i, s.lua[#s.lua]), function()
        local frame, err = run_in_display(s.lua)
        assert.is_nil(err and err.message)
        assert.is_truthy(frame)
      end)
    end

    it("run one after another in one display(), in the text's order, tag the floor's top in the stencil", function()
      local all = {}
      for _, s in ipairs(snippets) do for _, l in ipairs(s.lua) do all[#all + 1] = l end end
      local frame, err, extras = run_in_display(all,
        'emit("state", {glGetIntegerv(GL_STENCIL_FUNC), glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS), glIsEnabled(GL_STENCIL_TEST)})')
      assert.is_nil(err and err.message)
      -- the last snippets' state: glStencilFunc(GL_EQUAL, ...), GL_KEEP, the test turned off again
      assert.are.same({0x0202, 0x1E00, false}, scene.parse(extras.output).state)
      -- drawFloor() under the GL_REPLACE pass wrote 1 where the floor's top is, from the lab's camera above
      local tagged = frame:count{stencil = 1}
      assert.is_true(tagged > 100, tagged .. " pixels tagged")
      assert.are.equal(tagged, (frame:count{nonzero_stencil = true}))
    end)
  end)
end
