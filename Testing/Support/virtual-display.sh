#!/usr/bin/env bash
# Usage: virtual-display.sh WIDTHxHEIGHTxDEPTH COMMAND [ARGUMENT...]
#
# Runs COMMAND with a virtual X display of its own (Xvfb), for the tests that render
# (Debian's VTK renders through X). Unlike `xvfb-run -a`, which waits a fixed time for
# the server and then lets the command connect, this waits until the server itself says
# which display it has taken (`-displayfd`), so a machine busy with other jobs cannot
# make the command start before the server accepts connections ("bad X server
# connection"), and servers started at once cannot pick the same display.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 WIDTHxHEIGHTxDEPTH COMMAND [ARGUMENT...]" >&2
  exit 2
fi
screen=$1
shift

work=$(mktemp -d)
server=
stop_server() {
  if [ -n "$server" ]; then
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap stop_server EXIT

mkfifo "$work/display"
Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp 3>"$work/display" 2>"$work/server.log" &
server=$!
# The server writes its display number once it accepts connections; if it dies first,
# the pipe closes empty.
if ! read -r number <"$work/display"; then
  echo "virtual-display.sh: Xvfb did not start:" >&2
  cat "$work/server.log" >&2
  exit 1
fi
DISPLAY=":$number" "$@"
