# Set-up is part of every target: a fresh machine needs only `make demo` or `make test`.
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

.PHONY: setup system-deps demo test bench lint clean-cache constraints

setup: $(STAMP)

# open3d 0.20 needs the system library libusb-1.0 to import.
system-deps:
	@if ! ldconfig -p | grep -q 'libusb-1.0.so'; then \
	  echo "installing libusb-1.0-0 (needed by open3d)"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq libusb-1.0-0; \
	fi

$(STAMP): pyproject.toml constraints.txt | system-deps
	@command -v $(PYTHON) >/dev/null || { echo "needs $(PYTHON)"; exit 1; }
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	# torch first and pinned: this resolves to the CPU build on this machine.
	$(PY) -m pip install -q -c constraints.txt "torch==2.13.0"
	$(PY) -m pip install -q -c constraints.txt -e ".[dev]"
	@touch $(STAMP)

demo: setup system-deps
	$(VENV)/bin/regrasp demo

test: setup system-deps
	$(PY) -m pytest

bench: setup system-deps
	$(PY) benchmarks/run_all.py

lint: setup
	$(VENV)/bin/ruff check regrasp_tamp tests benchmarks

clean-cache:
	rm -rf .cache

# Re-pin constraints.txt to what the venv holds (after a change to pyproject.toml's dependencies).
constraints: setup
	@{ sed -n '/^#/p' constraints.txt; $(PY) -m pip freeze | grep -v -i -E '^-e|^regrasp|^torch=='; } > constraints.tmp
	@mv constraints.tmp constraints.txt
