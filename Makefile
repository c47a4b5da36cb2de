# The two set-up commands of the README: `make demo` and `make test`.
# `make test` is what CI runs: the suite, the suite again under ASan + UBSan (clang), and every
# fuzz target for FUZZ_SECONDS each. `make check` is the quick everyday run (the suite alone).
BUILD ?= build
JOBS ?= 2
FUZZ_SECONDS ?= 20

.PHONY: deps build demo check test asan fuzz bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/asmplan plan --db $(BUILD)/asmplan.db --product punching_machine --select-tools --out $(BUILD)/demo

check: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

asan: deps
	cmake --workflow --preset asan

fuzz: asan
	bash scripts/fuzz.sh build-asan $(FUZZ_SECONDS)

test: check fuzz

bench: build
	$(BUILD)/bench/asmplan_bench

clean:
	rm -rf $(BUILD) build-asan
