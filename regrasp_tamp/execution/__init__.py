"""Plans executed in Drake's physics with the true objects: open loop (`open_loop.execute`) and closed
loop, re-aiming or re-planning after a step that drifts (`closed_loop.execute_closed_loop`)."""

from regrasp_tamp.execution.open_loop import Execution, execute

__all__ = ["Execution", "execute"]
