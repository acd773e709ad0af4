#!/usr/bin/env bash
# imu-svg on a 10^7-row time series (aim: under 5 s, SVG under 2 MB), beside the time
# to read the same file with cat.
set -euo pipefail
cd "$(dirname "$0")/.."
rows=${1:-10000000}
cargo build --release --quiet --bins
bin=target/release
dir=bench-data
mkdir -p "$dir"
csv="$dir/static-$rows.csv"
[ -s "$csv" ] || "$bin/imu-sim" static --duration "$(awk -v n="$rows" 'BEGIN{printf "%.6f", (n-1)/200}')" --sensor mpu9250 > "$csv"
/usr/bin/time -o "$dir/time.out" -f '%e %M' cat "$csv" > /dev/null
read -r cat_s _ < "$dir/time.out"
for cols in ax ax,ay,az,gx,gy,gz; do
  /usr/bin/time -o "$dir/time.out" -f '%e %M' "$bin/imu-svg" --plot time --stack --columns "$cols" "$csv" > "$dir/series.svg"
  read -r s m < "$dir/time.out"
  size=$(wc -c < "$dir/series.svg")
  awk -v c="$cols" -v s="$s" -v m="$m" -v z="$size" -v cs="$cat_s" -v n="$rows" \
    'BEGIN { printf "%d rows, columns %-18s %6.2f s (%5.1fx cat), %6.1f MB peak, SVG %.0f kB\n", n, c, s, s / cs, m / 1024, z / 1024 }'
done
