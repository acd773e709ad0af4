# Experiments of the thesis, reproduced end to end with imukit's tools.
#   make -C examples demo      the main job on built-in example data (about 10 s)
#   make -C examples figures   the thesis's figures: noise (3.6, 3.7), trajectories (3.10-3.25)
BIN ?= ../target/release
OUT ?= out
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: demo figures build clean

build:
	cargo build --release --quiet --bins

$(OUT):
	mkdir -p $(OUT)

# 1. The thesis's square as its Arduino logger would have written it (MPU-9250 with the
#    thesis's own calibration errors, a jittery 5 ms loop), captured back into SI units.
# 2. The 20-position calibration experiment (thesis 3.2.3), fitted and applied.
# 3. A 10-minute static run (thesis 3.2.1): the noise report and its verdicts.
demo: build | $(OUT)
	imu-sim square --sensor mpu9250 --format arduino7 --jitter 0.5 \
	  --truth $(OUT)/square-truth.csv --params $(OUT)/sensor.json > $(OUT)/SQUARE.TXT
	imu-capture --format arduino7 $(OUT)/SQUARE.TXT > $(OUT)/square.csv
	imu-sim multipos --positions 20 --hold 2 --sensor mpu9250 --seed 2 > $(OUT)/multipos.csv
	imu-calib fit --gyro-model full $(OUT)/multipos.csv > $(OUT)/calib.json
	imu-calib apply $(OUT)/calib.json $(OUT)/square.csv > $(OUT)/square-calibrated.csv
	imu-sim static --duration 600 --sensor mpu9250 --seed 3 > $(OUT)/static.csv
	imu-noise $(OUT)/static.csv > $(OUT)/noise.json
	@grep -E '"verdict"' $(OUT)/noise.json | sed 's/^ */noise: /'
	imu-capture --format arduino7 data/static-arduino7.txt > $(OUT)/bundled-static.csv
	@echo "first rows of $(OUT)/square-calibrated.csv:"
	@head -3 $(OUT)/square-calibrated.csv

figures: demo
	imu-noise hist --bins 40 $(OUT)/static.csv | imu-svg --plot hist --title "Noise histograms (thesis fig. 3.6)" > $(OUT)/hist.svg
	imu-noise acf --lags 50 --columns ax,gx $(OUT)/static.csv | imu-svg --plot acf --title "Autocorrelation (thesis fig. 3.7)" > $(OUT)/acf.svg
	imu-noise allan --fit --columns gx,gy,gz $(OUT)/static.csv | imu-svg --plot allan --title "Gyroscope Allan deviation" > $(OUT)/allan.svg
	imu-svg --plot time --columns ax,ay,az --stack --title "Calibrated square run" $(OUT)/square-calibrated.csv > $(OUT)/square-signals.svg
	imu-sim circle --sensor mpu9250 --seed 4 --truth $(OUT)/circle-truth.csv > $(OUT)/circle.csv
	imu-calib apply $(OUT)/calib.json $(OUT)/circle.csv > $(OUT)/circle-calibrated.csv
	# Thesis figures 3.10-3.25: raw integration and an ML block estimator against the references.
	imu-integrate --method thesis --2d --init-rest 1.5 $(OUT)/square-calibrated.csv > $(OUT)/square-raw-traj.csv
	imu-est --model const --n-accel 5 --n-gyro 1 $(OUT)/square-calibrated.csv | imu-integrate --method thesis --2d --init-rest 1.5 > $(OUT)/square-const5-traj.csv
	imu-svg --plot xy --overlay $(OUT)/square-truth.csv --label "raw (thesis scheme)" --label "ML const, n = 5 (thesis best)" \
	  $(OUT)/square-raw-traj.csv $(OUT)/square-const5-traj.csv --title "Square: estimates against the 0.6 m reference" > $(OUT)/square-traj.svg
	imu-integrate --init-rest 1.5 --2d $(OUT)/circle-calibrated.csv > $(OUT)/circle-raw-traj.csv
	imu-est --model rts $(OUT)/circle-calibrated.csv | imu-integrate --init-rest 1.5 --2d > $(OUT)/circle-rts-traj.csv
	imu-svg --plot xy --overlay $(OUT)/circle-truth.csv --label raw --label "RTS-smoothed signals" \
	  $(OUT)/circle-raw-traj.csv $(OUT)/circle-rts-traj.csv --title "Circle: estimates against the r = 0.22 m reference" > $(OUT)/circle-traj.svg
	@ls -1 $(OUT)/*.svg

clean:
	rm -rf $(OUT)
