#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 30) with libFuzzer through
# `cargo fuzz` (nightly toolchain), seeded from the golden cases in tests/cmd.
# Usage: fuzz/run.sh [SECONDS]. Exit 1 on the first crash, with its input kept
# under fuzz/artifacts/<target>/. SANITIZER=none builds without AddressSanitizer (the
# code is safe Rust but for two libc calls; 3-5x the executions per second) and with
# debug assertions, so an integer overflow is a crash too.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-30}"
targets=(table_reader capture arduino documents numbers)

# Seed corpora (rebuilt each run; libFuzzer adds what it finds beside them).
for t in "${targets[@]}"; do mkdir -p "corpus/$t"; done
for f in ../tests/cmd/*.stdin; do
  name=$(basename "$f" .stdin)
  head -c 8192 "$f" > "corpus/table_reader/$name"
  head -c 8192 "$f" > "corpus/arduino/$name"
  # The capture target's first byte picks the format: one seed per format.
  for k in 0 1 2 3 4; do
    { printf "\\x$(printf %02x "$k")"; head -c 8192 "$f"; } > "corpus/capture/$name-$k"
  done
done
find ../tests/cmd ../examples -name '*.json' -size -64k 2>/dev/null | while read -r f; do
  cp "$f" "corpus/documents/$(echo "$f" | tr '/.' '__')"
done
# Numbers: the forms a table holds, and ones near them.
for n in 0.0 -0.0 0.005 9.80665 -0.0013323124061025418 0.10 1e-7 10.0 1e16 " 2.5" +1.5 \
    9007199254740993.0 4503599627370496.5 0.000012345678901234567; do
  printf '%s' "$n" > "corpus/numbers/$(echo "$n" | tr -c '0-9a-z' '_')"
done
printf ',start,end\nx_p,0,10\nx_a,10,20\ny_p,20,30\ny_a,30,40\nz_p,40,50\nz_a,50,60\nx_rot,60,70\ny_rot,70,80\nz_rot,80,90\n' \
  > corpus/documents/sections.csv

sanitizer="${SANITIZER:-address}"
flags=(--release -s "$sanitizer")
[ "$sanitizer" = none ] && flags+=(-a)
cargo +nightly fuzz build "${flags[@]}"
for t in "${targets[@]}"; do
  echo "== $t: ${seconds} s"
  cargo +nightly fuzz run "${flags[@]}" "$t" "corpus/$t" -- \
    -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 2>&1 \
    | grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|==|SUMMARY|Done)' || true
  if [ -n "$(ls -A "artifacts/$t" 2>/dev/null)" ]; then
    echo "fuzz target $t found a failing input: fuzz/artifacts/$t/" >&2
    exit 1
  fi
done
