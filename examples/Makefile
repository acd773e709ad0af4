# Experiments of the thesis, reproduced end to end with imukit's tools.
#   make -C examples demo      the main job on built-in example data (about 10 s)
#   make -C examples figures   the noise figures (thesis 3.6, 3.7) and the references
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
	imu-sim circle --sensor ideal --truth $(OUT)/circle-truth.csv > /dev/null
	imu-svg --plot xy --label square $(OUT)/square-truth.csv --title "Reference square (0.6 m)" > $(OUT)/square-truth.svg
	imu-svg --plot xy --label circle $(OUT)/circle-truth.csv --title "Reference circle (r = 0.22 m)" > $(OUT)/circle-truth.svg
	@ls -1 $(OUT)/*.svg

clean:
	rm -rf $(OUT)
