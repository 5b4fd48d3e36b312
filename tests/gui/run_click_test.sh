#!/usr/bin/env bash
# Runs tests/gui/click_every_widget.py, or skips (exit 77) without a display or xdotool.
#   run_click_test.sh SCRIPT STUDIO WORKDIR SCENE_ARGS...
set -euo pipefail
script=$1 studio=$2 work=$3
shift 3
if [ -z "${DISPLAY:-}" ]; then
  echo "skipped: no DISPLAY (run under Xvfb, e.g. .ci/run, or xvfb-run -a ctest)"
  exit 77
fi
command -v xdotool >/dev/null || { echo "skipped: xdotool is not installed"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
export XDG_CONFIG_HOME=$work/config
exec python3 "$script" "$studio" "$work" "$@"
