-- `make soak`: the watch soak at length (tests/helpers/soak.lua), 1000
-- mixed saves by default. Prints its figures; exit status 1 on any failure.
--
--   build/glsandbox exec tests/soak.lua [SAVES] [SIZE]

local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local soak = dofile(here .. "helpers/soak.lua")

local saves = tonumber((...)) or 1000
local size = tonumber((select(2, ...))) or 64
local p = assert(io.popen("mktemp -d /tmp/glsandbox-soak.XXXXXX", "r"))
local dir = p:read("l")
p:close()
assert(dir and dir:match("^/tmp/glsandbox%-soak%."), "mktemp failed")
local r = soak.run{saves = saves, size = size, dir = dir}
soak.print(r)
os.execute("rm -rf '" .. dir .. "'")
return #r.failures == 0 and 0 or 1
