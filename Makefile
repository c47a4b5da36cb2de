# SPDX-License-Identifier: Apache-2.0
# The two set-up commands of the README: `make demo` and `make test`.
# `make test` is what CI runs: the suite; the API reference (Doxygen, warnings fail it); the
# layout and clang-tidy checks of what changed since .ci/lint-base; the
# build without the optional components (no OpenCASCADE, libpq or cpp-httplib to be found) and
# its suite; the Debian packages, lintian-clean and installed into a fresh Debian 12 root
# where they plan (scripts/test-deb.sh); the Python wheel, installed into a fresh virtual
# environment where docs/python.md passes as a doctest (scripts/test-wheel.sh); campaigns killed and resumed, through GNU
# parallel and on a Slurm cluster started for the purpose (scripts/test-campaigns.sh); the product
# store's suite on a PostgreSQL server started for the purpose (scripts/test-postgres.sh); the suite again under ASan + UBSan (clang); and every
# fuzz target for FUZZ_SECONDS each. `make check` is the quick everyday run (the suite alone).
BUILD ?= build
JOBS ?= 2
FUZZ_SECONDS ?= 20

.PHONY: deps build demo check api lint minimal deb wheel campaigns postgres test asan fuzz bench clean

# ccache, when installed (scripts/install-deps.sh installs it): the build without the optional
# components compiles the same files with the same flags, and reuses the full build's objects.
# Expanded when a recipe runs, so after `deps` has installed it.
LAUNCHER = $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_SLOPPINESS := pch_defines,time_macros,include_file_mtime,include_file_ctime

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(LAUNCHER)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/asmplan plan --db $(BUILD)/asmplan.db --product punching_machine --select-tools --out $(BUILD)/demo

check: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The API reference of the installed headers (docs/api.md); any Doxygen warning fails it.
api: deps
	mkdir -p $(BUILD)/api
	ASMPLAN_API_DIR=$(BUILD)/api doxygen docs/Doxyfile

# clang-format and clang-tidy on what changed since .ci/lint-base (scripts/lint.sh).
lint: build
	bash scripts/lint.sh $(BUILD)

# core, rules and robot only: the CAD kernel and libpq are hidden from find_package and
# pkg-config finds nothing (no cpp-httplib), so the configure shows the build needs none of them. (Eigen
# stays: Orocos KDL's headers include it.)
minimal: build
	PKG_CONFIG_LIBDIR=/nonexistent cmake -S . -B build-minimal -DCMAKE_BUILD_TYPE=Release -DASMPLAN_WITH_CAD=OFF \
	  -DASMPLAN_WITH_SERVER=OFF -DASMPLAN_BUILD_BENCH=OFF -DCMAKE_DISABLE_FIND_PACKAGE_OpenCASCADE=ON \
	  -DASMPLAN_WITH_POSTGRESQL=OFF -DCMAKE_DISABLE_FIND_PACKAGE_PostgreSQL=ON $(LAUNCHER)
	cmake --build build-minimal -j $(JOBS)
	cd build-minimal && ctest --output-on-failure -j $(JOBS)

# The .deb packages: built, checked by lintian, installed with apt into a debootstrapped root.
deb: build
	bash scripts/test-deb.sh $(BUILD)

# The Python wheel: built offline, installed with pip into a fresh virtual environment.
wheel: build
	bash scripts/test-wheel.sh $(BUILD)

asan: deps
	cmake --workflow --preset asan

fuzz: asan
	bash scripts/fuzz.sh build-asan $(FUZZ_SECONDS)

# Campaigns against real programs: kill -9 and resumption, GNU parallel, and a single-node
# Slurm cluster started and stopped by the script (scripts/test-campaigns.sh).
campaigns: build
	bash scripts/test-campaigns.sh $(BUILD)

# The store's suite against a PostgreSQL server started and stopped by the script.
postgres: build
	bash scripts/test-postgres.sh $(BUILD)

test: check api lint minimal deb wheel campaigns postgres fuzz

bench: build
	$(BUILD)/bench/asmplan_bench
	$(BUILD)/bench/asmplan_collision_bench

clean:
	rm -rf $(BUILD) build-asan build-minimal
