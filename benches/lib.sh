# Shared by the benchmark scripts: build, the data folder, and timing helpers.
# shellcheck shell=bash
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo build --release --quiet --bins
bin=target/release
dir=bench-data
mkdir -p "$dir"

# best CMD... : the best wall time (s) of $RUNS runs (three unless set), output
# discarded.
best() {
  local b=""
  for _ in $(seq "${RUNS:-3}"); do
    /usr/bin/time -o "$dir/time.out" -f '%e' "$@" > /dev/null 2>&1
    local s; s=$(tail -1 "$dir/time.out")
    if [ -z "$b" ] || awk -v a="$s" -v b="$b" 'BEGIN{exit !(a<b)}'; then b=$s; fi
  done
  echo "$b"
}

# static_csv ROWS : the path of ROWS rows written by `imu-sim static` (200 Hz,
# mpu9250), made once.
static_csv() {
  local csv="$dir/est-$1.csv"
  [ -s "$csv" ] || "$bin/imu-sim" static \
    --duration "$(awk -v n="$1" 'BEGIN{printf "%.6f", (n-1)/200}')" --sensor mpu9250 > "$csv"
  echo "$csv"
}
