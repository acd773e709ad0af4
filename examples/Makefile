# Experiments of the thesis, reproduced end to end with imukit's tools.
#   make -C examples demo     the main job on built-in example data
BIN ?= ../target/release
OUT ?= out
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: demo build clean

build:
	cargo build --release --quiet --bins

$(OUT):
	mkdir -p $(OUT)

# The thesis's square as its Arduino logger would have written it (MPU-9250 with the
# thesis's own calibration errors, a jittery 5 ms loop), captured back into SI units,
# and the bundled static log captured the same way.
demo: build | $(OUT)
	imu-sim square --sensor mpu9250 --format arduino7 --jitter 0.5 \
	  --truth $(OUT)/square-truth.csv --params $(OUT)/sensor.json > $(OUT)/SQUARE.TXT
	imu-capture --format arduino7 $(OUT)/SQUARE.TXT > $(OUT)/square.csv
	imu-capture --format arduino7 data/static-arduino7.txt > $(OUT)/static.csv
	@echo "first rows of $(OUT)/square.csv:"
	@head -4 $(OUT)/square.csv

clean:
	rm -rf $(OUT)
