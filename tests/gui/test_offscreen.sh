#!/usr/bin/env bash
# --offscreen needs no display: with DISPLAY unset the studio renders through EGL into a
# framebuffer, and the screenshot shows the points and the spectrum panels as a window would.
#   test_offscreen.sh STUDIO CHECK WORKDIR
set -euo pipefail
studio=$1 check=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
env -u DISPLAY "$studio" --offscreen --preset two-class --frames 40 --iterations-per-frame 16 \
    --screenshot shot.png --test-layout layout.json 2> log.txt || { cat log.txt; exit 1; }
cat log.txt
"$check" screenshot shot.png layout.json
# Without --frames there is nothing to show: a clear refusal.
if env -u DISPLAY "$studio" --offscreen 2> refusal.txt; then exit 1; fi
grep -q "offscreen" refusal.txt
