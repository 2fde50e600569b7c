# vislight: the two commands of the quick start, and a few helpers.
#   make run   set up, then open the GUI (with a display) or render the default scene to out/
#   make test  set up, then run the whole test suite (Qt tests under Xvfb)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.vislight-installed

.PHONY: run test lint bench bench-quick screenshots api-images clean setup

$(STAMP): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh
	touch $(STAMP)

setup: $(STAMP)

run: $(STAMP)
	$(VENV)/bin/vislight run

test: $(STAMP)
	$(PY) -m ruff check vislight ui tests benchmarks examples
	$(VENV)/bin/lint-imports
	$(PY) -m pytest

lint: $(STAMP)
	$(PY) -m ruff check vislight ui tests benchmarks examples
	$(VENV)/bin/lint-imports

bench: $(STAMP)
	$(VENV)/bin/vislight bench -o out/bench

bench-quick: $(STAMP)
	$(VENV)/bin/vislight bench --quick -o out/bench-quick

screenshots: $(STAMP)
	xvfb-run -a -s "-screen 0 1600x1000x24" $(VENV)/bin/vislight gui \
		data/scenes/lecture_vs_corrected.toml --screenshot docs/images/gui_main.png
	xvfb-run -a -s "-screen 0 1600x1000x24" $(PY) -m vislight_ui.screenshots docs/images

# the pictures of docs/python-api.md: every example of examples/, saved into docs/images
api-images: $(STAMP)
	for f in examples/[a-z]*.py; do $(PY) $$f docs/images || exit 1; done

clean:
	rm -rf out .pytest_cache
