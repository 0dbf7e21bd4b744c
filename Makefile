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

# A drained triaxial test on a small sand specimen (prepared first when missing), about a minute.
demo: build
	$(BUILD)/grainlab run examples/quick/triaxial.toml --threads $(JOBS) --overwrite

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/grainlab-bench --packing ../shared/bench/dense80k.xyzr.gz --steps 3000 --threads 1

format:
	clang-format -i $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf build
