return [[
usage: glsandbox run SCRIPT [--size WxH] [--eye X,Y,Z] [--target X,Y,Z] [--trusted]

Opens SCRIPT in a window and reloads it whenever it, or a file it required,
is saved. Errors show over the last good frame; the window never closes
on them.

  mouse       left-drag orbits, right-drag or wheel zooms, middle- or
              shift-drag pans
  r           reset the camera          c   print --eye/--target for it
  b           cycle colour / stencil / depth view
  s           step mode: freeze the frame and step through its draws
  n / p       next / previous draw in step mode
  Esc         quit
]]
