# Thin wrapper around CMake, in the manner of neovim's top-level Makefile.
#   make build   configure (Release, build/) and build
#   make test    build, then run the whole ctest suite (CTEST_ARGS='-L golden' selects)
#   make report  build, then render the figure report into report/
#   make bench   build, then run the benchmarks
#   make install PREFIX=/usr/local   build, then install bin/globalswarm (and the firmware .hex)
#   make package build, then a Debian package (CPack): $(BUILD_DIR)/globalswarm_<version>_<arch>.deb
#   make golden-update  rewrite the golden baselines (review before committing)
#   make sanitize  ASan+UBSan build (build-asan/) and the CPU test suite under it
#   make fuzz    libFuzzer targets (clang, build-fuzz/), each run FUZZ_SECONDS from its seed corpus
# Every target first installs the missing Debian packages listed in .ci/debian-packages.

BUILD_DIR    ?= build
BUILD_TYPE   ?= Release
JOBS         ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE        ?= cmake
CTEST        ?= ctest
CPACK        ?= cpack
CMAKE_FLAGS  ?=
CTEST_ARGS   ?=
PREFIX       ?= /usr/local
SUDO         := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps configure build test report bench install package golden-update sanitize fuzz clean

all: build

deps:
	@missing=$$(grep -v '^\s*#' .ci/debian-packages | awk 'NF{print $$1}' | while read -r p; do \
	  dpkg-query -W -f='$${Status}\n' "$$p" 2>/dev/null | grep -q 'install ok installed' || echo "$$p"; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:" $$missing; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD_DIR)/CMakeCache.txt: | deps
	$(CMAKE) -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

configure: deps $(BUILD_DIR)/CMakeCache.txt

build: configure
	$(CMAKE) --build $(BUILD_DIR) -j $(JOBS)

# A test whose capability (OpenGL, simavr, Chromium, mpirun) is missing is skipped, or fails with
# GS_REQUIRE_ALL=1 in the environment, as .ci/run sets it (tests/capability.h).
test: build
	cd $(BUILD_DIR) && $(CTEST) --output-on-failure -j $(JOBS) $(CTEST_ARGS)

report: build
	$(BUILD_DIR)/globalswarm report --out report/

bench: build
	$(BUILD_DIR)/globalswarm-bench

install: build
	$(CMAKE) --install $(BUILD_DIR) --prefix $(PREFIX)

# The .deb declares its Debian dependencies (dpkg-shlibdeps for the shared libraries, plus the
# Mesa, font and ffmpeg packages the binary uses without linking them); see CMakeLists.txt.
package: build
	cd $(BUILD_DIR) && $(CPACK) -G DEB

# Rewrites the golden baselines and tests/golden/manifest.toml from the current build.
# CI never runs this; review the changed PNGs before committing them.
golden-update: build
	cd $(BUILD_DIR) && GLOBALSWARM_UPDATE_GOLDEN=1 $(CTEST) -L golden --output-on-failure

# AddressSanitizer + UndefinedBehaviorSanitizer (-fno-sanitize-recover=all, -O1 -g) in
# $(ASAN_DIR), then every test except the labels gl, browser and package: GL tests run Mesa's
# llvmpipe, which under ASan is very slow and reports leaks inside the uninstrumented driver; the
# browser test runs chromium; a .deb (package) is made from the Release build. Tests that start
# the globalswarm binary use the ASan one of $(ASAN_DIR).
ASAN_DIR     ?= build-asan
SAN_ENV      := ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1 \
                UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
                LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan_suppressions.txt:print_suppressions=0
sanitize: deps
	@[ -f $(ASAN_DIR)/CMakeCache.txt ] || $(CMAKE) -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=Debug -DGS_SANITIZE=ON $(CMAKE_FLAGS)
	$(CMAKE) --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && $(SAN_ENV) $(CTEST) --output-on-failure -j $(JOBS) -LE 'gl|browser|package' $(CTEST_ARGS)

# libFuzzer (clang, -fsanitize=fuzzer,address,undefined) in $(FUZZ_DIR): builds every target of
# tests/fuzz/ and runs each for FUZZ_SECONDS from a copy of its seed corpus (tests/fuzz/corpus/,
# which is never written). Findings (crash-*, timeout-*, oom-*) land in $(FUZZ_DIR)/fuzz/findings/;
# make one a file of tests/fuzz/regressions/<target>/ once it is fixed. FUZZ_TARGETS selects.
FUZZ_DIR     ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_NICE    ?= 10
FUZZ_TARGETS ?= scenario_toml sweep_toml figure_toml recording_csv tracker_lines rig_replies firmware_commands png_reader
# -max_len per target (bytes): room above the largest seed; 4096 for the others.
FUZZ_MAXLEN_png_reader    ?= 16384
FUZZ_MAXLEN_scenario_toml ?= 8192
FUZZ_MAXLEN_figure_toml   ?= 8192
FUZZ_MAXLEN_sweep_toml    ?= 8192
fuzz_maxlen   = $(or $(FUZZ_MAXLEN_$(1)),4096)
FUZZ_ENV     := ASAN_OPTIONS=detect_leaks=1:print_stacktrace=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
fuzz: deps
	@[ -f $(FUZZ_DIR)/CMakeCache.txt ] || CC=clang CXX=clang++ $(CMAKE) -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=Debug -DGS_FUZZ=ON $(CMAKE_FLAGS)
	$(CMAKE) --build $(FUZZ_DIR) -j $(JOBS) --target $(addsuffix _fuzz,$(FUZZ_TARGETS))
	@set -e; $(foreach t,$(FUZZ_TARGETS), \
	  work=$(FUZZ_DIR)/fuzz/work/$(t); out=$(FUZZ_DIR)/fuzz/findings/$(t); log=$(FUZZ_DIR)/fuzz/$(t).log; \
	  rm -rf $$work; mkdir -p $$work $$out; cp tests/fuzz/corpus/$(t)/* $$work/; \
	  echo "== fuzz $(t) for $(FUZZ_SECONDS) s (max_len $(call fuzz_maxlen,$(t))), log $$log"; \
	  rc=0; $(FUZZ_ENV) nice -n $(FUZZ_NICE) $(FUZZ_DIR)/fuzz/$(t)_fuzz $$work -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	    -rss_limit_mb=2048 -max_len=$(call fuzz_maxlen,$(t)) -artifact_prefix=$$out/ -print_final_stats=1 \
	    >$$log 2>&1 || rc=$$?; \
	  grep -E '^#[0-9]+[[:space:]]+DONE|^(==[0-9]+==)?ERROR|^SUMMARY|stat::(number_of_executed_units|average_exec_per_sec|peak_rss)' $$log || true; \
	  [ $$rc = 0 ] || { echo "fuzz $(t): FINDING (exit $$rc): $$log, $$out/"; exit 1; }; )

clean:
	rm -rf $(BUILD_DIR)
