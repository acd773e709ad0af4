# A study of 24 recordings (6 subjects x 4 sessions), processed per recording and
# collected into one table:
#   make -C examples/fleet -j2          data/, out/, table.csv and study.svg
#   make -C examples/fleet timing       the wall time with -j1 against -j2
# The same pipeline as Snakemake rules: Snakefile (snakemake --cores 2). Both write the
# same table.csv, byte for byte. Recordings are laid out as data/subject=NN/session=M/
# (imu-collect turns those folders into columns). The tools are built first (release;
# PROFILE=dev reuses `cargo test`'s build).
PROFILE ?= release
BIN ?= ../../target/$(if $(filter dev,$(PROFILE)),debug,$(PROFILE))
export PATH := $(abspath $(BIN)):$(PATH)
SHELL := bash

SUBJECTS := 01 02 03 04 05 06
SESSIONS := 1 2 3 4
RUNS := $(foreach s,$(SUBJECTS),$(foreach n,$(SESSIONS),subject=$(s)/session=$(n)))
EVALS := $(RUNS:%=out/%/eval.json)
NOISE := $(SUBJECTS:%=out/subject=%/noise.json)

# The subject (NN) and session (M) of a stem `subject=NN/session=M`, in a recipe.
parse = s='$*'; subj=$$(dirname $$s); subj=$${subj/subject=/}; sess=$$(basename $$s); sess=$${sess/session=/}

.PHONY: all build clean timing
.SECONDEXPANSION:
.DELETE_ON_ERROR:

all: table.csv study.svg

build:
	cargo build --profile $(PROFILE) --quiet --bins

# Recordings: in a real study these are the data; here imu-sim makes them.
data/%/run.csv data/%/truth.csv: | build
	@mkdir -p data/$*
	$(parse); sensor=$$(./study.sh sensor $$subj); IFS='|' read -r motion _ <<< "$$(./study.sh motion $$sess)"; \
	  imu-sim --sensor $$sensor --seed $$(./study.sh seed $$subj $$sess) \
	    --truth data/$*/truth.csv $$motion > data/$*/run.csv 2> /dev/null

# Per subject: a calibration session and a static run.
data/%/multipos.csv: | build
	@mkdir -p data/$*
	s='$*'; imu-sim --sensor $$(./study.sh sensor $${s#subject=}) --seed 7 multipos > $@ 2> /dev/null
data/%/static.csv: | build
	@mkdir -p data/$*
	s='$*'; imu-sim --sensor $$(./study.sh sensor $${s#subject=}) --seed 8 static --duration 60 > $@ 2> /dev/null

out/%/calib.json: data/%/multipos.csv
	@mkdir -p $(@D)
	imu-calib fit $< > $@ 2> $(@D)/calib.log
out/%/noise.json: data/%/static.csv
	@mkdir -p $(@D)
	imu-noise $< > $@ 2> $(@D)/noise.log

# Per recording: captured (checked and put in canonical form), calibrated with its
# subject's calibration, rests detected, integrated with zero-velocity updates, scored.
out/%/captured.csv: data/%/run.csv
	@mkdir -p $(@D)
	imu-capture --format csv $< > $@ 2> $(@D)/capture.log
out/%/calibrated.csv: out/%/captured.csv out/$$(dir $$*)calib.json
	imu-calib apply $(word 2,$^) $< > $@ 2> $(@D)/calib.log
out/%/detected.csv: out/%/calibrated.csv
	$(parse); IFS='|' read -r _ detect <<< "$$(./study.sh motion $$sess)"; \
	  imu-detect $$detect $< > $@ 2> $(@D)/detect.log
out/%/traj.csv: out/%/detected.csv
	imu-integrate --zupt --smooth $< > $@ 2> $(@D)/integrate.log
out/%/eval.json: data/%/truth.csv out/%/traj.csv
	imu-eval $^ > $@ 2> $(@D)/eval.log

table.csv: $(EVALS) | $(NOISE)
	imu-collect $(EVALS) > $@

# Final error as % of the distance, per subject (x) and session (one line each).
study.svg: table.csv
	awk -F, -f per-subject.awk $< > out/per-subject.csv
	imu-svg --plot time --columns session1,session2,session3,session4 \
	  --ylabel "final error (% of the path)" --title "Final error per subject (1-2 square, 3-4 walk)" \
	  out/per-subject.csv > $@

timing: build
	@for j in 1 2; do $(MAKE) --no-print-directory clean; s=$$(date +%s.%N); \
	   $(MAKE) --no-print-directory -j$$j table.csv > /dev/null; echo "$$j $$s $$(date +%s.%N)"; \
	 done | awk '{ t[$$1] = $$3 - $$2 } END { printf "fleet of 24: -j1 %.2f s, -j2 %.2f s: %.2fx\n", t[1], t[2], t[1] / t[2] }'

clean:
	rm -rf data out table.csv study.svg .snakemake
