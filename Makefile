# The two set-up commands of the README: `make demo` and `make test`.
BUILD ?= build
JOBS ?= 2

.PHONY: deps build demo test bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/asmplan plan --db $(BUILD)/asmplan.db --product punching_machine --select-tools --out $(BUILD)/demo

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/asmplan_bench

clean:
	rm -rf $(BUILD)
