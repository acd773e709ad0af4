#!/usr/bin/env bash
# imu-noise allan against allantools on the same 6-column static file, in the same run:
# wall time and peak memory of whole processes, and the ratio.
#
#   bash benches/noise.sh [ROWS]     (default 10000000: 14 h at 200 Hz)
#
# The peer needs a Python with pandas and allantools (PEER_PY, default
# .peer-venv/bin/python) and ../shared/bench/peers.py.
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-10000000}
peer_py=${PEER_PY:-.peer-venv/bin/python}
peers=../shared/bench/peers.py
dir=bench-data
mkdir -p "$dir"
cargo build --release --quiet --bins
bin=target/release
csv="$dir/static-$rows.csv"
rate=200
if [ ! -s "$csv" ]; then
  secs=$(awk -v n="$rows" -v r="$rate" 'BEGIN { printf "%.6f", (n - 1) / r }')
  "$bin/imu-sim" static --duration "$secs" --sensor mpu9250 --rate "$rate" > "$csv"
fi
# allantools' octave taus: m = 2^k while 2m <= N.
taus=$(awk -v n="$rows" -v r="$rate" 'BEGIN { m = 1; s = ""; while (2 * m <= n) { s = s (s == "" ? "" : ",") m / r; m *= 2 } print s }')

run() { # NAME CMD... -> prints NAME wall_s peak_MB
  local name=$1; shift
  /usr/bin/time -o "$dir/time.out" -f '%e %M' "$@" > "$dir/$name.out" 2> "$dir/$name.err" || { cat "$dir/$name.err"; exit 1; }
  read -r s m < <(tail -1 "$dir/time.out")
  printf '%-40s %8.2f s %9.1f MB\n' "$name" "$s" "$(awk -v m="$m" 'BEGIN{print m/1024}')"
  eval "secs_$name=$s"
}
echo "$rows rows x 6 columns ($(du -m "$csv" | cut -f1) MB)"
run imukit_load "$bin/imu-noise" allan --taus 0.005 "$csv"
run imukit_octave "$bin/imu-noise" allan --taus "$taus" "$csv"
run imukit_default "$bin/imu-noise" allan "$csv"
if [ -x "$peer_py" ] && [ -f "$peers" ] && "$peer_py" -c 'import allantools, pandas' 2>/dev/null; then
  run allantools "$peer_py" "$peers" allan "$csv" --rate "$rate"
  cat "$dir/allantools.out"
  awk -v a="$secs_allantools" -v b="$secs_imukit_octave" 'BEGIN { printf "pandas load + allantools (6 columns) / imu-noise allan, same taus: %.1fx\n", a / b }'
  compute=$(sed -n 's/.*"compute": \([0-9.]*\).*/\1/p' "$dir/allantools.out")
  awk -v a="$compute" -v o="$secs_imukit_octave" -v l="$secs_imukit_load" 'BEGIN { c = o - l; printf "deviation itself: allantools %.2f s, imu-noise %.2f s (octave run minus a one-tau run): %.1fx\n", a, c, a / c }'
else
  echo "(no Python with pandas and allantools at $peer_py: peer skipped)"
fi
