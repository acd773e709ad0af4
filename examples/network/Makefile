# The thesis's open question, answered for the MPU-9250: which sensor network (how many
# sensors, what geometry) reaches a target precision of the trajectory?
#   make -C examples/network          the report, the figures and a fused array on the turntable
# PROFILE=dev reuses the build of `cargo test` (CI does; the tools are optimised there too).
PROFILE ?= release
BIN ?= ../../target/$(if $(filter dev,$(PROFILE)),debug,$(PROFILE))
OUT ?= out
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: all build clean

all: build | $(OUT)
	@echo "== 1. MPU-9250 white noise (datasheet), 10 s of free inertial navigation, 1 cm:"
	@imu-design --horizon 10 --target-pos 0.01
	@echo "== 2. The same with the residual biases of a good calibration (0.3 mg, 0.003 °/s), independent:"
	@imu-design --horizon 10 --target-pos 0.01 --ba 0.003 --bg 5e-5
	@echo "== 3. ... and shared by all sensors (a common-mode error does not average):"
	@imu-design --horizon 10 --target-pos 0.01 --ba 0.003 --bg 5e-5 --shared-bias
	@echo "== 4. Zero-velocity updates every second (a walking foot) bound the horizon:"
	@imu-design --horizon 10 --zupt-every 1 --target-pos 0.001 --ba 0.003 --bg 5e-5 --shared-bias
	@echo "== 5. Geometry: the 32-IMU board's bound on ω is the gyro average up to 35 rad/s;"
	@echo "      a 1 m tetrahedron spinning at 20 rad/s lets the accelerometers add to it:"
	@imu-design --geometry grid4x4x2 --omega 0,0,35 --horizon 10 | tail -4
	@imu-design --geometry tetra --spacing 1 --omega 0,0,20 --horizon 10 | tail -4
	@echo "== 6. Monte Carlo check of the prediction (200 runs of N = 16, every term):"
	@imu-design --horizon 10 -n 16 --ba 0.003 --bg 5e-5 --ka 1e-4 --kg 1e-5 --mc 200 | tail -1
	imu-design --horizon 10 --sweep n > $(OUT)/by-n.csv
	imu-design --horizon 60 -n 32 --ba 0.003 --bg 5e-5 --shared-bias --sweep horizon > $(OUT)/by-horizon.csv
	imu-svg --plot loglog --columns total,velocity_random_walk,angle_random_walk \
	  --ylabel "position σ after 10 s (m)" --title "MPU-9250 array: error against the number of sensors" \
	  $(OUT)/by-n.csv > $(OUT)/error-vs-n.svg
	imu-svg --plot loglog --columns total,velocity_random_walk,accel_bias,angle_random_walk,gyro_bias \
	  --ylabel "position σ (m)" --title "32 MPU-9250s with shared residual biases: error against the horizon" \
	  $(OUT)/by-horizon.csv > $(OUT)/error-vs-horizon.svg
	@echo "== 7. The board on the turntable (0.22 m circle): one sensor against 32 fused:"
	imu-sim --seed 5 array --geometry grid4x4x2 circle --truth $(OUT)/circle-truth.csv > $(OUT)/circle-array.csv
	imu-fuse --geometry grid4x4x2 $(OUT)/circle-array.csv > $(OUT)/circle-fused.csv
	cut -d, -f1-7 $(OUT)/circle-array.csv | sed '1s/\.0//g' > $(OUT)/circle-one.csv
	imu-integrate --zupt --smooth $(OUT)/circle-one.csv > $(OUT)/circle-one-traj.csv
	imu-integrate --zupt --smooth $(OUT)/circle-fused.csv > $(OUT)/circle-fused-traj.csv
	@printf "  one sensor: RMSE "; imu-eval $(OUT)/circle-truth.csv $(OUT)/circle-one-traj.csv | awk -F': ' '/"rmse"/ {gsub(/,/, "", $$2); print $$2 " m"}'
	@printf "  32 fused:   RMSE "; imu-eval $(OUT)/circle-truth.csv $(OUT)/circle-fused-traj.csv | awk -F': ' '/"rmse"/ {gsub(/,/, "", $$2); print $$2 " m"}'
	@ls -1 $(OUT)/*.svg

build:
	cargo build --profile $(PROFILE) --quiet --bins

$(OUT):
	mkdir -p $(OUT)

clean:
	rm -rf $(OUT)
