#!/usr/bin/env bash
# Runs one GUI test script with the studio and checker paths, in a fresh work folder, or
# skips (exit 77) when there is no display to open a window on.
#   run_gui_test.sh SCRIPT STUDIO CHECK WORKDIR
set -euo pipefail
script=$1 studio=$2 check=$3 work=$4
if [ -z "${DISPLAY:-}" ]; then
  echo "skipped: no DISPLAY (run under Xvfb, e.g. .ci/run, or xvfb-run -a ctest)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
cd "$work"
# Settings (recent files, panel sizes) go to the test's folder, never the user's.
export XDG_CONFIG_HOME=$work/config
exec bash "$script" "$studio" "$check"
