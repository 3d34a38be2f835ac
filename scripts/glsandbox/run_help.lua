return [[
usage: glsandbox run SCRIPT [--size WxH] [--eye X,Y,Z] [--target X,Y,Z] [--trusted]
                            [--max-instructions N] [--max-memory MiB] [--max-seconds S] [--max-surface MiB]
                            [--polling] [--timing] [--print-overlay]

Opens SCRIPT in a window and reloads it whenever it, or a file it required,
is saved with new content. Each reload runs the script in a fresh Lua state
from OpenGL's default state, and init() runs again; the camera and the
script's own `keep` table (numbers, strings, booleans and tables of them)
carry over. An error in the script, at load, in init(), display() or a
callback, shows over the last good frame and in the terminal; the window
never closes on it. Save a fix and it runs again.

Mouse
  left-drag         orbit around the target
  right-drag, wheel zoom
  middle-drag, shift+left-drag
                    pan
  A script's mouse(button, state, x, y) and motion(x, y) get the events too.
  A script without camera{...} draws with GL's own matrices, as in C; a drag
  turns the host camera on. The camera moves the projection and modelview
  stacks the script leaves to the host; a display() that loads its own
  modelview is not moved (the terminal says why).

Keys that are always the window's (never passed to the script):
  Tab               cycle the view: colour, stencil, depth
  F1                show or hide this key list in the window
  F2                step mode: freeze the frame and step through its draws
  F3                the script's own view: its camera{} (and --eye/--target), or with
                    neither GL's matrices as the script sets them (a drag turns the camera on)
  F4                print the camera as --eye X,Y,Z --target X,Y,Z, ready
                    to paste into render, watch or a grading spec
  F5                save a PNG of what the window shows beside the script, as
                    SCRIPT-shot-001.png, then -002 and on (never over a file);
                    its text chunks note the view and the camera (--eye/--target)
Keys that are the window's only when the script defines no keyboard(), or
while it is broken (a script's own keys come first):
  r  reset the camera (as F3)   c  print the camera (as F4)   Esc  quit
In step mode the script is frozen and these keys are the window's:
  n or Right        next draw         p or Left   previous draw
  Home, End         first, last draw  Esc or F2   leave step mode
  s                 show or hide the draw's state in the box: stencil func,
                    op and masks, colour and depth masks, depth test, blend,
                    cull face and the matrix mode, as they were at the draw
  (a draw is one glBegin..glEnd, glCallList or glut shape; the title and
  the box at the top name it with its line and what it changed)
The help and the step box wrap to the window's width; a window too short
for all their lines shows the first ones and says how many more there are.

Views (the title shows the view and the value under the mouse)
  stencil           each value in its own colour, with a legend of the values
                    present and their pixel counts: 0 black, 1 yellow,
                    2 cyan, 3 magenta, 4 green, 5 orange, 6 blue, 7 lime,
                    8 pink, 9 teal, 10 lavender, 11 brown, 12 beige,
                    13 maroon, 14 mint, 15 olive, 16 white, above 16 spread hues
  depth             normalised over the drawn pixels' range: nearest white,
                    farthest dark grey, cleared (nothing drawn) black

Options
  --size WxH        the window's size (default: the script's
                    glutInitWindowSize, else 512x512)
  --eye, --target   the starting camera, as for render
  --trusted         open the whole Lua standard library (an instructor's script)
  --max-instructions, --max-memory, --max-seconds, --max-surface
                    the budgets, as for render; an endless loop
                    in display() is stopped by them and shown as an error
  --polling         watch the files by polling instead of inotify
  --timing          print, for each reload, how long after the change was seen
                    its first frame was shown
  --print-overlay   print the text drawn over the scene (help, step box, error)
                    to stdout whenever it changes: each box's place in window
                    pixels and each line as drawn, for reading it elsewhere

The window needs a display. Without one, use 'glsandbox render SCRIPT -o
OUT.png', or 'glsandbox watch SCRIPT -o OUT.png' to re-render on every save.
]]
