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

# less A B : whether time A is below B, either possibly empty (an empty B is beaten
# by any A, an empty A beats nothing).
less() { [ -n "$1" ] && { [ -z "$2" ] || awk -v a="$1" -v b="$2" 'BEGIN{exit !(a<b)}'; }; }

# smaller A B : the smaller of two times, either possibly empty.
smaller() {
  if less "$2" "$1"; then echo "$2"; else echo "$1"; fi
}

# baseline_bin : the folder of the build to time beside this one, or nothing. BASE=DIR
# names a folder holding an earlier release build's binaries; BASE_REV=REV (a commit
# or tag) builds that revision once, from `git archive`, into bench-data/base-REV/bin
# (the build shares bench-data/base-target, so a second revision rebuilds only
# imukit). Messages go to stderr. A build that fails returns 1 and leaves nothing
# behind, so `base=$(baseline_bin)` stops the script (command substitutions run
# without -e, and would otherwise go on to copy a previous revision's binaries).
baseline_bin() {
  if [ -n "${BASE:-}" ]; then
    echo "$BASE"
    return
  fi
  [ -n "${BASE_REV:-}" ] || return 0
  local rev
  rev=$(git rev-parse --short "${BASE_REV}^{commit}") || return 1
  local tree="$dir/base-$rev"
  if [ ! -x "$tree/bin/imu-capture" ]; then
    echo "building the baseline $BASE_REV ($rev) into $tree/bin ..." >&2
    rm -rf "$tree" && mkdir -p "$tree/src" "$tree/bin"
    if ! git archive "$rev" | tar -x -C "$tree/src" ||
      ! (cd "$tree/src" && CARGO_TARGET_DIR="$PWD/../../base-target" \
        cargo build --release --quiet --locked --bins) >&2; then
      echo "building the baseline $BASE_REV failed" >&2
      rm -rf "$tree"
      return 1
    fi
    find "$dir/base-target/release" -maxdepth 1 -type f -name 'imu*' -perm -u+x \
      -exec cp {} "$tree/bin/" \;
    rm -rf "$tree/src"
  fi
  echo "$tree/bin"
}
