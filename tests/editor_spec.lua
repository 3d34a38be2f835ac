-- The editor support files against the sandbox a scene really runs in:
-- every GL, GLU and GLUT name the sandbox has is defined in
-- editor/glsandbox.d.lua (lua-language-server) and declared in
-- editor/.luacheckrc (luacheck), with nothing stale in either; each function
-- there has its doc line and its parameters; each constant its value; and
-- luacheck with that configuration passes the lab and catches a typo.
-- When a binding is added: give it a signature in
-- scripts/glsandbox/editor_defs.lua and run
--   build/glsandbox exec scripts/glsandbox/editor_defs.lua

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local ROOT = here .. ".."
local DEFS = ROOT .. "/editor/glsandbox.d.lua"
local LUACHECKRC = ROOT .. "/editor/.luacheckrc"
local REGENERATE = "build/glsandbox exec scripts/glsandbox/editor_defs.lua"

local function read(path)
  local f = assert(io.open(path, "rb"))
  local text = f:read("a")
  f:close()
  return text
end

local function run(cmd)
  local p = assert(io.popen(cmd .. " 2>&1; echo \"exit $?\"", "r"))
  local out = p:read("a")
  p:close()
  return out
end

local function is_binding(name)
  return name:lower():match("^gl") ~= nil
end

-- A scene that prints each of its globals whose name matches PATTERN as
-- "name type value". pairs() sees only the real ones: the did-you-mean
-- __index of _G adds none. The constants and the rest are two renders, so
-- neither answer passes the output a render captures.
local LIST = [[
for name, value in pairs(_G) do
  if name:match(PATTERN) then
    print(name, type(value), type(value) == "number" and math.tointeger(value) or tostring(value))
  end
end
function display() end
]]

local function sandbox_globals()
  local globals = {}
  for _, pattern in ipairs({"^[A-Z]", "^[^A-Z]"}) do
    local source = ("local PATTERN = %q\n"):format(pattern) .. LIST
    local frame, err, extras = gs.render("(globals)", {source = source, size = 1})
    assert(frame, err and err.message)
    for name, t, value in extras.output:gmatch("([^\t\n]+)\t([^\t\n]+)\t([^\n]*)\n") do
      globals[name] = {type = t, value = value}
    end
  end
  return globals
end

-- The definitions file: functions with their doc and @param lines, and
-- constants with their values.
local function parse_defs(text)
  local functions, constants = {}, {}
  local block = {}
  for line in (text .. "\n"):gmatch("([^\n]*)\n") do
    local fname, params = line:match("^function ([%w_]+)%((.-)%) end$")
    local cname, value = line:match("^([%w_]+) = (.+)$")
    if fname then
      functions[fname] = {params = params, block = block}
      block = {}
    elseif cname then
      constants[cname] = {value = value, block = block}
      block = {}
    elseif line:match("^%-%-%-") then
      block[#block + 1] = line
    else
      block = {}
    end
  end
  return functions, constants
end

-- The luacheck configuration: run as luacheck does, in its own table.
local function luacheck_names()
  local env = {stds = {}}
  assert(load(read(LUACHECKRC), "=.luacheckrc", "t", env))()
  local std = assert(env.stds[env.std], ".luacheckrc: std names no stds entry")
  local read_only, writable = {}, {}
  for k, v in pairs(std.read_globals) do read_only[type(k) == "number" and v or k] = true end
  for k, v in pairs(std.globals) do writable[type(k) == "number" and v or k] = true end
  return read_only, writable, env
end

local function missing_from(names, set)
  local out = {}
  for name in pairs(names) do
    if not set[name] then out[#out + 1] = name end
  end
  table.sort(out)
  return out
end

describe("editor support", function()
  local globals = sandbox_globals()
  local bindings = {}
  for name in pairs(globals) do
    if is_binding(name) then bindings[name] = true end
  end

  it("sees the sandbox's bindings (the list it checks against is not empty)", function()
    for _, name in ipairs({"glStencilFunc", "gluPerspective", "glutSolidTeapot", "GL_STENCIL_TEST", "GLUT_STENCIL", "GL_TRUE"}) do
      assert.is_true(bindings[name], name .. " was not among the sandbox's globals")
    end
  end)

  describe("editor/glsandbox.d.lua", function()
    local text = read(DEFS)
    local functions, constants = parse_defs(text)
    local defined = {}
    for name in pairs(functions) do defined[name] = true end
    for name in pairs(constants) do defined[name] = true end

    it("is a lua-language-server meta file that loads as Lua", function()
      assert.are.equal("---@meta glsandbox\n", text:sub(1, #"---@meta glsandbox\n"))
      assert(load(text, "=glsandbox.d.lua", "t", {}))
    end)

    it("defines every GL, GLU and GLUT name of the sandbox", function()
      assert.are.same({}, missing_from(bindings, defined), "missing: run " .. REGENERATE)
    end)

    it("defines no GL, GLU or GLUT name the sandbox lacks", function()
      local stale = {}
      for name in pairs(defined) do
        if is_binding(name) and not bindings[name] then stale[#stale + 1] = name end
      end
      table.sort(stale)
      assert.are.same({}, stale, "stale: run " .. REGENERATE)
    end)

    it("gives each binding the kind the sandbox has: functions as functions, constants with their values", function()
      local wrong = {}
      for name in pairs(bindings) do
        local g = globals[name]
        if g.type == "function" and not functions[name] then wrong[#wrong + 1] = name .. " is a function" end
        if g.type == "userdata" then
          local c = constants[name]
          if not (c and c.value == "nil" and c.block[#c.block] == "---@type lightuserdata") then
            wrong[#wrong + 1] = name .. " is an opaque font, not defined as lightuserdata"
          end
        elseif g.type ~= "function" then
          local c = constants[name]
          local value = c and (math.tointeger(tonumber(c.value)) or c.value)
          if tostring(value) ~= g.value then
            wrong[#wrong + 1] = ("%s is %s, defined as %s"):format(name, g.value, c and c.value or "nothing")
          end
        end
      end
      table.sort(wrong)
      assert.are.same({}, wrong)
    end)

    it("documents each function in a line and names each parameter, in order", function()
      local bad = {}
      for name, f in pairs(functions) do
        if not (f.block[1] or ""):match("^%-%-%- %S") then bad[#bad + 1] = name .. ": no doc line" end
        local documented = {}
        for _, line in ipairs(f.block) do
          local p = line:match("^%-%-%-@param ([%w_%.]+%??) ")
          if p then documented[#documented + 1] = p:gsub("%?$", "") end
        end
        local params = {}
        for p in f.params:gmatch("[^,%s]+") do params[#params + 1] = p end
        if table.concat(documented, ",") ~= table.concat(params, ",") then
          bad[#bad + 1] = ("%s(%s): @param %s"):format(name, f.params, table.concat(documented, ","))
        end
      end
      table.sort(bad)
      assert.are.same({}, bad)
    end)

    it("documents each constant", function()
      local bad = {}
      for name, c in pairs(constants) do
        if is_binding(name) and not (c.block[1] or ""):match("^%-%-%- %S") then bad[#bad + 1] = name end
      end
      table.sort(bad)
      assert.are.same({}, bad)
    end)

    it("defines the host's globals and the callbacks a scene writes", function()
      for _, name in ipairs({"camera", "print", "require", "init", "display", "keyboard", "special", "mouse", "reshape", "idle"}) do
        assert.is_truthy(functions[name], name)
      end
      assert.are.equal("key, x, y", functions.keyboard.params)
      assert.are.equal("button, state, x, y", functions.mouse.params)
      assert.is_truthy(constants.keep)
    end)
  end)

  describe("editor/.luacheckrc", function()
    local read_only, writable = luacheck_names()

    it("declares every GL, GLU and GLUT name of the sandbox, read-only", function()
      assert.are.same({}, missing_from(bindings, read_only), "missing: run " .. REGENERATE)
    end)

    it("declares no GL, GLU or GLUT name the sandbox lacks", function()
      local stale = {}
      for name in pairs(read_only) do
        if is_binding(name) and not bindings[name] then stale[#stale + 1] = name end
      end
      table.sort(stale)
      assert.are.same({}, stale, "stale: run " .. REGENERATE)
    end)

    it("declares every other global of the sandbox, and lets a script define the callbacks and fill keep", function()
      local others = {}
      for name in pairs(globals) do
        if not is_binding(name) and name ~= "keep" then others[name] = true end
      end
      assert.are.same({}, missing_from(others, read_only))
      for _, name in ipairs({"init", "display", "keyboard", "special", "mouse", "reshape", "idle", "keep"}) do
        assert.is_true(writable[name], name)
      end
    end)
  end)

  it("are what the generator writes today", function()
    assert.are.equal("exit 0\n", run("cd " .. ROOT .. " && build/glsandbox exec scripts/glsandbox/editor_defs.lua --check"))
  end)

  describe("luacheck with editor/.luacheckrc", function()
    local luacheck = "luacheck --no-color --codes --config " .. LUACHECKRC

    it("passes every script of the reflection lab", function()
      local out = run("cd " .. ROOT .. "/examples/reflection && " .. luacheck .. " lab.lua step1_reflected_cube.lua " ..
                      "step2_blend.lua step3_stencil.lua solution.lua")
      assert.are.equal("Total: 0 warnings / 0 errors in 5 files\nexit 0\n", out:match("Total:.*$"))
    end)

    it("passes every script of the course labs, and their correct variants", function()
      local files = {}
      for _, lab in ipairs({"transforms", "lighting", "blending", "shadows", "textures", "clipplane", "picking"}) do
        for _, f in ipairs({"lab.lua", "solution.lua", "step*.lua", "corpus/ok_*.lua"}) do
          files[#files + 1] = "examples/" .. lab .. "/" .. f
        end
      end
      local out = run("cd " .. ROOT .. " && " .. luacheck .. " " .. table.concat(files, " "))
      assert.matches("^Total: 0 warnings / 0 errors in %d+ files\nexit 0\n$", out:match("Total:.*$"))
    end)

    it("reports a misspelled GL name, a call outside the sandbox and a stray global at their lines", function()
      local path = temp.path("stray.lua")
      local f = assert(io.open(path, "wb"))
      f:write("glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)\n",
              "function display()\n",
              "  glStencilFunk(GL_EQUAL, 1, 3)\n",
              "  os.execute('rm -rf /')\n",
              "  count = 1\n",
              "  keep.frames = (keep.frames or 0) + 1\n",
              "end\n")
      f:close()
      local out = run(luacheck .. " " .. path)
      local lines = {}
      for line in out:gmatch("[^\n]+") do
        if line:match("^%s+" .. path:gsub("%p", "%%%0") .. ":") then lines[#lines + 1] = line:match("^%s+(.*)$") end
      end
      assert.are.same({
        path .. ":3:3: (W113) accessing undefined variable 'glStencilFunk'",
        path .. ":4:3: (W143) accessing undefined field 'execute' of global 'os'",
        path .. ":5:3: (W111) setting non-standard global variable 'count'",
      }, lines)
      assert.are.equal("exit 1\n", out:match("exit %d+\n$"))
    end)
  end)
end)
