# Thin wrapper around CMake, in the manner of neovim's top-level Makefile.
#   make build   configure (Release, build/) and build
#   make test    build, then run the whole ctest suite
#   make report  build, then render the figure report into report/
#   make bench   build, then run the benchmarks
#   make golden-update  rewrite the golden baselines (review before committing)
# Every target first installs the missing Debian packages listed in .ci/debian-packages.

BUILD_DIR    ?= build
BUILD_TYPE   ?= Release
JOBS         ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE        ?= cmake
CTEST        ?= ctest
CMAKE_FLAGS  ?=
SUDO         := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps configure build test report bench golden-update clean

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

test: build
	cd $(BUILD_DIR) && $(CTEST) --output-on-failure -j $(JOBS)

report: build
	$(BUILD_DIR)/globalswarm report --out report/

bench: build
	$(BUILD_DIR)/globalswarm-bench

# Rewrites the golden baselines and tests/golden/manifest.toml from the current build.
# CI never runs this; review the changed PNGs before committing them.
golden-update: build
	cd $(BUILD_DIR) && GLOBALSWARM_UPDATE_GOLDEN=1 $(CTEST) -L golden --output-on-failure

clean:
	rm -rf $(BUILD_DIR)
