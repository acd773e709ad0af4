#!/usr/bin/env bash
# One hour of a 200 Hz foot-mounted walk (720,000 rows) through imu-integrate: the
# plain strapdown, the filter, and filter + smoother, with wall time and peak memory,
# beside the canonical passthrough (imu-capture reading and writing the same file).
# Aims: --zupt --smooth within 3x of the passthrough's time, --sd within 5x, in less
# memory than the input text and the states. Each mode's runs alternate with the
# passthrough's, best of five each: the ratios are what the issue checks, this
# machine's speed drifts from minute to minute, and a passthrough timed minutes
# earlier would skew them. BASE=DIR or BASE_REV=REV (see lib.sh) also times that build
# and its own passthrough in the same rounds, and prints its time and ratio beside.
source "$(dirname "$0")/lib.sh"
RUNS=${RUNS:-5}
rows=${1:-720000}
csv="$dir/walk-labelled-$rows.csv"
if [ ! -s "$csv" ]; then
  # About 200 samples a stride at 200 Hz, after a two-second rest: enough strides
  # for $rows rows, cut there.
  "$bin/imu-sim" walk --steps "$((rows / 200 + 10))" --sensor mpu9250-calibrated \
    | head -n "$((rows + 1))" | "$bin/imu-detect" --preset foot > "$csv"
fi
have=$(($(wc -l < "$csv") - 1))
[ "$have" -eq "$rows" ] || echo "note: $csv has $have rows, not $rows" >&2
# peak CMD... : peak resident memory (MB) of one run.
peak() {
  /usr/bin/time -o "$dir/mem.out" -f '%M' "$@" > /dev/null 2>&1
  awk '{ printf "%.0f", $1 / 1024 }' "$dir/mem.out"
}
pass_cmd=("$bin/imu-capture" -q --format csv "$csv")
base=$(baseline_bin)
base_pass=()
[ -n "$base" ] && base_pass=("$base/imu-capture" -q --format csv "$csv")
printf "passthrough (peak)                         %6s MB\n" "$(peak "${pass_cmd[@]}")"
for mode in "" "--zupt" "--zupt --smooth" "--zupt --smooth --sd"; do
  p="" s="" b="" bp=""
  for _ in $(seq "$RUNS"); do
    p=$(smaller "$p" "$(RUNS=1 best "${pass_cmd[@]}")")
    # shellcheck disable=SC2086
    s=$(smaller "$s" "$(RUNS=1 best "$bin/imu-integrate" $mode "$csv")")
    if [ -n "$base" ]; then
      bp=$(smaller "$bp" "$(RUNS=1 best "${base_pass[@]}")")
      # shellcheck disable=SC2086
      b=$(smaller "$b" "$(RUNS=1 best "$base/imu-integrate" $mode "$csv")")
    fi
  done
  # shellcheck disable=SC2086
  m=$(peak "$bin/imu-integrate" $mode "$csv")
  awk -v d="imu-integrate $mode" -v s="$s" -v p="$p" -v m="$m" -v b="$b" -v bp="$bp" 'BEGIN {
    printf "%-33s %6.2f s %6s MB  %5.1fx the passthrough (%.2f s)", d, s, m, s / p, p
    if (b != "") printf "  baseline %.2f s: %.1fx, %.1fx its own", b, b / p, b / bp
    printf "\n" }'
done
# The filter and smoother alone, in memory (no table I/O), for where the time goes.
cargo build --release --quiet --example zupt_rate
target/release/examples/zupt_rate "$csv"
