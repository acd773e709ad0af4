#!/usr/bin/env bash
# Rows per second of every imu-est model on 10^6 rows, as a ratio to the canonical
# passthrough (imu-capture reading and writing the same file) in the same run.
# Aim: point, const, line, quad and sg at >= 70 % of the passthrough's speed, rts >= 30 %.
# BASE=DIR: also time DIR/imu-est (a previous release build, e.g. a copy of
# target/release from an earlier commit) and print its ratio beside the new one.
source "$(dirname "$0")/lib.sh"
rows=${1:-1000000}
base=${BASE:-}
csv=$(static_csv "$rows")
pass=$(best "$bin/imu-capture" -q --format csv "$csv")
printf '%-28s %7s %12s %10s %10s\n' task "wall s" "rows/s" "vs pass" "baseline"
printf '%-28s %7.2f %12.3g %9.0f%%\n' passthrough "$pass" "$(awk -v n="$rows" -v s="$pass" 'BEGIN{print n/s}')" 100
for m in "point" "const -n 5" "line -n 5" "quad -n 5" "sg -n 9" "kalman" "rts"; do
  # shellcheck disable=SC2086
  s=$(best "$bin/imu-est" --model $m "$csv")
  b=""
  # shellcheck disable=SC2086
  [ -n "$base" ] && b=$(best "$base/imu-est" --model $m "$csv")
  awk -v m="$m" -v s="$s" -v p="$pass" -v n="$rows" -v b="$b" 'BEGIN {
    printf "%-28s %7.2f %12.3g %9.0f%%", "imu-est --model " m, s, n / s, 100 * p / s
    if (b != "") printf " %9.0f%%", 100 * p / b
    printf "\n" }'
done
