"""A candidate plan made real: the arm motions along a path of the regrasp graph.

Before any motion is planned, the path's placements must recover from every tilt and, with
`CertificationConfig.drake_check_plans`, hold in Drake; a plan's picks of what it placed are
aimed where Drake brings the object to rest (`PhysicsCertification.aimed_pick`). A failure drops
the failed edge from the graph (its subtree is dead) and the search goes on.
"""

from __future__ import annotations

import numpy as np

from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.operations import GraspOperation
from regrasp_tamp.plan import Node, Step
from regrasp_tamp.planner.certification import PhysicsCertification
from regrasp_tamp.planner.config import CertificationConfig
from regrasp_tamp.planner.graph import RegraspGraph, hand
from regrasp_tamp.planner.motion_steps import MotionSteps
from regrasp_tamp.scene import Scene


class PlanRealiser:
    def __init__(self, scene: Scene, config: CertificationConfig, graph: RegraspGraph,
                 certification: PhysicsCertification, motion: MotionSteps, world: CollisionWorld):
        self.q0, self.target = np.asarray(scene.q0, float), scene.target_object
        self.config, self.graph, self.certification = config, graph, certification
        self.motion, self.world = motion, world

    def realise(self, goal: Node, goal_op: GraspOperation) -> list[Step] | None:
        """Plan the arm motions of the path to `goal`, ending with `goal_op`; None (and the failed
        edge dropped) if one fails."""
        graph, certification = self.graph, self.certification
        path = graph.path_to(goal)
        for child in path[1:]:
            edge = graph.edges[child.id]
            parent = graph.nodes[edge.parent]
            if not certification.recovers(parent, edge.placement, all_tilts=True) or (
                    self.config.drake_check_plans and not certification.holds_in_drake(parent, child.id,
                                                                                       edge.placement)):
                graph.drop(child.id)
                return None
        aims = self.aimed_picks(path)
        certification.drake_rests_ahead([(graph.nodes[node_id].poses, name, support)
                                         for (node_id, name), support in aims.items()])
        q = self.q0
        steps: list[Step] = []
        for parent, child in zip(path[:-1], path[1:]):
            edge = graph.edges[child.id]
            if edge.pick is not None:
                pick = self.pick_step(q, parent, edge.pick, aims)
                if pick is None:
                    graph.drop(child.id)
                    return None
                steps.append(pick)
                q = pick.trajectory.q[-1]
            grasp = edge.pick.grasp if edge.pick is not None else parent.held_grasp
            with self.world.at(parent.poses, hand(parent)):
                step = self.motion.place_step(q, edge.place, grasp, parent.poses, edge.placement.support.name)
            if step is None:
                graph.drop(child.id)
                return None
            steps.append(step)
            q = edge.place.q_retreat
        final = self.pick_step(q, goal, goal_op, aims)
        if final is None:
            graph.drop(goal.id)
            return None
        steps.append(final)
        return steps

    def aimed_picks(self, path: list[Node]) -> dict[tuple[int, str], str]:
        """(node id, object) -> support name, for each pick along `path` of an object the path has
        placed before, the final pick of the target included."""
        placed: dict[str, str] = {}
        aims = {}
        for parent, child in zip(path[:-1], path[1:]):
            edge = self.graph.edges[child.id]
            if edge.pick is not None and edge.object_name in placed:
                aims[(parent.id, edge.object_name)] = placed[edge.object_name]
            placed[edge.object_name] = edge.placement.support.name
        if self.target in placed:
            aims[(path[-1].id, self.target)] = placed[self.target]
        return aims

    def pick_step(self, q: np.ndarray, node: Node, op: GraspOperation,
                  aims: dict[tuple[int, str], str]) -> Step | None:
        """The pick step of `op` at `node` from q, aimed (`aimed_pick`) where `aims` has it."""
        poses = node.poses
        if (node.id, op.object_name) in aims:
            poses, op = self.certification.aimed_pick(poses, op, aims[(node.id, op.object_name)])
        with self.world.at(node.poses, hand(node)):
            return self.motion.pick_step(q, op, poses)


__all__ = ["PlanRealiser"]
