# One entry point for students, instructors and CI. Every target creates the project's virtual
# environment first if it is missing (or out of date with the requirements): the students' set
# (requirements.txt: the notebooks, their widgets, Voila) for lab, practice, present and figures;
# the developers' (requirements-dev.txt: the test tools, linters and type checker too) for the
# rest. Both live in .venv, each with its stamp; the developers' set includes the students'.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
NB     ?= 01
PORT   ?= 8866
IP     ?= 127.0.0.1
# Voila runs in notebooks/ so that notebooks/voila.json applies: it leaves out the cells tagged
# hide-in-app (the worked solution), keeping the exercise and the interactive section.
PRESENTED = $(firstword $(wildcard notebooks/$(NB)_*.ipynb))
# make present, for a room (tools/present.py): a token is made when IP is not a loopback address
# and none is given (TOKEN=, or VOILA_ARGS=--token=..); figures and readouts SCALE times larger;
# POOL kernels preheated; kernels idle CULL seconds with no page connected are shut down.
TOKEN  ?=
SCALE  ?= 1.5
POOL   ?= 10
CULL   ?= 600
# More options for Voila, e.g. VOILA_ARGS=--theme=dark.
VOILA_ARGS ?=

# make practice SEED=N: the practice notebook of variant N, written once into PRACTICE_DIR (your
# answers in it are kept when you come back) and opened in JupyterLab.
SEED         ?=
PRACTICE_DIR ?= practice
PRACTICE_NB   = $(PRACTICE_DIR)/practice-$(shell echo '$(SEED)' | sed 's/^0*\([0-9]\)/\1/').ipynb

.PHONY: help venv lab exercises practice test lint bench present figures screenshots notebooks clean

help:  ## list the targets
	@grep -E '^[a-z]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

# The developers' set: everything (pyproject.toml's `dev` extra, editable).
# Installed by uv (from the registry, into the venv: its downloads in parallel, a clean
# machine's venv in a fraction of pip's time); PIP=pip installs it with pip instead.
PIP ?= uv
$(BIN)/.installed: requirements-dev.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip $(if $(filter uv,$(PIP)),uv)
	$(if $(filter uv,$(PIP)),$(BIN)/uv pip install --quiet --python $(BIN)/python,$(BIN)/python -m pip install --quiet) -r requirements-dev.txt
	touch $@

# The students' set: requirements.txt's extras (its one line `.[notebooks,...]`), editable so
# that the notebooks see this clone's package; no pytest, ruff or Playwright.
STUDENT_EXTRAS := $(shell sed -n 's/^\.\[\(.*\)\]$$/\1/p' requirements.txt)
$(BIN)/.installed-lab: requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[$(STUDENT_EXTRAS)]"
	touch $@

# What the students' targets need: the developers' set where it is installed, else the students'.
STUDENT_SET := $(if $(wildcard $(BIN)/.installed),$(BIN)/.installed,$(BIN)/.installed-lab)

venv: $(BIN)/.installed  ## create the virtual environment .venv with the developers' set (tests, linters)

# JupyterLab refuses to run as root (containers, CI machines) unless told to.
LAB_ARGS ?= $(if $(filter 0,$(shell id -u)),--allow-root)

lab: $(STUDENT_SET)  ## open the notebook collection in JupyterLab (the students' set only; the exercises: notebooks/exercises/)
	@echo "The notebooks are in notebooks/; the exercises, where you write the code and run its checks, in notebooks/exercises/ (make exercises opens them)."
	$(BIN)/jupyter lab --ServerApp.root_dir=$(CURDIR) --LabApp.default_url=/lab/tree/notebooks $(LAB_ARGS)

exercises: $(STUDENT_SET)  ## open the exercises in JupyterLab: write the functions, run the check under each
	@echo "Run a notebook's set-up cell, replace each ... by your code, run its cell, then the check cell below it. Solutions: notebooks/exercises/solutions/."
	$(BIN)/jupyter lab --ServerApp.root_dir=$(CURDIR) --LabApp.default_url=/lab/tree/notebooks/exercises $(LAB_ARGS)

practice: $(STUDENT_SET)  ## your own exam, answers checked as you go: make practice SEED=N (any whole number)
	@case "$(SEED)" in ''|*[!0-9]*) echo "make practice SEED=N: N is your own number, a non-negative integer (e.g. make practice SEED=2027); the same N always gives the same exam"; exit 2;; esac
	test -f $(PRACTICE_NB) || $(BIN)/planar3r practice --seed $(SEED) --out $(PRACTICE_DIR)
	$(BIN)/jupyter lab --ServerApp.root_dir=$(CURDIR) --LabApp.default_url=/lab/tree/$(PRACTICE_NB) $(LAB_ARGS)

# make test spreads the suite over JOBS processes (pytest-xdist): the browser tests in one of them,
# one after another (they share one browser and time what a page does), every other module's
# or notebook's tests in one process each beside them (the grouping: conftest.py).
JOBS ?= auto

test: venv  ## run the whole test suite: unit tests, doctests, notebooks (nbval), browser tests
	$(BIN)/python -m pytest -n $(JOBS) --dist loadgroup --no-loadscope-reorder

lint: venv  ## ruff; the package's layers (lint-imports); its rules (tools/lint_rules.py); its types (mypy)
	$(BIN)/ruff check .
	$(BIN)/lint-imports
	$(BIN)/python tools/lint_rules.py
	$(BIN)/mypy

bench: venv  ## print the benchmark table (slider costs, H on large grids, nbval wall time, time to interactive)
	$(BIN)/python -m benchmarks

present: $(STUDENT_SET)  ## notebook NB as a classroom app under Voila, e.g. make present NB=03 (IP=0.0.0.0 for the room)
	@test -n "$(PRESENTED)" || { echo "no notebook notebooks/$(NB)_*.ipynb (NB=01..04)"; exit 1; }
	cd notebooks && $(abspath $(BIN))/python $(CURDIR)/tools/present.py $(notdir $(PRESENTED)) \
	    --ip=$(IP) --port=$(PORT) --token='$(TOKEN)' --scale=$(SCALE) --pool=$(POOL) \
	    --cull-idle=$(CULL) -- $(VOILA_ARGS)

screenshots: venv  ## the README's pictures of an app before and after Show answers (needs Chromium)
	$(BIN)/python tools/app_screenshots.py $(NB)

figures: $(STUDENT_SET)  ## regenerate the README's pictures in docs/
	$(BIN)/python -m planar3r.figures docs

clean:  ## remove the virtual environment and caches
	rm -rf $(VENV) .pytest_cache .hypothesis .ruff_cache .import_linter_cache .mypy_cache artifacts

notebooks: venv  ## re-execute every notebook in place, the exercises and their solutions too (refresh the committed outputs)
	$(BIN)/python tools/execute_notebooks.py
