-- GLUT's shapes against freeglut itself: every solid and wire shape, lit
-- and unlit, rendered by glsandbox headless and by libglut (Debian's
-- freeglut 3.4) from the C program tests/freeglut/shapes.c, with the same
-- GL state. The C program draws through OSMesa, as glsandbox does, and in a
-- freeglut window under a private Xvfb (GLX); both must match glsandbox's
-- pixels exactly: threshold 0, no slack, no pixel allowed to differ. A few
-- shapes are also shown in glsandbox's live window (glsandbox run, GLX)
-- and screenshot against the reference's window.
-- Both sides render on this machine in the same run, so llvmpipe's
-- CPU-dependent colour can't come between them.

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local xvfb = require "helpers.xvfb"

local ROOT = scene.ROOT
local REF_GLX = ROOT .. "/build/tests/freeglut-shapes-glx"
local REF_OSMESA = ROOT .. "/build/tests/freeglut-shapes-osmesa"
local SIZE = 256
local EXACT = {threshold = 0, slack = 0, allowed = 0}
local BACKGROUND = {32, 32, 32}   -- glClearColor(0.125, ...) in both scenes

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
local function sh(cmd) return os.execute(cmd) == true end
local function read(path) return scene.read(path) or "" end
local function write(path, text)
  local f = assert(io.open(path, "wb"))
  f:write(text)
  f:close()
end

-- name, call, C arguments. The sizes are not 1 where the shape takes one,
-- so freeglut's float scaling is exercised, and the counts are uneven.
local SHAPES = {
  {"cube", "Cube", {1.3}},
  {"sphere", "Sphere", {1.2, 24, 16}},
  {"cone", "Cone", {1.0, 2.0, 20, 5}},
  {"cylinder", "Cylinder", {0.8, 1.7, 18, 4}},
  {"torus", "Torus", {0.4, 1.1, 14, 26}},
  {"teapot", "Teapot", {1.1}},
  {"teacup", "Teacup", {1.4}},
  {"teaspoon", "Teaspoon", {1.6}},
  {"tetrahedron", "Tetrahedron", {}},
  {"octahedron", "Octahedron", {}},
  {"dodecahedron", "Dodecahedron", {}},
  {"icosahedron", "Icosahedron", {}},
  {"rhombic_dodecahedron", "RhombicDodecahedron", {}},
  {"sierpinski_sponge", "SierpinskiSponge", {3, 0.25, -0.125, 0.5, 1.7}},
}

-- A number as the shortest text that reads back as the same double.
local function num(x)
  for digits = 1, 17 do
    local text = ("%." .. digits .. "g"):format(x)
    if tonumber(text) == x then return text end
  end
end

-- The Lua form of a call: the sponge's offset is a table, as C's double[3].
local function lua_call(fn, args)
  if fn:match("SierpinskiSponge$") then
    return ("%s(%d, {%s, %s, %s}, %s)"):format(fn, args[1], num(args[2]), num(args[3]), num(args[4]), num(args[5]))
  end
  local parts = {}
  for i, a in ipairs(args) do parts[i] = num(a) end
  return fn .. "(" .. table.concat(parts, ", ") .. ")"
end

-- tests/freeglut/shapes.c set_state, call for call. init() takes both
-- matrix stacks, so the host never loads its camera into them: Mesa keeps
-- a matrix's classification across glLoadIdentity, and a camera loaded
-- before display() would change how it inverts the modelview for the
-- normals, moving a lit pixel or two by one level.
local function scene_text(lit, call)
  return table.concat({
    "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)",
    "function init()",
    "  glMatrixMode(GL_PROJECTION)",
    "  glLoadIdentity()",
    "  glMatrixMode(GL_MODELVIEW)",
    "  glLoadIdentity()",
    "end",
    "function display()",
    "  glViewport(0, 0, " .. SIZE .. ", " .. SIZE .. ")",
    "  glClearColor(0.125, 0.125, 0.125, 1.0)",
    "  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)",
    "  glEnable(GL_DEPTH_TEST)",
    "  glMatrixMode(GL_PROJECTION)",
    "  glLoadIdentity()",
    "  glFrustum(-1, 1, -1, 1, 2, 20)",
    "  glMatrixMode(GL_MODELVIEW)",
    "  glLoadIdentity()",
    "  glTranslatef(0, 0, -6)",
    "  glRotatef(30, 1, 0, 0)",
    "  glRotatef(40, 0, 1, 0)",
    lit and table.concat({
      "  glEnable(GL_LIGHTING)",
      "  glEnable(GL_LIGHT0)",
      "  glLightfv(GL_LIGHT0, GL_POSITION, {1.0, 2.0, 3.0, 0.0})",
      "  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, {0.75, 0.5, 0.25, 1.0})",
      "  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {1.0, 1.0, 1.0, 1.0})",
      "  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40)",
    }, "\n") or table.concat({
      "  glDisable(GL_LIGHTING)",
      "  glColor3f(0.75, 0.5, 0.25)",
    }, "\n"),
    "  " .. call,
    "end",
  }, "\n") .. "\n"
end

local CASES = {}
for _, s in ipairs(SHAPES) do
  for _, kind in ipairs({"Solid", "Wire"}) do
    for _, lit in ipairs({true, false}) do
      local fn = "glut" .. kind .. s[2]
      CASES[#CASES + 1] = {
        name = kind:lower() .. "_" .. s[1] .. (lit and "_lit" or "_unlit"),
        lit = lit, calls = {{fn, s[3]}}, lua = lua_call(fn, s[3]),
      }
    end
  end
end

-- glRect in each form, tilted by the scene's rotations; the "v" forms
-- against C's scalar form of the same type, which GL defines them by.
for _, r in ipairs({
  {"rectf", "glRectf", "glRectf(-1.25, -0.5, 1.5, 1)", {-1.25, -0.5, 1.5, 1}},
  {"rectd", "glRectd", "glRectd(-1.25, -0.5, 1.5, 1)", {-1.25, -0.5, 1.5, 1}},
  {"recti", "glRecti", "glRecti(-1, -2, 2, 1)", {-1, -2, 2, 1}},
  {"rects", "glRects", "glRects(-2, -1, 1, 2)", {-2, -1, 1, 2}},
  {"rectfv", "glRectf", "glRectfv({-1.25, -0.5}, {1.5, 1})", {-1.25, -0.5, 1.5, 1}},
  {"rectdv", "glRectd", "glRectdv({-1.25, -0.5}, {1.5, 1})", {-1.25, -0.5, 1.5, 1}},
  {"rectiv", "glRecti", "glRectiv({-1, -2}, {2, 1})", {-1, -2, 2, 1}},
  {"rectsv", "glRects", "glRectsv({-2, -1}, {1, 2})", {-2, -1, 1, 2}},
}) do
  for _, lit in ipairs({true, false}) do
    CASES[#CASES + 1] = {name = r[1] .. (lit and "_lit" or "_unlit"), lit = lit, calls = {{r[2], r[4]}}, lua = r[3]}
  end
end

-- freeglut computes a teaset piece's normals at the size of its first call
-- in the process and keeps them; a scene is one process. These run in a
-- reference process of their own, so its first call is the scene's.
for _, piece in ipairs({{"Teapot", 0.5, 1.2}, {"Teacup", 0.75, 1.5}, {"Teaspoon", 1.25, 2.5}}) do
  for _, kind in ipairs({"Solid", "Wire"}) do
    local fn, first, second = "glut" .. kind .. piece[1], piece[2], piece[3]
    CASES[#CASES + 1] = {
      name = kind:lower() .. "_" .. piece[1]:lower() .. "_two_sizes", lit = true, own_process = true,
      calls = {{fn, {first}}, {"glTranslatef", {0, -1.25, 0}}, {fn, {second}}},
      lua = ("%s(%g) glTranslatef(0, -1.25, 0) %s(%g)"):format(fn, first, fn, second),
    }
  end
end

local function case_line(c)
  local calls = {}
  for i, call in ipairs(c.calls) do
    local args = {}
    for k, a in ipairs(call[2]) do args[k] = ("%.17g"):format(a) end
    calls[i] = call[1] .. " " .. table.concat(args, " ")
  end
  return ("%s %d %s\n"):format(c.name, c.lit and 1 or 0, table.concat(calls, " ; "))
end

local function shape_pixels(frame)
  return frame:count({where = function(r, g, b)
    return r ~= BACKGROUND[1] or g ~= BACKGROUND[2] or b ~= BACKGROUND[3]
  end})
end

local tmp, display, xvfb_pid

local function start_xvfb()
  display, xvfb_pid = xvfb.start(tmp, "1024x768x24")
end

-- Runs one reference program on a cases file; its PNGs go to tmp/DIR.
local function reference(bin, dir, cases)
  assert(sh("mkdir -p " .. q(tmp .. "/" .. dir)))
  local ok = sh(("DISPLAY=:%s %s --size %d --out %s <%s 2>%s"):format(display, q(bin), SIZE,
    q(tmp .. "/" .. dir), q(cases), q(tmp .. "/" .. dir .. ".err")))
  assert(ok, bin .. " failed: " .. read(tmp .. "/" .. dir .. ".err"))
end

-- Every case through both programs: the shared cases in one process each,
-- each own_process case in a process of its own.
local function references()
  local shared = {}
  for i, c in ipairs(CASES) do
    if c.own_process then
      write(tmp .. "/case" .. i .. ".txt", case_line(c))
    else
      shared[#shared + 1] = case_line(c)
    end
  end
  write(tmp .. "/cases.txt", table.concat(shared))
  for _, ref in ipairs({{REF_OSMESA, "osmesa"}, {REF_GLX, "glx"}}) do
    reference(ref[1], ref[2], tmp .. "/cases.txt")
    for i, c in ipairs(CASES) do
      if c.own_process then reference(ref[1], ref[2], tmp .. "/case" .. i .. ".txt") end
    end
  end
end

local function load(dir, c)
  local frame, err = gs.load_png(tmp .. "/" .. dir .. "/" .. c.name .. ".png")
  assert(frame, err)
  return frame
end

local function differ(a, b)
  local r = gs.compare(a, b, EXACT)
  return r.mismatched, r
end

-- The live window too (glsandbox run, freeglut on GLX): a screenshot of
-- the script's window against the reference program's window.
local function poll(fn, timeout)
  local deadline = gs.clock() + (timeout or 15)
  while true do
    local r = fn()
    if r or gs.clock() > deadline then return r end
    sh("sleep 0.05")
  end
end

local function window_shot(c)
  local dir = tmp .. "/window_" .. c.name
  assert(sh("mkdir -p " .. q(dir)))
  local path = dir .. "/" .. c.name .. ".lua"
  write(path, (scene_text(c.lit, c.lua):gsub("\n", "\nglutInitWindowSize(" .. SIZE .. ", " .. SIZE .. ")\n", 1)))
  assert(sh(("DISPLAY=:%s %s run %s >%s 2>&1 & echo $! >%s"):format(display, q(ROOT .. "/build/glsandbox"), q(path),
    q(dir .. "/out.txt"), q(dir .. "/pid"))))
  local pid = read(dir .. "/pid"):match("%d+")
  local shot = poll(function()
    local p = io.popen(("DISPLAY=:%s xdotool search --name %s 2>/dev/null"):format(display,
      q("^glsandbox: " .. c.name .. "[.]lua")))
    local id = p:read("l")
    p:close()
    if not id then return nil end
    local file = dir .. "/shot.png"
    os.remove(file)
    if not sh(("DISPLAY=:%s import -window %s png:%s 2>/dev/null"):format(display, id, q(file))) then return nil end
    -- Until the first frame is up the window is black.
    local frame = gs.load_png(file)
    if not frame then return nil end
    local r, g, b = frame:pixel(0, 0)
    return r == BACKGROUND[1] and g == BACKGROUND[2] and b == BACKGROUND[3] and shape_pixels(frame) > 150 and frame
  end)
  sh("kill " .. pid .. " 2>/dev/null")
  assert(shot, "no window showed the shape; its output: " .. read(dir .. "/out.txt"))
  return shot
end

describe("GLUT shapes are freeglut's to the bit", function()
  setup(function()
    for _, bin in ipairs({REF_GLX, REF_OSMESA}) do
      assert(io.open(bin), bin .. " is missing: `make freeglut-ref` builds it (make test does)"):close()
    end
    tmp = os.tmpname()
    os.remove(tmp)
    assert(sh("mkdir -p " .. q(tmp)))
    start_xvfb()
    references()
  end)

  teardown(function()
    if xvfb_pid then sh("kill " .. xvfb_pid .. " 2>/dev/null") end
    if tmp then sh("rm -rf " .. q(tmp)) end
  end)

  for _, c in ipairs(CASES) do
    it(c.lua .. (c.lit and " lit" or " unlit") .. " matches libglut through OSMesa and GLX in every pixel", function()
      local mine, err = gs.render(c.name .. ".lua", {source = scene_text(c.lit, c.lua), size = SIZE})
      assert(mine, err and err.message)
      -- A shape that drew nothing would match trivially.
      assert.is_true(shape_pixels(mine) > 150, c.name .. " drew " .. shape_pixels(mine) .. " pixels")
      local osmesa_px = differ(mine, load("osmesa", c))
      local glx_px = differ(mine, load("glx", c))
      assert.are.same({osmesa = 0, glx = 0}, {osmesa = osmesa_px, glx = glx_px})
    end)
  end

  for _, name in ipairs({"solid_teapot_lit", "solid_sphere_lit", "wire_torus_lit"}) do
    it(name .. ": glsandbox run's window matches freeglut's window in every pixel", function()
      local c
      for _, k in ipairs(CASES) do if k.name == name then c = k end end
      local shot = window_shot(c)
      assert.are.equal(0, (differ(shot, load("glx", c))))
    end)
  end
end)

local function scene_error(body)
  local frame, err = gs.render("shapes.lua", {source = "function display()\n" .. body .. "\nend\n", size = 32})
  assert.is_nil(frame)
  return err.message
end

describe("GLUT shape arguments", function()
  it("refuses counts below a shape's minimum, naming the argument, the range and the line", function()
    assert.are.equal("shapes.lua:2: bad argument #2 to 'glutSolidSphere' (2 is out of range [3, 1024])",
      scene_error("glutSolidSphere(1, 2, 8)"))
    assert.are.equal("shapes.lua:2: bad argument #4 to 'glutWireCylinder' (0 is out of range [1, 1024])",
      scene_error("glutWireCylinder(1, 2, 8, 0)"))
  end)

  it("bounds the Sierpinski sponge's levels, whose work grows fourfold per level", function()
    assert.are.equal("shapes.lua:2: bad argument #1 to 'glutSolidSierpinskiSponge' (9 is out of range [0, 8])",
      scene_error("glutSolidSierpinskiSponge(9, {0, 0, 0}, 1)"))
  end)

  it("takes the sponge's offset as a table of three numbers, as C's double offset[3]", function()
    assert.are.equal("shapes.lua:2: bad argument #2 to 'glutWireSierpinskiSponge' (table of 3 numbers expected, got 2)",
      scene_error("glutWireSierpinskiSponge(2, {0, 0}, 1)"))
  end)

  it("refuses a size that overflows the float freeglut computes in", function()
    assert.are.equal("shapes.lua:2: bad argument #1 to 'glutSolidTeacup' "
      .. "(1e+39 overflows the float GLUT computes its shapes in)", scene_error("glutSolidTeacup(1e39)"))
  end)

  it("refuses arguments to a polyhedron, which takes none", function()
    assert.are.equal("shapes.lua:2: glutSolidDodecahedron takes 0 arguments, got 1",
      scene_error("glutSolidDodecahedron(1)"))
  end)

  it("refuses a shape between glBegin and glEnd", function()
    assert.matches("^shapes.lua:2: glBegin without glEnd: this glBegin%(GL_LINES%) is still open at line 2, where "
      .. "glutWireTeaspoon found it", scene_error("glBegin(GL_LINES) glutWireTeaspoon(1) glEnd()"))
  end)

  it("refuses a glRect*v corner that is not a table of two numbers of the form's type", function()
    assert.are.equal("shapes.lua:2: bad argument #2 to 'glRectfv' (table of 2 numbers {x, y} expected, got 3)",
      scene_error("glRectfv({0, 0}, {1, 1, 1})"))
    assert.are.equal("shapes.lua:2: bad argument #1 to 'glRectiv' (element 2 (0.5) is not an integer)",
      scene_error("glRectiv({0, 0.5}, {1, 1})"))
    assert.are.equal("shapes.lua:2: bad argument #2 to 'glRectsv' (element 1 (40000) is out of range [-32768, 32767])",
      scene_error("glRectsv({0, 0}, {40000, 1})"))
  end)
end)

describe("GLUT shapes in display lists", function()
  it("a shape compiled into a list and called draws the pixels the shape draws directly", function()
    local function render(body)
      local text = scene_text(true, body):gsub("^", "")
      local frame, err = gs.render("list.lua", {source = text, size = 128})
      assert(frame, err and err.message)
      return frame
    end
    for _, call in ipairs({"glutSolidTeapot(1.1)", "glutSolidSierpinskiSponge(4, {0, 0, 0}, 1.5)",
                           "glutWireTorus(0.4, 1.1, 14, 26)"}) do
      local direct = render(call)
      local listed = render("local l = glGenLists(1) glNewList(l, GL_COMPILE) " .. call .. " glEndList() glCallList(l)")
      assert.is_true(shape_pixels(direct) > 100)
      assert.are.equal(0, (differ(direct, listed)))
    end
  end)
end)

-- Why the scenes above take both matrix stacks in init(): with the same
-- final matrices and the same vertices, Mesa 22.3's lighting depends on
-- what a matrix held before its last glLoadIdentity (it keeps the matrix's
-- classification, which picks the routine that inverts the modelview for
-- the normals). So a camera the host loaded before display() moved a lit
-- pixel or two of a C program's frame, shape or no shape. This scene has
-- no GLUT shape: a lit bumpy strip of plain glBegin/glEnd.
describe("Mesa's lighting and a matrix's history", function()
  local function bumpy(history)
    return table.concat({
      "glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH)",
      "function init()",
      "  glMatrixMode(GL_PROJECTION) glLoadIdentity()",
      "  glMatrixMode(GL_MODELVIEW) glLoadIdentity() " .. history,
      "end",
      "function display()",
      "  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)",
      "  glEnable(GL_DEPTH_TEST)",
      "  glMatrixMode(GL_PROJECTION) glLoadIdentity() glFrustum(-1, 1, -1, 1, 2, 20)",
      "  glMatrixMode(GL_MODELVIEW) glLoadIdentity()",
      "  glTranslatef(0, 0, -6) glRotatef(30, 1, 0, 0) glRotatef(40, 0, 1, 0)",
      "  glEnable(GL_LIGHTING) glEnable(GL_LIGHT0)",
      "  glLightfv(GL_LIGHT0, GL_POSITION, {1.0, 2.0, 3.0, 0.0})",
      "  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, {1.0, 1.0, 1.0, 1.0})",
      "  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40)",
      "  local n = 64",
      "  for i = 0, n - 1 do",
      "    glBegin(GL_TRIANGLE_STRIP)",
      "    for j = 0, n do",
      "      for _, k in ipairs({i, i + 1}) do",
      "        local x, y = -2 + 4 * j / n, -2 + 4 * k / n",
      "        local nx, ny = math.sin(7.3 * x + 3.1 * y), math.cos(5.7 * y - 2.3 * x)",
      "        glNormal3f(nx, ny, 1.0) glVertex3f(x, y, 0.3 * nx * ny)",
      "      end",
      "    end",
      "    glEnd()",
      "  end",
      "end",
    }, "\n") .. "\n"
  end

  it("a gluLookAt or glScalef undone by glLoadIdentity still moves lit pixels by a level", function()
    local function render(history)
      local frame, err = gs.render("bumpy.lua", {source = bumpy(history), size = SIZE})
      assert(frame, err and err.message)
      return frame
    end
    local plain = render("")
    local moved, worst = 0, 0
    for _, history in ipairs({"gluLookAt(0, 2.5, 5, 0, 0, 0, 0, 1, 0)", "glScalef(2, 2, 2)"}) do
      local n, r = differ(plain, render(history))
      moved, worst = moved + n, math.max(worst, r.max_diff)
    end
    assert.is_true(moved > 0, "no pixel moved: this Mesa no longer keeps a matrix's history")
    assert.are.equal(1, worst)
  end)
end)

describe("GLUT shapes and the current vertex state", function()
  it("leave the current normal and texture coordinate as they were, as freeglut's array draws do", function()
    local R = scene.state([[
      glNormal3f(0.25, 0.5, 0.75)
      glTexCoord2f(0.125, 0.375)
      glutSolidSphere(1, 8, 8)
      emit("after_sphere", glGetFloatv(GL_CURRENT_NORMAL))
      glutSolidTeapot(1)
      emit("after_teapot", glGetFloatv(GL_CURRENT_NORMAL))
      emit("teapot_texcoord", glGetFloatv(GL_CURRENT_TEXTURE_COORDS))
      glutWireSierpinskiSponge(2, {0, 0, 0}, 1)
      local list = glGenLists(1)
      glNewList(list, GL_COMPILE) glutSolidTorus(0.3, 1, 8, 8) glEndList()
      glCallList(list)
      emit("after_list", glGetFloatv(GL_CURRENT_NORMAL))
    ]])
    assert.are.same({0.25, 0.5, 0.75}, R.after_sphere)
    assert.are.same({0.25, 0.5, 0.75}, R.after_teapot)
    assert.are.same({0.125, 0.375, 0, 1}, R.teapot_texcoord)
    assert.are.same({0.25, 0.5, 0.75}, R.after_list)
  end)

  it("a shape compiled with GL_COMPILE_AND_EXECUTE draws once as it compiles and again when called", function()
    local function render(body)
      local frame, err = gs.render("list.lua", {source = scene_text(true, body), size = 128})
      assert(frame, err and err.message)
      return frame
    end
    local direct = render("glutSolidSphere(1.2, 24, 16)")
    local compiled = render("local l = glGenLists(1) glNewList(l, GL_COMPILE_AND_EXECUTE) "
      .. "glutSolidSphere(1.2, 24, 16) glEndList()")
    local called = render("local l = glGenLists(1) glNewList(l, GL_COMPILE_AND_EXECUTE) "
      .. "glutSolidSphere(1.2, 24, 16) glEndList() glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT) glCallList(l)")
    assert.are.equal(0, (differ(direct, compiled)))
    assert.are.equal(0, (differ(direct, called)))
  end)
end)
