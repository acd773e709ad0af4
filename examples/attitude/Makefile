# Every attitude filter scored against the truth: on the BROAD trials in
# ../shared/data/broad when that folder is there (optical truth; inclination RMSE over
# the scored rows, and 9D heading), else on simulated motions with imu-sim's exact truth.
# Figures: out/<trial>.svg (roll, pitch, yaw against the truth); notes in out/<trial>.log.
#   make -C examples/attitude
# PROFILE=dev reuses the build of `cargo test`.
PROFILE ?= release
BIN ?= ../../target/$(if $(filter dev,$(PROFILE)),debug,$(PROFILE))
BROAD ?= ../../../shared/data/broad
OUT ?= out
export PATH := $(abspath $(BIN)):$(PATH)

TRIALS := $(patsubst $(BROAD)/%.imu.csv,%,$(wildcard $(BROAD)/*.imu.csv))
MOTIONS := multipos figure8 walk

# score EVAL-ARGS TRUTH ESTIMATE: "inclination (heading)" in degrees.
score = imu-eval $(1) $(2) $(3) | sed -n 's/.*"\(inclination\|heading\)_rmse_deg": \([0-9.]*\).*/\2/p' \
  | xargs printf '%6.2f (%5.2f)'

.PHONY: all build clean

all: build | $(OUT)
ifneq ($(TRIALS),)
	@echo "BROAD: inclination RMSE, degrees (heading RMSE; 6D with the mean heading offset removed)"
	@printf '%-44s %-15s %-15s %-15s %-15s %-15s\n' trial vqf "vqf --mag" "--offline --mag" madgwick mahony
	@for t in $(TRIALS); do \
	  imu=$(BROAD)/$$t.imu.csv; truth=$(BROAD)/$$t.truth.csv; \
	  imu-attitude --sd $$imu > $(OUT)/$$t.vqf.csv 2>> $(OUT)/$$t.log; \
	  imu-attitude --mag $$imu > $(OUT)/$$t.vqf9.csv 2>> $(OUT)/$$t.log; \
	  imu-attitude --offline --mag $$imu > $(OUT)/$$t.offline9.csv 2>> $(OUT)/$$t.log; \
	  imu-attitude --filter madgwick $$imu > $(OUT)/$$t.madgwick.csv 2>> $(OUT)/$$t.log; \
	  imu-attitude --filter mahony $$imu > $(OUT)/$$t.mahony.csv 2>> $(OUT)/$$t.log; \
	  imu-svg --plot attitude --overlay $$truth --title "$$t: VQF 9D against the optical truth" $(OUT)/$$t.vqf9.csv > $(OUT)/$$t.svg; \
	  printf '%-44s %-15s %-15s %-15s %-15s %-15s\n' $$t \
	    "$$($(call score,--mask movement,$$truth,$(OUT)/$$t.vqf.csv))" \
	    "$$($(call score,--mask movement --heading-offset keep,$$truth,$(OUT)/$$t.vqf9.csv))" \
	    "$$($(call score,--mask movement --heading-offset keep,$$truth,$(OUT)/$$t.offline9.csv))" \
	    "$$($(call score,--mask movement,$$truth,$(OUT)/$$t.madgwick.csv))" \
	    "$$($(call score,--mask movement,$$truth,$(OUT)/$$t.mahony.csv))"; \
	done
else
	@echo "($(BROAD) is absent: simulated motions, MPU-9250 preset, exact truth)"
	@echo "inclination RMSE, degrees (heading RMSE after removing the mean offset)"
	@printf '%-10s %-15s %-15s %-15s %-15s\n' motion vqf "vqf --offline" madgwick mahony
	@for m in $(MOTIONS); do \
	  imu-sim --seed 3 --truth $(OUT)/$$m.truth.csv $$m > $(OUT)/$$m.csv 2>/dev/null; \
	  printf '%-10s' $$m; \
	  for f in "" "--offline" "--filter madgwick" "--filter mahony"; do \
	    imu-attitude --rates instant $$f $(OUT)/$$m.csv > $(OUT)/$$m.est.csv 2>> $(OUT)/$$m.log; \
	    printf ' %-15s' "$$($(call score,--attitude,$(OUT)/$$m.truth.csv,$(OUT)/$$m.est.csv))"; \
	  done; echo; \
	  imu-attitude --rates instant $(OUT)/$$m.csv 2>/dev/null \
	    | imu-svg --plot attitude --overlay $(OUT)/$$m.truth.csv --title "$$m: VQF against the truth" > $(OUT)/$$m.svg; \
	done
endif

build:
	cargo build --profile $(PROFILE) --quiet --bins

$(OUT):
	mkdir -p $(OUT)

clean:
	rm -rf $(OUT)
