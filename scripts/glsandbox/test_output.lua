-- busted output handler for `glsandbox test`: one line per failure with the
-- spec's file:line, TAP with --tap, and always a closing line
-- "N passed, N failed" (", N skipped") that CI and people read.

local settings = require "glsandbox.test_settings"

local function where(element)
  local t = element and element.trace
  if t and t.short_src then return t.short_src .. ":" .. tostring(t.currentline) end
  return "?"
end

local function text(message)
  if type(message) == "string" then return message end
  if message == nil then return "(no message)" end
  local ok, pretty = pcall(require, "pl.pretty")
  return ok and pretty.write(message) or tostring(message)
end

return function(options)
  local busted = require "busted"
  local handler = require("busted.outputHandlers.base")()
  local counter = 0

  local function report(kind, element, parent, message, trace)
    counter = counter + 1
    local name = handler.getFullName(element)
    local body = text(message)
    if settings.tap then
      print(("not ok %d - %s"):format(counter, name))
      print("# " .. where(element) .. ": " .. body:gsub("\n", "\n# "))
    else
      io.stdout:write(("%s %s\n  %s: %s\n"):format(kind, name, where(element), body:gsub("\n", "\n  ")))
      if kind == "ERROR" and trace and trace.traceback then
        io.stdout:write("  ", (trace.traceback:gsub("\n", "\n  ")), "\n")
      end
    end
    return nil, true
  end

  handler.testEnd = function(element, parent, status)
    if status == "success" then
      counter = counter + 1
      if settings.tap then print(("ok %d - %s"):format(counter, handler.getFullName(element))) end
    elseif status == "pending" then
      counter = counter + 1
      if settings.tap then print(("ok %d - # SKIP %s"):format(counter, handler.getFullName(element))) end
    end
    return nil, true
  end

  handler.failureTest = function(element, parent, message, trace)
    return report("FAIL", element, parent, message, trace)
  end

  handler.errorTest = function(element, parent, message, trace)
    return report("ERROR", element, parent, message, trace)
  end

  handler.error = function(element, parent, message, trace)
    if element.descriptor ~= "it" then return report("ERROR", element, parent, message, trace) end
    return nil, true
  end

  handler.suiteEnd = function()
    if settings.tap then print("1.." .. counter) end
    local failed = handler.failuresCount + handler.errorsCount
    local line = ("%d passed, %d failed"):format(handler.successesCount, failed)
    if handler.pendingsCount > 0 then line = line .. (", %d skipped"):format(handler.pendingsCount) end
    print(line)
    io.stdout:flush()
    return nil, true
  end

  busted.subscribe({"test", "end"}, handler.testEnd, {predicate = handler.cancelOnPending})
  busted.subscribe({"failure", "it"}, handler.failureTest)
  busted.subscribe({"error", "it"}, handler.errorTest)
  busted.subscribe({"failure"}, handler.error)
  busted.subscribe({"error"}, handler.error)
  busted.subscribe({"suite", "end"}, handler.suiteEnd)
  return handler
end
