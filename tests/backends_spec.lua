-- The headless backends (core/backends/): which one renders, how it is
-- chosen, what the executables link, and that OSMesa and EGL give the same
-- pixels. Cross-backend tests need both built in; with one, the tests of
-- that one still run.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local temp = require "helpers.temp"
local W = dofile(here .. "/helpers/watch_process.lua")

local SOLUTION = "examples/reflection/solution.lua"
local BUILT = gs.backends()
-- make test-sanitize runs this spec in a tree of sanitized executables
-- with no plain build (.ci/test-sanitize): the build tests run in make test.
local SANITIZED = os.getenv("GLSANDBOX_SANITIZED") == "1"
local function plain_build_only()
  if SANITIZED then pending("builds the tree: runs in make test, not in the sanitized tree") end
  return SANITIZED
end
local BOTH = #BUILT == 2

local function quote(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- Runs a shell command line; returns the exit status and stdout+stderr.
local function run(line)
  local p = assert(io.popen(line .. " 2>&1"))
  local out = p:read("a")
  local _, _, status = p:close()
  return status, out
end

local function glsandbox(words, env)
  local parts = {}
  for k, v in pairs(env or {}) do parts[#parts + 1] = k .. "=" .. quote(v) end
  parts[#parts + 1] = "build/glsandbox"
  for _, w in ipairs(words) do parts[#parts + 1] = quote(w) end
  -- The caller's GLSANDBOX_BACKEND (a suite run on one backend) must not
  -- decide what these tests choose.
  return run("env -u GLSANDBOX_BACKEND " .. table.concat(parts, " "))
end

local function executable(name)
  return "build/glsandbox-" .. name
end

local function renderer_line()
  local frame = assert(gs.render("probe.lua", {size = 1, source = [[
function display() print(glGetString(GL_RENDERER)) print(glGetString(GL_VERSION)) end]]}))
  local renderer, version = frame.output:match("([^\n]*)\n([^\n]*)")
  return renderer, version
end

describe("glsandbox --version", function()
  it("names the backends built in and the one in use, with its GL renderer and version", function()
    local status, out = glsandbox({"--version", "--backend", gs.backend()})
    assert.equal(0, status)
    local renderer, version = renderer_line()
    local where = gs.backend() == "egl" and " (surfaceless platform, software)" or ""
    assert.equal(("glsandbox\nbackends built in: %s\nbackend in use: %s%s: %s, OpenGL %s\n"):format(
      table.concat(BUILT, ", "), gs.backend(), where, renderer, version), out)
  end)

  it("uses the first backend built in when none is asked for", function()
    local _, out = glsandbox({"--version"})
    assert.truthy(out:find("\nbackend in use: " .. BUILT[1], 1, true), out)
  end)
end)

describe("choosing a backend", function()
  for _, command in ipairs({"render", "watch", "test", "grade", "exec", "--version"}) do
    it(command .. " refuses a backend that is not built in with exit status 2", function()
      local status, out = glsandbox({command, "--backend", "vulkan"})
      assert.equal(2, status)
      assert.equal(("glsandbox %s: --backend 'vulkan' is not a backend built into this glsandbox (built in: %s)\n")
        :format(command, table.concat(BUILT, ", ")), out)
    end)
  end

  it("names GLSANDBOX_BACKEND in the refusal when the environment asked", function()
    local status, out = glsandbox({"render", SOLUTION, "-o", temp.path("x.png")}, {GLSANDBOX_BACKEND = "vk"})
    assert.equal(2, status)
    assert.equal("glsandbox render: GLSANDBOX_BACKEND 'vk' is not a backend built into this glsandbox (built in: " ..
                 table.concat(BUILT, ", ") .. ")\n", out)
  end)

  it("says that --backend needs a value", function()
    local status, out = glsandbox({"render", SOLUTION, "--backend"})
    assert.equal(2, status)
    assert.equal("glsandbox render: --backend needs a value\n", out)
  end)

  for _, name in ipairs(BUILT) do
    it("exec --backend " .. name .. " runs the program on " .. name .. ", and the choice reaches child processes",
       function()
      local prog = temp.file("which.lua", [[
local gs = require "glsandbox"
local p = io.popen("build/glsandbox exec " .. arg[1])
print(gs.backend(), os.getenv("GLSANDBOX_BACKEND"), p:read("a"))
p:close()
]])
      local child = temp.file("child.lua", 'print(require("glsandbox").backend())')
      local status, out = glsandbox({"exec", "--backend", name, prog, child})
      assert.equal(0, status, out)
      assert.equal(name .. "\t" .. name .. "\t" .. name .. "\n\n", out)
    end)

    it("an option after exec's FILE is the program's, not a backend choice (" .. name .. ")", function()
      local prog = temp.file("args.lua", 'print(require("glsandbox").backend(), ...)')
      local status, out = glsandbox({"exec", "--backend", name, prog, "--backend", "x"})
      assert.equal(0, status, out)
      assert.equal(name .. "\t--backend\tx\n", out)
    end)

    it("render --backend " .. name .. " renders there: the size limit's message names it", function()
      local status, out = glsandbox({"render", "--backend", name, SOLUTION, "-o", temp.path("x.png"),
                                     "--size", "16384x16", "--supersample", "2"})
      assert.equal(2, status)
      assert.equal(SOLUTION .. ": 16384x16 supersampled is larger than the " .. name ..
                   " backend's limit of 16384\n", out)
    end)

    it("GLSANDBOX_BACKEND=" .. name .. " chooses it, and --backend overrides the environment", function()
      local prog = temp.file("which.lua", 'print(require("glsandbox").backend())')
      local _, out = glsandbox({"exec", prog}, {GLSANDBOX_BACKEND = name})
      assert.equal(name .. "\n", out)
      local other = BUILT[#BUILT] == name and BUILT[1] or BUILT[#BUILT]
      _, out = glsandbox({"exec", "--backend", other, prog}, {GLSANDBOX_BACKEND = name})
      assert.equal(other .. "\n", out)
    end)

    it("test --backend " .. name .. " runs the specs on " .. name, function()
      local spec = temp.file("which_spec.lua", [[
describe("x", function() it("runs on the chosen backend", function()
  assert.equal(os.getenv("WANT"), require("glsandbox").backend())
end) end)
]])
      local status, out = glsandbox({"test", "--backend", name, spec}, {WANT = name})
      assert.equal(0, status, out)
      assert.truthy(out:find("1 passed, 0 failed", 1, true), out)
    end)

    it("watch --backend " .. name .. " runs in " .. name .. "'s executable", function()
      local dir = temp.dir()
      local w = W.start{exe = "build/glsandbox", script = SOLUTION, output = dir .. "/out.png", dir = dir,
                        args = {"--backend", name, "--size", "32"}}
      w:wait_for(function(log) return W.count(log, "^rendered ") >= 1 end, "the first render", 30)
      local p = assert(io.popen("readlink /proc/" .. w.pid .. "/exe"))
      local exe = p:read("l")
      p:close()
      w:stop()
      local want = "/build/glsandbox-" .. name
      assert.equal(want, exe:sub(-#want))
    end)
  end
end)

describe("the headless executables", function()
  it("build/glsandbox, which picks the backend, links nothing but libc", function()
    local status, out = run("ldd build/glsandbox")
    assert.equal(0, status)
    local libs = {}
    -- The sanitizer runtimes and what they pull in, in the sanitized build.
    local runtime = SANITIZED and {["libasan.so.8"] = true, ["libubsan.so.1"] = true, ["libm.so.6"] = true,
                                   ["libgcc_s.so.1"] = true, ["libstdc++.so.6"] = true} or {}
    for lib in out:gmatch("\t(%S+)") do
      if not lib:match("^linux%-vdso") and not lib:match("ld%-linux") and not runtime[lib] then libs[#libs + 1] = lib end
    end
    assert.same({"libc.so.6"}, libs)
  end)

  for _, name in ipairs(BUILT) do
    it(name .. "'s executable links no X11, xcb, GLX, libGL or freeglut, and no other backend's library", function()
      local status, out = run("ldd " .. executable(name))
      assert.equal(0, status)
      local banned = {"libX11", "libxcb", "libGLX", "libGL%.so", "libglut", "libwayland"}
      if name == "osmesa" then
        banned[#banned + 1] = "libEGL"
        banned[#banned + 1] = "libOpenGL"
      else
        banned[#banned + 1] = "libOSMesa"
      end
      for _, lib in ipairs(banned) do
        assert.falsy(out:find("\t" .. lib), lib .. " in:\n" .. out)
      end
      assert.truthy(out:find(name == "osmesa" and "\tlibOSMesa" or "\tlibEGL", 1), out)
    end)
  end

  if gs.backend() == "egl" then
    it("the egl backend starts Mesa's EGL driver only when a scene renders", function()
      local prog = temp.file("maps.lua", [[
local gs = require "glsandbox"
local function loaded()
  local f = assert(io.open("/proc/self/maps"))
  local maps = f:read("a")
  f:close()
  return maps:find("libEGL_mesa", 1, true) ~= nil
end
local before = loaded()
assert(gs.render("scene.lua", {size = 4, source = "function display() end"}))
print(before, loaded())
]])
      local status, out = glsandbox({"exec", "--backend", "egl", prog})
      assert.equal(0, status, out)
      assert.equal("false\ttrue\n", out)
    end)
  end
end)

describe("the egl backend's platform", function()
  it("picks surfaceless or a device as egl_platform.c decides, on machines this one is not", function()
    local exe = temp.path("egl_platform_test")
    local status, out = run(("cc -std=c11 -Wall -Wextra -Werror -Icore/backends -o %s tests/c/egl_platform_test.c " ..
                             "core/backends/egl_platform.c"):format(quote(exe)))
    assert.equal(0, status, out)
    status, out = run(quote(exe))
    assert.equal(0, status)
    local f = assert(io.open("tests/c/egl_platform_test.expected"))
    assert.equal(f:read("a"), out)
    f:close()
  end)

  local has_egl = false
  for _, b in ipairs(BUILT) do has_egl = has_egl or b == "egl" end
  if has_egl then
    it("GLSANDBOX_EGL_PLATFORM=device renders on Mesa's software device the pixels surfaceless renders", function()
      local _, out = glsandbox({"--version", "--backend", "egl"}, {GLSANDBOX_EGL_PLATFORM = "device"})
      assert.truthy(out:find("backend in use: egl (device platform, device 0 of 1, software): ", 1, true), out)
      local a, b = temp.path("surfaceless.png"), temp.path("device.png")
      local s1, o1 = glsandbox({"render", "--backend", "egl", SOLUTION, "-o", a, "--size", "128"},
                               {GLSANDBOX_EGL_PLATFORM = "surfaceless"})
      local s2, o2 = glsandbox({"render", "--backend", "egl", SOLUTION, "-o", b, "--size", "128"},
                               {GLSANDBOX_EGL_PLATFORM = "device"})
      assert.equal(0, s1, o1)
      assert.equal(0, s2, o2)
      local diff = gs.compare(assert(gs.load_png(a)), assert(gs.load_png(b)), {threshold = 0, slack = 0, allowed = 0})
      assert.equal(0, diff.mismatched)
    end)

    it("an unknown GLSANDBOX_EGL_PLATFORM is a GL error that names the backend and the choices", function()
      local status, out = glsandbox({"render", "--backend", "egl", SOLUTION, "-o", temp.path("x.png")},
                                    {GLSANDBOX_EGL_PLATFORM = "gpu"})
      assert.equal(1, status)
      assert.equal(SOLUTION .. ": cannot create the GL surface: the egl backend did not start: " ..
                   "GLSANDBOX_EGL_PLATFORM='gpu' is not one of auto, surfaceless, device\n", out)
    end)
  end
end)

-- Every example, lab step and bench twin scene, and a scene with stencil
-- but no depth, rendered in one process per backend (tests/data/render_each.lua).
local function scenes()
  local list = {}
  local p = assert(io.popen("ls examples/reflection/*.lua examples/variants/*.lua bench/scenes/*.lua"))
  for path in p:lines() do
    if not path:match("/grading%.lua$") then list[#list + 1] = path end
  end
  p:close()
  return list
end

local STENCIL_ONLY = [[
glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL)
camera{eye = {0, 2.5, 5}, target = {0, 0, 0}}
function display()
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  glEnable(GL_STENCIL_TEST)
  glStencilFunc(GL_ALWAYS, 1, 255)
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
  glEnable(GL_LIGHTING)
  glEnable(GL_LIGHT0)
  glEnable(GL_COLOR_MATERIAL)
  glColor3f(0.2, 0.5, 0.9)
  glutSolidSphere(1, 24, 16)
  glStencilFunc(GL_NOTEQUAL, 1, 255)
  glColor3f(0.9, 0.3, 0.1)
  glutSolidTeapot(1.2)
end
]]

local function render_each(name, list)
  local dir = temp.dir()
  local words = {"exec", "--backend", name, "tests/data/render_each.lua", dir, "128"}
  for _, s in ipairs(list) do words[#words + 1] = s end
  local status, out = glsandbox(words)
  assert.equal(0, status, out)
  return dir, out
end

local function diff(a, b, opts)
  local fa, fb = gs.load_png(a), gs.load_png(b)
  assert(fa and fb, "missing " .. (fa and b or a))
  return gs.compare(fa, fb, opts)
end

describe("an install", function()
  it("under any prefix runs every backend built in, the others from libexec", function()
    if plain_build_only() then return end
    local prefix = temp.dir()
    local status, out = run("make -s install PREFIX=" .. quote(prefix))
    assert.equal(0, status, out)
    for _, name in ipairs(BUILT) do
      status, out = run(("env -u GLSANDBOX_BACKEND -u GLSANDBOX_SCRIPTS %s/bin/glsandbox --version --backend %s")
        :format(quote(prefix), name))
      assert.equal(0, status, out)
      assert.truthy(out:find("\nbackend in use: " .. name, 1, true), out)
    end
  end)
end)

if BOTH then
  describe("OSMesa and EGL", function()
    local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}

    it("render every example, lab step and twin scene with 0 differing pixels in colour, depth and stencil", function()
      local list = scenes()
      assert.is_true(#list >= 15, "expected the lab, its steps, the variants and the bench scenes")
      local d1, o1 = render_each("osmesa", list)
      local d2, o2 = render_each("egl", list)
      assert.equal(o1, o2)  -- the same depth and stencil bits, the same errors
      local differing = {}
      for n, path in ipairs(list) do
        local bits = o1:match("\n?" .. n .. " (%d+ %d+)\n")
        assert(bits, path .. " did not render: " .. o1)
        local depth, stencil = bits:match("(%d+) (%d+)")
        local buffers = {"color"}
        if depth ~= "0" then buffers[#buffers + 1] = "depth" end
        if stencil ~= "0" then buffers[#buffers + 1] = "stencil" end
        for _, buf in ipairs(buffers) do
          local file = ("/%d.%s.png"):format(n, buf)
          local r = diff(d1 .. file, d2 .. file, EXACT)
          if r.mismatched > 0 then differing[#differing + 1] = ("%s %s: %d"):format(path, buf, r.mismatched) end
        end
      end
      assert(#differing == 0, "pixels differ:\n" .. table.concat(differing, "\n"))
    end)

    it("stencil without depth: EGL's FBO has exact stencil, colour within 1 level of OSMesa", function()
      -- No EGL config has stencil without depth, so EGL renders it into an
      -- FBO, which Mesa stores bottom row first (OSMesa's RGBA buffer is
      -- top row first): the rasteriser walks the triangles the other way
      -- and interpolated colours may round one level apart.
      local scene = temp.file("stencil_only.lua", STENCIL_ONLY)
      local d1, o1 = render_each("osmesa", {scene})
      local d2, o2 = render_each("egl", {scene})
      assert.equal("1 0 8\n", o1)
      assert.equal("1 0 8\n", o2)
      assert.equal(0, diff(d1 .. "/1.stencil.png", d2 .. "/1.stencil.png", EXACT).mismatched)
      local colour = diff(d1 .. "/1.color.png", d2 .. "/1.color.png", EXACT)
      assert.is_true(colour.max_diff <= 1, "colour differs by up to " .. colour.max_diff .. " levels")
      local within = diff(d1 .. "/1.color.png", d2 .. "/1.color.png", {threshold = 1, slack = 0, allowed = 0})
      assert.equal(0, within.mismatched)
    end)

    it("grade the variants to the same scores and notes in forked workers", function()
      local csv = {}
      for _, name in ipairs({"osmesa", "egl"}) do
        local out = temp.dir()
        local words = {"grade", "--backend", name, "--reference", SOLUTION, "--out", out, "--quiet", "--size", "96x96"}
        local p = assert(io.popen("ls examples/variants/*.lua"))
        for path in p:lines() do words[#words + 1] = path end
        p:close()
        local status, text = glsandbox(words)
        assert.is_true(status == 0 or status == 1, text)
        csv[name] = assert(io.open(out .. "/summary.csv")):read("a")
      end
      assert.truthy(#csv.osmesa > 100, csv.osmesa)
      assert.equal(csv.osmesa, csv.egl)
    end)
  end)
end

describe("building without OSMesa", function()
  -- A pkg-config that knows no osmesa, as on a distribution after Mesa
  -- 25.1; the tree is copied and built in a temporary folder, never in
  -- build/. -O0 keeps the build short: the build, not the optimiser, is
  -- what this shows.
  local function hidden_pkg_config(dir, hide)
    local path = dir .. "/pkg-config"
    local f = assert(io.open(path, "w"))
    f:write("#!/bin/sh\nfor a in \"$@\"; do case \"$a\" in ", table.concat(hide, "|"),
            ") exit 1;; esac; done\nexec pkg-config \"$@\"\n")
    f:close()
    assert(os.execute("chmod +x " .. quote(path)))
    return path
  end

  local function copy_tree(dir)
    local status, out = run(("mkdir -p %s/src && cp -R Makefile config.mk .ci core bindings scripts tools %s/src/")
      :format(quote(dir), quote(dir)))
    assert.equal(0, status, out)
    return dir .. "/src"
  end

  it("with pkg-config finding no osmesa, builds an EGL-only glsandbox that renders what this one renders", function()
    if plain_build_only() then return end
    local dir = temp.dir()
    local src = copy_tree(dir)
    local pc = hidden_pkg_config(dir, {"osmesa"})
    local status, out = run(("make -s -C %s -j2 build/glsandbox build/glsandbox-egl PKG_CONFIG=%s CFLAGS='-O0 -g0'")
      :format(quote(src), quote(pc)))
    assert.equal(0, status, out)
    local exe = src .. "/build/glsandbox"
    local _, built = run("cd " .. quote(src .. "/build") .. " && ls -d glsandbox*")
    assert.equal("glsandbox\nglsandbox-egl\n", built)
    local _, libs = run("ldd " .. quote(src .. "/build/glsandbox-egl"))
    assert.falsy(libs:find("libOSMesa", 1, true), libs)
    assert.truthy(libs:find("libEGL", 1, true), libs)
    local _, version = run("env -u GLSANDBOX_BACKEND " .. quote(exe) .. " --version")
    local want = "^glsandbox\nbackends built in: egl\nbackend in use: egl %(surfaceless platform, software%): "
    assert.truthy(version:find(want), version)
    local theirs, ours = temp.path("egl_only.png"), temp.path("ours.png")
    status, out = run(("env -u GLSANDBOX_BACKEND %s render %s -o %s --size 128")
      :format(quote(exe), SOLUTION, quote(theirs)))
    assert.equal(0, status, out)
    status, out = glsandbox({"render", SOLUTION, "-o", ours, "--size", "128"})
    assert.equal(0, status, out)
    assert.equal(0, diff(theirs, ours, {threshold = 0, slack = 0, allowed = 0}).mismatched)
  end)

  it("with pkg-config finding neither backend, stops at once and says which packages it looked for", function()
    if plain_build_only() then return end
    local dir = temp.dir()
    local src = copy_tree(dir)
    local pc = hidden_pkg_config(dir, {"osmesa", "egl"})
    local status, out = run(("make -s -C %s build/glsandbox PKG_CONFIG=%s"):format(quote(src), quote(pc)))
    assert.equal(2, status)
    assert.truthy(out:find("no headless backend: pkg-config finds neither osmesa nor egl opengl.  Stop.", 1, true), out)
  end)
end)
