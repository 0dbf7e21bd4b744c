# The two commands of the README. Each installs what is missing, builds in Release, then runs.
# In CI (CI=true) the build treats warnings as errors.
PRESET := $(if $(CI),ci,release)
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)

.PHONY: setup build demo test bench format clean

setup:
	@bash scripts/setup.sh

build: setup
	cmake --preset $(PRESET)
	cmake --build $(BUILD) -j $(JOBS)

# Seed 000's reduced triaxial test (its specimen prepared first when missing), about 4 minutes on
# 2 cores; `grainlab run examples/quick/triaxial.toml` is the one-minute version.
demo: build
	$(BUILD)/grainlab run examples/sand-pebble/triaxial-reduced.toml --threads $(JOBS) --overwrite

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/grainlab-bench --packing ../shared/bench/dense80k.xyzr.gz --steps 3000 --threads 1

format:
	clang-format -i $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf build
