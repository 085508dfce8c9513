"""The oracle's tilted drops (`BulletOracle.recovers_from_tilt`) two at a time: every second one in
a second PyBullet process while this process simulates the others (the planner runs on one core
of a two-core machine).

PyBullet's trials do not depend on what a process simulated before (each creates its bodies
afresh), so a verdict of the second process is the one this process would have found, and the
plans are the same with the worker, without it, or while it is still starting (the drops are then
all simulated here). `REGRASP_PHYSICS_WORKER=0` turns it off.
"""

from __future__ import annotations

import atexit
import functools
import os
import pickle
import select
import subprocess
import sys
from collections.abc import Sequence

import numpy as np

from regrasp_tamp.assets.library import Asset, get_asset
from regrasp_tamp.stability import bullet_oracle

_READY = b"ready\n"


class _Worker:
    """The second process, fed pickled requests on its stdin; usable once it has said it is ready."""

    def __init__(self):
        self.process = subprocess.Popen([sys.executable, "-m", __name__], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        self.ready = False
        self.sent = 0  # requests are numbered, and each reply carries its number
        atexit.register(self.close)

    def available(self) -> bool:
        if self.process.poll() is not None:
            return False
        if not self.ready and select.select([self.process.stdout], [], [], 0)[0]:
            self.ready = self.process.stdout.readline() == _READY
        return self.ready

    def submit(self, request: tuple) -> int:
        self.sent += 1
        pickle.dump((self.sent, request), self.process.stdin)
        self.process.stdin.flush()
        return self.sent

    def result(self, number: int) -> bool:
        """The reply to request `number` (replies to earlier requests, left unread when an error
        interrupted their caller, are skipped)."""
        while True:
            replied, verdict = pickle.load(self.process.stdout)
            if replied == number:
                return bool(verdict)

    def close(self) -> None:
        if self.process.poll() is None:
            self.process.stdin.close()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()


@functools.cache
def _worker() -> _Worker | None:
    if os.environ.get("REGRASP_PHYSICS_WORKER", "1") == "0":
        return None
    try:
        return _Worker()
    except OSError:
        return None


def start_worker() -> None:
    """Start the second process now (it takes a few seconds to import), if it is not running."""
    _worker()


def tilt_verdicts(obj: Asset, support: Asset | None, X_SO: np.ndarray, axes: Sequence[int],
                  tilt_deg: float) -> dict[int, bool]:
    """`bullet_oracle().recovers_from_tilt` of the resting pose X_SO for `axes`: all of them, every
    second one in the worker, when it is ready; else here, in order, up to the first that fails."""

    def local(axis: int) -> bool:
        return bullet_oracle().recovers_from_tilt(obj, support, X_SO, axis, tilt_deg=tilt_deg)

    worker = _worker()
    remote: dict[int, int] = {}  # axis -> request number
    if worker is not None and worker.available():
        try:
            for axis in axes[1::2]:
                remote[axis] = worker.submit((obj.name, support and support.name, X_SO, axis, tilt_deg))
        except OSError:  # the worker died: simulate them here
            remote = {}
    verdicts: dict[int, bool] = {}
    for axis in axes:
        if axis not in remote:
            verdicts[axis] = local(axis)
            if not remote and not verdicts[axis]:
                return verdicts
    for axis, number in remote.items():
        try:
            verdicts[axis] = worker.result(number)
        except (OSError, EOFError, pickle.UnpicklingError):
            verdicts[axis] = local(axis)
    return {axis: verdicts[axis] for axis in axes}


def _serve() -> None:
    """The worker's loop: a request (object, support or None, X_SO, axis, tilt) in, a verdict out."""
    replies = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # PyBullet prints to stdout: keep it off the replies
    requests = sys.stdin.buffer
    oracle = bullet_oracle()
    replies.write(_READY)
    replies.flush()
    while True:
        try:
            number, (obj, support, X_SO, axis, tilt_deg) = pickle.load(requests)
        except EOFError:
            return
        verdict = oracle.recovers_from_tilt(get_asset(obj), support and get_asset(support), X_SO, axis,
                                            tilt_deg=tilt_deg)
        pickle.dump((number, verdict), replies)
        replies.flush()


if __name__ == "__main__":
    _serve()


__all__ = ["start_worker", "tilt_verdicts"]
