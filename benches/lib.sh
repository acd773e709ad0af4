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
