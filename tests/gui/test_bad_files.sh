#!/usr/bin/env bash
# Bad input shows as an error in the app, which keeps running: a scene file that does not
# exist, a spectrum of a class that does not exist. The run still finishes and draws points.
set -euo pipefail
studio=$1 check=$2
echo '{"fsot_scene": 1, "classes": [{"function": {"type": "staircase", "points": [[0, 0.5]]}}]}' > bad.json
"$studio" --scene missing.json --frames 5 --iterations-per-frame 4 --screenshot missing.png \
          --test-layout layout.json 2> log_missing.txt
grep -q "error: cannot read scene file 'missing.json'" log_missing.txt || { cat log_missing.txt; exit 1; }
"$studio" --scene bad.json --spectrum class:7 --frames 5 --iterations-per-frame 4 --screenshot bad.png \
          --test-layout layout.json 2> log_bad.txt
grep -q "error: bad.json: scene classes\[0\].function.points: maximum value is 0.5" log_bad.txt || { cat log_bad.txt; exit 1; }
grep -q "error: --spectrum 'class:7'" log_bad.txt || { cat log_bad.txt; exit 1; }
# It fell back to the default scene and drew it.
"$check" points-visible bad.png layout.json
echo "errors reported, app kept running"
# A number beyond a double (the library's raw out_of_range used to end the app) and a duplicate
# key: refused in one line naming the key, and the app runs on.
echo '{"fsot_scene": 1, "optimizer": {"step_size": 1e400}, "classes": [{}]}' > overflow.json
"$studio" --scene overflow.json --frames 3 --screenshot overflow.png --test-layout layout.json 2> log_overflow.txt
grep -q "error: overflow.json: optimizer.step_size: number 1e400 is out of range" log_overflow.txt || { cat log_overflow.txt; exit 1; }
[ -s overflow.png ] || { echo "FAIL: no screenshot after the overflowing number"; exit 1; }
echo '{"fsot_scene": 1, "classes": [{"weight": 1, "weight": 2}]}' > duplicate.json
"$studio" --scene duplicate.json --frames 3 --screenshot duplicate.png --test-layout layout.json 2> log_duplicate.txt
grep -q "error: duplicate.json: classes\[0\].weight: duplicate key" log_duplicate.txt || { cat log_duplicate.txt; exit 1; }
[ -s duplicate.png ] || { echo "FAIL: no screenshot after the duplicate key"; exit 1; }
echo "overflowing number and duplicate key reported, app kept running"
# A backend this build does not have: the error shows, the window still runs and draws.
"$studio" --preset two-class --backend cuda --frames 3 --screenshot cuda.png --test-layout layout.json 2> log_cuda.txt
grep -q "error: backend cuda: this build has no CUDA backend\|error: backend cuda: no CUDA device" log_cuda.txt || { cat log_cuda.txt; exit 1; }
[ -s cuda.png ] || { echo "FAIL: no screenshot after the backend error"; exit 1; }
echo "backend error reported, app kept running"
# A bad image on the command line (a text file named .png): its error stays on the status bar
# in red; the notes that follow at once (which backend runs, the renderer) used to hide it.
echo "not a png" > text.png
"$studio" text.png --frames 5 --iterations-per-frame 4 --screenshot text.png.shot.png \
          --test-layout layout_text.json 2> log_text.txt
grep -q "error: cannot read image '.*text.png': Not a PNG file" log_text.txt || { cat log_text.txt; exit 1; }
"$check" notice-is-error text.png.shot.png layout_text.json
"$check" points-visible text.png.shot.png layout_text.json
echo "bad image reported on the status bar, app kept running"
