# The two commands of the README. Each installs what is missing, builds in Release, then runs.
# In CI (CI=true) the build treats warnings as errors.
PRESET := $(if $(CI),ci,release)
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)

.PHONY: setup build demo test sanitize-quick test-sanitize fuzz bench format clean

setup:
	@bash scripts/setup.sh

build: setup
	cmake --preset $(PRESET)
	cmake --build $(BUILD) -j $(JOBS)

# Seed 000's reduced triaxial test (its specimen prepared first when missing), about 4 minutes on
# 2 cores; `grainlab run examples/quick/triaxial.toml` is the one-minute version.
demo: build
	$(BUILD)/grainlab run examples/sand-pebble/triaxial-reduced.toml --threads $(JOBS) --overwrite

test: build sanitize-quick
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The readers and the engine's state under AddressSanitizer and UndefinedBehaviorSanitizer
# (clang), with a 15 s fuzz run of each reader: part of `make test`, a few minutes.
sanitize-quick: setup
	cmake --preset sanitize
	cmake --build build/sanitize -j $(JOBS) --target sanitize-quick
	ctest --test-dir build/sanitize --output-on-failure -j $(JOBS) -L sanitize-quick

# The whole suite under the sanitizers (about an hour on 2 cores).
test-sanitize: setup
	cmake --preset sanitize
	cmake --build build/sanitize -j $(JOBS)
	ctest --test-dir build/sanitize --output-on-failure -j $(JOBS)

# The longer fuzz run: FUZZ_SECONDS per reader (docs/reliability.md).
FUZZ_SECONDS ?= 900
fuzz: setup
	cmake --preset sanitize
	cmake --build build/sanitize -j $(JOBS) --target sanitize-quick
	for r in scenario specimen stl checkpoint; do \
	  bash fuzz/run_fuzzer.sh build/sanitize $$r build/sanitize/fuzz-long-$$r $(FUZZ_SECONDS) || exit 1; \
	done

# The engine benchmark of docs/performance.md on an 80,000-sphere packing, made first if missing
# (about 8 minutes on 2 threads).
bench: build
	test -f $(BUILD)/dense80k.xyzr.gz || $(BUILD)/grainlab-bench --make-packing \
	  $(BUILD)/dense80k.xyzr.gz --particles 80000 --threads 2
	$(BUILD)/grainlab-bench --packing $(BUILD)/dense80k.xyzr.gz --steps 3000 --threads 1

format:
	clang-format -i $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf build
