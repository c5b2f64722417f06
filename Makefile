# Thin wrapper over CMake. `make demo` and `make test` are the two commands of the README.
# ccache (installed by scripts/install-deps) shares its cache between clones: paths below the
# repository are hashed relative to it.
export CCACHE_BASEDIR ?= $(CURDIR)
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
# make fuzz: seconds per target, the fuzz build folder, the targets (fuzz/*_fuzz.cpp).
FUZZ_SECONDS ?= 60
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_TARGETS ?= scene_json plan_json ros_map dxf

.PHONY: all deps configure build test demo bench clean format fuzz

all: build

deps:
	@scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# The demo needs the program only; `make test` and `make bench` build the rest.
demo: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target asip
	@$(BUILD_DIR)/bin/asip demo --out out/demo

bench: build
	@for b in $(BUILD_DIR)/bin/*_bench; do echo "== $$b"; $$b; done

# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for FUZZ_SECONDS, growing
# the corpus in $(FUZZ_BUILD_DIR)/corpus/<target> from the seeds in fuzz/corpus/<target>;
# crashing inputs are written to $(FUZZ_BUILD_DIR)/artifacts/<target>/.
fuzz: deps
	@scripts/install-fuzz-deps
	@CC=clang CXX=clang++ cmake -S fuzz -B $(FUZZ_BUILD_DIR) >/dev/null
	@cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS)
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD_DIR)/corpus/$$t $(FUZZ_BUILD_DIR)/artifacts/$$t; \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD_DIR)/bin/$${t}_fuzz -max_total_time=$(FUZZ_SECONDS) -timeout=20 \
	    -rss_limit_mb=2048 -print_final_stats=1 -dict=fuzz/$$t.dict \
	    -artifact_prefix=$(FUZZ_BUILD_DIR)/artifacts/$$t/ \
	    $(FUZZ_BUILD_DIR)/corpus/$$t fuzz/corpus/$$t || exit 1; \
	done

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	@rm -rf $(BUILD_DIR) out
