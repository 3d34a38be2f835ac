-- gs.parallel's wall-time budget is per task, and gs.parallel_progress()
-- restarts it: the grader's batch of submissions is bounded per
-- submission, however many a batch holds.

local gs = require "glsandbox"

-- A task of `items` steps of `seconds` each, beating after each when asked.
local function steps(items, seconds, beat)
  return function()
    for _ = 1, items do
      os.execute(("sleep %g"):format(seconds))
      if beat then gs.parallel_progress() end
    end
    return "finished"
  end
end

describe("gs.parallel's timeout", function()
  it("lets a task that reports progress run past its timeout, each step within it", function()
    local results = gs.parallel(1, 1, steps(4, 0.3, true), {timeout = 1})
    assert.same({ok = true, value = "finished"}, results[1])
  end)

  it("still ends the same task at its timeout when it reports no progress", function()
    local results = gs.parallel(1, 1, steps(4, 0.3, false), {timeout = 1})
    assert.is_false(results[1].ok)
    assert.equal("killed after the wall-time budget of 1 s (a hang, or an endless loop in C)", results[1].reason)
  end)

  it("ends a task that reported progress once a step runs past the timeout", function()
    local results = gs.parallel(1, 1, function()
      gs.parallel_progress()
      os.execute("sleep 2")
      return "finished"
    end, {timeout = 0.5})
    assert.is_false(results[1].ok)
    assert.equal("killed after the wall-time budget of 0.5 s (a hang, or an endless loop in C)", results[1].reason)
  end)

  it("tells on_progress every beat of a task before its on_done, those sent with the answer too", function()
    local told, checked = {}, 0
    gs.parallel(8, 2, function()
      for _ = 1, 20 do gs.parallel_progress() end
      return "done"
    end, {
      timeout = 5,
      -- A slow on_progress: the tasks' last beats and answers arrive while it runs.
      on_progress = function(i, beats)
        told[i] = beats
        local until_s = gs.clock() + 0.003
        repeat until gs.clock() > until_s
      end,
      on_done = function(i, result)
        assert.same({ok = true, value = "done"}, result)
        assert.equal(20, told[i], "task " .. i)
        checked = checked + 1
      end,
    })
    assert.equal(8, checked)
  end)

  it("does nothing outside a task", function()
    assert.has_no.errors(function() gs.parallel_progress() end)
  end)
end)
