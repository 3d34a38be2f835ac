-- glSelectBuffer and glFeedbackBuffer called again: each new buffer
-- replaces the one GL held, and the replaced one is only memory. The held
-- buffer is kept in the registry under a key of its own; it once shared the
-- metatable's name, so the second call gave the new buffer the old buffer
-- as its "metatable" and the collector read past it (ASan: heap-buffer-
-- overflow in the buffer's __gc). Under make test-sanitize this spec is
-- what catches that; here it checks the records GL writes into the last
-- buffer given.

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local scene = require "helpers.scene"

describe("selection and feedback buffers given again", function()
  it("GL writes into the last buffer given; the replaced ones are collected safely", function()
    local R = scene.state([[
  glSelectBuffer(4)
  glSelectBuffer(8)
  collectgarbage()
  glSelectBuffer(64)
  glRenderMode(GL_SELECT)
  glInitNames()
  glPushName(7)
  glRectf(-1, -1, 1, 1)
  local hits, buf = glRenderMode(GL_RENDER)
  emit("hits", hits)
  emit("names", {buf[1], buf[4]})
  glFeedbackBuffer(2, GL_2D)
  glFeedbackBuffer(64, GL_2D)
  collectgarbage()
  glRenderMode(GL_FEEDBACK)
  glPassThrough(5)
  local n, fb = glRenderMode(GL_RENDER)
  emit("fb", {n, fb[1] == GL_PASS_THROUGH_TOKEN, fb[2]})
  -- Left in GL_SELECT with a replaced buffer: closing the scene takes it
  -- from GL before its memory goes.
  glSelectBuffer(16)
  glSelectBuffer(32)
  glRenderMode(GL_SELECT)
]])
    assert.equal(1, R.hits)
    assert.same({1, 7}, R.names)  -- one name on the stack, the name pushed
    assert.same({2, true, 5}, R.fb)
  end)
end)
