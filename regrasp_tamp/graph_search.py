"""The planner's search loop over the regrasp graph (`planner._Search` builds the graph and its streams).

`best_first` pops nodes by the number of pick-and-place steps so far, the target's moves first at
each depth, plus the placements still needed where the search can estimate them (resting faces on
the way to a goal face, `turnover`; goals on supports, `goal_steering`); `dfs` (the paper's) by depth.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Iterator

from regrasp_tamp.plan import TABLE, Node, Step


def best_first(search, held) -> tuple[list[Step] | None, int]:
    """Search one graph from the scene's state until a plan, the deadline or dry streams: (the plan's
    steps or None, the candidate plans that failed in motion planning or Drake)."""
    config = search.config
    poses = {name: X for name, X in search.placements.observed.items() if held is None or name != held.name}
    root = search.add_node(poses, None, 0, held.name if held else None, held.grasp if held else None,
                           {name: TABLE for name in poses})
    counter = itertools.count()
    frontier: list = []
    yielded: dict[tuple[int, bool], int] = {}

    def push(node: Node, target_only: bool) -> None:
        """Best-first key: steps so far (moving another object first counts half a step more); when
        the search is `turning`, plus the placements still needed (`placements_needed`) and the
        sibling penalty, ties to the newest node; else ties to the oldest."""
        if config.search == "dfs":
            key, tie = -node.depth - (0.5 if target_only else 0.0), next(counter)
        elif search.turning:
            key = (node.depth + (0.0 if target_only else 0.5) + search.placements_needed(node)
                   + config.sibling_penalty * yielded.get((node.id, target_only), 0))
            tie = -next(counter)
        else:  # with goals on supports known, plus the target placements still needed, ties to the newest
            needed = search.goal_placements_needed(node)
            key = node.depth + (0.0 if target_only else 0.5) + needed
            tie = -next(counter) if needed else next(counter)
        heapq.heappush(frontier, (key, tie, node.id, target_only))

    generators: dict[tuple[int, bool], Iterator[Node]] = {}

    def enqueue(node: Node) -> None:
        for target_only in (True, False):
            generators[(node.id, target_only)] = search.children(node, target_only)
            push(node, target_only)

    root_goal = search.goal_operation(root)
    if root_goal is not None:
        steps = search.realise(root, root_goal)
        if steps is not None:
            return steps, 0
    enqueue(root)
    failures = 0
    while frontier and time.perf_counter() < search.deadline:
        with search.timer.time("search"):
            _, _, node_id, target_only = heapq.heappop(frontier)
            node = search.nodes[node_id]
        if not search.is_alive(node):
            continue
        child = next(generators[(node_id, target_only)], None)
        if child is None:
            continue
        yielded[(node_id, target_only)] = yielded.get((node_id, target_only), 0) + 1
        push(node, target_only)
        search.expanded += 1
        goal_op = search.goal_operation(child)
        if goal_op is not None:
            steps = search.realise(child, goal_op)
            if steps is not None:
                return steps, failures
            failures += 1
        enqueue(child)
    return None, failures


__all__ = ["best_first"]
