#!/usr/bin/env bash
# The study's design, shared by the Makefile and the Snakefile: what each subject and
# session is. `study.sh sensor SUBJECT` prints the subject's sensor preset; `study.sh
# motion SESSION` the session's motion and its imu-sim and imu-detect arguments;
# `study.sh seed SUBJECT SESSION` the simulation seed.
set -euo pipefail
case "$1" in
  sensor) # Odd subjects wear an uncalibrated MPU-9250, even ones a calibrated one.
    if [ $((10#$2 % 2)) = 1 ]; then echo mpu9250; else echo mpu9250-calibrated; fi ;;
  motion) # Sessions 1-2: the thesis's square on a table; 3-4: a foot-mounted walk.
    case "$2" in
      1|2) echo "square|--detector aided --window 0.2" ;;
      *) echo "walk --steps 20|--preset foot" ;;
    esac ;;
  seed) echo $((10#$2 * 10 + $3)) ;;
  *) echo "study.sh: sensor|motion|seed" >&2; exit 2 ;;
esac
