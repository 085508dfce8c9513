"""What the subcommands share: defaults, help texts, JSON output and the planner's options."""

from __future__ import annotations

import json
from pathlib import Path

from regrasp_tamp.paths import SCENES_DIR

DEFAULT_SCENE = SCENES_DIR / "teaser.yaml"
PLANNER_HELP = ("set a PlannerConfig field, SECTION.FIELD=VALUE (repeatable), e.g. --planner "
                "certification.recovery_tilt_deg=5")
THREADS_HELP = "torch threads of the learned sampler (default 1; 2: faster on an idle 2-core machine, plans may differ)"


def print_json(data, out: str | None = None) -> None:
    text = json.dumps(data, indent=2)
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(text + "\n")
    else:
        print(text)


def planner_config(args, *overrides: str):
    """PlannerConfig from the flags' `overrides` ("SECTION.FIELD=VALUE") and then `--planner`'s."""
    from regrasp_tamp.planner import PlannerConfig

    return PlannerConfig().with_overrides([*overrides, *(args.planner or [])])
