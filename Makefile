# Two set-up commands on a fresh machine: `make demo` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install demo test test-slow bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	# Test-only JavaScript checkers of the GLB export (Khronos validator, three.js loader).
	if command -v npm >/dev/null; then npm install --silent --no-save --prefix $(VENV) gltf-validator@2.0.0-dev.3.10 three@0.170.0; fi
	touch $(STAMP)

install: $(STAMP)

# Exit 1 from synthesize means the clip was written but the motion failed (a fall,
# a timeout): the demo still shows it. Bad input (2) or a policy problem (3) fail.
DEMO ?= corridor_walk
demo: $(STAMP)
	@$(BIN)/interscene synthesize examples/$(DEMO)/scene.json examples/$(DEMO)/instruction.json -o out/demo --seed 0; \
	rc=$$?; \
	if [ $$rc -eq 1 ]; then echo "demo: clip written to out/demo, but the motion failed: see out/demo/metrics.json"; \
	elif [ $$rc -ne 0 ]; then exit $$rc; else echo "demo: clip written to out/demo"; fi

test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow" tests

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow tests

bench: $(STAMP)
	for b in bench/bench_*.py; do $(BIN)/python $$b || exit 1; done

clean:
	rm -rf out build *.egg-info
