"""What the subcommands share: defaults, help texts, JSON output and the planner's options."""

from __future__ import annotations

import argparse
import json
import math
import os
from pathlib import Path

from regrasp_tamp.paths import SCENES_DIR

DEFAULT_SCENE = SCENES_DIR / "teaser.yaml"
PLANNER_HELP = ("set a PlannerConfig field, SECTION.FIELD=VALUE (repeatable, after --config), e.g. --planner "
                "certification.recovery_tilt_deg=5")
CONFIG_HELP = "the planner's settings as YAML, {section: {field: value}} (see docs/planner.md)"
THREADS_HELP = "torch threads of the learned sampler (default 1; 2: faster on an idle 2-core machine, plans may differ)"


def print_json(data, out: str | None = None) -> None:
    text = json.dumps(data, indent=2)
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(text + "\n")
    else:
        print(text)


def check_output(path: str | None, option: str) -> None:
    """Refuse an output path that cannot be written, before any work: a folder, or under a folder
    that is read-only or is a file (missing folders are made when the file is written)."""
    if path is None:
        return
    target = Path(path)
    if target.is_dir():
        raise ValueError(f"{option} {path}: is a folder, not a file")
    parent = target.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise ValueError(f"{option} {path}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK) or (target.exists() and not os.access(target, os.W_OK)):
        raise ValueError(f"{option} {path}: not writable")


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
