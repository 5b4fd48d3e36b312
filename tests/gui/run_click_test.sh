#!/usr/bin/env bash
# Runs tests/gui/click_every_widget.py on a display of its own, or skips (exit 77) without one.
#   run_click_test.sh SCRIPT STUDIO WORKDIR [--scene-specific] SCENE_ARGS...
# With Xvfb installed the walk gets a private Xvfb server (a free display number, chosen by
# Xvfb itself): walks run side by side, and xdotool never moves the pointer of a desktop the
# tests were started from. Without Xvfb it uses $DISPLAY, if there is one.
set -euo pipefail
script=$1 studio=$2 work=$3
shift 3
command -v xdotool >/dev/null || { echo "skipped: xdotool is not installed"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
if command -v Xvfb >/dev/null; then
  Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null || true' EXIT
  for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
  [ -s "$work/display" ] || { echo "Xvfb did not start:"; cat "$work/xvfb.log"; exit 1; }
  export DISPLAY=:$(head -1 "$work/display")
elif [ -z "${DISPLAY:-}" ]; then
  echo "skipped: no Xvfb and no DISPLAY"
  exit 77
fi
export XDG_CONFIG_HOME=$work/config
flags=()
if [ "${1:-}" = --scene-specific ]; then flags=(--scene-specific); shift; fi
python3 "$script" "${flags[@]}" "$studio" "$work" "$@"
