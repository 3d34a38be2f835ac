-- The reflection lab against its C twin (bench/twins/reflection.c, the same
-- GL calls from C on OSMesa's RGBA buffer): both render in this run, and
-- their frames must be identical, alpha included. The lab asks for no
-- GLUT_ALPHA, so this is also the proof that a scene without an alpha
-- buffer renders into the same buffer, with the same rounding, as the C
-- program does (bindings/alpha_mask.h).

local gs = require "glsandbox"
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "tests"
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"
local temp = require "helpers.temp"

local ROOT = scene.ROOT
local SOLUTION = ROOT .. "/examples/reflection/solution.lua"
local TWIN = ROOT .. "/build/bench/reflection"
local EXACT = {threshold = 0, slack = 0, allowed = 0, ignore_alpha = false}

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local built, build_log
local function build_twin()
  if built ~= nil then return built end
  local log = temp.path("build.log")
  built = os.execute(("cd %s && make -s -f bench/Makefile build/bench/reflection >%s 2>&1"):format(q(ROOT), q(log)))
          == true
  build_log = scene.read(log) or ""
  return built
end

describe("the reflection lab and its C twin", function()
  it("build from bench/twins", function()
    assert(build_twin(), build_log)
  end)

  for _, size in ipairs({256, 512}) do
    it(("render the same %d² frame, bit for bit"):format(size), function()
      assert(build_twin(), build_log)
      local png = temp.path(("c%d.png"):format(size))
      local cmd = ("%s --size %d --out %s"):format(q(TWIN), size, q(png))
      local p = assert(io.popen(cmd .. " 2>&1"))
      local out = p:read("a")
      assert.is_true(p:close() == true, cmd .. ": " .. out)
      local want = assert(gs.load_png(png))
      local got, err = gs.render(SOLUTION, {size = size})
      assert(got, err and err.message)
      local r = gs.compare(got, want, EXACT)
      assert.equal(size * size, r.compared)
      assert.equal(0, r.mismatched, ("%d of %d pixels differ, by up to %d levels"):format(r.mismatched, r.compared,
                                                                                           r.max_diff))
      -- A frame of the clear colour alone would match a twin that drew nothing:
      -- the red cube and its reflection cover about 2% of the frame.
      local red = got:count{where = function(red, green, blue) return red > 150 and green < 100 and blue < 100 end}
      assert.is_true(red > size * size / 100, "the lab draws its red cube: " .. red .. " red pixels")
      assert.is_true(got:count{color = {255, 255, 255}} < size * size * 0.9, "the lab draws more than its clear colour")
    end)
  end
end)
