# Two commands do everything on a fresh machine: `make demo` and `make test`. `make check` is the edit-test loop: ruff and
# the unit tier (pytest.ini; unimorph_harness/tiers.py says what each tier holds).
SHELL := /bin/bash
ENV := source scripts/env.sh

.PHONY: setup demo test check lint bench figures clean params params-check

setup:
	@bash scripts/setup.sh

demo: setup
	@$(ENV) && python scripts/demo.py

test: setup
	@$(ENV) && ruff check . && python -m pytest -q -n auto --dist loadfile test

check: setup
	@$(ENV) && ruff check . && python -m pytest -q -m unit test

lint: setup
	@$(ENV) && ruff check .

# The quick regression benchmarks at their full settings (a few minutes on 2 cores), then the figures page. The
# others run longer and by hand: docs/figures.md names each one's command, and every benchmark's --help its options.
bench: setup
	@$(ENV) && python benchmarks/bench_morphology.py && python benchmarks/bench_single_view.py \
		&& python benchmarks/bench_node_startup.py && python benchmarks/figures.py

# docs/figures.md and README's figures block from benchmarks/results/ (JSON only: no venv needed)
figures:
	@python3 benchmarks/figures.py

clean:
	rm -rf build install log .venv

# config/params.yaml and the parameter table of docs/node.md, from unimorph_grasp_ros/grasp_service/parameters.py
PARAMS_MAIN := python -c 'import sys; from unimorph_grasp_ros.grasp_service.parameters import main; sys.exit(main(sys.argv[1:]))'
params: setup
	@$(ENV) && $(PARAMS_MAIN) --write

params-check: setup
	@$(ENV) && $(PARAMS_MAIN)

# docs/images/grasp.png, the README picture: scripts/readme_image.py (plan, then verify --png; fixed seed)
.PHONY: readme-image
readme-image: setup
	@$(ENV) && python scripts/readme_image.py
