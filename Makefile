# The README's two commands: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
STSOPT := $(BUILD_DIR)/stsopt
# The compiler launcher of the build folders: ccache where it is installed (as scripts/fuzz.sh
# does), none where it is not. COMPILER_LAUNCHER= passes none, and a folder configured before
# keeps the launcher it has (CMake's cache); CCACHE_DISABLE=1 makes ccache only compile.
COMPILER_LAUNCHER ?= $(shell command -v ccache 2>/dev/null)
CMAKE_LAUNCHER_FLAG := $(if $(COMPILER_LAUNCHER),-DCMAKE_CXX_COMPILER_LAUNCHER=$(COMPILER_LAUNCHER))

.PHONY: deps configure build cli demo demo-real test test-sanitize fuzz bench study-random \
  compare-backends figures \
  install clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_LAUNCHER_FLAG) >/dev/null

# Everything: the library, the command line, the tests and the benchmarks.
build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The command line alone, for the demos: they need neither the tests nor the benchmarks.
cli: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target stsopt_cli

# The paper's whole study: the alpha sweep, the trade-offs and the figures. Its default
# discretization (timed ends, N 30, degree 2) verifies every highlighted solution, so any
# non-zero exit fails the make (README, First run).
demo: cli
	@echo "$(STSOPT) pareto paper --out results/paper"
	@$(STSOPT) pareto paper --out results/paper
	@echo "figures: results/paper/*.png (and .svg); trade-offs: results/paper/tradeoff.md"

# A real crane's front: the mega-max load move (README, Real cranes), nine alphas.
demo-real: cli
	@echo "$(STSOPT) pareto megamax-load --alphas 0.1:0.1:0.9 --out results/megamax-load"
	@$(STSOPT) pareto megamax-load --alphas 0.1:0.1:0.9 --out results/megamax-load; code=$$?; \
	if [ $$code -eq 4 ]; then \
	  echo "make demo-real: exit 4: a highlighted solution's drive replay is NOT verified (README, Real cranes)"; \
	elif [ $$code -ne 0 ]; then exit $$code; fi

# The figures the README shows, regenerated from a fresh sweep.
figures: cli
	$(STSOPT) pareto paper --out results/readme --format png --quiet --no-verify
	mkdir -p docs/figures
	cp results/readme/*.png docs/figures/
	cp results/readme/tradeoff.md docs/figures/tradeoff.md

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The CLI, the library with its headers and CMake package, and the Python module (README,
# "Installing").
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer, in their own build
# folder (README, "Robustness checks"). SANITIZE_LABEL_EXCLUDE: the ctest labels left out; the
# solve-heavy executables are not even built when that label is.
SANITIZE_BUILD_DIR ?= build-sanitize
SANITIZE_LABEL_EXCLUDE ?= solve-heavy
test-sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSTSOPT_SANITIZE=address,undefined -DSTSOPT_BUILD_BENCHMARKS=OFF -DSTSOPT_BUILD_PYTHON=OFF \
	  -DSTSOPT_BUILD_SOLVE_HEAVY_TESTS=$(if $(findstring solve-heavy,$(SANITIZE_LABEL_EXCLUDE)),OFF,ON) \
	  $(CMAKE_LAUNCHER_FLAG) >/dev/null
	@cmake --build $(SANITIZE_BUILD_DIR) -j $(JOBS)
	cd $(SANITIZE_BUILD_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) $(if $(SANITIZE_LABEL_EXCLUDE),-LE '$(SANITIZE_LABEL_EXCLUDE)')

# libFuzzer on the scenario and solution readers, FUZZ_SECONDS each (scripts/fuzz.sh).
FUZZ_SECONDS ?= 60
fuzz: deps
	@FUZZ_SECONDS=$(FUZZ_SECONDS) JOBS=$(JOBS) bash scripts/fuzz.sh

# All timings; e.g. make bench BENCH_FILTER=Pareto for the sweeps alone.
BENCH_FILTER ?= .
bench: build
	$(BUILD_DIR)/bench/stsopt_bench --benchmark_filter='$(BENCH_FILTER)'

# The random-scenario study (README, "Robustness checks"): COUNT scenarios from seed SEED, each
# solved cold at every alpha of ALPHAS by its own `stsopt solve` process, two at a time; the
# report goes to STUDY_OUT/report.md and report.csv. Exits 1 on a crash, a hang, an exit code
# the README does not list, or fewer than 98 % converged.
COUNT ?= 30
SEED ?= 1
ALPHAS ?= 0.5
TIME_LIMIT ?= 120
STUDY_OUT ?= results/random-study
study-random: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target stsopt_cli stsopt_random_scenarios
	python3 bench/random_study.py --stsopt $(STSOPT) \
	  --generator $(BUILD_DIR)/bench/stsopt_random_scenarios --seed $(SEED) --count $(COUNT) \
	  --alphas $(ALPHAS) --time-limit $(TIME_LIMIT) --out $(STUDY_OUT)

# Every scenario of the test suite cold at ALPHAS with both backends (issue 10): CANDIDATE
# against REFERENCE, the relative objective within 1e-6 and nothing REFERENCE converges failing
# (bench/backend_comparison.py; exits 1 otherwise). Writes COMPARE_OUT/report.md and report.csv.
COMPARE_ALPHAS ?= 0.01,0.5,0.99
REFERENCE ?= ipopt-mumps
CANDIDATE ?= ipopt-stage
COMPARE_OUT ?= results/backend-comparison
compare-backends: cli
	python3 bench/backend_comparison.py --stsopt $(STSOPT) --alphas $(COMPARE_ALPHAS) \
	  --reference $(REFERENCE) --candidate $(CANDIDATE) --jobs 2 --out $(COMPARE_OUT)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_BUILD_DIR) build-fuzz
