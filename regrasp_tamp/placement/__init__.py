"""Stable-placement prediction (numpy + torch only; nothing of Drake, the station or the planner)."""

from regrasp_tamp.placement.baselines import HeuristicSampler, RandomSampler
from regrasp_tamp.placement.cem import CEMConfig
from regrasp_tamp.placement.clearance import ClearanceConfig
from regrasp_tamp.placement.sampler import MODELS_DIR, PlacementSampler, PlacementSamples

SAMPLERS = ("learned", "random", "heuristic")
PLANNER_INPUT_TURNS = 6  # the planner needs placements in new orientations (see sampler.INPUT_TURNS)
PLANNER_CEM = CEMConfig(refine_top_k=8)  # the planner queries often: refine the 8 best proposals only
# The planner settles every proposal against the object models itself (contact.settle); the
# cloud-based clearance check cost it planned scenes in the sixteenth session's A/B (docs/planner.md)
# (it takes poses leaning on a mug's inner wall for poses inside the wall), so it is off there.
PLANNER_CLEARANCE = ClearanceConfig(max_depth_m=None)
# Torch threads of the planner's sampler. Two on an idle 2-core machine save 0.5-1.4 s of a scene's
# sampling (twentieth session), but the sums come out in another order: the plans can differ from
# one thread's (bench_11 lost its 7-step plan in 60 s), and beside another job two threads are slower.
PLANNER_THREADS = 1


def make_sampler(name: str, models_dir: str | None = None, threads: int | None = None):
    """A placement sampler for the planner by name: the learned one (the weights in `models_dir`,
    default the shipped ones; shown the object in all `INPUT_TURNS`, CEM on the 8 best proposals,
    no clearance check, `threads` torch threads, default `PLANNER_THREADS`) or a baseline."""
    if name not in SAMPLERS:
        raise ValueError(f"unknown sampler '{name}'; choose from {list(SAMPLERS)}")
    if name == "learned":
        sampler = PlacementSampler.load(models_dir or MODELS_DIR, cem=PLANNER_CEM, threads=threads or PLANNER_THREADS)
        return sampler.with_input_turns(PLANNER_INPUT_TURNS).with_clearance(PLANNER_CLEARANCE)
    return {"random": RandomSampler, "heuristic": HeuristicSampler}[name]()


__all__ = ["PLANNER_CLEARANCE", "PLANNER_THREADS", "SAMPLERS", "CEMConfig", "ClearanceConfig", "HeuristicSampler",
           "PlacementSampler", "PlacementSamples", "RandomSampler", "make_sampler"]
