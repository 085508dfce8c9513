"""The stability oracle's protocol in Drake (hydroelastic contact), the engine the robot executes in.

Used to measure how far the PyBullet labels can be trusted (`benchmarks/bench_oracle.py`) and by the
planner to check a candidate plan's placements in the physics it will be executed in
(`PlannerConfig.drake_check_plans`); only nominal dynamics are supported here.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from regrasp_tamp.assets.library import asset_sdf
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.paths import SDF_DIR
from regrasp_tamp.physics.protocol import NOMINAL, Dynamics, OracleConfig, StabilityResult, verdict

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DrakeOracleConfig:
    time_step_s: float = 0.002
    contact_model: str = "hydroelastic_with_fallback"
    discrete_contact_approximation: str = "lagged"
    check_interval_s: float = 0.01


class DrakeOracle:
    """The protocol in Drake. Each (object, support) pair's diagram is built once, and each
    support's settled pose on the table found once; every trial then runs in a fresh context."""

    def __init__(self, config: OracleConfig | None = None, drake_config: DrakeOracleConfig | None = None):
        self.config = config or OracleConfig()
        self.drake_config = drake_config or DrakeOracleConfig()
        self._diagrams: dict[tuple[str | None, str | None], tuple] = {}
        self._settled: dict[str, np.ndarray] = {}

    def _build(self, obj: ObjectModel | None, support: ObjectModel | None):
        """(diagram, plant, scene graph, object body, support body) on the table; None for a body left out."""
        key = (obj.name if obj is not None else None, support.name if support is not None else None)
        if key not in self._diagrams:
            d = self.drake_config
            builder = DiagramBuilder()
            plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
                time_step=d.time_step_s, contact_model=d.contact_model,
                discrete_contact_approximation=d.discrete_contact_approximation), builder)
            parser = Parser(plant)
            parser.SetAutoRenaming(True)
            parser.AddModels(str(SDF_DIR / "table.sdf"))
            plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("table_top"))
            object_model = parser.AddModels(str(asset_sdf(obj)))[0] if obj is not None else None
            support_model = parser.AddModels(str(asset_sdf(support)))[0] if support is not None else None
            plant.Finalize()
            diagram = builder.Build()
            object_body = plant.GetBodyByName(obj.name, object_model) if obj is not None else None
            support_body = plant.GetBodyByName(support.name, support_model) if support is not None else None
            self._diagrams[key] = (diagram, plant, scene_graph, object_body, support_body)
        return self._diagrams[key]

    def settled_support_pose(self, support: ObjectModel) -> np.ndarray:
        """X_WS of the support after it settles on the table from its canonical pose (found once)."""
        if support.name not in self._settled:
            diagram, plant, _, _, support_body = self._build(None, support)
            context = diagram.CreateDefaultContext()
            plant_context = plant.GetMyContextFromRoot(context)
            plant.SetFreeBodyPose(plant_context, support_body, RigidTransform())
            self._run(Simulator(diagram, context), plant, plant_context, support_body)
            self._settled[support.name] = support_body.EvalPoseInWorld(plant_context).GetAsMatrix4()
        return self._settled[support.name]

    def check(self, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray,
              dynamics: Dynamics = NOMINAL, raise_m: float | None = None) -> StabilityResult:
        """The protocol: the object dropped from `raise_m` (default the protocol's) above X_SO; 0 is
        how the robot lets it go, in place."""
        if dynamics != NOMINAL:
            raise ValueError("the Drake oracle runs nominal dynamics only")
        c = self.config
        try:
            X_WS = self.settled_support_pose(support) if support is not None else np.eye(4)
        except RuntimeError as err:  # the support alone cannot be simulated (as below)
            return self._failed(obj, support, X_SO, err)
        X_WO_target = X_WS @ X_SO
        X_WO_start = X_WO_target.copy()
        X_WO_start[2, 3] += c.raise_m if raise_m is None else raise_m
        diagram, plant, scene_graph, object_body, support_body = self._build(obj, support)
        context = diagram.CreateDefaultContext()
        plant_context = plant.GetMyContextFromRoot(context)
        if support_body is not None:
            plant.SetFreeBodyPose(plant_context, support_body, RigidTransform(X_WS))
        plant.SetFreeBodyPose(plant_context, object_body, RigidTransform(X_WO_start))
        simulator = Simulator(diagram, context)
        depth = self._penetration(plant, scene_graph, plant_context, object_body)
        if depth > c.penetration_tol_m:
            return StabilityResult(False, "penetration", X_SO.copy(), np.zeros((0, 3)), 0.0, 0.0, 0.0, 0.0, 0.0)
        start = simulator.get_context().get_time()
        try:
            settled = self._run(simulator, plant, plant_context, object_body)
        except RuntimeError as err:  # e.g. a sliver face of an estimated convex part: no contact surface
            return self._failed(obj, support, X_SO, err)
        X_WO_rest = object_body.EvalPoseInWorld(plant_context).GetAsMatrix4()
        X_WS_rest = support_body.EvalPoseInWorld(plant_context).GetAsMatrix4() if support_body is not None else X_WS
        touching = self._touching(plant, scene_graph, plant_context, object_body)
        on_support = int(support_body.index()) in touching if support_body is not None else bool(touching)
        on_ground = any(support_body is None or i != int(support_body.index()) for i in touching)
        stable, reason, dp, dth, sp, sth = verdict(c, X_WO_target, X_WO_rest, X_WS, X_WS_rest, on_support, on_ground,
                                                   settled, support_body is not None)
        return StabilityResult(stable, reason, np.linalg.inv(X_WS_rest) @ X_WO_rest, np.zeros((0, 3)), dp, dth, sp,
                               sth, simulator.get_context().get_time() - start)

    @staticmethod
    def _failed(obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray, err: RuntimeError) -> StabilityResult:
        """A simulation Drake cannot run (a sliver face of an estimated part: no contact surface) is
        judged unstable, logged."""
        _log.warning("Drake could not simulate '%s' on '%s' (%s): judged unstable", obj.name,
                     support.name if support is not None else "the table", str(err).splitlines()[0][:160])
        return StabilityResult(False, "simulation_failed", X_SO.copy(), np.zeros((0, 3)), 0.0, 0.0, 0.0, 0.0, 0.0)

    def rest_pose(self, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray,
                  max_shift_m: float) -> np.ndarray | None:
        """X_SO where the object, let go in place at X_SO, comes to rest on the support (or the table): where it
        stays, or, when it topples, slides or sinks by at most `max_shift_m` and stays there when let go
        again (as `BulletOracle.rest_pose`; 0: only where it stays). None if it does neither (fell off,
        pushed the support)."""
        result = self.check(obj, support, X_SO, NOMINAL, 0.0)
        if not result.stable:
            if result.reason not in ("toppled", "slid", "floating", "not_settled") or \
                    result.object_translation_m > max_shift_m:
                return None
            result = self.check(obj, support, result.X_SO_rest, NOMINAL, 0.0)
            if not result.stable:
                return None
        return result.X_SO_rest

    def _run(self, simulator, plant, plant_context, body) -> bool:
        c, d = self.config, self.drake_config
        start, still = simulator.get_context().get_time(), 0
        needed = max(1, int(round(c.settled_steps * c.time_step_s / d.check_interval_s)))
        while simulator.get_context().get_time() - start < c.max_sim_time_s:
            simulator.AdvanceTo(simulator.get_context().get_time() + d.check_interval_s)
            V = body.EvalSpatialVelocityInWorld(plant_context)
            elapsed = simulator.get_context().get_time() - start
            if elapsed >= c.min_sim_time_s and np.linalg.norm(V.translational()) < c.settle_linear_m_s and \
                    np.linalg.norm(V.rotational()) < c.settle_angular_rad_s:
                still += 1
                if still >= needed:
                    return True
            else:
                still = 0
        return False

    @staticmethod
    def _penetration(plant, scene_graph, plant_context, object_body) -> float:
        query = plant.get_geometry_query_input_port().Eval(plant_context)
        own = set(plant.GetCollisionGeometriesForBody(object_body))
        depth = 0.0
        for pair in query.ComputePointPairPenetration():
            if (pair.id_A in own) != (pair.id_B in own):
                depth = max(depth, pair.depth)
        return depth

    @staticmethod
    def _touching(plant, scene_graph, plant_context, object_body, margin_m: float = 0.002) -> set[int]:
        """Body indices whose collision geometry lies within `margin_m` of the object."""
        query = plant.get_geometry_query_input_port().Eval(plant_context)
        inspector = query.inspector()
        own = set(plant.GetCollisionGeometriesForBody(object_body))
        touching = set()
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(margin_m):
            if (pair.id_A in own) != (pair.id_B in own):
                other = pair.id_B if pair.id_A in own else pair.id_A
                touching.add(int(plant.GetBodyFromFrameId(inspector.GetFrameId(other)).index()))
        return touching


@functools.cache
def drake_oracle() -> DrakeOracle:
    """The process's shared Drake oracle (its diagrams and settled supports are kept)."""
    return DrakeOracle()
