# The commands people type. Each target creates the virtual environment (.venv) if it is
# missing and installs the pinned dependencies (requirements.lock) into it first.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.eme121-installed
PORT   ?= 8000
# make check-site clicks the rerun viewer on the first page that has one (it is one snippet on
# every page; each click loads 43 MB of wasm in a software renderer, 30-140 s): VIEWERS=all for
# every page
VIEWERS ?= one
# the largest first visit of a page, MB (issue 11's goal)
PAGE_LIMIT_MB ?= 5
NODE_STAMP := node_modules/.eme121-installed
# TeX set for `make pdf` (Debian packages; measured as the smallest that builds the book)
TEX_PACKAGES := latexmk texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended \
                texlive-xetex fonts-freefont-otf lmodern poppler-utils

.PHONY: all book executed test lint pdf pdf-deps check-site browser-deps node-deps serve lab bench clean venv

all: book

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	@$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "eme121 needs Python 3.11 (set PYTHON=python3.11)"'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip>=24"
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e .
	# the notebooks' kernel, inside the venv, so no kernel of another Python is picked up
	$(BIN)/python -m ipykernel install --sys-prefix --name eme121 --display-name "Python (eme121)" >/dev/null
	$(BIN)/rerun analytics disable >/dev/null 2>&1 || true
	touch $(STAMP)

# the site's JavaScript dependencies (uPlot), from the npm registry, exactly as package-lock.json
# pins them
node-deps: $(NODE_STAMP)

$(NODE_STAMP): package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	touch $(NODE_STAMP)

# the site: every notebook executed afresh, warnings are errors
book: $(STAMP) $(NODE_STAMP) executed
	$(BIN)/python -m eme121.web.viewer _extra
	$(BIN)/jupyter-book build . --all -W -n --keep-going
	@# the PDF is served beside the site once built (make pdf copies it too)
	test ! -f _build/latex/eme121.pdf || cp _build/latex/eme121.pdf _build/html/eme121.pdf

# every notebook executed once (in parallel, one per core) for this package source; both
# builds read the results; the time of each is in _build/execution-times.txt
executed: $(STAMP)
	$(BIN)/python tools/execute_book.py

# tests/ and every notebook (nbval), two workers, one notebook per worker; the 15 slowest are listed.
# The browser and TeX tests need chromium and xelatex: installed first, so none of them skips
# (the JavaScript's own tests, tests/js, run under Node's test runner inside it: test_js_*.py)
test: $(STAMP) $(NODE_STAMP) lint browser-deps pdf-deps
	$(BIN)/python -m pytest -n 2 --dist loadfile --durations=15

# the linters: ruff (configuration and its few justified exceptions: pyproject.toml, [tool.ruff])
# and import-linter (the package's layers, the chapters' independence, no import circle:
# pyproject.toml, [tool.importlinter])
lint: $(STAMP)
	$(BIN)/ruff check src tests bench tools
	$(BIN)/lint-imports --no-cache

pdf-deps:
	@command -v xelatex >/dev/null && command -v latexmk >/dev/null && command -v pdftotext >/dev/null || \
	  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $(TEX_PACKAGES); }

pdf: $(STAMP) pdf-deps executed
	rm -rf _build/latex
	$(BIN)/jupyter-book build . --builder pdflatex --all
	@# fails on missing content, raw markup and any overfull box over 20 pt (see tools/check_pdf.py)
	$(BIN)/python tools/check_pdf.py _build/latex --strict
	test ! -d _build/html || cp _build/latex/eme121.pdf _build/html/eme121.pdf

# Debian's chromium and its driver, for the real-browser check of the site
browser-deps:
	@command -v chromium >/dev/null && command -v chromedriver >/dev/null || \
	  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium chromium-driver; }

# the built site in a real (headless) browser, served on 127.0.0.1: see tools/check_site.py
check-site: $(STAMP) $(NODE_STAMP) browser-deps
	@test -d _build/html || { echo "no site yet: run 'make book' (and 'make pdf') first"; exit 1; }
	$(BIN)/python tools/check_site.py _build/html --viewers $(VIEWERS) --page-limit-mb $(PAGE_LIMIT_MB)

serve:
	@test -d _build/html || { echo "no site yet: run 'make book' first"; exit 1; }
	$(BIN)/python -m http.server $(PORT) --bind 127.0.0.1 --directory _build/html

lab: $(STAMP)
	$(BIN)/jupyter lab --ip 127.0.0.1 --no-browser book

bench: $(STAMP) $(NODE_STAMP)
	$(BIN)/python bench/bench_lab1.py
	$(BIN)/python bench/bench_sweep.py
	$(BIN)/python bench/bench_startup.py
	$(BIN)/python bench/bench_js.py

clean:
	rm -rf _build _extra/rerun-viewer _extra/recordings .pytest_cache
