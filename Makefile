# highways: the two commands of the README, plus explicit long targets.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
PACKAGES := cmake g++ make pkg-config libbox2d-dev libosmesa6-dev libstb-dev libyaml-cpp-dev \
  libgtest-dev libgmock-dev ffmpeg libcli11-dev nlohmann-json3-dev libbenchmark-dev gnuplot-nox parallel ccache
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

FUZZ_PACKAGES := clang libclang-rt-14-dev
FUZZ_SECONDS ?= 60

.PHONY: demo test deps configure build clean sanitize fuzz soak mutants ci-long bench clang-check fuzz-deps

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

# Everything: libraries, the highways CLI, every test binary and the microbenchmarks.
build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The demo builds only what it runs: the highways binary (no test binaries).
demo: configure
	@cmake --build $(BUILD) --target highways -j $(JOBS)
	@mkdir -p out
	./$(BUILD)/highways run scenarios/default.yaml --json out/default.json
	@echo "summary: out/default.json"
	./$(BUILD)/highways render scenarios/default.yaml --out out/default.mp4 --to 10 --quiet
	./$(BUILD)/highways render scenarios/default.yaml --highways out/highways.png --quiet
	@echo "video: out/default.mp4"
	@echo "highway map: out/highways.png"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	@# On CI (CI=true) the long targets run too, so none of them can rot unnoticed (docs/reliability.md).
	@if [ "$$CI" = "true" ]; then $(MAKE) --no-print-directory ci-long; fi

# What CI runs after the normal suite: the sanitizer build and suite, 30 s of fuzzing, the quick mutants (once
# that target exists) and a 5-minute-simulated soak. Measured in docs/reliability.md ("What CI runs").
ci-long:
	$(MAKE) --no-print-directory sanitize
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=30
	@# HOOK (mutants): the safety-net issue adds `make mutants`; CI runs its quickest form once the target exists.
	@if grep -q '^mutants:' $(firstword $(MAKEFILE_LIST)); then $(MAKE) --no-print-directory mutants MUTANTS=quick; \
	else echo "ci: no mutants target yet, skipped"; fi
	$(MAKE) --no-print-directory soak SOAK_SECONDS=300

# AddressSanitizer + UndefinedBehaviorSanitizer build of everything, then the whole test suite.
sanitize: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIGHWAYS_SANITIZE=ON >/dev/null
	@cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

# clang and its fuzzer runtime, for `fuzz` and `clang-check`.
fuzz-deps: deps
	@missing=$$(for p in $(FUZZ_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; fi

# libFuzzer on the scenario loader and override parser for FUZZ_SECONDS over the seed corpus in tests/fuzz/corpus.
fuzz: fuzz-deps
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIGHWAYS_FUZZ=ON >/dev/null
	@cmake --build build-fuzz --target scenario_fuzz -j $(JOBS)
	@mkdir -p build-fuzz/corpus build-fuzz/artifacts
	./build-fuzz/tests/fuzz/scenario_fuzz -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
	  -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus tests/fuzz/corpus
	@echo "fuzz: no crash in $(FUZZ_SECONDS) s; copy any file from build-fuzz/artifacts/ to tests/fuzz/regressions/"

# Every target built with clang -Werror (build-clang/), nothing run: clang's warnings differ from GCC's, and CI's only
# clang build is the fuzz target, which compiles a part of the code. Run before landing (docs/reliability.md).
clang-check: fuzz-deps
	@CC=clang CXX=clang++ cmake -S . -B build-clang -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build build-clang -j $(JOBS)
	@echo "clang-check: every target builds with clang -Werror"

# One hour simulated at density 0.5 with Box2D, AHA and injected faults (scenarios/soak.yaml), or only its first
# SOAK_SECONDS simulated seconds (CI: SOAK_SECONDS=300).
SOAK_SECONDS ?=
soak: build
	HIGHWAYS_SOAK=1 $(if $(SOAK_SECONDS),HIGHWAYS_SOAK_SECONDS=$(SOAK_SECONDS)) ./$(BUILD)/tests/sim_tests --gtest_filter='Soak.*'

# Mutation check: each mutant of tests/mutants/mutants.txt applied alone to a scratch copy (build-mutants/), rebuilt
# incrementally and tested; fails if any mutant survives or no longer applies. MUTANTS=full (default) runs the
# whole ctest suite per mutant (about an hour on 2 cores); MUTANTS=quick (CI) only each mutant's killing tests.
MUTANTS ?= full
mutants: deps
	tests/mutants/run_mutants.sh $(if $(filter quick,$(MUTANTS)),--quick,$(if $(filter full,$(MUTANTS)),,$(error MUTANTS must be quick or full))) --jobs $(JOBS)

# Google Benchmark microbenchmarks, not part of ctest (docs/performance.md): one safety-monitor step, one plan() per
# planner, one Box2D backend step and Box2D alone, at 625 and 10,000 (plan(): 6,400) vehicles. JSON in out/bench/.
bench: configure
	@cmake --build $(BUILD) --target micro_bench -j $(JOBS)
	@mkdir -p out/bench
	for b in monitor_bench plan_bench box2d_bench; do \
	  ./$(BUILD)/tests/$$b --benchmark_out=out/bench/$$b.json --benchmark_out_format=json || exit 1; done

clean:
	rm -rf $(BUILD) build-asan build-fuzz build-mutants out
