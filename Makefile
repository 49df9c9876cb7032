# The two commands a new machine needs (see README):
#   make demo   set up, then run the default pipeline (synthetic human hand -> retargeter -> simulated hand)
#   make test   set up (with test-only system packages), then run the test suite
#   make lint   the quality gate: ruff (lint + format check) and mypy, configured in pyproject.toml
.PHONY: demo test setup bench graph lint
VENV := .venv

setup:
	@bash scripts/setup.sh

demo: setup
	$(VENV)/bin/orca run

test:
	@bash scripts/setup.sh --test
	$(VENV)/bin/python -m pytest -q

lint: setup
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/mypy orca

# make bench: every benchmarks/bench_*.py, on to the end; fails at the end naming the ones that failed.
# make bench BENCH_ARGS=--smoke: each in its smoke mode (tiny sizes, ~1.5 min; figures mean nothing).
BENCH_ARGS ?=
bench: setup
	@PYTHON=$(VENV)/bin/python bash scripts/bench.sh $(BENCH_ARGS)

# make graph: redraw the package import graph in docs/developing.md (scripts/import_graph.py; the layers are there)
graph:
	$(VENV)/bin/python scripts/import_graph.py --write
