"""What the subcommands share: defaults, help texts, JSON output, progress, logging and the planner's options."""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import sys
import threading
import time
from pathlib import Path

from regrasp_tamp.errors import InputError
from regrasp_tamp.paths import BENCH_SCENES_DIR, SCENES_DIR

DEFAULT_SCENE = "teaser"
MODELS_HELP = "the placement sampler's weights (default: the shipped ones, regrasp_tamp/placement/models/)"
SCENE_HELP = "scene YAML, or the name of a scene the package ships (teaser, tabletop, bench_00 ... bench_29)"
PLANNER_HELP = ("set a PlannerConfig field, SECTION.FIELD=VALUE (repeatable, after --config), e.g. --planner "
                "certification.recovery_tilt_deg=5")
CONFIG_HELP = "the planner's settings as YAML, {section: {field: value}} (see docs/planner.md)"
KNOWLEDGE_HELP = ("where the planner's object models come from: perceived (estimated from the cameras' clouds "
                  "alone, the default) or models (the library's true models)")
THREADS_HELP = "torch threads of the learned sampler (default 1; 2: faster on an idle 2-core machine, plans may differ)"
JSON_HELP = "write the result as JSON to OUT ('-': standard output, and nothing else there)"
STDOUT = "-"  # as an output path: standard output

_log = logging.getLogger("regrasp_tamp.cli")
# Where `print_json(data, "-")` writes: standard output as it was when `main` started (`main`
# sends the commands' other printing to standard error while JSON goes to standard output).
json_stream = None


def scene_path(scene: str) -> Path:
    """The YAML file of the scene argument: a path as given when it exists, else a shipped scene's
    name (`SCENES_DIR`, `BENCH_SCENES_DIR`). A missing file with a suffix is left to `Scene.from_yaml`'s error."""
    path = Path(scene)
    if path.exists() or path.suffix:
        return path
    shipped = [d / f"{scene}.yaml" for d in (SCENES_DIR, BENCH_SCENES_DIR) if (d / f"{scene}.yaml").is_file()]
    if not shipped:
        raise InputError(f"{scene}: no such scene file, and no shipped scene of that name (teaser, tabletop, "
                         "bench_00 ... bench_29)")
    return shipped[0]


def json_to_stdout(args) -> bool:
    """Whether this command's JSON goes to standard output (`--json -`)."""
    return getattr(args, "json", None) == STDOUT


def write_output(text: str, out: str) -> None:
    """`text` to the file `out` (its folders made), or to standard output for `out == "-"`."""
    if out == STDOUT:
        stream = json_stream or sys.stdout
        stream.write(text + "\n")
        stream.flush()
        return
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    Path(out).write_text(text + "\n")
    _log.info("wrote %s", out)


def print_json(data, out: str | None = STDOUT) -> None:
    """`data` as indented JSON to the file `out`, or to standard output (`out` "-" or None)."""
    write_output(json.dumps(data, indent=2), out or STDOUT)


def check_output(path: str | None, option: str) -> None:
    """Refuse an output path that cannot be written, before any work: a folder, or under a folder
    that is read-only or is a file (missing folders are made when the file is written). "-"
    (standard output) is always fine."""
    if path is None or path == STDOUT:
        return
    target = Path(path)
    if target.is_dir():
        raise InputError(f"{option} {path}: is a folder, not a file")
    parent = target.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise InputError(f"{option} {path}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK) or (target.exists() and not os.access(target, os.W_OK)):
        raise InputError(f"{option} {path}: not writable")


class _Formatter(logging.Formatter):
    """INFO as the bare message; the other levels prefixed with theirs ("warning: ...")."""

    def format(self, record: logging.LogRecord) -> str:
        message = record.getMessage()
        if record.exc_info:
            message += "\n" + self.formatException(record.exc_info)
        if record.levelno == logging.INFO:
            return message
        return f"{record.levelname.lower()}: {message}"


def configure_logging(verbosity: int) -> logging.Handler:
    """Log to standard error at the level `verbosity` selects for the library (logger
    `regrasp_tamp`): -2 and below ERROR, -1 WARNING (`-q`, Drake's INFO lines dropped too), 0 INFO
    (the default), 1 and above DEBUG (`-v`); other packages' warnings. The handler sits on the
    root logger (so that Drake's first message does not add `logging.basicConfig`'s); `main`
    removes it with `remove_logging` when the command ends."""
    level = {-2: logging.ERROR, -1: logging.WARNING, 0: logging.INFO}.get(max(-2, min(verbosity, 1)),
                                                                         logging.DEBUG)
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(_Formatter())
    root = logging.getLogger()
    root.addHandler(handler)
    if root.level > logging.WARNING or root.level == logging.NOTSET:
        root.setLevel(logging.WARNING)
    logging.getLogger("regrasp_tamp").setLevel(level)
    if level > logging.INFO:  # Drake sets its logger's level when pydrake loads: filter here instead
        handler.addFilter(lambda record: record.name != "drake" or record.levelno >= level)
    return handler


def remove_logging(handler: logging.Handler) -> None:
    logging.getLogger().removeHandler(handler)


class SearchProgress:
    """A one-line display of the planner's progress on a terminal, redrawn in place twice a second:
    "planning: 14 nodes, 31 edges, 12.5 s". Use as `solve_regrasp(..., progress=display)` inside
    `with display:`; where `stream` is not a terminal it draws nothing."""

    def __init__(self, stream=None, enabled: bool | None = None, interval_s: float = 0.5):
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.interval_s = interval_s
        self.latest: dict = {}
        self.start = time.perf_counter()
        self._stop = threading.Event()
        self._thread = None

    def __call__(self, info: dict) -> None:
        self.latest = dict(info)

    def line(self) -> str:
        info = self.latest
        search = f" (search {info['search']})" if info.get("search", 1) > 1 else ""
        return (f"planning: {info.get('nodes', 0)} nodes, {info.get('edges', 0)} edges, "
                f"{time.perf_counter() - self.start:.1f} s{search}")

    def _draw(self) -> None:
        self.stream.write("\r" + self.line() + "\x1b[K")
        self.stream.flush()

    def _run(self) -> None:
        while not self._stop.wait(self.interval_s):
            self._draw()

    def __enter__(self) -> SearchProgress:
        self.start = time.perf_counter()
        if self.enabled:
            self._thread = threading.Thread(target=self._run, daemon=True)
            self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
            self._draw()
            self.stream.write("\n")
            self.stream.flush()


def planner_config(args, *overrides: str):
    """PlannerConfig from `--config FILE` (default: the defaults), then the flags' `overrides`
    ("SECTION.FIELD=VALUE"), then `--planner`'s."""
    from regrasp_tamp.planner import PlannerConfig

    base = PlannerConfig.from_yaml(args.config) if args.config else PlannerConfig()
    return base.with_overrides([*overrides, *(args.planner or [])])


def positive_seconds(text: str) -> float:
    """argparse type: a positive, finite number of seconds."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"must be a positive number of seconds, not {text!r}")
    return value


def unit_interval(text: str) -> float:
    """argparse type: a number in [0, 1]."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be a number in [0, 1], not {text!r}")
    return value


def count(least: int):
    """argparse type: an integer >= `least`."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = least - 1
        if value < least:
            raise argparse.ArgumentTypeError(f"must be an integer >= {least}, not {text!r}")
        return value

    return parse
