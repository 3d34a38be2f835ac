-- The tool around the commands: the man page, bash completion, what
-- `make install` puts where, and the help texts.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local lfs = require "lfs"
local temp = require "helpers.temp"
local scene = require "helpers.scene"

-- Absolute: the completion tests run in other folders.
local ROOT = scene.ROOT:sub(1, 1) == "/" and scene.ROOT or lfs.currentdir() .. "/" .. scene.ROOT
local EXE = ROOT .. "/build/glsandbox"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- Runs a shell command; returns its exit code and its output (both streams).
local function sh(cmd)
  local outf = temp.path("out")
  local _, _, code = os.execute("(" .. cmd .. ") >" .. q(outf) .. " 2>&1")
  return code, scene.read(outf)
end

describe("the man page", function()
  it("renders with man -l, with a section for every command", function()
    local code, text = sh("MANWIDTH=100 man -l " .. q(ROOT .. "/build/glsandbox.1"))
    assert.equal(0, code, text)
    assert.matches("NAME\n%s+glsandbox %- fixed%-function OpenGL labs in Lua", text)
    assert.matches("\nCOMMANDS\n", text)
    for _, cmd in ipairs({"render", "run", "watch", "test", "grade", "exec"}) do
      assert.matches("\n   " .. cmd .. "\n       usage: glsandbox " .. cmd, text, 1, false)
    end
    assert.matches("--buffer color|stencil|depth|all", text, 1, true)
  end)
end)

describe("bash completion", function()
  -- Sources the completion, runs it for the words given (the last being the
  -- one completed) in folder dir, and returns the candidates, sorted.
  local function complete(dir, ...)
    local words = {...}
    local quoted = {}
    for i, w in ipairs(words) do quoted[i] = q(w) end
    local script = table.concat({
      "cd " .. q(dir),
      "source " .. q(ROOT .. "/completions/glsandbox"),
      "COMP_WORDS=(" .. table.concat(quoted, " ") .. ")",
      "COMP_CWORD=" .. (#words - 1),
      "_glsandbox",
      "printf '%s\\n' \"${COMPREPLY[@]}\" | sort",
    }, "\n")
    local code, out = sh("bash -c " .. q(script))
    assert.equal(0, code, out)
    local got = {}
    for line in out:gmatch("[^\n]+") do got[#got + 1] = line end
    return got
  end

  it("registers itself for glsandbox (complete -p)", function()
    local code, out = sh("bash -c " .. q("source " .. q(ROOT .. "/completions/glsandbox") .. "; complete -p glsandbox"))
    assert.equal(0, code, out)
    assert.equal("complete -F _glsandbox glsandbox\n", out)
  end)

  it("completes the commands", function()
    assert.same({"render", "run"}, complete(ROOT, "glsandbox", "r"))
    assert.same({"grade"}, complete(ROOT, "glsandbox", "gr"))
  end)

  it("completes a command's flags from its --help", function()
    assert.same({"--every"}, complete(ROOT, EXE, "render", "--ev"))
    assert.same({"--max-reloads"}, complete(ROOT, EXE, "watch", "--max-r"))
  end)

  it("completes --buffer's choices", function()
    assert.same({"stencil", "stencil-raw"}, complete(ROOT, EXE, "render", "--buffer", "st"))
  end)

  it("completes scripts as .lua files and folders", function()
    local dir = temp.dir()
    for _, name in ipairs({"lab.lua", "step1.lua", "out.png"}) do assert(io.open(dir .. "/" .. name, "w")):close() end
    assert(lfs.mkdir(dir .. "/variants"))
    assert.same({"lab.lua", "step1.lua", "variants"}, complete(dir, EXE, "render", ""))
  end)
end)

describe("make install", function()
  it("installs the executables, docs, lab handout, man page and completion where bash-completion looks", function()
    -- make test-sanitize's tree has no plain build to install (.ci/test-sanitize).
    if os.getenv("GLSANDBOX_SANITIZED") == "1" then
      pending("installs the tree: runs in make test, not in the sanitized tree")
      return
    end
    local dest = temp.dir()
    local code, out = sh("make -s -C " .. q(ROOT) .. " install DESTDIR=" .. q(dest))
    assert.equal(0, code, out)
    local _, dir = sh("pkg-config --variable=completionsdir bash-completion")
    dir = dir:match("^(%S+)") or "/usr/share/bash-completion/completions"
    for _, path in ipairs({
      "/usr/local/bin/glsandbox", "/usr/local/libexec/glsandbox/glsandbox-window",
      "/usr/local/share/glsandbox/docs/api.md", "/usr/local/share/glsandbox/examples/reflection/README.md",
      "/usr/local/share/man/man1/glsandbox.1", dir .. "/glsandbox",
    }) do
      assert.equal("file", lfs.attributes(dest .. path, "mode"), path)
    end
  end)
end)

describe("help texts", function()
  it("run --help ends with its own last sentence", function()
    local code, out = sh(q(EXE) .. " run --help")
    assert.equal(0, code, out)
    assert.equal("OUT.png', or 'glsandbox watch SCRIPT -o OUT.png' to re-render on every save.\n",
                 out:match("[^\n]*\n$"))
  end)
end)
