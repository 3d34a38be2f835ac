-- `make fuzz`: the structured display-list fuzzer, long.
--   FUZZ_ITERATIONS  seeds to run (default 2000)
--   FUZZ_SECONDS     stop starting seeds after this long (default: no limit)
--   FUZZ_SEED        the first seed (default 1); seeds are consecutive
--   FUZZ_EXE         the glsandbox to run (default: build/glsandbox beside tests/)
-- Prints each failing seed, keeping its script, and exits 1 if any failed.
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local fuzz = require "helpers.fuzz_lists"

local function knob(name, default)
  local v = os.getenv(name)
  if v == nil or v == "" then return default end
  local n = tonumber(v)
  if not n or n < 0 then
    io.stderr:write(("%s must be a number >= 0, got '%s'\n"):format(name, v))
    os.exit(2)
  end
  return n
end

local iterations, seconds, first = knob("FUZZ_ITERATIONS", 2000), knob("FUZZ_SECONDS", math.huge), knob("FUZZ_SEED", 1)
local root = here:match("^(.*)/[^/]*$") or "."
local exe = os.getenv("FUZZ_EXE") or (root .. "/build/glsandbox")
local p = assert(io.popen("mktemp -d"))
local dir = p:read("l")
p:close()

local clock = os.time()
local ran, failed = 0, 0
for seed = first, first + iterations - 1 do
  if os.time() - clock >= seconds then break end
  local verdict = fuzz.check(exe, dir, seed)
  ran = ran + 1
  if verdict then
    failed = failed + 1
    print(verdict)
  end
  if ran % 100 == 0 then io.stderr:write(("fuzz: %d seeds, %d failed\n"):format(ran, failed)) end
end
print(("fuzz: seeds %d..%d, %d ran, %d failed, %d s%s"):format(first, first + ran - 1, ran, failed,
  os.time() - clock, failed > 0 and ", failing scripts kept in " .. dir or ""))
if failed == 0 then os.execute("rm -rf '" .. dir:gsub("'", "'\\''") .. "'") end
os.exit(failed == 0 and 0 or 1)
