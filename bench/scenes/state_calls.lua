-- Per-call cost of the state calls, measured inside one display(), round
-- by round, the loops alternating so a noisy neighbour hits all alike:
--   plain    five generated plain bindings (bindings/gl_plain.c): glDisable,
--            glDepthFunc, glBlendFunc, glStencilOp, glClearColor
--   disable  glDisable(GL_DITHER), generated
--   enable   glEnable(GL_DITHER), hand-written (bindings/gl_state.c): the
--            same argument check and GL call, plus its warning's test
-- Each repeats one state, so Mesa returns early and what is timed is the
-- binding: Lua's call into C, the argument checks and the error check.
-- Prints nanoseconds per call, one figure a round, the first round being
-- the warm-up:
--   state_ns plain P1 P2 ... disable D1 ... enable E1 ...
local N = 20000
local ROUNDS = 9

local function plain()
  for _ = 1, N do
    glDisable(GL_BLEND)
    glDepthFunc(GL_LESS)
    glBlendFunc(GL_ONE, GL_ZERO)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glClearColor(0, 0, 0, 0)
  end
  return 5 * N
end

local function disable()
  for _ = 1, 5 * N do glDisable(GL_DITHER) end
  return 5 * N
end

local function enable()
  for _ = 1, 5 * N do glEnable(GL_DITHER) end
  return 5 * N
end

function display()
  local loops = {{"plain", plain}, {"disable", disable}, {"enable", enable}}
  local ns = {plain = {}, disable = {}, enable = {}}
  for round = 1, ROUNDS do
    for k = 1, #loops do
      local loop = loops[(k + round - 2) % #loops + 1]
      local t0 = os.clock()
      local calls = loop[2]()
      ns[loop[1]][round] = ("%.2f"):format((os.clock() - t0) * 1e9 / calls)
    end
  end
  print(("state_ns plain %s disable %s enable %s"):format(table.concat(ns.plain, " "),
    table.concat(ns.disable, " "), table.concat(ns.enable, " ")))
end
