# Two commands do everything on a fresh machine: `make demo` and `make test`.
SHELL := /bin/bash
ENV := source scripts/env.sh

.PHONY: setup demo test lint bench clean

setup:
	@bash scripts/setup.sh

demo: setup
	@$(ENV) && python scripts/demo.py

test: setup
	@$(ENV) && ruff check . && python -m pytest -q test

lint: setup
	@$(ENV) && ruff check .

bench: setup
	@$(ENV) && python benchmarks/bench_morphology.py

clean:
	rm -rf build install log .venv
