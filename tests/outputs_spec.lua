-- Output paths, as render -o, --trace, watch -o and the grader write them:
-- a regular file is replaced atomically, a symbolic link's target is
-- written and the link stays, a FIFO is written through and stays a FIFO,
-- "-" is standard output; a failed write (a closed pipe, a file-size limit,
-- a full disk) is reported with the system's reason and a non-zero exit.
-- No test names a device as a path: a FIFO made here is the device-like case.
-- Each FIFO's reader runs under `timeout`, so a writer that never opens the
-- FIFO (the old rename over it) fails the test instead of hanging it.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local gs = require "glsandbox"
local json = require "dkjson"
local lfs = require "lfs"
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local EXE = scene.ROOT .. "/build/glsandbox"
local SOLUTION = scene.ROOT .. "/examples/reflection/solution.lua"
local CORPUS = scene.ROOT .. "/tests/corpus"
local PNG_SIGNATURE = "\137PNG\r\n\26\n"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

-- Runs a shell command line; returns its exit code, stdout and stderr.
local function sh(cmd)
  local out, err = temp.path("stdout"), temp.path("stderr")
  local _, _, code = os.execute("( " .. cmd .. " ) >" .. q(out) .. " 2>" .. q(err))
  return code, scene.read(out) or "", scene.read(err) or ""
end

local function render(args)
  local parts = {"LP_NUM_THREADS=0", q(EXE), "render"}
  for _, a in ipairs(args) do parts[#parts + 1] = q(a) end
  return table.concat(parts, " ")
end

local function write(path, text)
  local f = assert(io.open(path, "wb"))
  assert(f:write(text))
  assert(f:close())
end

local function lines(text)
  local list = {}
  for line in text:gmatch("[^\n]+") do list[#list + 1] = line end
  return list
end

local function mode(path) return lfs.symlinkattributes(path, "mode") end

local function entries(dir)
  local list = {}
  for e in lfs.dir(dir) do
    if e ~= "." and e ~= ".." then list[#list + 1] = e end
  end
  table.sort(list)
  return list
end

local function assert_png(bytes, w, h)
  assert.are.equal(PNG_SIGNATURE, bytes:sub(1, 8))
  assert.are.equal("IEND\174\66\96\130", bytes:sub(-8))
  local copy = temp.file("copy.png", bytes)
  local frame = assert(gs.load_png(copy))
  assert.are.same({w, h}, {frame.width, frame.height})
end

-- A 256x256 image of random pixels: its PNG (about 200 KiB) is larger than
-- a pipe's 64 KiB buffer, so a writer to a FIFO nobody reads blocks in the
-- middle of the PNG.
local NOISE = [[
glutInitWindowSize(256, 256)
function display()
  glClear(GL_COLOR_BUFFER_BIT)
  glMatrixMode(GL_PROJECTION)
  glLoadIdentity()
  gluOrtho2D(0, 256, 0, 256)
  glMatrixMode(GL_MODELVIEW)
  glLoadIdentity()
  math.randomseed(7)
  glBegin(GL_POINTS)
  for y = 0, 255 do
    for x = 0, 255 do
      glColor3f(math.random(), math.random(), math.random())
      glVertex2f(x + 0.5, y + 0.5)
    end
  end
  glEnd()
end
]]

describe("render -o and --trace write through to what the path names", function()
  it("a symbolic link to a regular file gets its target written, and stays a link", function()
    local dir = temp.dir()
    write(dir .. "/real.png", "old")
    assert(lfs.link("real.png", dir .. "/link.png", true))
    local code, out, err = sh(render{SOLUTION, "-o", dir .. "/link.png", "--size", "32x24"})
    assert.are.same({0, "", ""}, {code, out, err})
    assert.are.equal("link", mode(dir .. "/link.png"))
    assert.are.equal("real.png", lfs.symlinkattributes(dir .. "/link.png", "target"))
    assert_png(scene.read(dir .. "/real.png"), 32, 24)
    assert.are.same({"link.png", "real.png"}, entries(dir))
  end)

  it("a link whose target doesn't exist yet gets its target created, and stays a link", function()
    local dir = temp.dir()
    assert(lfs.mkdir(dir .. "/frames"))
    assert(lfs.link("frames/latest.png", dir .. "/view.png", true))
    local code, _, err = sh(render{SOLUTION, "-o", dir .. "/view.png", "--size", "16"})
    assert.are.same({0, ""}, {code, err})
    assert.are.equal("link", mode(dir .. "/view.png"))
    assert_png(scene.read(dir .. "/frames/latest.png"), 16, 16)
  end)

  it("a FIFO receives the PNG's bytes from its reader's side, and stays a FIFO", function()
    local dir = temp.dir()
    local fifo, got = dir .. "/live.png", dir .. "/got.png"
    assert.are.equal(0, (sh("mkfifo " .. q(fifo))))
    local code, _, err = sh("timeout 30 cat " .. q(fifo) .. " > " .. q(got) .. " & reader=$!; " ..
      render{SOLUTION, "-o", fifo, "--size", "40x30"} .. "; status=$?; wait $reader; exit $status")
    assert.are.same({0, ""}, {code, err})
    assert.are.equal("named pipe", mode(fifo))
    assert_png(scene.read(got), 40, 30)
  end)

  it("a regular file is replaced whole, keeps its permissions, and no temporary file is left beside it", function()
    local dir = temp.dir()
    local png = dir .. "/out.png"
    write(png, "old")
    assert.are.equal(0, (sh("chmod 640 " .. q(png))))
    local code, _, err = sh(render{SOLUTION, "-o", png, "--size", "8"})
    assert.are.same({0, ""}, {code, err})
    assert.are.equal("file", mode(png))
    assert.are.equal("rw-r-----", lfs.attributes(png, "permissions"))
    assert_png(scene.read(png), 8, 8)
    assert.are.same({"out.png"}, entries(dir))
  end)

  it("-o - writes the PNG to standard output, and the script's print() goes to standard error", function()
    local script = temp.file("talks.lua",
      "print('hello from the script')\nfunction display() glClear(GL_COLOR_BUFFER_BIT) end\n")
    local code, out, err = sh(render{script, "-o", "-", "--size", "20x10"})
    assert.are.same({0, "hello from the script\n"}, {code, err})
    assert_png(out, 20, 10)
  end)

  it("--trace - writes the JSON trace to standard output, and nothing else", function()
    local dir = temp.dir()
    local code, out, err = sh(render{SOLUTION, "-o", dir .. "/out.png", "--size", "16", "--trace", "-"})
    assert.are.same({0, ""}, {code, err})
    local trace = json.decode(out)
    assert.are.equal("table", type(trace))
    assert.is_true(#trace.draws > 0)
  end)

  it("-o - with --trace - is bad usage: both would go to standard output", function()
    local code, out, err = sh(render{SOLUTION, "-o", "-", "--trace", "-"})
    assert.are.same({2, "", "glsandbox render: -o - and --trace - would both write to standard output; send one " ..
      "of them to a file\n"}, {code, out, err})
  end)

  it("a folder as the output is an error that names it", function()
    local dir = temp.dir()
    local code, _, err = sh(render{SOLUTION, "-o", dir, "--size", "8"})
    assert.are.same({2, "glsandbox render: cannot write " .. dir .. ": Is a directory\n"}, {code, err})
  end)

  it("a loop of links is an error that names it, and no file is made", function()
    local dir = temp.dir()
    assert(lfs.link("b.png", dir .. "/a.png", true))
    assert(lfs.link("a.png", dir .. "/b.png", true))
    local code, _, err = sh(render{SOLUTION, "-o", dir .. "/a.png", "--size", "8"})
    assert.are.same({2, "glsandbox render: cannot write " .. dir .. "/a.png: Too many levels of symbolic links\n"},
      {code, err})
    assert.are.same({"a.png", "b.png"}, entries(dir))
  end)

  it("frame:save follows a link too", function()
    local dir = temp.dir()
    assert(lfs.link("target.png", dir .. "/saved.png", true))
    local frame = assert(gs.render(SOLUTION, {size = 12}))
    assert.is_true(frame:save(dir .. "/saved.png"))
    assert.are.equal("link", mode(dir .. "/saved.png"))
    assert_png(scene.read(dir .. "/target.png"), 12, 12)
  end)
end)

describe("watch -o", function()
  it("writes its frame through a FIFO to the FIFO's reader", function()
    local dir = temp.dir()
    local fifo, got = dir .. "/live.png", dir .. "/got.png"
    local script = temp.file("lab.lua", "function display() glClear(GL_COLOR_BUFFER_BIT) end\n")
    assert.are.equal(0, (sh("mkfifo " .. q(fifo))))
    local code, _, err = sh("timeout 30 cat " .. q(fifo) .. " > " .. q(got) .. " & reader=$!; " ..
      "LP_NUM_THREADS=0 " .. q(EXE) .. " watch " .. q(script) .. " -o " .. q(fifo) .. " --size 24x12 --max-reloads 0; " ..
      "status=$?; wait $reader; " ..
      "exit $status")
    assert.are.same({0, ""}, {code, err})
    assert.are.equal("named pipe", mode(fifo))
    assert_png(scene.read(got), 24, 12)
  end)

  it("refuses -o -: it writes anew on every save", function()
    local code, _, err = sh(q(EXE) .. " watch " .. q(SOLUTION) .. " -o -")
    assert.are.same({2, "glsandbox watch: it writes anew on every save, so '-' (standard output) can't be its " ..
      "output; give a file or a FIFO\n"}, {code, err})
  end)
end)

describe("a write that fails is reported with the system's reason", function()
  it("a FIFO whose reader closes in the middle of the PNG: exit 2, 'Broken pipe'", function()
    local dir = temp.dir()
    local fifo = dir .. "/early.png"
    local script = temp.file("noise.lua", NOISE)
    assert.are.equal(0, (sh("mkfifo " .. q(fifo))))
    -- The reader opens the FIFO, reads nothing and leaves; the PNG is
    -- larger than the pipe's buffer, so the writer meets the closed end.
    -- SIGPIPE is ignored, as a program under a supervisor often has it, so
    -- the write returns EPIPE instead of killing the process.
    local code, out, err = sh("timeout 30 sh -c " .. q("exec 3<" .. q(fifo) .. "; sleep 0.2") .. " & trap '' PIPE; " ..
      render{script, "-o", fifo} .. "; status=$?; wait; exit $status")
    assert.are.same({2, "", "glsandbox render: cannot write " .. fifo .. ": Broken pipe\n"}, {code, out, err})
    assert.are.equal("named pipe", mode(fifo))
  end)

  it("a file-size limit (EFBIG): exit 2, 'File too large', and the old PNG is kept", function()
    local dir = temp.dir()
    local png = dir .. "/out.png"
    local script = temp.file("noise.lua", NOISE)
    write(png, "the old frame")
    -- ulimit -f counts 512-byte blocks; SIGXFSZ ignored makes the write fail with EFBIG.
    local code, _, err = sh("trap '' XFSZ; ulimit -f 16; " .. render{script, "-o", png})
    assert.are.same({2, "glsandbox render: cannot write " .. png .. ": File too large\n"}, {code, err})
    assert.are.equal("the old frame", scene.read(png))
    assert.are.same({"out.png"}, entries(dir))
  end)

  it("the trace under a file-size limit: exit 2, 'File too large'", function()
    local dir = temp.dir()
    local code, _, err = sh("trap '' XFSZ; ulimit -f 1; " ..
      render{SOLUTION, "-o", "-", "--size", "4", "--trace", dir .. "/trace.json"} .. " > " .. q(dir .. "/out.png"))
    assert.are.same({2, "glsandbox render: cannot write " .. dir .. "/trace.json: File too large\n"}, {code, err})
    assert.are.same({"out.png"}, entries(dir))
  end)

  -- A worker writes each result's files; when it can't, the grader writes a
  -- failed result in their place, and says so again when that fails too.
  it("grade under a file-size limit names each file it could not write, exits 3; the small summary.csv fits", function()
    local out = temp.dir()
    local code, _, err = sh("trap '' XFSZ; ulimit -f 1; LP_NUM_THREADS=0 " .. q(EXE) .. " grade --quiet --jobs 1 " ..
      "--reference " .. q(SOLUTION) .. " " .. q(CORPUS .. "/ok_scaled.lua") .. " --out " .. q(out))
    assert.are.equal(3, code)
    assert.are.same({
      "glsandbox grade: cannot write " .. out .. "/ok_scaled/results.json: File too large",
      "glsandbox grade: cannot write " .. out .. "/ok_scaled/results.json: File too large",
      "glsandbox grade: cannot write " .. out .. "/index.html: File too large",
      "glsandbox grade: the grader failed on 1 submission (see above); their results may be wrong",
    }, lines(err))
    assert.are.same({".grade-run.json", "ok_scaled", "summary.csv"}, entries(out))
    assert.are.same({}, entries(out .. "/ok_scaled"))
  end)
end)

-- A small tmpfs is a real full disk. It needs root and mount namespaces
-- (unshare -m), as CI has; elsewhere the two limits above still run.
local function can_mount_tmpfs()
  local dir = temp.dir()
  local code = sh("unshare -m sh -c " .. q("mount -t tmpfs -o size=16k tmpfs " .. q(dir)))
  return code == 0
end

describe("on a full disk (a 64 KiB tmpfs, filled)", function()
  local available = can_mount_tmpfs()

  -- Runs cmd with a full tmpfs mounted on a fresh folder, passed as $DISK.
  local function on_full_disk(cmd)
    local disk = temp.dir()
    local inner = "mount -t tmpfs -o size=64k tmpfs " .. q(disk) .. " && " ..
      "(yes > " .. q(disk .. "/filler") .. ") 2>&1 | grep -q 'No space left on device' && " ..
      "mkdir " .. q(disk .. "/out") .. " && DISK=" .. q(disk) .. " && " .. cmd
    local code, out, err = sh("unshare -m sh -c " .. q(inner))
    return code, out, err, disk
  end

  it("render says 'No space left on device' and exits 2", function()
    if not available then return pending("needs root and mount namespaces (unshare -m) to mount a small tmpfs") end
    local code, _, err, disk = on_full_disk(render{SOLUTION, "-o", "@DISK@"}:gsub("'@DISK@'", '"$DISK/out/x.png"'))
    assert.are.same({2, "glsandbox render: cannot write " .. disk .. "/out/x.png: No space left on device\n"},
      {code, err})
  end)

  it("grade names each file it could not write, never blames the submissions' answers, and exits 3", function()
    if not available then return pending("needs root and mount namespaces (unshare -m) to mount a small tmpfs") end
    local code, _, err, disk = on_full_disk("LP_NUM_THREADS=0 " .. q(EXE) .. " grade --quiet --jobs 1 --reference " ..
      q(SOLUTION) .. " " .. q(CORPUS .. "/ok_scaled.lua") .. " " .. q(CORPUS .. "/bug_depth_test.lua") ..
      ' --out "$DISK/out" && echo "unreachable" || { status=$?; ls -A "$DISK/out"/* >&2; exit $status; }')
    local out = disk .. "/out"
    assert.are.equal(3, code)
    assert.are.equal(table.concat({
      "glsandbox grade: cannot write " .. out .. "/ok_scaled/results.json: No space left on device",
      "glsandbox grade: cannot write " .. out .. "/ok_scaled/results.json: No space left on device",
      "glsandbox grade: cannot write " .. out .. "/bug_depth_test/results.json: No space left on device",
      "glsandbox grade: cannot write " .. out .. "/bug_depth_test/results.json: No space left on device",
      "glsandbox grade: cannot write " .. out .. "/summary.csv: No space left on device",
      out .. "/bug_depth_test:",
      "",
      out .. "/ok_scaled:",
      "",
    }, "\n"), err)
  end)
end)
