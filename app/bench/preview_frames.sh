#!/usr/bin/env bash
# The window's frame-time benchmark (docs/performance.md, "The window's frame times"): rt-preview under its own
# Xvfb at 1280x720 on perf_all_objects, driven by xdotool.
#   1. orbiting: a left-button drag in circles for 3 s;
#   2. refining: the same view at 256 samples, from a restart to convergence, without input;
# each phase's UI frames (rt-preview --frame-log: the UI thread's time from a frame's events to its
# buffer swap) as median and 99th percentile; then the window's time to converge the 256-sample
# frame against rt-render --progressive at the viewport's size in the same minute.
#   app/bench/preview_frames.sh BUILD_DIR [OUT_DIR]     (needs xvfb, xdotool)
set -euo pipefail
build=$(cd "${1:?usage: preview_frames.sh BUILD_DIR [OUT_DIR]}" && pwd)
out=$(mkdir -p "${2:-$build/preview-frames}" && cd "${2:-$build/preview-frames}" && pwd)
root=$(cd "$(dirname "$0")/../.." && pwd)
scene="$root/tests/seed-scenes/perf/perf_all_objects.rt"

. "$(dirname "$0")/window_bench.sh"
start_xvfb "$out/xvfb.log"
trap 'kill $xvfb 2>/dev/null; kill $preview 2>/dev/null || true' EXIT
export XDG_STATE_HOME="$out/state"
now_ms() {  # the frame log's clock (glfwGetTime since the window's start) is read from its last row
  tail -n 1 "$1" | cut -d, -f1
}

run_window() {  # $1: log name, then extra options
  local log="$out/$1.csv"; shift
  "$build/rt-preview" "$scene" --width 1280 --height 720 --frame-log "$log" "$@" >"$out/stdout.txt" 2>&1 &
  preview=$!
  for _ in $(seq 100); do grep -q converged "$out/stdout.txt" 2>/dev/null && break; sleep 0.1; done
}

# 1. Orbiting for 3 s (a circle of 60 pixels around the viewport's centre, a step every 10 ms).
run_window orbit
from=$(now_ms "$out/orbit.csv")
xdotool mousemove 630 360 mousedown 1
for i in $(seq 300); do
  a=$(awk -v i="$i" 'BEGIN { printf "%d %d", 630 + 60 * cos(i / 20), 360 + 60 * sin(i / 20) }')
  xdotool mousemove $a
  sleep 0.01
done
xdotool mouseup 1
to=$(now_ms "$out/orbit.csv")
echo "orbiting:  $(stats "$out/orbit.csv" "$from" "$to")"
kill $preview; wait $preview || true

# 2. Refining a 256-sample frame with no input. The window starts at 1 sample (its first frame
# compiles the shaders and uploads the font, 0.4-0.6 s of the UI thread, while the workers start);
# then the samples field is typed to 256 three times (with 1 between): each edit restarts the job,
# and its "converged" line times that job from its restart.
rm -f "$out/stdout.txt"
run_window refine --set samples=1 --widgets "$out/widgets.txt"
type_samples() {  # Ctrl+click the samples slider, select all, type $1, Return
  local x y
  read -r x y < <(awk '$1 == "samples" { printf "%d %d\n", ($2 + $4) / 2, ($3 + $5) / 2 }' "$out/widgets.txt")
  xdotool mousemove "$x" "$y" sleep 0.1 keydown ctrl click 1 keyup ctrl sleep 0.1 key ctrl+a type "$1"
  xdotool key Return mousemove 1270 710
}
from=""
for run in 1 2 3; do
  type_samples 256
  for _ in $(seq 200); do [ "$(grep -c '256 samples' "$out/stdout.txt")" -ge "$run" ] && break; sleep 0.05; done
  [ -z "$from" ] && from=$(now_ms "$out/refine.csv")
  sleep 0.5
  type_samples 1
  sleep 1
done
kill $preview; wait $preview || true
echo "refining:  $(stats "$out/refine.csv" "$from" 1e12)"
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
line=$(grep -m1 '256 samples' "$out/stdout.txt")
size=$(echo "$line" | sed -E 's/converged ([0-9]+)x([0-9]+).*/\1 \2/')
read -r w h <<<"$size"
window_ms=$(grep '256 samples' "$out/stdout.txt" | sed -E 's/.* in ([0-9.]+) ms/\1/' | median)
render_ms=$(for _ in 1 2 3 4 5; do
  "$build/rt-render" "$scene" -o "$out/render.png" --width "$w" --height "$h" --samples 256 --progressive \
    --stats | sed -E 's/.*"render_ms":([0-9.]+).*/\1/'
done | median)
echo "converge:  window ${window_ms} ms (median of 3 restarts), rt-render --progressive ${render_ms} ms" \
  "(median of 5) at ${w}x${h}, ratio $(awk -v a="$window_ms" -v b="$render_ms" 'BEGIN { printf "%.2f", a / b }')"
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
