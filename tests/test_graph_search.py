"""The search loops on a small made-up graph: best-first and depth-first order, dead subtrees, the
deadline, and failed candidate plans."""

import time
from dataclasses import dataclass

from regrasp_tamp.planner.graph_search import SearchProblem, best_first, dfs


@dataclass(frozen=True)
class N:
    name: str
    depth: int


# root -> a, b; a -> a1, a2; b -> b1; a2 and b1 are goals.
TREE = {"root": ["a", "b"], "a": ["a1", "a2"], "b": ["b1"], "a1": [], "a2": [], "b1": []}
DEPTH = {"root": 0, "a": 1, "b": 1, "a1": 2, "a2": 2, "b1": 2}


def problem(goals=("a2", "b1"), failing=(), dead=(), deadline_s=60.0, log=None):
    log = [] if log is None else log

    def streams(node):
        return [("only", (N(c, DEPTH[c]) for c in TREE[node.name]))]

    def reach(node):
        log.append(node.name)
        if node.name in failing:
            return None, True
        return (f"plan to {node.name}", False) if node.name in goals else (None, False)

    return SearchProblem(root=N("root", 0), streams=streams, reach=reach, node_id=lambda n: n.name,
                         alive=lambda n: n.name not in dead, deadline=time.perf_counter() + deadline_s), log


def test_best_first_pops_the_least_priority_and_reaches_the_nearest_goal():
    prefer_b = {"root": 0.0, "a": 5.0, "b": 1.0}
    p, log = problem()
    result = best_first(p, lambda node, label, yielded: (prefer_b.get(node.name, 9.0) + yielded, False))
    # root yields a (key 0), then root again (key 1) yields b; b (key 1) beats a (key 5) and yields b1
    assert result.plan == "plan to b1" and log == ["root", "a", "b", "b1"]
    assert result.expanded == 3 and result.failures == 0


def test_the_sibling_penalty_in_the_priority_moves_the_search_on_to_other_nodes():
    p, log = problem(goals=("a2",))
    # without a penalty the root would yield all its children before any grandchild
    result = best_first(p, lambda node, label, yielded: (DEPTH[node.name] + 2.0 * yielded, True))
    assert result.plan == "plan to a2" and log.index("a1") < log.index("b")


def test_dfs_goes_deep_first_and_counts_failed_candidate_plans():
    p, log = problem(failing=("a2",))
    result = dfs(p, depth=lambda node: node.depth)
    assert log == ["root", "a", "a1", "a2", "b", "b1"]
    assert result.plan == "plan to b1" and result.failures == 1


def test_a_dead_subtree_is_not_expanded():
    p, log = problem(dead=("a",))
    result = dfs(p, depth=lambda node: node.depth)
    assert "a1" not in log and "a2" not in log and result.plan == "plan to b1"


def test_the_loop_stops_at_the_deadline_without_a_plan():
    p, log = problem(deadline_s=-1.0)
    result = best_first(p, lambda node, label, yielded: (0.0, False))
    assert result.plan is None and log == ["root"] and result.expanded == 0


def test_a_goal_at_the_root_needs_no_search():
    p, log = problem(goals=("root",))
    result = dfs(p, depth=lambda node: node.depth)
    assert result.plan == "plan to root" and result.expanded == 0 and log == ["root"]
