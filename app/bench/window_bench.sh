# Sourced by the window benchmarks (preview_frames.sh, drag_frames.sh): a private Xvfb on a free
# display, and the percentiles of a frame log (rt-preview --frame-log).

# Starts Xvfb (its output to $1), exports DISPLAY; $xvfb is its pid.
start_xvfb() {
  local display=""
  for n in $(seq 150 250); do
    if [ ! -e "/tmp/.X$n-lock" ]; then display=":$n"; break; fi
  done
  Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp -noreset >"$1" 2>&1 &
  xvfb=$!
  export DISPLAY=$display
  sleep 1
}

# Percentiles of the frame_ms column of rows whose t_ms lies in [$2, $3) of log $1.
stats() {
  awk -F, -v from="$2" -v to="$3" 'NR > 1 && $1 >= from && $1 < to { print $2 }' "$1" | sort -n |
    awk '{ v[NR] = $1 } END { if (NR == 0) { print "no frames"; exit }
      m = v[int((NR + 1) / 2)]; p = v[int(NR * 0.99 + 0.999)]; if (p == "") p = v[NR];
      printf "%d frames, median %.1f ms, 99th percentile %.1f ms\n", NR, m, p }'
}
