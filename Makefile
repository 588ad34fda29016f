# The two commands of the README (`make run`, `make test`) and a few more, over the CMake presets.
# Each target first installs any missing Debian package (scripts/setup-deps is quiet when all is there).
JOBS   ?= $(shell nproc)
STC    := build/default/app/stc
CTEST_ARGS ?=
# Debian's python3 (python3-h5py, python3-matplotlib), not a pyenv or venv one that may lack them.
PYTHON ?= $(shell test -x /usr/bin/python3 && echo /usr/bin/python3 || echo python3)
RUN_DIR := build/default/runs

.PHONY: run test rig-test asan-test fuzz fuzz-smoke fuzz-build validate reference deps configure build clean

# The default scenario: its run log and its plot, then their paths.
run: build
	@mkdir -p $(RUN_DIR)
	$(STC) run scenarios/library/default.yaml -o $(RUN_DIR)/default.h5
	@$(PYTHON) validation/plot_run.py $(RUN_DIR)/default.h5 -o $(RUN_DIR)/default.png > /dev/null
	@echo "run log: $(RUN_DIR)/default.h5"
	@echo "plot:    $(RUN_DIR)/default.png"

test: build rig-test fuzz-smoke
	ctest --preset default -j $(JOBS) $(CTEST_ARGS)

# The rig build (STC_DAQ=comedi, preset rig-comedi): stc-rig and the comedi backend's tests against the fake
# device, plus the missing-board error. Only what that build adds is built and run here.
rig-test: deps
	@cmake --preset rig-comedi >/dev/null
	@cmake --build --preset rig-comedi -j $(JOBS) --target stc-rig test_hal_comedi
	cd build/rig-comedi && ctest -j $(JOBS) -R "^(Comedi|cli\.rig_)" $(CTEST_ARGS)

# The validation report: the dissertation's tables reproduced from simulation, beside its numbers, with
# figures, errata and the plant calibration residuals → validation/report/REPORT.md, then the full regression
# campaign (every Ch VI run against validation/regress/full_baseline.json); ≈ 4 minutes on 2 cores.
# The report heads with the fidelity verdict (validation/targets/fidelity.yaml; SEEDS=N for N seeds per target):
# a failing fidelity target fails `make validate`, after the regression has run.
SEEDS ?= 1
validate: build
	@rc=0; $(PYTHON) validation/report/make_report.py --stc $(STC) --fresh --seeds $(SEEDS) || rc=$$?; \
	$(STC) regress validation/regress/full_campaign.yaml --baseline validation/regress/full_baseline.json -j $(JOBS) || exit $$?; \
	echo "report: validation/report/REPORT.md"; \
	if [ $$rc -ne 0 ]; then echo "validate: the report's fidelity verdict failed (exit $$rc; failing ids above)" >&2; exit $$rc; fi

# The generated reference pages of the file formats (docs/reference/), from the readers' declarations; a test
# (cli.reference_docs_current) fails when they are stale.
reference: build
	@for f in scenario controller model campaign calibration reduced-model le-template rig run-log; do $(STC) schema $$f > docs/reference/$$f.md; done
	@echo "docs/reference/ regenerated"

# The libFuzzer targets of the input readers (preset fuzz, clang; docs/fuzzing.md): each run for FUZZ_SECONDS
# from its seeds in fuzz/corpus/, one at a time, printing executions per second, coverage and any finding
# (saved under build/fuzz/findings/); FUZZ_FORK=1 goes on after a finding. `make fuzz-smoke` runs each for
# about 10 s (part of `make test`).
FUZZ_SECONDS ?= 600
FUZZ_TARGETS := fuzz_scenario fuzz_controller fuzz_model fuzz_le_template fuzz_campaign fuzz_run_log
fuzz-build: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS) --target $(FUZZ_TARGETS)

fuzz: fuzz-build
	fuzz/run.sh $(FUZZ_SECONDS)

# The smoke run in `make test` is seeded (the same mutations each time) and gives one input 120 s, not 10: a
# test machine under load must not turn a slow input into a failed build; crashes and sanitizer reports still fail.
fuzz-smoke: fuzz-build
	@rm -rf build/fuzz/smoke-corpus
	FUZZ_CORPUS=build/fuzz/smoke-corpus FUZZ_SEED=1 FUZZ_TIMEOUT_S=120 fuzz/run.sh 10 $(FUZZ_SMOKE_TARGETS)

FUZZ_SMOKE_TARGETS ?= scenario controller model le_template campaign run_log

asan-test: deps
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS) $(CTEST_ARGS)

deps:
	@scripts/setup-deps

configure: deps
	@cmake --preset default >/dev/null

build: configure
	@cmake --build --preset default -j $(JOBS)

clean:
	rm -rf build
