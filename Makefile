# naogait: the two commands a new user needs.
#   make demo   create .venv if missing, install naogait, run the main job
#   make test   the same install, then ruff (lint + format), mypy and the whole pytest suite
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
OUT    ?= build

.PHONY: demo test install lint typecheck pytest clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

# constraints.txt pins every dependency at the version the figures in docs/ were measured with
$(STAMP): pyproject.toml constraints.txt | $(BIN)/python
	$(BIN)/python -m pip install --upgrade pip >/dev/null
	$(BIN)/python -m pip install -c constraints.txt -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

demo: install
	$(BIN)/naogait demo --out $(OUT) --report report

lint: install
	$(BIN)/ruff check src tests benchmarks tools
	$(BIN)/ruff format --check src tests benchmarks tools

typecheck: install
	$(BIN)/mypy

pytest: install
	$(BIN)/python -m pytest -q -n 2
	$(BIN)/python -m pytest -q -n 2 -m slow

test: lint typecheck pytest

clean:
	rm -rf $(OUT) .pytest_cache .mypy_cache .ruff_cache
