#!/usr/bin/env bash
# Runs a GUI test in a real X server: the caller's display when there is
# one, else a private Xvfb (xvfb-run), with Mesa's software OpenGL.
set -euo pipefail
export LIBGL_ALWAYS_SOFTWARE=1 QT_QPA_PLATFORM=xcb
if [ -n "${DISPLAY:-}" ] && xdpyinfo > /dev/null 2>&1; then exec "$@"; fi
exec xvfb-run -a -s "-screen 0 1920x1200x24" "$@"
