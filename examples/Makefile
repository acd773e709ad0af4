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

# Capture the bundled Arduino log (thesis 3.1.3 format) into the canonical table.
demo: build | $(OUT)
	imu-capture --format arduino7 data/static-arduino7.txt > $(OUT)/static.csv
	@echo "first rows of $(OUT)/static.csv:"
	@head -4 $(OUT)/static.csv

clean:
	rm -rf $(OUT)
