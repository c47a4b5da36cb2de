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
	$(BUILD)/asmplan db list $(BUILD)/asmplan.db
	$(BUILD)/asmplan solve --db $(BUILD)/asmplan.db --product punching_machine --algo exact --objective lakshman --list 3

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/asmplan_bench

clean:
	rm -rf $(BUILD)
