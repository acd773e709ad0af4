#!/usr/bin/env bash
# imu-fuse on five minutes of the 32-IMU board turning at 200 Hz (60,000 rows × 193
# columns), beside the canonical passthrough of the same file (imu-capture reading and
# writing it).
source "$(dirname "$0")/lib.sh"
seconds=${1:-300}
csv="$dir/array-grid-$seconds.csv"
# A turntable of `seconds` s: turns of 4 s, 1 s rests.
[ -s "$csv" ] || "$bin/imu-sim" array --geometry grid4x4x2 circle --turns "$((seconds / 4))" --period 4 --rest 1 > "$csv"
rows=$(($(wc -l < "$csv") - 1))
pass=$(best "$bin/imu-capture" -q --format csv "$csv")
for extra in "" "--sd"; do
  # shellcheck disable=SC2086
  s=$(best "$bin/imu-fuse" --geometry grid4x4x2 $extra "$csv")
  awk -v d="imu-fuse $extra" -v s="$s" -v p="$pass" -v n="$rows" \
    'BEGIN { printf "%-16s %6.2f s %9.0f rows/s  %5.2fx the passthrough (%.2f s)\n", d, s, n / s, s / p, p }'
done
