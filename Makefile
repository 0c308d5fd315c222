# The two commands a newcomer needs:
#   make demo   set up, then run the main job on the built-in Dante II network
#   make test   set up, then run the whole test suite (slow, exhaustive and pybullet tests included)
# Set-up creates .venv, installs gaitnet with its test tools, and installs Graphviz and SPIN
# through the system package manager when it can (as root, or with password-less sudo).
# make test also builds TChecker (the reference timed checker) from ../shared when tck-reach is missing.

VENV   ?= .venv
PYTHON ?= python3
OUT    ?= out
BIN    := $(VENV)/bin
JOBS   ?= 2          # test processes (pytest-xdist, one file per process at a time); JOBS=0 runs in one
STAMP  := $(VENV)/.gaitnet-installed

.PHONY: setup demo test fast bench clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	@bash .ci/system-deps
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev,bench,cosim,cluster]'
	@touch $(STAMP)

demo: setup
	$(BIN)/gaitnet validate
	$(BIN)/gaitnet render -o $(OUT)/dante2.svg
	$(BIN)/gaitnet render --focus 'free_foot[0]' -o $(OUT)/free_foot.svg
	$(BIN)/gaitnet render --focus raise_legs -o $(OUT)/raise_legs.svg
	$(BIN)/gaitnet simulate --seconds 200 --fault slip@5:30 --fault bump@6:100 \
	  -o $(OUT)/slip-and-bump.jsonl --plot $(OUT)/slip-and-bump.png
	$(BIN)/gaitnet replay $(OUT)/slip-and-bump.jsonl
	@# exit 1 means a property fails (gait-order does; docs/verification.md): that is a result, not an error
	$(BIN)/gaitnet check --faults 2 --counterexample $(OUT)/gait-order.jsonl; test $$? -le 1
	$(BIN)/gaitnet replay $(OUT)/gait-order.jsonl
	$(BIN)/gaitnet report -o $(OUT)/report
	@echo "demo: open $(OUT)/report/index.html in a browser (diagrams, traces and plots are in $(OUT)/)"

# pytest exits 5 when it collects no test; that is not a failure of the suite.
test: setup
	@bash .ci/tchecker
	@PATH="$$PATH:$$HOME/.local/bin" $(BIN)/python -m pytest -m "slow or exhaustive or pybullet or not slow" -p no:cacheprovider -n $(JOBS) --dist loadfile $(PYTEST_ARGS); \
	  rc=$$?; if [ $$rc -eq 5 ]; then echo "pytest collected no tests"; rc=0; fi; exit $$rc

fast: setup
	$(BIN)/python -m pytest

bench: setup
	$(BIN)/python bench/table.py

clean:
	rm -rf $(VENV) $(OUT) build *.egg-info
