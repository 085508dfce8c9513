"""The regrasp graph of one search: its nodes, the edge that made each child, and the dropped edges.

A node is an arrangement (`plan.Node`); an edge moves one object by a grasping operation followed
by a placement operation. The graph only records them: the search (`search.RegraspSearch`) makes
them, the loop (`graph_search`) orders them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from regrasp_tamp.manip.collision import HeldObject
from regrasp_tamp.manip.operations import GraspOperation, PlaceOperation
from regrasp_tamp.plan import Node, Placement
from regrasp_tamp.scene import Grasp


@dataclass(frozen=True, eq=False)
class Edge:
    parent: int
    child: int
    object_name: str
    placement: Placement
    pick: GraspOperation | None  # None: the object starts in the hand
    place: PlaceOperation


class RegraspGraph:
    """Nodes by id (the root is 0), the edge into each child, and the children whose edge was
    dropped (a failed motion or physics check: their subtrees are dead)."""

    def __init__(self):
        self.nodes: dict[int, Node] = {}
        self.edges: dict[int, Edge] = {}  # child id -> the edge that made it
        self.dead: set[int] = set()

    @property
    def root(self) -> Node:
        return self.nodes[0]

    def add_node(self, poses: dict[str, np.ndarray], parent: int | None, depth: int, held: str | None = None,
                 held_grasp: Grasp | None = None, supports: dict[str, str] | None = None) -> Node:
        node = Node(len(self.nodes), dict(poses), parent, depth, held, held_grasp, dict(supports or {}))
        self.nodes[node.id] = node
        return node

    def add_edge(self, edge: Edge) -> None:
        self.edges[edge.child] = edge

    def drop(self, node_id: int) -> None:
        """Drop the edge into `node_id`, and so its subtree."""
        self.dead.add(node_id)

    def is_alive(self, node: Node) -> bool:
        while node is not None:
            if node.id in self.dead:
                return False
            node = self.nodes.get(node.parent) if node.parent is not None else None
        return True

    def path_to(self, node: Node) -> list[Node]:
        path = [node]
        while path[-1].parent is not None:
            path.append(self.nodes[path[-1].parent])
        return path[::-1]


def world_pose(node: Node, name: str, observed: dict[str, np.ndarray]) -> np.ndarray:
    """Where `name` is at `node` (the held object: in the hand at the start configuration, where it
    was `observed`)."""
    return observed[name] if node.held == name else node.poses[name]


def hand(node: Node, empty: bool = False) -> HeldObject | None:
    """What is in the hand at `node`, for `CollisionWorld.at`; `empty` for grasp screens (they empty
    the hand, and attaching an object's shapes to the gripper rebuilds the checker)."""
    return HeldObject(node.held, node.held_grasp) if node.held and not empty else None


__all__ = ["Edge", "RegraspGraph", "hand", "world_pose"]
