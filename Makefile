# vislight: the two commands of the quick start, and a few helpers.
#   make run   set up, then open the GUI (with a display) or render the default scene to out/
#   make test  set up, then run the whole test suite (Qt tests under Xvfb)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.vislight-installed
# pytest-xdist workers (each its own Xvfb from pytest-xvfb and its own EGL context)
WORKERS ?= 2

.PHONY: run test test-gl test-no-opengl upgrade mutants lint bench bench-quick screenshots api-images lessons translations clean setup

$(STAMP): pyproject.toml constraints.txt scripts/setup.sh scripts/vislight-early-sigint.pth
	bash scripts/setup.sh
	touch $(STAMP)

setup: $(STAMP)

run: $(STAMP)
	$(VENV)/bin/vislight run

# every test runs once: those marked render/gui with OpenGL and Xvfb, the rest with OpenGL
# taken away (which proves they need none); each half over $(WORKERS) xdist workers
test: $(STAMP)
	$(PY) -m ruff check vislight ui tests benchmarks examples
	$(VENV)/bin/lint-imports
	$(MAKE) --no-print-directory test-gl
	$(MAKE) --no-print-directory test-no-opengl

# the tests that render (EGL) or open a Qt window (each worker's own Xvfb, -noreset)
test-gl: $(STAMP)
	$(PY) -m pytest -n $(WORKERS) -m "render or gui"

# the tests not marked render/gui, with every VTK render window made to fail (and no EGL,
# no X): proves they need no OpenGL, and that the tests mark every one that does
test-no-opengl: $(STAMP)
	env -u DISPLAY VISLIGHT_BLOCK_OPENGL=1 $(PY) -m pytest -n $(WORKERS) -q -p no:xvfb -m "not render and not gui"

# a deliberate upgrade of the stack: the newest packages, the baselines made again, the
# new versions pinned (look at tests/_failed_images and the new baselines before committing)
upgrade:
	VISLIGHT_UNPINNED=1 bash scripts/setup.sh
	$(PY) -m pytest -n $(WORKERS) -m render --regen-baselines -q
	(head -3 constraints.txt; $(VENV)/bin/pip freeze --exclude-editable | grep -v "^vislight") > constraints.txt.new
	mv constraints.txt.new constraints.txt
	touch $(STAMP)
	@echo "upgrade: now run make test, look at git diff tests/baselines, and commit"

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
