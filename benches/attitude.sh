#!/usr/bin/env bash
# imu-attitude's throughput: 10⁶ rows of a 200 Hz walk through each filter, against
# the canonical passthrough (imu-capture reading and writing the same file) in the same
# run, and against imufusion called from Python per sample (../shared/bench/peers.py,
# when a Python with numpy, pandas and imufusion is given as PEER_PY).
# Aims: VQF at >= 50 % of the passthrough's rows per second, >= 10x imufusion's
# per-sample rate (the in-memory figure of examples/attitude_rate.rs against
# imufusion's compute time).
source "$(dirname "$0")/lib.sh"
rows=${1:-1000000}
csv="$dir/walk-$rows.csv"
if [ ! -s "$csv" ]; then
  # ~200 rows a step at 200 Hz; a few more steps than needed, then cut to size.
  "$bin/imu-sim" walk --steps "$((rows / 180 + 10))" --sensor mpu9250-calibrated \
    | head -n "$((rows + 1))" > "$csv"
fi
pass=$(best "$bin/imu-capture" -q --format csv "$csv")
awk -v s="$pass" -v n="$rows" 'BEGIN { printf "%-34s %6.2f s %9.0f rows/s\n", "passthrough", s, n / s }'
for mode in "" "--bias" "--filter madgwick" "--filter mahony" "--offline"; do
  # shellcheck disable=SC2086
  s=$(best "$bin/imu-attitude" $mode "$csv")
  awk -v d="imu-attitude $mode" -v s="$s" -v p="$pass" -v n="$rows" \
    'BEGIN { printf "%-34s %6.2f s %9.0f rows/s  %5.0f %% of the passthrough\n", d, s, n / s, 100 * p / s }'
done
# The filters alone, in memory (no parsing or formatting): the per-sample figure.
rate=$(cargo run --quiet --release --example attitude_rate -- "$csv")
echo "$rate"
vqf_ns=$(awk '$1 == "vqf" { print $2 }' <<< "$rate")
peers=../shared/bench/peers.py
if [ -n "${PEER_PY:-}" ] && [ -f "$peers" ]; then
  # The rows peers.py actually read (its own count), not the size asked for.
  "$PEER_PY" "$peers" fusion "$csv" | awk -v v="$vqf_ns" '{
    match($0, /"compute": [0-9.]+/); c = substr($0, RSTART + 11, RLENGTH - 11);
    match($0, /"rows": [0-9]+/); n = substr($0, RSTART + 8, RLENGTH - 8);
    ns = 1e9 * c / n;
    printf "%-34s %6.2f s %9.0f rows/s  (compute alone, %.0f ns/sample: %.1fx VQF'"'"'s time)\n",
      "imufusion from Python", c, n / c, ns, ns / v }'
fi
