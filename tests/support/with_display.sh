#!/usr/bin/env bash
# Runs a command on an X display of its own: a new Xvfb on the first free
# display number (Xvfb picks it and says which, so two tests started at once
# never share or race for one). Tests that draw can then run side by side
# under ctest -j.
set -u
fifo=$(mktemp -u "${TMPDIR:-/tmp}/plush-display.XXXXXX")
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
server=$!
read -r display < "$fifo"
rm -f "$fifo"
if [ -z "${display:-}" ]; then
  echo "with_display.sh: Xvfb did not start" >&2
  exit 1
fi
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null' EXIT
DISPLAY=":$display" "$@"
