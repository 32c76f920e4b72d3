#!/usr/bin/env bash
# The window's frame times while a light is dragged in the image (docs/performance.md, "The
# window's frame times"): rt-preview under its own Xvfb at 1280x720 on a generated field of
# spheres (default spheres_100k_1L), the light selected in the Scene panel's list, then its marker
# dragged by xdotool in circles (300 moves, one every 10 ms plus xdotool's own time). Prints the
# UI frames of the drag (rt-preview --frame-log) as median and 99th percentile, and how many of
# them showed the image of the input before them or a newer one (the log's "behind" column).
#   app/bench/drag_frames.sh BUILD_DIR [OUT_DIR] [SCENE_NAME]     (needs xvfb, xdotool)
set -euo pipefail
build=$(cd "${1:?usage: drag_frames.sh BUILD_DIR [OUT_DIR] [SCENE_NAME]}" && pwd)
out=$(mkdir -p "${2:-$build/drag-frames}" && cd "${2:-$build/drag-frames}" && pwd)
name=${3:-spheres_100k_1L}
scene="$out/$name.rt"
[ -f "$scene" ] || "$build/rt-bench" --write-scene "$name:$scene"

. "$(dirname "$0")/window_bench.sh"
start_xvfb "$out/xvfb.log"
preview=""
trap 'kill $xvfb 2>/dev/null; [ -z "$preview" ] || kill $preview 2>/dev/null || true' EXIT
export XDG_STATE_HOME="$out/state"

widget() {  # the centre of widget $1 in the window's last frame
  awk -v n="$1" '$1 == n { printf "%d %d", ($2 + $4) / 2, ($3 + $5) / 2 }' "$out/widgets.txt"
}
log="$out/frames.csv"
"$build/rt-preview" "$scene" --width 1280 --height 720 --frame-log "$log" --widgets "$out/widgets.txt" \
  >"$out/stdout.txt" 2>&1 &
preview=$!
for _ in $(seq 600); do grep -q converged "$out/stdout.txt" 2>/dev/null && break; sleep 0.1; done
for _ in $(seq 100); do [ -n "$(widget list.light.0)" ] && break; sleep 0.1; done
xdotool mousemove $(widget list.light.0) click 1
for _ in $(seq 100); do [ -n "$(widget gizmo.centre)" ] && break; sleep 0.1; done
sleep 1
read -r cx cy <<<"$(widget gizmo.centre)"
from=$(tail -n 1 "$log" | cut -d, -f1)
xdotool mousemove "$cx" "$cy" mousedown 1
for i in $(seq 300); do
  xdotool mousemove $(awk -v i="$i" -v x="$cx" -v y="$cy" \
    'BEGIN { printf "%d %d", x + 60 * sin(i / 20), y + 60 * (1 - cos(i / 20)) }')
  sleep 0.01
done
xdotool mouseup 1
to=$(tail -n 1 "$log" | cut -d, -f1)
echo "dragging the light: $(stats "$log" "$from" "$to")"
awk -F, -v from="$from" -v to="$to" 'NR > 1 && $1 >= from && $1 < to { n++; if ($3 == 0) fresh++; if ($3 > worst) worst = $3 }
  END { printf "frames showing the previous input'"'"'s image or a newer one: %d of %d (the worst %d restarts behind)\n", fresh, n, worst }' "$log"
