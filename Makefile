# Two commands do everything on a fresh machine:
#   make demo   install vivgym and run the main job on its default configuration
#   make test   install the test tools and run the fast test suite
PYTHON ?= python3
TORCH_CPU ?= torch==2.13.0

.PHONY: install install-dev demo quick test test-slow test-ray lint bench clean-cache

install:
	$(PYTHON) -m pip install --quiet "$(TORCH_CPU)"
	$(PYTHON) -m pip install --quiet -e .

install-dev:
	$(PYTHON) -m pip install --quiet "$(TORCH_CPU)"
	$(PYTHON) -m pip install --quiet -e ".[dev]"

# The main job (about 6 minutes on 2 cores, numba compilation included): best fixed setting,
# PPO and SAC trained on the slow flow over 5 seeds each, every policy evaluated on both
# backends, report in results/main/report.md.
demo: install
	vivgym main configs/main.yaml --overwrite

# A one-minute look at the physics: modes and a steady simulation of the Fig. 8 conductor.
quick: install
	mkdir -p results
	vivgym modes configs/paper/fig8.yaml --count 5
	vivgym simulate configs/paper/fig8.yaml --sigma 0 --plot results/fig8_sigma0.png

test: install-dev
	$(PYTHON) -m ruff check .
	$(PYTHON) -m pytest -q -n 2 -m "not slow"

# The Ray path (optional extra vivgym[ray]) in its own virtual environment under build/: ray
# pins gymnasium 1.2.2, which must not replace the gymnasium of the main environment. Runs the
# RLlib tests (one PPO iteration per ID with a separate env-runner process) and a tiny
# `vivgym sweep` (2 seeds x PPO and SAC as Ray Tune trials on a local Ray, then the report).
RAY_VENV ?= build/venv-ray
test-ray:
	$(PYTHON) -m venv $(RAY_VENV)
	$(RAY_VENV)/bin/python -m pip install --quiet "$(TORCH_CPU)"
	$(RAY_VENV)/bin/python -m pip install --quiet -e ".[ray,dev]"
	$(RAY_VENV)/bin/python -m pytest -q -m slow tests/test_workers.py tests/test_sweep.py

test-slow: install-dev
	$(PYTHON) -m pytest -q -m slow

bench: install
	vivgym bench rom
	vivgym bench slowflow
	vivgym bench env

# numba caches compiled kernels beside the sources (__pycache__/*.nbi, *.nbc) and checks only
# each kernel's own file: after changing a physics module, clear the caches of the kernels that
# call into it (or all of them) so that none keeps an inlined copy of the old code.
clean-cache:
	find vivgym agents -name "*.nbi" -delete
	find vivgym agents -name "*.nbc" -delete
