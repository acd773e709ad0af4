#!/usr/bin/env bash
# Throughput of imu-capture (Arduino log -> canonical CSV) and of a canonical
# read-then-write passthrough, against `cat` (the I/O floor) and pandas on the same
# file in the same run; then the passthrough and pandas' read_csv once more on as many
# rows written by `imu-sim static` (longer floats). Prints wall time, peak memory,
# rows/s and ratios.
#
#   bash benches/io.sh [ROWS]        (default 1000000)
#
# pandas timings need a Python with pandas (PEER_PY, default .peer-venv/bin/python)
# and ../shared/bench/peers.py; without them those rows are skipped. pandas is timed two
# ways: the whole process (start-up and `import pandas` included, as /usr/bin/time sees
# it) and in-process (peers.py's perf_counter around read_csv alone, import excluded).
# BASE=DIR or BASE_REV=REV (see lib.sh) also times that build's passthrough in the same
# rounds and prints its ratios to pandas beside the new ones.
source "$(dirname "$0")/lib.sh"
rows=${1:-1000000}
peer_py=${PEER_PY:-.peer-venv/bin/python}
peers=../shared/bench/peers.py

log="$dir/arduino-$rows.txt"
csv="$dir/canonical-$rows.csv"
if [ ! -s "$log" ]; then
  # A deterministic Arduino-style log: slowly varying counts plus a little LCG noise.
  awk -v n="$rows" 'BEGIN { s = 12345; for (i = 0; i < n; i++) {
      line = "";
      for (k = 0; k < 6; k++) { s = (s * 1103515245 + 12345) % 2147483648;
        v = int(((k == 2) ? 16384 : 0) + 2000 * sin(i / 500 + k) + s % 64 - 32);
        line = line v "\t" }
      s = (s * 1103515245 + 12345) % 2147483648;
      print line (4 + s % 3) } }' > "$log"
fi
[ -s "$csv" ] || "$bin/imu-capture" --quiet --format arduino7 "$log" > "$csv"

# The same number of rows written by imu-sim static, the file the aim is set on.
sim=$(static_csv "$rows")

# Tasks by name: a command line (paths without spaces). Every round times each task
# once, so the ratios compare runs minutes apart no more than the tasks' own order;
# each task keeps its best wall time (bash's microsecond clock) and that run's peak
# memory. A pandas "read" run also gives read_csv's own time in-process (its JSON
# "load": import excluded), kept as TASK_inproc.
declare -A cmds secs mem
order=(cat capture passthrough passthrough_1thread passthrough_sim)
cmds[cat]="cat $csv"
cmds[capture]="$bin/imu-capture --quiet --format arduino7 $log"
cmds[passthrough]="$bin/imu-capture --quiet --format csv $csv"
# The same with formatting on the calling thread (the writer before it was pipelined).
cmds[passthrough_1thread]="env IMUKIT_THREADS=1 $bin/imu-capture --quiet --format csv $csv"
cmds[passthrough_sim]="$bin/imu-capture --quiet --format csv $sim"
base=$(baseline_bin)
if [ -n "$base" ]; then
  order+=(base_passthrough base_passthrough_sim)
  cmds[base_passthrough]="$base/imu-capture --quiet --format csv $csv"
  cmds[base_passthrough_sim]="$base/imu-capture --quiet --format csv $sim"
fi
have_peers=0
if [ -x "$peer_py" ] && [ -f "$peers" ] && "$peer_py" -c 'import pandas' 2>/dev/null; then
  have_peers=1
  order+=(pandas_read pandas_read_sim pandas_roundtrip)
  cmds[pandas_read]="$peer_py $peers read $csv"
  cmds[pandas_read_sim]="$peer_py $peers read $sim"
  cmds[pandas_roundtrip]="$peer_py $peers roundtrip $csv"
fi
for _ in 1 2 3; do
  for name in "${order[@]}"; do
    t0=$EPOCHREALTIME
    # shellcheck disable=SC2086
    /usr/bin/time -o "$dir/time.out" -f '%M' ${cmds[$name]} > "$dir/task.out" 2> /dev/null
    s=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN{printf "%.4f", b - a}')
    if less "$s" "${secs[$name]:-}"; then
      secs[$name]=$s
      mem[$name]=$(tail -1 "$dir/time.out")
    fi
    load=$(sed -n 's/.*"load": *\([0-9.eE+-]*\).*/\1/p' "$dir/task.out")
    if [ -n "$load" ] && less "$load" "${secs[${name}_inproc]:-}"; then
      secs[${name}_inproc]=$load
      mem[${name}_inproc]=$(tail -1 "$dir/time.out")
    fi
  done
done

size=$(du -m "$csv" | cut -f1)
printf '%s rows, canonical file %s MB\n' "$rows" "$size"
printf '%-34s %9s %10s %12s\n' task "wall s" "peak MB" "rows/s"
for k in cat capture passthrough passthrough_1thread base_passthrough pandas_read \
  pandas_read_inproc pandas_roundtrip passthrough_sim base_passthrough_sim pandas_read_sim_inproc; do
  [ -n "${secs[$k]:-}" ] || continue
  awk -v k="$k" -v s="${secs[$k]}" -v m="${mem[$k]}" -v n="$rows" \
    'BEGIN { printf "%-34s %9.3f %10.1f %12.3g\n", k, s, m / 1024, (s > 0 ? n / s : 0) }'
done
ratio() { awk -v a="${secs[$1]}" -v b="${secs[$2]}" -v l="$3" 'BEGIN { printf "%-60s %7.2fx\n", l, (b > 0 ? a / b : 0) }'; }
echo
ratio passthrough cat "passthrough time / cat time (I/O floor)"
ratio passthrough_1thread passthrough "one-thread passthrough time / pipelined passthrough time"
if [ "$have_peers" = 1 ]; then
  ratio pandas_roundtrip passthrough "pandas read+write time / passthrough time (aim >= 10)"
  ratio pandas_read passthrough "pandas read-only process time / passthrough time"
  ratio pandas_read_inproc passthrough "pandas read_csv in-process / passthrough time (aim >= 0.6)"
  ratio pandas_read_sim_inproc passthrough_sim "the same on the imu-sim static file (aim >= 0.6)"
  if [ -n "$base" ]; then
    ratio pandas_read_inproc base_passthrough "  the baseline build: pandas read_csv in-process / its passthrough"
    ratio pandas_read_sim_inproc base_passthrough_sim "  the same on the imu-sim static file"
  fi
  ratio pandas_read capture "pandas read-only time / imu-capture arduino7 time"
else
  echo "(pandas not found at $peer_py or $peers missing: peer ratios skipped)"
fi
