"""Stable-placement prediction (numpy + torch only; nothing of Drake, the station or the planner).

The samplers and their settings load on first use (PEP 562 `__getattr__`), so that `placement.data`
(numpy only) imports without torch: the physics worker (`stability_worker`) starts in half the time.
"""

import importlib

SAMPLERS = ("learned", "random", "heuristic")
PLANNER_INPUT_TURNS = 6  # the planner needs placements in new orientations (see sampler.INPUT_TURNS)
# Torch threads of the planner's sampler. Two on an idle 2-core machine save 0.5-1.4 s of a scene's
# sampling, but the sums come out in another order: the plans can differ from
# one thread's (bench_11 lost its 7-step plan in 60 s), and beside another job two threads are slower.
PLANNER_THREADS = 1
_EXPORTS = {"HeuristicSampler": "baselines", "RandomSampler": "baselines", "CEMConfig": "cem",
            "ClearanceConfig": "clearance", "MODELS_DIR": "sampler", "PlacementSampler": "sampler",
            "PlacementSamples": "sampler"}


def _planner_cem():
    """The planner queries often: CEM refines the 8 best proposals only."""
    from regrasp_tamp.placement.cem import CEMConfig

    return CEMConfig(refine_top_k=8)


def _planner_clearance():
    """No clearance check: the planner settles every proposal against the object models itself
    (contact.settle), and with the cloud-based check it plans fewer benchmark scenes
    (docs/history/planner.md: the check takes poses leaning on a mug's inner wall for poses inside the wall)."""
    from regrasp_tamp.placement.clearance import ClearanceConfig

    return ClearanceConfig(max_depth_m=None)


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    if name == "PLANNER_CEM":
        return _planner_cem()
    if name == "PLANNER_CLEARANCE":
        return _planner_clearance()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def make_sampler(name: str, models_dir: str | None = None, threads: int | None = None):
    """A placement sampler for the planner by name: the learned one (the weights in `models_dir`,
    default the shipped ones; shown the object in all `INPUT_TURNS`, CEM on the 8 best proposals,
    no clearance check, `threads` torch threads, default `PLANNER_THREADS`) or a baseline."""
    from regrasp_tamp.errors import InputError
    from regrasp_tamp.placement.baselines import HeuristicSampler, RandomSampler
    from regrasp_tamp.placement.sampler import MODELS_DIR, PlacementSampler

    if name not in SAMPLERS:
        raise InputError(f"unknown sampler '{name}'; choose from {list(SAMPLERS)}")
    if name == "learned":
        sampler = PlacementSampler.load(models_dir or MODELS_DIR, cem=_planner_cem(),
                                        threads=threads or PLANNER_THREADS)
        return sampler.with_input_turns(PLANNER_INPUT_TURNS).with_clearance(_planner_clearance())
    return {"random": RandomSampler, "heuristic": HeuristicSampler}[name]()


__all__ = ["PLANNER_CLEARANCE", "PLANNER_THREADS", "SAMPLERS", "CEMConfig", "ClearanceConfig", "HeuristicSampler",
           "PlacementSampler", "PlacementSamples", "RandomSampler", "make_sampler"]
