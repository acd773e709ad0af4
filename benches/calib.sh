#!/usr/bin/env bash
# imu-calib fit on a 30-minute multi-position recording at 200 Hz (200 positions),
# printed beside a canonical passthrough of the same file (reading and writing it).
source "$(dirname "$0")/lib.sh"
csv="$dir/multipos-30min.csv"
[ -s "$csv" ] || "$bin/imu-sim" multipos --positions 200 --hold 7.5 --sensor mpu9250 --seed 2 > "$csv"
rows=$(($(wc -l < "$csv") - 1))
pass=$(best "$bin/imu-capture" -q "$csv")
acc=$(best "$bin/imu-calib" fit "$csv")
full=$(best "$bin/imu-calib" fit --gyro-model full "$csv")
echo "$rows rows (30 min at 200 Hz, 200 positions)"
printf '%-44s %6.2f s\n' "passthrough (imu-capture)" "$pass" "imu-calib fit (frosio + gyro offset)" "$acc" "imu-calib fit --gyro-model full" "$full"
awk -v a="$full" -v p="$pass" 'BEGIN { printf "fit --gyro-model full / passthrough: %.2fx (aim: fit under 1 s)\n", a / p }'
