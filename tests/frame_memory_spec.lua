-- A frame's pixels are C memory behind a small userdata. The collector is
-- charged for them when the frame is made, so a loop that renders frame
-- after frame and drops each holds a couple of frames, not all of them;
-- frame:free() gives them back at once.

local gs = require "glsandbox"
local report = require "glsandbox.report"

local SCENE = [[
glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL)
function display()
  glClearColor(0.2, 0.4, 0.6, 1.0)
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
end
]]

local SIZE = 1024
local FRAME_KIB = SIZE * SIZE * (4 + 4 + 1) // 1024

local function rss_kib()
  return tonumber(report.read_file("/proc/self/status"):match("\nVmRSS:%s*(%d+) kB"))
end

local function render()
  return assert(gs.render("frame_memory.lua", {source = SCENE, size = SIZE, reuse_context = true}))
end

describe("frame memory", function()
  it("stays within 3 frames over 40 renders at 1024x1024 whose frames are dropped, not freed", function()
    collectgarbage()
    render()  -- the context and the first frame's pages, before the baseline
    collectgarbage()
    local start, peak = rss_kib(), 0
    for _ = 1, 40 do
      local frame = render()
      assert.are.equal(SIZE, frame.width)
      local now = rss_kib()
      if now > peak then peak = now end
    end
    assert(peak - start <= 3 * FRAME_KIB,
      ("resident memory grew from %d to %d KiB: more than 3 frames (%d KiB)"):format(start, peak, 3 * FRAME_KIB))
  end)

  it("gives the pixels back on frame:free(), after which the frame says it was freed", function()
    local frame = render()
    assert.are.same({51, 102, 153, 255}, {frame:pixel(0, 0)})
    frame:free()
    frame:free()  -- twice is harmless
    local ok, err = pcall(function() return frame:pixel(0, 0) end)
    assert.is_false(ok)
    assert.are.equal("the frame was freed (frame:free()); render again for a new one", (err:gsub("^.-:%d+: ", "")))
  end)
end)
