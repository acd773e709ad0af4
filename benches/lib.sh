# Shared by the benchmark scripts: build, the data folder, and timing helpers.
# shellcheck shell=bash
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo build --release --quiet --bins
bin=target/release
dir=bench-data
mkdir -p "$dir"

# best CMD... : the best wall time (s) of $RUNS runs (three unless set), output
# discarded. Timed by bash's microsecond clock: /usr/bin/time's 10 ms steps are 3 %
# of a 0.3 s run.
best() {
  local b=""
  for _ in $(seq "${RUNS:-3}"); do
    local t0=$EPOCHREALTIME
    "$@" > /dev/null 2>&1
    local s; s=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN{printf "%.4f", b - a}')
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

# smaller A B : the smaller of two times, either possibly empty.
smaller() {
  if [ -z "$1" ] || awk -v a="$2" -v b="$1" 'BEGIN{exit !(a<b)}'; then echo "$2"; else echo "$1"; fi
}
