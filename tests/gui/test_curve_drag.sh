#!/usr/bin/env bash
# Drives the real window with xdotool: drags a control point of the red class's curve down and
# saves with Ctrl+S (the saved class function changed); exports the points with Ctrl+E and
# Enter in the studio's file dialog (which suggests <scene>.txt in the working folder); undoes the drag with Ctrl+Z and saves again (the function is back);
# quits with Ctrl+Q.
set -euo pipefail
studio=$1 check=$2
command -v xdotool >/dev/null || { echo "skipped: xdotool is not installed"; exit 77; }
"$studio" --preset two-class --paused --max-fps 30 --test-layout layout.json --save-path saved.json \
          --file-dialog builtin 2> log.txt &
pid=$!
trap 'kill $pid 2>/dev/null || true; cat log.txt' EXIT

wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^fsot-studio$' | head -n 1)
# Wait for frame 10 or later: the layout settles in the first frames (the optimizer panel
# fits its content), moving the curve editor.
for _ in $(seq 300); do
  [ -s layout.json ] && grep -q '"curve.0.handle.1"' layout.json && grep -Eq '"frame": [1-9][0-9]+' layout.json && break
  sleep 0.1
done
read -r x y < <("$check" rect-center layout.json curve.0.handle.1)
echo "window $wid, dragging control point 1 of class 0 from ($x, $y)"
xdotool mousemove --window "$wid" "$x" "$y"
sleep 0.3
xdotool mousedown 1
sleep 0.2
for dy in 8 16 24 32 40 48; do
  xdotool mousemove --window "$wid" "$x" $((y + dy))
  sleep 0.05
done
sleep 0.2
xdotool mouseup 1
sleep 0.3
# Keys held for a moment, as a person would (the app also catches instant taps).
press() { xdotool keydown "$1"; sleep 0.15; xdotool keyup "$1"; sleep 0.3; }
wait_for() { for _ in $(seq 100); do [ -s "$1" ] && return 0; sleep 0.1; done; echo "FAIL: $2"; exit 1; }

press ctrl+s
wait_for saved.json "Ctrl+S saved nothing"
mv saved.json after_drag.json
press ctrl+e
press Return
wait_for two-class.txt "Ctrl+E and Enter exported no points"
press ctrl+z
press ctrl+s
wait_for saved.json "Ctrl+S after Ctrl+Z saved nothing"
press ctrl+q
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then
  echo "FAIL: Ctrl+Q did not quit the studio; its state:"
  grep -A12 '"state"' layout.json
  exit 1
fi
wait $pid
trap - EXIT
cat log.txt
"$check" function-changed two-class after_drag.json 0
"$check" function-same two-class saved.json 0
lines=$(wc -l < two-class.txt)
[ "$lines" -eq 1024 ] || { echo "FAIL: exported $lines points, expected 1024"; exit 1; }
echo "PASS: drag, save, export, undo, save"
