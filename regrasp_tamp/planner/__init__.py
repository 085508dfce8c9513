"""The regrasp-graph planner: `solve_regrasp(scene)` and its `PlannerConfig`.

Parts, bottom up: `config`, `models` (the sampler and object-model interfaces), `streams`
(placements, grasps, stage timing), `graph` (nodes and edges), `picks`, `certification`,
`turnover`, `goal_steering`, `motion_steps` and `realise`, assembled by `search.RegraspSearch`;
`graph_search` holds the search loops and `solve` the entry point. `plan_check` re-checks a
finished plan densely.
"""

from regrasp_tamp.planner.config import PlannerConfig
from regrasp_tamp.planner.solve import solve_regrasp

__all__ = ["PlannerConfig", "solve_regrasp"]
