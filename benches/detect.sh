#!/usr/bin/env bash
# Rows per second of imu-detect on 10^6 rows, as a ratio to the canonical passthrough
# (imu-capture reading and writing the same file) in the same run. Aim: >= 50 %.
source "$(dirname "$0")/lib.sh"
rows=${1:-1000000}
csv="$dir/walk-$rows.csv"
[ -s "$csv" ] || "$bin/imu-sim" walk --steps "$((rows / 200 - 4))" --sensor mpu9250-calibrated | head -n "$((rows + 1))" > "$csv"
pass=$(best "$bin/imu-capture" -q --format csv "$csv")
for d in glrt aided; do
  s=$(best "$bin/imu-detect" --detector "$d" "$csv")
  awk -v d="$d" -v s="$s" -v p="$pass" -v n="$rows" 'BEGIN { printf "imu-detect --detector %-6s %6.2f s %10.3g rows/s, %4.0f%% of the passthrough (%.2f s)\n", d, s, n / s, 100 * p / s, p }'
done
