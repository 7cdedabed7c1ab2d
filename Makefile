# The README's two commands: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
STSOPT := $(BUILD_DIR)/stsopt

.PHONY: deps build demo test bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# Exit 4 is the honest outcome here: the paper's own grid (N = 100, uniform) converges, but its
# time-domain replay dips into a stack (see README, Verification). The demo shows that report,
# notes it and succeeds; any other failure still fails the make.
demo: build
	@echo "$(STSOPT) solve paper --out results/paper"
	@$(STSOPT) solve paper --out results/paper; code=$$?; \
	if [ $$code -eq 4 ]; then \
	  echo "make demo: exit 4 is expected: the paper's discretization converges but is NOT verified (its replay hits a stack; README, Verification)"; \
	elif [ $$code -ne 0 ]; then exit $$code; fi

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD_DIR)/bench/stsopt_bench

clean:
	rm -rf $(BUILD_DIR)
