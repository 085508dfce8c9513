"""Stable-placement prediction (numpy + torch only; nothing of Drake, the station or the planner)."""

from regrasp_tamp.placement.baselines import HeuristicSampler, RandomSampler
from regrasp_tamp.placement.cem import CEMConfig
from regrasp_tamp.placement.sampler import PlacementSampler, PlacementSamples

SAMPLERS = ("learned", "random", "heuristic")


def make_sampler(name: str):
    """A placement sampler by name: the learned one (shipped weights) or a baseline."""
    if name not in SAMPLERS:
        raise ValueError(f"unknown sampler '{name}'; choose from {list(SAMPLERS)}")
    return {"learned": PlacementSampler.load, "random": RandomSampler, "heuristic": HeuristicSampler}[name]()


__all__ = ["SAMPLERS", "CEMConfig", "HeuristicSampler", "PlacementSampler", "PlacementSamples", "RandomSampler",
           "make_sampler"]
