#!/usr/bin/env bash
# A headless run renders its frames and writes a screenshot whose pixels show the points (in
# both classes' colours) and the spectrum panels (images and radial plots with content).
set -euo pipefail
studio=$1 check=$2
"$studio" --preset two-class --frames 40 --iterations-per-frame 16 --screenshot shot.png \
          --test-layout layout.json 2> log.txt || { cat log.txt; exit 1; }
cat log.txt
"$check" screenshot shot.png layout.json
