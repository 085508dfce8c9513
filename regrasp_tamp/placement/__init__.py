"""Stable-placement prediction (numpy + torch only; nothing of Drake, the station or the planner)."""

from regrasp_tamp.placement.baselines import HeuristicSampler, RandomSampler
from regrasp_tamp.placement.cem import CEMConfig
from regrasp_tamp.placement.sampler import PlacementSampler, PlacementSamples

__all__ = ["CEMConfig", "HeuristicSampler", "PlacementSampler", "PlacementSamples", "RandomSampler"]
