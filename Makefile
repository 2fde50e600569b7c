# vislight: the two commands of the quick start, and a few helpers.
#   make run   set up, then open the GUI (with a display) or render the default scene to out/
#   make test  set up, then run the whole test suite (Qt tests under Xvfb)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.vislight-installed

.PHONY: run test test-no-opengl mutants lint bench bench-quick screenshots api-images lessons translations clean setup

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
	$(MAKE) --no-print-directory test-no-opengl

# the tests not marked render/gui, with every VTK render window made to fail (and no EGL,
# no X): proves they need no OpenGL, and that tests/conftest.py marks every one that does
test-no-opengl: $(STAMP)
	env -u DISPLAY VISLIGHT_BLOCK_OPENGL=1 $(PY) -m pytest -q -p no:xvfb -m "not render and not gui"

# mutation testing (not part of make test): plants 39 lighting mistakes in copies of the
# tree and runs the oracle, render and reference tests against each; prints the table
mutants: $(STAMP)
	$(PY) scripts/mutants.py -j 2

lint: $(STAMP)
	$(PY) -m ruff check vislight ui tests benchmarks examples
	$(VENV)/bin/lint-imports

bench: $(STAMP)
	$(VENV)/bin/vislight bench -o out/bench

bench-quick: $(STAMP)
	$(VENV)/bin/vislight bench --quick -o out/bench-quick

screenshots: $(STAMP)
	xvfb-run -a -s "-noreset -screen 0 1600x1000x24" $(PY) -m vislight_ui.screenshots docs/images

# the pictures of docs/python-api.md: every example of examples/, saved into docs/images
api-images: $(STAMP)
	for f in examples/[a-z]*.py; do $(PY) $$f docs/images || exit 1; done

# docs/lessons: a page per lesson with its screenshots in English and Croatian
lessons: $(STAMP)
	xvfb-run -a -s "-noreset -screen 0 1600x1000x24" $(PY) -m vislight_ui.lesson_docs docs/lessons

# the GUI's tr() strings into ui/i18n/vislight_hr.ts, and its compiled .qm
translations: $(STAMP)
	$(PY) scripts/translations.py update release missing

clean:
	rm -rf out .pytest_cache
