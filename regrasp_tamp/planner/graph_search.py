"""Search loops over a lazily generated graph: `best_first` and the paper's `dfs`.

They know nodes only through what is passed in: a node's child streams (each a lazy iterator of
children, with a label), a goal test that tries to turn a node into a plan (`reach`: a plan, or
None and whether a candidate plan failed), whether a node is still alive (its edge not dropped),
and, for best-first, a priority. A node is popped once per child it yields: after each child its
stream goes back on the frontier with its new priority.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Callable, Hashable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar

N = TypeVar("N")  # a node
P = TypeVar("P")  # a plan
K = Hashable  # a child stream's label


@dataclass
class SearchResult(Generic[P]):
    plan: P | None
    failures: int  # candidate plans that failed (`reach` said so)
    expanded: int  # children generated


@dataclass(frozen=True)
class SearchProblem(Generic[N, P]):
    """What a search loop needs of a graph. `streams(node)`: the node's labelled child streams, in
    order; `reach(node)`: (a plan ending at node or None, whether a candidate plan failed there);
    `node_id(node)`: a hashable id; `alive(node)`: False once its edge (or an ancestor's) is dropped."""

    root: N
    streams: Callable[[N], list[tuple[K, Iterator[N]]]]
    reach: Callable[[N], tuple[P | None, bool]]
    node_id: Callable[[N], Hashable]
    alive: Callable[[N], bool]
    deadline: float  # time.perf_counter() value
    on_pop: Callable[[], object] | None = None  # a context manager timing each pop


def best_first(problem: SearchProblem[N, P],
               priority: Callable[[N, K, int], tuple[float, bool]]) -> SearchResult[P]:
    """Pop the stream of least `priority(node, label, children it has yielded)`; its second value
    says whether ties go to the newest push (else to the oldest)."""
    counter = itertools.count()

    def key(node: N, label: K, yielded: int):
        value, newest_first = priority(node, label, yielded)
        tie = next(counter)
        return value, -tie if newest_first else tie

    return _loop(problem, key)


def dfs(problem: SearchProblem[N, P], depth: Callable[[N], int]) -> SearchResult[P]:
    """Depth first (the paper's search): the deepest node's streams first, in their order, ties to the
    oldest push."""
    counter = itertools.count()
    order: dict[K, int] = {}

    def key(node: N, label: K, yielded: int):
        return (-depth(node), order.setdefault(label, len(order))), next(counter)

    return _loop(problem, key)


def _loop(problem: SearchProblem[N, P], key: Callable[[N, K, int], tuple]) -> SearchResult[P]:
    frontier: list = []
    nodes: dict[Hashable, N] = {}
    streams: dict[tuple[Hashable, K], Iterator[N]] = {}
    yielded: dict[tuple[Hashable, K], int] = {}

    def push(node: N, label: K) -> None:
        entry_id = (problem.node_id(node), label)
        heapq.heappush(frontier, (*key(node, label, yielded.get(entry_id, 0)), entry_id))

    def enqueue(node: N) -> None:
        nodes[problem.node_id(node)] = node
        for label, stream in problem.streams(node):
            streams[(problem.node_id(node), label)] = stream
            push(node, label)

    plan, failed = problem.reach(problem.root)
    if plan is not None:
        return SearchResult(plan, 0, 0)
    enqueue(problem.root)
    failures = expanded = 0
    while frontier and time.perf_counter() < problem.deadline:
        if problem.on_pop is not None:
            with problem.on_pop():
                *_, entry_id = heapq.heappop(frontier)
        else:
            *_, entry_id = heapq.heappop(frontier)
        node = nodes[entry_id[0]]
        if not problem.alive(node):
            continue
        child = next(streams[entry_id], None)
        if child is None:
            continue
        yielded[entry_id] = yielded.get(entry_id, 0) + 1
        push(node, entry_id[1])
        expanded += 1
        plan, failed = problem.reach(child)
        if plan is not None:
            return SearchResult(plan, failures, expanded)
        failures += failed
        enqueue(child)
    return SearchResult(None, failures, expanded)


__all__ = ["SearchProblem", "SearchResult", "best_first", "dfs"]
