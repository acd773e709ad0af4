# Experiments of the thesis, reproduced end to end with imukit's tools.
#   make -C examples demo      the main job, end to end, on generated data (about 10 s)
#   make -C examples figures   the thesis's figures: noise (3.6, 3.7), trajectories (3.10-3.25)
# PROFILE=dev reuses the build of `cargo test` (CI does; the tools are optimised there too).
PROFILE ?= release
BIN ?= ../target/$(if $(filter dev,$(PROFILE)),debug,$(PROFILE))
OUT ?= out
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: demo figures build clean

build:
	cargo build --profile $(PROFILE) --quiet --bins

$(OUT):
	mkdir -p $(OUT)

# imu-eval's RMSE, final error and final error as % of the distance, on one line.
# $(call report,LABEL,TRUTH,TRAJECTORY)
report = imu-eval $(2) $(3) | awk -F': ' -v label="$(1)" \
  '/"rmse"/ {r=$$2} /"final_error"/ {f=$$2} /"final_error_pct"/ {p=$$2} \
   END {gsub(/,/,"",r); gsub(/,/,"",f); gsub(/,/,"",p); \
        printf "  %-52s RMSE %7.4f m   final %7.4f m  (%5.2f %% of the path)\n", label, r, f, p}'

# The main job, end to end, on generated data:
# 1. The thesis's square (0.6 m, 1 s pauses) as its Arduino logger would have written it
#    (MPU-9250 with the thesis's own calibration errors, a jittery 5 ms loop), captured
#    back into SI units.
# 2. The 20-position calibration experiment (thesis 3.2.3), fitted and applied.
# 3. A static run (thesis 3.2.1): the noise report and its verdicts.
# 4. Trajectories: the thesis's pipeline (planar, offsets from the rest, with and without
#    its best ML estimator), then rests detected, zero-velocity updates and smoothing;
#    the same for the 0.22 m circle. Each stage's error against the truth is printed.
demo: build | $(OUT)
	imu-sim square --sensor mpu9250 --format arduino7 --jitter 0.5 \
	  --truth $(OUT)/square-truth.csv --params $(OUT)/sensor.json > $(OUT)/SQUARE.TXT
	imu-capture --format arduino7 $(OUT)/SQUARE.TXT > $(OUT)/square.csv
	imu-sim multipos --positions 20 --hold 2 --sensor mpu9250 --seed 2 > $(OUT)/multipos.csv
	imu-calib fit --gyro-model full $(OUT)/multipos.csv > $(OUT)/calib.json
	imu-calib apply $(OUT)/calib.json $(OUT)/square.csv > $(OUT)/square-calibrated.csv
	imu-sim static --duration 300 --sensor mpu9250 --seed 3 > $(OUT)/static.csv
	imu-calib apply $(OUT)/calib.json $(OUT)/static.csv | imu-noise > $(OUT)/noise.json
	@grep -E '"verdict"' $(OUT)/noise.json | sed 's/^ */noise: /'
	imu-capture --format arduino7 data/static-arduino7.txt > $(OUT)/bundled-static.csv
	imu-integrate --method thesis --2d --init-rest 1.5 $(OUT)/square.csv > $(OUT)/square-thesis-raw.csv
	imu-integrate --method thesis --2d --init-rest 1.5 $(OUT)/square-calibrated.csv > $(OUT)/square-thesis.csv
	imu-est --model const --n-accel 5 --n-gyro 1 $(OUT)/square-calibrated.csv \
	  | imu-integrate --method thesis --2d --init-rest 1.5 > $(OUT)/square-thesis-const5.csv
	imu-detect --detector aided --window 0.2 $(OUT)/square-calibrated.csv > $(OUT)/square-labelled.csv
	imu-integrate --zupt $(OUT)/square-labelled.csv > $(OUT)/square-zupt.csv
	imu-integrate --zupt --smooth --sd --noise $(OUT)/noise.json $(OUT)/square-labelled.csv > $(OUT)/square-smooth.csv
	imu-sim circle --sensor mpu9250 --seed 4 --truth $(OUT)/circle-truth.csv > $(OUT)/circle.csv
	imu-calib apply $(OUT)/calib.json $(OUT)/circle.csv > $(OUT)/circle-calibrated.csv
	imu-integrate --method thesis --2d --init-rest 1.5 $(OUT)/circle-calibrated.csv > $(OUT)/circle-thesis.csv
	imu-integrate --zupt --smooth $(OUT)/circle-calibrated.csv > $(OUT)/circle-smooth.csv
	@echo "square, side 0.6 m (the thesis's experiment):"
	@$(call report,thesis pipeline on the raw capture,$(OUT)/square-truth.csv,$(OUT)/square-thesis-raw.csv)
	@$(call report,thesis pipeline after imu-calib,$(OUT)/square-truth.csv,$(OUT)/square-thesis.csv)
	@$(call report,thesis pipeline with ML const n = 5,$(OUT)/square-truth.csv,$(OUT)/square-thesis-const5.csv)
	@$(call report,imu-detect | imu-integrate --zupt,$(OUT)/square-truth.csv,$(OUT)/square-zupt.csv)
	@$(call report,imu-detect | imu-integrate --zupt --smooth,$(OUT)/square-truth.csv,$(OUT)/square-smooth.csv)
	@echo "circle, radius 0.22 m, rests only at start and end:"
	@$(call report,thesis pipeline after imu-calib,$(OUT)/circle-truth.csv,$(OUT)/circle-thesis.csv)
	@$(call report,imu-integrate --zupt --smooth (built-in detector),$(OUT)/circle-truth.csv,$(OUT)/circle-smooth.csv)

figures: demo
	imu-noise hist --bins 40 $(OUT)/static.csv | imu-svg --plot hist --title "Noise histograms (thesis fig. 3.6)" > $(OUT)/hist.svg
	imu-noise acf --lags 50 --columns ax,gx $(OUT)/static.csv | imu-svg --plot acf --title "Autocorrelation (thesis fig. 3.7)" > $(OUT)/acf.svg
	imu-noise allan --fit --columns gx,gy,gz $(OUT)/static.csv | imu-svg --plot allan --title "Gyroscope Allan deviation" > $(OUT)/allan.svg
	imu-svg --plot time --columns ax,ay,az --stack --title "Calibrated square run" $(OUT)/square-calibrated.csv > $(OUT)/square-signals.svg
	# Thesis figures 3.10-3.25: raw integration and an ML block estimator against the references.
	imu-integrate --method thesis --2d --init-rest 1.5 $(OUT)/square-calibrated.csv > $(OUT)/square-raw-traj.csv
	imu-est --model const --n-accel 5 --n-gyro 1 $(OUT)/square-calibrated.csv | imu-integrate --method thesis --2d --init-rest 1.5 > $(OUT)/square-const5-traj.csv
	imu-svg --plot xy --overlay $(OUT)/square-truth.csv --label "raw (thesis scheme)" --label "ML const, n = 5 (thesis best)" \
	  --label "zero-velocity updates + RTS" \
	  $(OUT)/square-raw-traj.csv $(OUT)/square-const5-traj.csv $(OUT)/square-smooth.csv --title "Square: estimates against the 0.6 m reference" > $(OUT)/square-traj.svg
	imu-integrate --init-rest 1.5 --2d $(OUT)/circle-calibrated.csv > $(OUT)/circle-raw-traj.csv
	imu-est --model rts $(OUT)/circle-calibrated.csv | imu-integrate --init-rest 1.5 --2d > $(OUT)/circle-rts-traj.csv
	imu-svg --plot xy --overlay $(OUT)/circle-truth.csv --label raw --label "RTS-smoothed signals" \
	  --label "zero-velocity updates + RTS" \
	  $(OUT)/circle-raw-traj.csv $(OUT)/circle-rts-traj.csv $(OUT)/circle-smooth.csv --title "Circle: estimates against the r = 0.22 m reference" > $(OUT)/circle-traj.svg
	@ls -1 $(OUT)/*.svg

clean:
	rm -rf $(OUT)
