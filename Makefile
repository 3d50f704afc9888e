# debond: the two set-up commands of the README.
#   make run    install missing Debian packages, build (Release), run the main job
#   make test   the same set-up, then the whole test suite (ctest)
BUILD ?= build
JOBS ?= $(shell nproc)
RUN_DIR ?= runs
# Two threads where there are two cores: the main job (7 460 particles) steps
# in 44.9 s on two against 54.5 s on one, the same history bit for bit.
RUN_THREADS ?= $(shell n=$$(nproc); [ $$n -ge 2 ] && echo 2 || echo 1)

FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600

.PHONY: all deps configure build run test bench fuzz sanitize format clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@mkdir -p $(BUILD) && cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD)/configure.log 2>&1 || (cat $(BUILD)/configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job needs only the debond program: building the test suite and the
# benchmarks as well would double the wait of a first `make run`.
run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target debond
	@$(BUILD)/debond --threads $(RUN_THREADS) run scenarios/main.toml -o $(RUN_DIR)/main --force

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@bash bench/run_all.sh $(BUILD)

# The scenario parser under libFuzzer with the sanitizers (clang-14), in a
# build folder of its own; fails when the fuzzer finds a crash.
fuzz:
	@bash scripts/install-deps.sh --dev
	@bash fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer,
# with the engine's invariant checks on (as CI runs it).
sanitize: deps
	@bash scripts/sanitize.sh build-sanitize

# Reformat every C++ file by .clang-format (CI fails on an unformatted file).
format:
	@bash scripts/install-deps.sh --dev
	@bash scripts/check-format.sh --fix

clean:
	rm -rf $(BUILD)
