#!/bin/sh
# The man page's COMMANDS section for help2man --include: each command's
# own --help text, preformatted. Usage: man_commands.sh path/to/glsandbox
set -eu
exe=$1
# roff: a backslash is \e; a line starting with . or ' would be a request.
roff() { sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/" -e 's/^-/\\-/' ; }
printf '[COMMANDS]\n'
for cmd in render run watch test grade exec; do
  printf '.SS %s\n.nf\n' "$cmd"
  "$exe" "$cmd" --help | roff
  printf '.fi\n'
done
printf '[FILES]\n'
printf 'The documentation (api.md: the Lua API, the GL and GLUT calls, the errors)\n'
printf 'and the lab handouts are installed under the share folder, e.g.\n'
printf '.IR /usr/local/share/glsandbox/docs/api.md ,\n'
printf '.IR /usr/local/share/glsandbox/examples/reflection/README.md .\n'
