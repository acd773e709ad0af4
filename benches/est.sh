#!/usr/bin/env bash
# Rows per second of every imu-est model on 10^6 rows, as a ratio to the canonical
# passthrough (imu-capture reading and writing the same file) in the same run.
# Aim: point, const, line, quad and sg at >= 70 % of the passthrough's speed, rts >= 30 %.
# BASE=DIR (an earlier release build's folder) or BASE_REV=REV (a commit or tag, built
# once, see lib.sh): also time that build's imu-est and its own passthrough in the same
# rounds and print its wall time and its share of this build's passthrough's speed
# and of its own (the old ratio, as that build measured it).
# Each model's runs alternate with the passthrough's (and the baseline's), best of
# $RUNS (five unless set) each: this machine's speed drifts from minute to minute,
# and a passthrough timed minutes earlier would skew the ratio.
source "$(dirname "$0")/lib.sh"
rows=${1:-1000000}
base=$(baseline_bin)
csv=$(static_csv "$rows")
pass_cmd=("$bin/imu-capture" -q --format csv "$csv")
base_pass=()
[ -n "$base" ] && base_pass=("$base/imu-capture" -q --format csv "$csv")
printf '%-28s %7s %12s %8s %8s %8s %9s %9s\n' task "wall s" "rows/s" "vs pass" "pass s" \
  "base s" "vs pass" "vs own"
for m in "point" "const -n 5" "line -n 5" "quad -n 5" "sg -n 9" "kalman" "rts"; do
  p="" s="" b="" bp=""
  for _ in $(seq "${RUNS:-5}"); do
    p=$(smaller "$p" "$(RUNS=1 best "${pass_cmd[@]}")")
    # shellcheck disable=SC2086
    s=$(smaller "$s" "$(RUNS=1 best "$bin/imu-est" --model $m "$csv")")
    if [ -n "$base" ]; then
      bp=$(smaller "$bp" "$(RUNS=1 best "${base_pass[@]}")")
      # shellcheck disable=SC2086
      b=$(smaller "$b" "$(RUNS=1 best "$base/imu-est" --model $m "$csv")")
    fi
  done
  awk -v m="$m" -v s="$s" -v p="$p" -v n="$rows" -v b="$b" -v bp="$bp" 'BEGIN {
    printf "%-28s %7.2f %12.3g %7.0f%% %8.2f", "imu-est --model " m, s, n / s, 100 * p / s, p
    if (b != "") printf " %8.2f %8.0f%% %8.0f%%", b, 100 * p / b, 100 * bp / b
    printf "\n" }'
done
