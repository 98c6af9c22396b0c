# Quick start:  make demo   (render the demo scene)
#               make test   (install POV-Ray if needed, run the whole suite)
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test test-fast venv povray browser suite stress coverage bench teaching explain-demo fuzz clean

venv: $(STAMP)

# the compiled kernels' sources (tracer.compiled.sources() hashes the same files)
KERNEL_SOURCES := $(wildcard tracer/compiled/*.py tracer/compiled/kernels/*.py tracer/shapes/*.py) tracer/roots.py tracer/polysolve.py

$(STAMP): pyproject.toml $(KERNEL_SOURCES)
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[test,cluster]' --config-settings editable_mode=compat
	@# the compiled kernels need a C compiler (Debian's gcc; installed here when root)
	@command -v cc >/dev/null 2>&1 || command -v gcc >/dev/null 2>&1 || [ "$$(id -u)" != 0 ] || \
	  (apt-get install -y -q gcc >/dev/null 2>&1 || \
	   (apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q gcc >/dev/null))
	@# the kernels ahead of time (numba's pycc); without pycc, numba's just-in-time cache filled instead
	$(BIN)/python -m tracer.compiled.build || $(BIN)/python -m tracer.compiled.build --jit || \
	  echo "warning: the compiled kernels were not built; povc compiles them just in time (minutes on the first run)"
	$(BIN)/python -m compileall -q tracer sdl compare >/dev/null
	touch $(STAMP)

demo: venv
	$(BIN)/povc render scenes/demo.pov +W640 +H480 -o out/demo.png
	@echo "demo image: $(CURDIR)/out/demo.png"

# POV-Ray 3.7 is the reference renderer the tests compare against.
povray:
	@if command -v povray >/dev/null 2>&1 && [ -d /usr/share/povray-3.7/scenes ]; then \
	  echo "povray: $$(command -v povray)"; \
	elif [ "$$(id -u)" = 0 ]; then \
	  (apt-get install -y -q povray povray-includes povray-examples >/dev/null 2>&1 || \
	   (apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q povray povray-includes povray-examples >/dev/null)) \
	  && echo "installed povray: $$(command -v povray)"; \
	else \
	  echo "POV-Ray 3.7 is missing: install it with 'sudo apt-get install povray povray-includes povray-examples'"; exit 1; \
	fi

# Debian's chromium opens povc explain's pages in a test (skipped without it)
browser:
	@command -v chromium >/dev/null 2>&1 || [ "$$(id -u)" != 0 ] || \
	  (DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium >/dev/null 2>&1 || \
	   (apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium >/dev/null 2>&1)) || \
	  echo "chromium not installed: the browser test of povc explain will be skipped"

# the suite on two workers (pytest-xdist): renders use both cores, but parsing, preparing and
# starting processes are one core's work; tests of scenes that write files share one worker
TEST_WORKERS ?= 2
TEST_PARALLEL := -n $(TEST_WORKERS) --dist loadgroup

test: venv povray browser
	$(BIN)/python -m pytest $(TEST_PARALLEL)

# the quick subset while working: everything that does not run POV-Ray
test-fast: venv
	$(BIN)/python -m pytest $(TEST_PARALLEL) -m "not povray"

suite: venv povray
	$(BIN)/povc suite scenes/*.pov --report out/report

stress: venv povray
	$(BIN)/python -m compare.stress

coverage: venv povray
	$(BIN)/povc suite --povray-scenes +W80 +H60 --jobs 2 --report out/povray-scenes \
	  --coverage-md out/povray-scenes/coverage.md || true

# issue 21's contract over mutated scenes for 30 minutes (FUZZ_SECONDS=...); failures in out/fuzz
FUZZ_SECONDS ?= 1800
fuzz: venv
	$(BIN)/python -m compare.fuzz --seconds $(FUZZ_SECONDS) --out out/fuzz

bench: venv povray
	$(BIN)/povc bench scenes --out out/bench --quick

# the course notes' topics as pictures (povc explain pages and maps), regenerated from the tracer
teaching: venv
	$(BIN)/python -m compare.teaching docs/teaching

# one pixel's page: the hollow shell's two intervals, its shadow rays
explain-demo: venv
	$(BIN)/povc explain scenes/12_csg_noncontiguous.pov 80 60 +W160 +H120 --out out/explain-demo

clean:
	rm -rf out .cache .pytest_cache
