#!/usr/bin/env bash
# Builds the seed corpora and runs one libFuzzer target for a bounded time.
#   tests/fuzz/run.sh BUILD_DIR parser|height_map SECONDS [extra libFuzzer flags]
# The working corpus lives in BUILD_DIR/fuzz-corpus/TARGET (kept between runs); findings are
# written to BUILD_DIR/fuzz-findings/. Exit status is non-zero on any crash, leak or timeout.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "$1" && pwd)"
target="$2"
seconds="$3"
shift 3

corpus="$build/fuzz-corpus/$target"
seeds="$build/fuzz-seeds/$target"
findings="$build/fuzz-findings"
mkdir -p "$corpus" "$seeds" "$findings"
case "$target" in
parser)
  dict="$root/tests/fuzz/rt.dict"
  find "$root/scenes" "$root/tests/seed-scenes" "$root/tests/hard" "$root/tests/fuzz/regressions" \
    -name '*.rt' -size -64k -exec cp -t "$seeds" {} + 2>/dev/null || true
  ;;
height_map)
  dict="$root/tests/fuzz/xpm.dict"
  find "$root/scenes" "$root/tests/seed-scenes" "$root/tests/xpm" "$root/tests/fuzz/regressions" \
    \( -name '*.xpm' -o -name '*.png' \) -size -64k -exec cp -t "$seeds" {} + 2>/dev/null || true
  ;;
*)
  echo "unknown target '$target' (parser or height_map)" >&2
  exit 2
  ;;
esac

# -timeout: one input may take at most 5 s; -rss_limit_mb bounds memory; leaks are reported by
# LeakSanitizer at exit of each input run (detect_leaks=1 is the default with ASan).
exec "$build/fuzz_$target" "$corpus" "$seeds" -dict="$dict" -max_total_time="$seconds" -timeout=5 \
  -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$findings/$target-" -print_final_stats=1 "$@"
