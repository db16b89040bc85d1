# The book's two commands are `make book` and `make test`; both do all of their own set-up.
SHELL := /bin/bash
.DEFAULT_GOAL := help

VENV   ?= .venv
PY     := $(VENV)/bin/python
JB     := $(VENV)/bin/jupyter-book
STAMP  := $(VENV)/.rotbook-installed
HTML   := _build/html
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
# The modules whose docstring Examples `make test` runs (__init__.py and the private modules
# that define every public function; tests/test_docstrings.py checks that none lives elsewhere).
DOCTESTS := $(wildcard src/rotations/_*.py)

# Off-screen VTK through EGL; no display is needed. The book build marks its kernels so that
# scenes and players rely on the site's shared scripts instead of inlining them.
export VTK_DEFAULT_OPENGL_WINDOW := vtkEGLRenderWindow
export PYDEVD_DISABLE_FILE_VALIDATION := 1
export PIP_DISABLE_PIP_VERSION_CHECK := 1

.PHONY: help setup system-test book html test lab serve notebooks bench clean

help:
	@echo "make book       set up, execute every chapter, build the site into $(HTML)"
	@echo "make test       set up, then lint, unit tests, notebooks, strict build, browser test"
	@echo "make lab        JupyterLab with the chapters opening as notebooks"
	@echo "make serve      serve $(HTML) on http://127.0.0.1:8000"
	@echo "make notebooks  write .ipynb copies of the chapters under _build/ipynb"
	@echo "make bench      run the speed benchmarks of the rotations package"
	@echo "make clean      remove _build (and the execution cache in it)"

# --- set-up: a virtual environment holding exactly requirements.lock, and the project -------
$(STAMP): requirements.lock pyproject.toml
	@test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet -r requirements.lock
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	@touch $@

setup: $(STAMP)
	@tools/ensure-system.sh book

system-test: $(STAMP)
	@tools/ensure-system.sh test

# --- the book -------------------------------------------------------------------------------
html: setup
	@# Chapters run in parallel into the execution cache first; the build then only renders.
	@$(PY) book/_ext/rotbook_exec.py --jobs $(JOBS)
	@# A failed build must not leave an environment that makes the next run look clean.
	ROTBOOK_BUILD=1 $(JB) build . --builder html -W -n --keep-going || { rm -rf _build/.doctrees; exit 1; }
	@$(PY) tools/report.py exec-times

book: html
	@echo "The book is at $(abspath $(HTML)/index.html)"

# --- the tests: each stage stops the run and names itself when it fails ----------------------
test: setup system-test
	@# The chapters' code cells are linted too, at their own line numbers (tools/lint_chapters.py).
	@tools/stage.sh "lint: ruff check, and the chapters' code" \
		sh -c '$(VENV)/bin/ruff check . && $(PY) tools/lint_chapters.py'
	@# Spread over the cores (pytest-xdist): the tests are independent, and most of them compute.
	@tools/stage.sh "package tests: pytest tests, and the docstrings' examples" \
		$(PY) -m pytest -q tests $(DOCTESTS) --doctest-modules -m "not notebooks and not browser" -n $(JOBS)
	@tools/stage.sh "notebooks: every chapter from a fresh kernel" $(PY) -m pytest -q tests -m notebooks
	@tools/stage.sh "strict book build: -W -n --keep-going" $(MAKE) --no-print-directory html
	@# Two browsers at once (pytest-xdist, from the lock): the stage waits on pages more than it computes.
	@tools/stage.sh "browser: every page in headless chromium" $(PY) -m pytest -q tests -m browser -n $(JOBS)
	@$(PY) tools/report.py page-weights
	@echo "make test: all stages passed"

# --- working with the sources ------------------------------------------------------------------
lab: setup
	@# jupytext (installed from the lock) opens the MyST chapters as notebooks.
	$(VENV)/bin/jupyter lab --ip 127.0.0.1 notebooks

serve:
	@test -f $(HTML)/index.html || { echo "no site yet: run 'make book' first"; exit 1; }
	$(PY) -m http.server --bind 127.0.0.1 --directory $(HTML) 8000

notebooks: setup
	@mkdir -p _build/ipynb
	@for f in notebooks/*.md; do $(VENV)/bin/jupytext --quiet --to ipynb -o _build/ipynb/$$(basename $${f%.md}).ipynb $$f; done
	@echo "notebooks written to _build/ipynb/"

bench: setup
	OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 $(PY) benchmarks/bench.py

clean:
	rm -rf _build
