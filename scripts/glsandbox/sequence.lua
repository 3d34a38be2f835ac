-- render --frames N --every K: every K-th frame written, as numbered PNGs
-- (-o 'frame%03d.png') or as one animated GIF (-o anim.gif).

local gs = require "glsandbox"
local options = require "glsandbox.options"
local buffer_output = require "glsandbox.buffer_output"

local M = {}

M.HELP = [[
  --every K                with --frames N, write frames 0, K, 2K, ... (default
                           every frame) as a sequence numbered 0, 1, 2, ...:
                           -o 'frame%03d.png' writes frame000.png, frame001.png
                           and on (one %d, or %03d for a width up to 9; %% for
                           a literal %); -o anim.gif writes an animated GIF,
                           K/60 s a frame (at least 2/100 s), looping
]]

local function is_gif(path) return path:lower():match("%.gif$") ~= nil end

-- How many %d directives path holds, and the first other directive
-- ("%s", a lone "%"), or nil; "%%" is a literal %.
local function directives(path)
  local count, bad, pos = 0, nil, 1
  while true do
    local at = path:find("%", pos, true)
    if not at then break end
    if path:sub(at + 1, at + 1) == "%" then
      pos = at + 2
    else
      local spec = path:match("^%%0?%d?d", at)
      if spec then
        count = count + 1
        pos = at + #spec
      else
        bad = bad or path:match("^%%[-+ #0]*%d*%.?%d*%a?", at)
        pos = at + 1
      end
    end
  end
  return count, bad
end

-- Whether -o and --every ask for a sequence; usage errors for mixes that can't be one.
function M.wanted(opts)
  local out = opts.output
  local count, bad = directives(out)
  local gif = is_gif(out)
  local numbered = count > 0
  if numbered or opts.every then
    if bad then
      options.usage_error("render: -o '%s': '%s' is not a frame number; write %%d or %%03d (and %%%% for a literal %%)",
                          out, bad)
    end
    if count > 1 then
      options.usage_error("render: -o '%s' has %d frame numbers; a sequence's name takes exactly one, such as " ..
                          "frame%%03d.png", out, count)
    end
  end
  if not numbered and not gif then
    if opts.every then
      options.usage_error("render: --every %d writes a sequence: give -o a name with a frame number, such as " ..
                          "'frame%%03d.png', or an animated GIF such as anim.gif", opts.every)
    end
    return false
  end
  if out == "-" then options.usage_error("render: a sequence can't go to standard output") end
  if numbered and gif then
    options.usage_error("render: -o '%s': an animated GIF is one file; drop the frame number", out)
  end
  if gif and opts.buffer and opts.buffer ~= "color" then
    options.usage_error("render: an animated GIF holds the colour buffer; drop --buffer %s or write a PNG sequence " ..
                        "such as -o 'frame%%03d.png'", opts.buffer)
  end
  return true
end

-- Renders the sequence; returns what gs.render returns.
function M.render(script, ropts, opts)
  local every = opts.every or 1
  ropts.every = every
  local out = opts.output
  if is_gif(out) then
    -- GIF delays are hundredths of a second, and viewers slow anything under 2 to 10.
    local gif = gs.gif_writer(out, math.max(2, math.floor(every * 100 / 60 + 0.5)))
    ropts.on_frame = function(frame) gif:add(frame) end
    local frame, err, extras = gs.render(script, ropts)
    if frame then
      local ok, why = pcall(gif.close, gif)
      if not ok then return nil, {kind = "output", message = tostring(why)}, extras end
    end
    return frame, err, extras
  end
  ropts.on_frame = function(frame, index)
    local written, why = buffer_output.write(frame, out:format(index), opts.buffer, script)
    if not written then error(why, 0) end
  end
  return gs.render(script, ropts)
end

return M
