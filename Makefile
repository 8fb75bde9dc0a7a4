# Two set-up commands on a fresh machine: `make demo` and `make test`.
# Every Python package comes from requirements-dev.lock (exact versions and hashes,
# resolved by `make lock`); the runtime image uses requirements.lock, the same pins
# without the training and test extras. torch is the CPU build (torch==2.13.0+cpu),
# which this kind of machine keeps in /opt/wheels (pip finds it there).
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
LOCK := requirements-dev.lock
RUNTIME_LOCK := requirements.lock
JS_LOCK := tests/js/package-lock.json
# One resolution for both locks: the runtime lock is constrained to the dev lock's pins.
UV_COMPILE := $(BIN)/uv pip compile pyproject.toml --quiet --generate-hashes --python-version 3.11 \
	--python-platform x86_64-manylinux_2_28 --find-links /opt/wheels --no-header

.PHONY: install demo test test-slow bench lock system-test-deps clean

$(STAMP): pyproject.toml $(LOCK) $(JS_LOCK)
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --require-hashes --no-deps -r $(LOCK)
	$(BIN)/pip install -q --no-deps --no-build-isolation -e .
	$(BIN)/pip check
	# Test-only JavaScript checkers of the GLB export, from their own lock file.
	if command -v npm >/dev/null; then cp tests/js/package.json $(JS_LOCK) $(VENV)/ && npm ci --silent --prefix $(VENV); fi
	touch $(STAMP)

install: $(STAMP)

# Re-resolve both lock files from pyproject.toml (needs the package index).
lock: $(STAMP)
	$(UV_COMPILE) --extra dev --extra build -o $(LOCK)
	$(UV_COMPILE) --extra build -c $(LOCK) -o $(RUNTIME_LOCK)
	cd tests/js && npm install --silent --package-lock-only

# The Debian packages the tests drive (Chromium for the preview page, Blender for
# the import checks). Installed when we are root with apt; otherwise the tests that
# need them skip and say why.
SYSTEM_TEST_PACKAGES := chromium blender python3-numpy
system-test-deps:
	@missing=""; for p in $(SYSTEM_TEST_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -z "$$missing" ]; then exit 0; fi; \
	if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		echo "installing the tests' system packages:$$missing"; \
		(apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing) >/dev/null \
		|| echo "could not install$$missing: the tests that need them will skip"; \
	else echo "not root or no apt-get: the tests that need$$missing will skip"; fi

# Exit 1 from synthesize means the clip was written but the motion failed (a fall,
# a timeout): the demo still shows it. Bad input (2) or a policy problem (3) fail.
DEMO ?= corridor_walk
demo: $(STAMP)
	@$(BIN)/interscene synthesize examples/$(DEMO)/scene.json examples/$(DEMO)/instruction.json -o out/demo --seed 0; \
	rc=$$?; \
	if [ $$rc -eq 1 ]; then echo "demo: clip written to out/demo, but the motion failed: see out/demo/metrics.json"; \
	elif [ $$rc -ne 0 ]; then exit $$rc; else echo "demo: clip written to out/demo"; fi

test: $(STAMP) system-test-deps
	$(BIN)/python -m pytest -q -m "not slow" tests

test-slow: $(STAMP) system-test-deps
	$(BIN)/python -m pytest -q -m slow tests

bench: $(STAMP)
	for b in bench/bench_*.py; do $(BIN)/python $$b || exit 1; done

clean:
	rm -rf out build *.egg-info
