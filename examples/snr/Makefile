# The thesis's proposed experiment (its 3.4): do the estimators help when the signal is
# weak? The 0.6 m square of the thesis, on the thesis's sensor (imu-sim's MPU-9250
# preset, calibrated), from its own speed down to 20 dB less signal-to-noise: slower
# squares (accelerations scale with the speed squared) and a phone-like vibration added
# (a 35 Hz tone with harmonics and amplitude modulation). Every estimator smooths the
# accelerometer (the gyroscope stays as measured, as the thesis's n_gyro = 1) into the
# thesis's trajectory scheme (imu-integrate --method thesis --2d, offsets from the
# initial rest) and imu-eval scores the path against the truth. SNR is measured on the
# data: the true horizontal acceleration's power over that of the measured minus true.
# Two references: zero-velocity updates and the RTS smoother on the trajectory
# (imu-detect's aided detector, estimation of the state rather than of the signal), and
# an estimate that never leaves the origin (an RMSE above it carries no information).
#   make -C examples/snr        the table (out/table.csv) and the figure (out/snr.svg)
# PROFILE=dev reuses the build of `cargo test`.
PROFILE ?= release
BIN ?= ../../target/$(if $(filter dev,$(PROFILE)),debug,$(PROFILE))
OUT ?= out
SEEDS ?= 1 2 3 4 5 6
export PATH := $(abspath $(BIN)):$(PATH)

# speed:vibration-amplitude (m/s², 0: none), from the thesis's conditions down.
CONDITIONS := 1:0 0.7:0 0.5:0 0.5:0.1 0.4:0.15

# name=imu-est arguments (point: the thesis's per-sample estimate, which on calibrated
# data is the measurement itself: the baseline). n = 5 as the thesis's best block size;
# the AR order by BIC up to 4 (8, the default, finds the same error at 8× the time).
ESTIMATORS := \
  point=--model~point \
  const5=--model~const~-n~5 \
  line5=--model~line~-n~5 \
  quad5=--model~quad~-n~5 \
  sg9=--model~sg~-n~9 \
  kalman-rw=--model~kalman~--signal~rw \
  kalman-cv=--model~kalman~--signal~cv \
  kalman-ar=--model~kalman~--signal~ar~--max-order~4 \
  rts-cv=--model~rts \
  rts-ar=--model~ar~--max-order~4

# For comparison, estimation of the state instead of the signal: the rests found by
# imu-detect, zero-velocity updates and the RTS smoother over the trajectory.
DETECT := imu-detect --detector aided --window 0.2
ZUPT := imu-integrate --zupt --smooth

.PHONY: all build clean

all: build | $(OUT)
	@printf 'speed,vibration,snr,snr_db' > $(OUT)/table.csv; \
	for e in $(ESTIMATORS); do printf ',%s' "$${e%%=*}" >> $(OUT)/table.csv; done; echo ',zupt-rts,origin' >> $(OUT)/table.csv
	@for c in $(CONDITIONS); do \
	  speed=$${c%%:*}; vib=$${c##*:}; \
	  extra=""; [ "$$vib" != 0 ] && extra="--vibration 35,$$vib"; \
	  snr_sum=0; \
	  for s in $(SEEDS); do \
	    base=$(OUT)/sq-$$speed-$$vib-$$s; \
	    imu-sim --seed $$s square --speed $$speed $$extra --truth $$base.truth.csv > $$base.csv; \
	    paste -d, $$base.csv $$base.truth.csv | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($$i == "ax" && !a) a = i; else if ($$i == "ax") ta = i; if ($$i == "ay" && !b) b = i; else if ($$i == "ay") tb = i } next } \
	      { sp += $$ta^2 + $$tb^2; np += ($$a - $$ta)^2 + ($$b - $$tb)^2 } END { print sp / np }' > $$base.snr; \
	    for e in $(ESTIMATORS); do \
	      name=$${e%%=*}; args=$$(echo "$${e#*=}" | tr '~' ' '); \
	      imu-est $$args --columns ax,ay,az $$base.csv 2>> $(OUT)/log \
	        | imu-integrate --method thesis --2d --init-rest 1.5 2>> $(OUT)/log > $$base.$$name.traj.csv; \
	      imu-eval $$base.truth.csv $$base.$$name.traj.csv | sed -n 's/.*"rmse": \([0-9.eE+-]*\).*/\1/p' > $$base.$$name.rmse; \
	    done; \
	    $(DETECT) $$base.csv 2>> $(OUT)/log | $(ZUPT) 2>> $(OUT)/log > $$base.zupt-rts.traj.csv; \
	    imu-eval $$base.truth.csv $$base.zupt-rts.traj.csv | sed -n 's/.*"rmse": \([0-9.eE+-]*\).*/\1/p' > $$base.zupt-rts.rmse; \
	    awk -F, 'NR > 1 { s += $$2^2 + $$3^2; n++ } END { print sqrt(s / n) }' $$base.truth.csv > $$base.origin.rmse; \
	  done; \
	  snr=$$(cat $(OUT)/sq-$$speed-$$vib-*.snr | awk '{ s += $$1 } END { print s / NR }'); \
	  printf '%s,%s,%.3f,%.1f' $$speed $$vib $$snr $$(awk -v s=$$snr 'BEGIN { print 10 * log(s) / log(10) }') >> $(OUT)/table.csv; \
	  for name in $(foreach e,$(ESTIMATORS),$(firstword $(subst =, ,$(e)))) zupt-rts origin; do \
	    printf ',%.4f' $$(cat $(OUT)/sq-$$speed-$$vib-*.$$name.rmse | awk '{ s += $$1 } END { print s / NR }') >> $(OUT)/table.csv; \
	  done; echo >> $(OUT)/table.csv; \
	done
	@echo "Trajectory RMSE (m), mean of seeds $(SEEDS), the thesis's square and integration scheme:"
	@column -s, -t $(OUT)/table.csv
	@awk -F, 'NR == 1 { for (i = 5; i <= NF; i++) n[i] = $$i; next } \
	  { best = 5; for (i = 6; i < NF - 1; i++) if ($$i < $$best) best = i; \
	    printf "  SNR %5.1f dB: best %-10s %.4f m, %5.1f %% below the measured signals (%.4f m)\n", \
	      $$4, n[best], $$best, 100 * (1 - $$best / $$5), $$5; \
	    printf "                zero-velocity updates + RTS on the trajectory %.4f m; never moving %.4f m\n", \
	      $$(NF - 1), $$NF }' $(OUT)/table.csv
	@cut -d, -f3,5- $(OUT)/table.csv | imu-svg --plot loglog \
	  --columns point,const5,quad5,sg9,kalman-rw,rts-ar,zupt-rts,origin \
	  --title "Square: trajectory RMSE (m) against SNR (power ratio)" > $(OUT)/snr.svg
	@echo "figure: $(OUT)/snr.svg"

build:
	cargo build --profile $(PROFILE) --quiet --bin imu-sim --bin imu-est --bin imu-detect \
	  --bin imu-integrate --bin imu-eval --bin imu-svg

$(OUT):
	mkdir -p $(OUT)

clean:
	rm -rf $(OUT)
