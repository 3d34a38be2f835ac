-- C habits met with the fix: a script that fails because of a C construct
-- gets Lua's own message (its position and words kept, so they can be
-- searched) followed by what the C habit was and the Lua form; valid Lua
-- that a C habit gives another meaning gets a warning. Each test runs an
-- inline scene named inline.lua and matches the whole message.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local gs = require "glsandbox"

local MARK = "` is C"  -- core/c_habits.h's C_HABIT_MARK: in every habit sentence

local function fails_with(source, message)
  local err = scene.fail(source)
  assert.are.equal(message, err.message)
  return err
end

local function parse_fails_with(source, message)
  local err = fails_with(source, message)
  assert.are.equal("syntax", err.kind)
  return err
end

describe("a parse error a C habit explains", function()
  it("`!=` keeps Lua's words and gives `~=`", function()
    parse_fails_with("if x != 1 then end",
      "inline.lua:1: 'then' expected near '!': `!=` is C; Lua writes `~=`")
  end)

  it("`&&` and `||` give `and` and `or`", function()
    parse_fails_with("if x && y then end", "inline.lua:1: unexpected symbol near '&': `&&` is C; Lua writes `and`")
    parse_fails_with("if x || y then end", "inline.lua:1: unexpected symbol near '|': `||` is C; Lua writes `or`")
  end)

  it("`!x` gives `not x`, with the operand the script wrote", function()
    parse_fails_with("if !glIsEnabled(GL_BLEND) then end",
      "inline.lua:1: unexpected symbol near '!': `!glIsEnabled(GL_BLEND)` is C; Lua writes `not glIsEnabled(GL_BLEND)`")
  end)

  it("`i++` and `++i` give `i = i + 1`", function()
    parse_fails_with("count++;", "inline.lua:1: syntax error near '+': `count++` is C; Lua writes `count = count + 1`")
    parse_fails_with("x = ++n", "inline.lua:1: unexpected symbol near '+': `++n` is C; Lua writes `n = n + 1`")
  end)

  it("`i--` as a statement is told apart by the next line's error: in Lua `--` starts a comment", function()
    parse_fails_with("local i = 3\ni--;\nj = 2",
      "inline.lua:3: syntax error near 'j': on line 2, `i--` is C; Lua writes `i = i - 1` (in Lua `--` starts a comment)")
    parse_fails_with("function display()\n  count--\nend",
      "inline.lua:3: syntax error near 'end': on line 2, `count--` is C; Lua writes `count = count - 1` "
      .. "(in Lua `--` starts a comment)")
  end)

  it("`+=` and its friends give the assignment, with the script's names", function()
    parse_fails_with("x += 1", "inline.lua:1: syntax error near '+': `x += 1` is C; Lua writes `x = x + 1`")
    parse_fails_with("angle -= 5;", "inline.lua:1: syntax error near '-': `angle -= 5` is C; Lua writes `angle = angle - 5`")
    parse_fails_with("scale *= a + 2;",
      "inline.lua:1: syntax error near '*': `scale *= a + 2` is C; Lua writes `scale = scale * (a + 2)`")
    parse_fails_with("t.x /= 2", "inline.lua:1: syntax error near '/': `t.x /= 2` is C; Lua writes `t.x = t.x / 2`")
    parse_fails_with("mode |= GLUT_DEPTH",
      "inline.lua:1: syntax error near '|': `mode |= GLUT_DEPTH` is C; Lua writes `mode = mode | GLUT_DEPTH`")
    parse_fails_with("bits ^= 1", "inline.lua:1: syntax error near '^': `bits ^= 1` is C; Lua writes `bits = bits ~ 1`")
  end)

  it("`1.0f` and C's other number suffixes give the bare number", function()
    parse_fails_with("glColor3f(1.0f, 0, 0)",
      "inline.lua:1: malformed number near '1.0f': `1.0f` is C; Lua writes `1.0` (Lua numbers take no suffix)")
    parse_fails_with("x = 10L",
      "inline.lua:1: malformed number near '10L': `10L` is C; Lua writes `10` (Lua numbers take no suffix)")
  end)

  it("a `//` comment at the start of a line or after a `;` gives `--`", function()
    parse_fails_with("// draw the floor\nx = 1",
      "inline.lua:1: unexpected symbol near '//': `//` is C; Lua writes `--` for a comment")
    parse_fails_with("x = 1; // one", "inline.lua:1: unexpected symbol near '//': `//` is C; Lua writes `--` for a comment")
  end)

  it("a `//` comment after code that Lua reads as a division names the comment's line", function()
    parse_fails_with("x = 1 // set x\ny = 2",
      "inline.lua:2: syntax error near 'y': on line 1, `//` is C; Lua writes `--` for a comment")
  end)

  it("`/* */` gives `--[[ ]]`", function()
    parse_fails_with("/* the floor */\nx = 1", "inline.lua:1: unexpected symbol near '/': `/* */` is C; "
      .. "Lua writes `--[[ ]]` for a comment (or `--` for one line)")
    parse_fails_with("x = 1 /* one */", "inline.lua:1: unexpected symbol near '*': `/* */` is C; "
      .. "Lua writes `--[[ ]]` for a comment (or `--` for one line)")
  end)

  it("a C `for` header gives the numeric for with the bounds worked out", function()
    parse_fails_with("for (int i = 0; i < 10; i++) {\n}",
      "inline.lua:1: <name> expected near '(': `for (int i = 0; i < 10; i++)` is C; Lua writes `for i = 0, 9 do` ... `end`")
    parse_fails_with("for (i = 0; i <= n; ++i) {",
      "inline.lua:1: <name> expected near '(': `for (i = 0; i <= n; ++i)` is C; Lua writes `for i = 0, n do` ... `end`")
    parse_fails_with("for (int i = 10; i > 0; i--) {",
      "inline.lua:1: <name> expected near '(': `for (int i = 10; i > 0; i--)` is C; Lua writes `for i = 10, 1, -1 do` "
      .. "... `end`")
    parse_fails_with("for (i = 0; i < n; i += 2) {",
      "inline.lua:1: <name> expected near '(': `for (i = 0; i < n; i += 2)` is C; Lua writes `for i = first, last do` "
      .. "... `end` (or `while cond do` ... `end`)")
  end)

  it("a C `if` or `while` header, which Lua reads as a call, is named at its own line", function()
    parse_fails_with("if (x > 1) {\n  y = 2\n}",
      "inline.lua:3: 'then' expected near <eof>: on line 1, `if (x > 1) {` is C; Lua writes `if x > 1 then` ... `end`")
    parse_fails_with("if (x) {\n  glBegin(GL_QUADS)\n  glEnd()\n}",
      "inline.lua:3: '}' expected (to close '{' at line 1) near 'glEnd': on line 1, `if (x) {` is C; "
      .. "Lua writes `if x then` ... `end`")
    parse_fails_with("if (x)\n  y()\n",
      "inline.lua:2: 'then' expected near 'y': on line 1, `if (x)` is C; Lua writes `if x then` ... `end`")
    parse_fails_with("if (x > 1)\n{\n  glBegin(GL_QUADS)\n  glEnd()\n}",
      "inline.lua:4: '}' expected (to close '{' at line 2) near 'glEnd': on line 1, `if (x > 1)` is C; "
      .. "Lua writes `if x > 1 then` ... `end`")
    parse_fails_with("if (x) { y = 1; }",
      "inline.lua:1: 'then' expected near <eof>: `if (x) {` is C; Lua writes `if x then` ... `end`")
    parse_fails_with("if (done) return;",
      "inline.lua:1: 'then' expected near 'return': `if (done)` is C; Lua writes `if done then` ... `end`")
    parse_fails_with("if (x) {\n  y = 1;\n} else if (z) {\n  y = 2;\n}",
      "inline.lua:3: 'then' expected near 'else': on line 1, `if (x) {` is C; Lua writes `if x then` ... `end`")
    parse_fails_with("while (going) {\n}",
      "inline.lua:2: 'do' expected near <eof>: on line 1, `while (going) {` is C; Lua writes `while going do` ... `end`")
  end)

  it("braces around a block give `end`, `else` and the function header", function()
    parse_fails_with("function display() {\nend",
      "inline.lua:1: unexpected symbol near '{': `function display() {` is C; Lua writes `function display()` ... `end`")
    parse_fails_with("function display()\nend\n}", "inline.lua:3: unexpected symbol near '}': `}` is C; Lua writes `end`")
    parse_fails_with("if x then\n  y = 1\n} else {",
      "inline.lua:3: unexpected symbol near '}': `} else {` is C; Lua writes `else`")
  end)

  it("`void`, `int` and `float` declarations give `function` and `local`", function()
    parse_fails_with("void drawFloor(int n, float half) {\n}",
      "inline.lua:1: syntax error near 'drawFloor': `void drawFloor(int n, float half)` is C; "
      .. "Lua writes `function drawFloor(n, half)` ... `end`")
    parse_fails_with("int count = 3;", "inline.lua:1: syntax error near 'count': `int count = 3;` is C; Lua writes `local count = 3`")
    parse_fails_with("float half;", "inline.lua:1: syntax error near 'half': `float half;` is C; Lua writes `local half`")
    parse_fails_with("int i, j;", "inline.lua:1: syntax error near 'i': `int i, j;` is C; Lua writes `local i, j`")
    parse_fails_with("int a = 1, b[2] = {1, 2}, *c;", "inline.lua:1: syntax error near 'a': "
      .. "`int a = 1, b[2] = {1, 2}, *c;` is C; Lua writes `local a, b, c = 1, {1, 2}, nil`")
    parse_fails_with("GLfloat white[4] = {1, 1, 1, 1};", "inline.lua:1: syntax error near 'white': "
      .. "`GLfloat white[4] = {1, 1, 1, 1};` is C; Lua writes `local white = {1, 1, 1, 1}`")
  end)

  it("`#include` and `#define` are named; a `#!` first line stays accepted", function()
    parse_fails_with("x = 1\n#include <GL/glut.h>", "inline.lua:2: unexpected symbol near '#': `#include` is C: "
      .. "glsandbox provides GL, GLU and GLUT already; delete the line (a module of your own is `require \"name\"`)")
    parse_fails_with("x = 1\n#define HALF 1.5",
      "inline.lua:2: unexpected symbol near '#': `#define` is C; Lua writes `local HALF = 1.5`")
    parse_fails_with("x = 1\n#ifdef DEBUG",
      "inline.lua:2: unexpected symbol near '#': `#ifdef` is C; Lua has no preprocessor: use a `local` or an `if`")
    for _, first in ipairs({"#!/usr/bin/env glsandbox", "# a comment line"}) do
      local frame, err, extras = scene.render(first .. "\nfunction display() end\n")
      assert.is_truthy(frame, err and err.message)
      assert.are.same({}, extras.warnings)
    end
    parse_fails_with("function display() end\n#!/usr/bin/env lua5.4\n", "inline.lua:2: unexpected symbol near '#'")
  end)

  it("an `#include` first line, which Lua skips, is a warning", function()
    local frame, err, extras = scene.render("#include <GL/glut.h>\nfunction display() end\n")
    assert.is_truthy(frame, err and err.message)
    assert.are.same({"inline.lua:1: warning: `#include` is C: glsandbox provides GL, GLU and GLUT already; delete the "
      .. "line (a module of your own is `require \"name\"`)"}, extras.warnings)
  end)

  it("`->` gives `.`", function()
    parse_fails_with("p->x = 1", "inline.lua:1: syntax error near '-': `p->x` is C; Lua writes `p.x`")
    parse_fails_with("y = light->pos", "inline.lua:1: unexpected symbol near '>': `light->pos` is C; Lua writes `light.pos`")
  end)

  it("a plain Lua mistake gets Lua's message alone", function()
    parse_fails_with("x = {\n  a = 1\n  b = 2\n}", "inline.lua:3: '}' expected (to close '{' at line 1) near 'b'")
    parse_fails_with("local s = [[\n!= && ++\n]] x y", "inline.lua:3: syntax error near 'y'")
    parse_fails_with("if x then\n  y = 1\n", "inline.lua:3: 'end' expected (to close 'if' at line 1) near <eof>")
    parse_fails_with("t = \"a != b\" y", "inline.lua:1: syntax error near <eof>")
    parse_fails_with("if (a > b) and c\n  x()\nend", "inline.lua:2: 'then' expected near 'x'")
    parse_fails_with("local faces =\n{\n  a = 1\n  b = 2\n}", "inline.lua:4: '}' expected (to close '{' at line 2) near 'b'")
  end)
end)

describe("a run-time error a C habit explains", function()
  it("`printf` gives print with string.format", function()
    fails_with("function display()\n  printf(\"%d\\n\", 1)\nend",
      "inline.lua:2: attempt to call a nil value (global 'printf'): `printf` is C; "
      .. "Lua writes `print(string.format(\"%d\", x))`, or `print(x)`")
  end)

  it("`NULL` gives `nil`", function()
    fails_with("function display()\n  glCallList(NULL)\nend",
      "inline.lua:2: bad argument #1 to 'glCallList' (number expected, got nil): `NULL` is C; Lua writes `nil`")
    fails_with("function display()\n  local n = NULL.x\nend",
      "inline.lua:2: attempt to index a nil value (global 'NULL'): `NULL` is C; Lua writes `nil`")
  end)

  it("a `//` comment after code, which Lua reads as floor division by a nil global, gives `--`", function()
    fails_with("function display()\n  local x = 1.5 // cells\nend",
      "inline.lua:2: attempt to perform arithmetic on a nil value (global 'cells'): `// cells` is C; "
      .. "Lua writes `-- cells` for a comment (in Lua `//` is floor division)")
  end)

  it("a defined NULL and a real floor division get Lua's message alone", function()
    fails_with("NULL = 0\nfunction display()\n  glCallList(nil)\nend",
      "inline.lua:3: bad argument #1 to 'glCallList' (number expected, got nil)")
    fails_with("function display()\n  local x = 7 // (count)\nend",
      "inline.lua:2: attempt to perform arithmetic on a nil value (global 'count')")
  end)
end)

describe("valid Lua that a C habit gives another meaning", function()
  local function warnings_of(source)
    local frame, err, extras = scene.render(source)
    assert.is_truthy(frame, err and err.message)
    return extras.warnings
  end

  it("`x = i--;` warns that nothing is decremented", function()
    assert.are.same({"inline.lua:3: warning: `i--` is C; Lua writes `i = i - 1` (in Lua `--` starts a comment, so "
      .. "nothing is decremented here)"}, warnings_of("function display()\n  local i = 2\n  local x = i--;\nend"))
  end)

  it("comparing glIsEnabled's result with a number warns, on either side", function()
    assert.are.same({
      "inline.lua:2: warning: `glIsEnabled(GL_LIGHTING) == 1` is C; Lua writes `glIsEnabled(GL_LIGHTING)` or "
        .. "`not glIsEnabled(GL_LIGHTING)` (glIsEnabled returns true or false here, and in Lua true == 1 is false)",
      "inline.lua:3: warning: `0 ~= glIsEnabled(GL_BLEND)` is C; Lua writes `glIsEnabled(GL_BLEND)` or "
        .. "`not glIsEnabled(GL_BLEND)` (glIsEnabled returns true or false here, and in Lua true == 1 is false)",
    }, warnings_of("function display()\n  if glIsEnabled(GL_LIGHTING) == 1 then end\n"
      .. "  if 0 ~= glIsEnabled(GL_BLEND) then end\nend"))
  end)

  it("comparing glGetBooleanv's or glIsList's result with a number warns too", function()
    assert.are.same({
      "inline.lua:2: warning: `glGetBooleanv(GL_DEPTH_WRITEMASK) == 0` is C; Lua writes "
        .. "`glGetBooleanv(GL_DEPTH_WRITEMASK)` or `not glGetBooleanv(GL_DEPTH_WRITEMASK)` (glGetBooleanv returns "
        .. "true or false here, and in Lua true == 1 is false)",
      "inline.lua:3: warning: `glIsList(1) ~= 0` is C; Lua writes `glIsList(1)` or `not glIsList(1)` (glIsList "
        .. "returns true or false here, and in Lua true == 1 is false)",
    }, warnings_of("function display()\n  if glGetBooleanv(GL_DEPTH_WRITEMASK) == 0 then end\n"
      .. "  if glIsList(1) ~= 0 then end\n  if glGetError() == 0 then end\nend"))
  end)

  it("Lua comments, strings and real comparisons don't warn", function()
    assert.are.same({}, warnings_of("function display() -- draws nothing\n  local s = \"i--;\" -- i++\n"
      .. "  local on = glIsEnabled(GL_BLEND) == true\n  local n = 3 --[[ n-- ]]\nend--\n"))
  end)
end)

describe("text made of C and Lua tokens", function()
  it("always ends in a frame or a message that names the script's line", function()
    local tokens = {"x", "i", "(", ")", "{", "}", "[", "]", "!", "=", "==", "!=", "&&", "||", "&", "|", "+", "++",
      "+=", "-", "--", "-=", "->", ">", "<", "<<=", "*", "/", "//", "/*", "*/", "%", "^", "#", "#include", "#define",
      "?", ":", ";", ",", ".", "\"", "'", "[[", "]]", "--[[", "1.0f", "10L", "for", "if", "while", "else", "do",
      "then", "end", "function", "void", "int", "float", "GLfloat", "NULL", "printf", "glIsEnabled", "\n", "\n",
      " ", "\t", "1", "0", "cells", "local", "return", "\\", "x--;", "display"}
    local seed = 1
    local function rand(n)  -- a fixed sequence, the same every run
      seed = (seed * 1103515245 + 12345) % 2147483648
      return seed % n + 1
    end
    for _ = 1, 300 do
      local parts = {}
      for k = 1, rand(30) do parts[k] = tokens[rand(#tokens)] .. (rand(3) == 1 and " " or "") end
      local text = table.concat(parts)
      local frame, err = scene.render(text .. "\nfunction display() end\n", {max_instructions = 100000})
      if not frame then
        assert.is_truthy(err.message:match("^inline%.lua:"), text .. "\n=> " .. err.message)
      end
    end
  end)
end)

-- Every script of the tree: no habit sentence in its warnings, or in its
-- error if it has one (the corpus has scripts that fail on purpose).
local function lua_files(dir, out)
  local ls = assert(io.popen("find '" .. dir .. "' -name '*.lua' -not -name '*_spec.lua' | sort"))
  for path in ls:lines() do out[#out + 1] = path end
  ls:close()
  return out
end

describe("no false habit sentences", function()
  it("in any example, lab step, corpus script, test data script or C twin's Lua script", function()
    local files = {}
    lua_files(scene.ROOT .. "/examples", files)
    lua_files(scene.TESTS .. "/corpus", files)
    lua_files(scene.TESTS .. "/data", files)
    lua_files(scene.TESTS .. "/twins", files)
    assert.is_true(#files >= 40, "found " .. #files .. " scripts")
    local rendered = 0
    for _, path in ipairs(files) do
      local frame, err, extras = gs.render(path, {size = 16, max_instructions = 2000000, max_seconds = 2})
      if frame then rendered = rendered + 1 end
      local said = {}
      for _, w in ipairs(extras and extras.warnings or {}) do said[#said + 1] = w end
      if err then said[#said + 1] = err.message end
      for _, text in ipairs(said) do
        assert.is_nil(text:find(MARK, 1, true), path .. ": " .. text)
      end
    end
    assert.is_true(rendered >= 30, "rendered " .. rendered)
  end)
end)
