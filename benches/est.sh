#!/usr/bin/env bash
# Rows per second of every imu-est model on 10^6 rows, as a ratio to the canonical
# passthrough (imu-capture reading and writing the same file) in the same run.
# Aim: point, const, line, quad and sg at >= 70 % of the passthrough's speed, rts >= 30 %.
# BASE=DIR: also time DIR/imu-est (a previous release build, e.g. a copy of
# target/release from an earlier commit) and print its ratio beside the new one.
# Each model's runs alternate with the passthrough's (and the baseline's), best of
# $RUNS each: this machine's speed drifts from minute to minute, and a passthrough
# timed minutes earlier would skew the ratio.
source "$(dirname "$0")/lib.sh"
rows=${1:-1000000}
base=${BASE:-}
csv=$(static_csv "$rows")
pass_cmd=("$bin/imu-capture" -q --format csv "$csv")
printf '%-28s %7s %12s %10s %10s %8s\n' task "wall s" "rows/s" "vs pass" "baseline" "pass s"
for m in "point" "const -n 5" "line -n 5" "quad -n 5" "sg -n 9" "kalman" "rts"; do
  p="" s="" b=""
  for _ in $(seq "${RUNS:-3}"); do
    p=$(smaller "$p" "$(RUNS=1 best "${pass_cmd[@]}")")
    # shellcheck disable=SC2086
    s=$(smaller "$s" "$(RUNS=1 best "$bin/imu-est" --model $m "$csv")")
    # shellcheck disable=SC2086
    [ -n "$base" ] && b=$(smaller "$b" "$(RUNS=1 best "$base/imu-est" --model $m "$csv")")
  done
  awk -v m="$m" -v s="$s" -v p="$p" -v n="$rows" -v b="$b" 'BEGIN {
    printf "%-28s %7.2f %12.3g %9.0f%%", "imu-est --model " m, s, n / s, 100 * p / s
    if (b != "") printf " %9.0f%%", 100 * p / b; else printf " %10s", ""
    printf " %8.2f\n", p }'
done
