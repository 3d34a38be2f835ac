-- build/glsandbox exec bench/backends.lua [GRADE_ROUNDS]: only make bench's
-- section 9, OSMesa against EGL (bench/lib/backends.lua), printed.
package.path = "bench/?.lua;" .. package.path
local gs = require "glsandbox"
local measure = require "lib.measure"
local backends = require "lib.backends"

local rounds = math.tointeger(tonumber((...) or ""))
if rounds then backends.GRADE_ROUNDS = rounds end
measure.run("make -s -f bench/Makefile build/bench/proc_stat")
measure.run("mkdir -p build/bench/tmp")
local t0 = gs.clock()
local function say(f, ...) io.write(("[%5.1f s] "):format(gs.clock() - t0), f:format(...), "\n") end
local r = backends.run({glsandbox = "build/glsandbox", proc_stat = "build/bench/proc_stat", tmp = "build/bench/tmp",
                        say = say})
io.write(table.concat(r.lines, "\n"), "\n")
return 0
