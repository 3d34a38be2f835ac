-- render --frames N --every K: numbered PNG sequences and animated GIFs
-- (giflib), and the messages for names that can't be a sequence.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local lfs = require "lfs"
local temp = require "helpers.temp"
local scene = require "helpers.scene"

local EXE = scene.ROOT .. "/build/glsandbox"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- Runs a shell command; returns its exit code and standard output.
local function sh(cmd)
  local outf = temp.path("stdout")
  local _, _, code = os.execute(cmd .. " >" .. q(outf) .. " 2>&1")
  return code, scene.read(outf)
end

local function render(args)
  local parts = {q(EXE), "render"}
  for _, a in ipairs(args) do parts[#parts + 1] = q(a) end
  return sh(table.concat(parts, " "))
end

-- An orange square moving right by one unit a second.
local SLIDE = [[
glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
function display()
  glMatrixMode(GL_PROJECTION) glLoadIdentity() glMatrixMode(GL_MODELVIEW) glLoadIdentity()
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
  local x = -1 + glutGet(GLUT_ELAPSED_TIME) / 1000
  glColor3f(1, 0.5, 0)
  glBegin(GL_QUADS) glVertex2f(x, -0.2) glVertex2f(x + 0.2, -0.2) glVertex2f(x + 0.2, 0.2) glVertex2f(x, 0.2) glEnd()
end
]]

local SAME = {threshold = 3, slack = 1}

describe("render --every", function()
  local script = temp.file("slide.lua", SLIDE)

  it("writes frames 0, K, 2K... of N as consecutive numbers in the %03d name", function()
    local dir = temp.dir()
    local code, out = render({script, "--frames", "60", "--every", "10", "--size", "64", "-o", dir .. "/f%03d.png"})
    assert.equal(0, code, out)
    local names = {}
    for entry in lfs.dir(dir) do
      if entry ~= "." and entry ~= ".." then names[#names + 1] = entry end
    end
    table.sort(names)
    assert.same({"f000.png", "f001.png", "f002.png", "f003.png", "f004.png", "f005.png"}, names)
    for k = 0, 5 do
      -- Frame 10k is at 10k/60 s: the last frame of a render of 10k + 1 frames.
      local want = assert(gs.render(script, {size = 64, frames = 10 * k + 1}))
      local got = assert(gs.load_png(("%s/f%03d.png"):format(dir, k)))
      assert.equal(0, gs.compare(got, want, SAME).mismatched, "frame " .. k)
    end
    local first, last = gs.load_png(dir .. "/f000.png"), gs.load_png(dir .. "/f005.png")
    assert.is_true(gs.compare(first, last, SAME).mismatched > 0, "the square moved")
  end)

  it("writes each frame of a sequence as --buffer asks", function()
    local dir = temp.dir()
    assert.equal(0, (render({script, "--frames", "3", "--size", "32", "--buffer", "all", "-o", dir .. "/s%d.png"})))
    for k = 0, 2 do
      assert.equal(3 * 32 + 8, (assert(gs.load_png(("%s/s%d.png"):format(dir, k)))).width)
    end
  end)

  it("writes an animated GIF of the same frames, K/60 s each, looping", function()
    local dir = temp.dir()
    local gif = dir .. "/anim.gif"
    assert.equal(0, (render({script, "--frames", "60", "--every", "10", "--size", "64", "-o", gif})))
    local code, out = sh("identify -format '%T %s\\n' " .. q(gif))
    assert.equal(0, code, out)
    -- 10/60 s is 16.7 hundredths: 17.
    assert.equal("17 0\n17 1\n17 2\n17 3\n17 4\n17 5\n", out)
    local code2, verbose = sh("identify -verbose " .. q(gif .. "[0]"))
    assert.equal(0, code2, verbose)
    assert.equal("0", verbose:match("Iterations: (%d+)"), "0 iterations: forever")
    -- Flat colours keep their exact values (no 5-bit quantisation).
    local png = dir .. "/three.png"
    assert.equal(0, (sh("convert " .. q(gif .. "[3]") .. " " .. q(png))))
    local want = assert(gs.render(script, {size = 64, frames = 31}))
    assert.equal(0, gs.compare(assert(gs.load_png(png)), want, SAME).mismatched)
  end)

  it("refuses a name with two frame numbers", function()
    local code, out = render({script, "--frames", "2", "-o", temp.path("f%d_%d.png")})
    assert.equal(2, code)
    assert.matches("^glsandbox render: %-o '.-f%%d_%%d%.png' has 2 frame numbers; a sequence's name takes exactly one, " ..
                   "such as frame%%03d%.png\n$", out)
  end)

  it("refuses a directive that is not a frame number", function()
    local code, out = render({script, "--every", "2", "-o", temp.path("f%s.png")})
    assert.equal(2, code)
    assert.matches("'%%s' is not a frame number; write %%d or %%03d %(and %%%% for a literal %%%)\n$", out)
  end)

  it("refuses --every without a sequence's name", function()
    local code, out = render({script, "--every", "2", "-o", temp.path("f.png")})
    assert.equal(2, code)
    assert.equal("glsandbox render: --every 2 writes a sequence: give -o a name with a frame number, such as " ..
                 "'frame%03d.png', or an animated GIF such as anim.gif\n", out)
  end)

  it("refuses a GIF of another buffer than colour", function()
    local code, out = render({script, "--buffer", "depth", "-o", temp.path("a.gif")})
    assert.equal(2, code)
    assert.equal("glsandbox render: an animated GIF holds the colour buffer; drop --buffer depth or write a PNG " ..
                 "sequence such as -o 'frame%03d.png'\n", out)
  end)

  it("keeps a % that is no directive in a single PNG's name", function()
    local dir = temp.dir()
    assert.equal(0, (render({script, "--size", "8", "-o", dir .. "/100%.png"})))
    assert.is_truthy(lfs.attributes(dir .. "/100%.png"))
  end)
end)
