# naogait: the two commands a new user needs.
#   make demo   create .venv if missing, install naogait, run the main job
#   make test   the same install, then ruff (lint + format), mypy and the whole pytest suite
#               (installs Debian's chromium for the replay's browser test when it is missing)
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
OUT    ?= build
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: demo test install lint typecheck pytest browser clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

# constraints.txt pins every dependency at the version the figures in docs/ were measured with
$(STAMP): pyproject.toml constraints.txt | $(BIN)/python
	$(BIN)/python -m pip install --upgrade pip >/dev/null
	$(BIN)/python -m pip install -c constraints.txt -e '.[test]'
	$(BIN)/python -m naogait.warmup
	touch $(STAMP)

install: $(STAMP)

demo: install
	$(BIN)/naogait demo --out $(OUT) --report report

lint: install
	$(BIN)/ruff check src tests benchmarks tools
	$(BIN)/ruff format --check src tests benchmarks tools

typecheck: install
	$(BIN)/mypy

# the 3D replay is tested in a real browser (tests/report/test_replay_browser.py)
browser:
	@command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1 || \
	  { echo "installing Debian's chromium for the browser test"; \
	    $(SUDO) apt-get update -qq && $(SUDO) apt-get install -y -qq chromium >/dev/null; }

pytest: install browser
	$(BIN)/python -m pytest -q -n 2
	NAOGAIT_BROWSER=required $(BIN)/python -m pytest -q -n 2 -m slow

test: lint typecheck pytest

clean:
	rm -rf $(OUT) .pytest_cache .mypy_cache .ruff_cache
