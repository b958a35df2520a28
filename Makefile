# Two commands do everything on a fresh machine: `make demo` and `make test`. `make check` is the edit-test loop: ruff and
# the unit tier (pytest.ini; unimorph_harness/tiers.py says what each tier holds).
SHELL := /bin/bash
ENV := source scripts/env.sh

.PHONY: setup demo test check lint bench clean params params-check

setup:
	@bash scripts/setup.sh

demo: setup
	@$(ENV) && python scripts/demo.py

test: setup
	@$(ENV) && ruff check . && python -m pytest -q test

check: setup
	@$(ENV) && ruff check . && python -m pytest -q -m unit test

lint: setup
	@$(ENV) && ruff check .

bench: setup
	@$(ENV) && python benchmarks/bench_morphology.py

clean:
	rm -rf build install log .venv

# config/params.yaml and the parameter table of docs/node.md, from unimorph_grasp_ros/grasp_service/parameters.py
PARAMS_MAIN := python -c 'import sys; from unimorph_grasp_ros.grasp_service.parameters import main; sys.exit(main(sys.argv[1:]))'
params: setup
	@$(ENV) && $(PARAMS_MAIN) --write

params-check: setup
	@$(ENV) && $(PARAMS_MAIN)
