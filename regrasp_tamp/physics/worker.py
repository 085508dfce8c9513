"""A second physics process for the planner's checks (the planner itself runs in one
thread): every second tilted drop of `BulletOracle.recovers_from_tilt` (`tilt_verdicts`),
and the next candidate's `BulletOracle.rest_pose` while this process checks the current one
(`in_worker`); a candidate plan's Drake trials (`DrakeOracle.check`, for its aimed picks) while
this process plans its motions.

PyBullet's trials do not depend on what a process simulated before (each creates its bodies
afresh), nor Drake's (each runs in a fresh context), so an answer of the second process is the one
this process would have found, and the plans are the same with the worker, without it, or while it
is still starting (everything is then simulated here). `REGRASP_PHYSICS_WORKER=0` turns it off.
If the worker dies, that is logged once (its own output is in `physics_worker.log` in the cache
folder) and its checks are simulated here from then on, with the same answers.
"""

from __future__ import annotations

import atexit
import functools
import logging
import os
import pickle
import select
import subprocess
import sys
from collections.abc import Sequence

import numpy as np

from regrasp_tamp.assets.library import Asset, get_asset
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.paths import cache_dir
from regrasp_tamp.physics.bullet import bullet_oracle

_READY = b"ready\n"
_log = logging.getLogger(__name__)


class _Worker:
    """The second process, fed numbered, pickled requests on its stdin; usable once it has said it is
    ready. Replies are kept by number until they are asked for."""

    def __init__(self):
        self.log_path = cache_dir() / "physics_worker.log"
        with open(self.log_path, "ab") as log:
            self.process = subprocess.Popen([sys.executable, "-m", __name__], stdin=subprocess.PIPE,
                                            stdout=subprocess.PIPE, stderr=log)
        self.ready = False
        self.lost = False
        self.sent = 0
        self.replies: dict[int, object] = {}
        self.models_sent: set[str] = set()  # names of the models (other than library assets) it holds
        atexit.register(self.close)

    def available(self) -> bool:
        if self.process.poll() is not None:
            self.mark_lost()
            return False
        if not self.ready and select.select([self.process.stdout], [], [], 0)[0]:
            self.ready = self.process.stdout.readline() == _READY
        return self.ready

    def carried(self, model: ObjectModel | None) -> tuple[str, object] | None:
        """A model as a request carries it: a library asset by name (the worker has the library), any
        other model (a user's object, an estimate) whole the first time (pickling one takes ~50 ms), then
        by name (a user object's or an estimate's name is unique to its shape)."""
        if model is None:
            return None
        if isinstance(model, Asset) and model.folder is None:
            return "asset", model.name
        if model.name in self.models_sent:
            return "known", model.name
        self.models_sent.add(model.name)
        return "model", model

    def submit(self, request: tuple) -> int:
        self.sent += 1
        pickle.dump((self.sent, request), self.process.stdin)
        self.process.stdin.flush()
        return self.sent

    def result(self, number: int):
        while number not in self.replies:
            replied, value = pickle.load(self.process.stdout)
            self.replies[replied] = value
        return self.replies.pop(number)

    def mark_lost(self) -> None:
        """Note (once, in the log) that the process has stopped: its checks run here from now on."""
        if not self.lost:
            self.lost = True
            _log.warning("the physics worker (pid %d) has stopped (exit code %s; its output: %s); its checks run "
                         "in this process from now on, with the same answers", self.process.pid,
                         self.process.poll(), self.log_path)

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


_RECEIVED: dict[str, ObjectModel] = {}  # in the worker: the models sent whole, by name


def _received(carried: tuple[str, object] | None) -> ObjectModel | None:
    """The model a request carries (`_Worker.carried`)."""
    if carried is None:
        return None
    how, what = carried
    if how == "asset":
        return get_asset(what)
    if how == "model":
        _RECEIVED[what.name] = what
        return what
    return _RECEIVED[what]


def _run(method: str, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray, *args):
    """`bullet_oracle().method(...)`; "drake_M": `drake_oracle().M(...)`."""
    if method.startswith("drake_"):
        from regrasp_tamp.physics.drake import drake_oracle

        oracle, method = drake_oracle(), method.removeprefix("drake_")
    else:
        oracle = bullet_oracle()
    return getattr(oracle, method)(obj, support, X_SO, *args)


class Pending:
    """An oracle call sent to the worker; `result()` waits for its answer (simulated here instead if
    the worker has died)."""

    def __init__(self, worker: _Worker, request: tuple):
        method, obj, support, X_SO, *args = request
        self.worker, self.request = worker, request
        self.number = worker.submit((method, worker.carried(obj), worker.carried(support), X_SO, *args))

    def result(self):
        try:
            return self.worker.result(self.number)
        except (OSError, EOFError, pickle.UnpicklingError):
            self.worker.mark_lost()
            return _run(*self.request)


def in_worker(method: str, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray, *args) -> Pending | None:
    """`bullet_oracle().method(obj, support, X_SO, *args)` started in the worker (`recovers_from_tilt`
    or `rest_pose`; "drake_M": `drake_oracle().M`), or None when the worker is not ready."""
    worker = _worker()
    if worker is None or not worker.available():
        return None
    try:
        return Pending(worker, (method, obj, support, X_SO, *args))
    except OSError:  # the worker has died
        worker.mark_lost()
        return None


def tilt_verdicts(obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray, axes: Sequence[int],
                  tilt_deg: float) -> dict[int, bool]:
    """`bullet_oracle().recovers_from_tilt` of the resting pose X_SO for `axes`: all of them, every
    second one in the worker, when it is ready; else here, in order, up to the first that fails."""
    remote = {axis: in_worker("recovers_from_tilt", obj, support, X_SO, axis, tilt_deg) for axis in axes[1::2]}
    remote = {axis: pending for axis, pending in remote.items() if pending is not None}
    verdicts: dict[int, bool] = {}
    for axis in axes:
        if axis not in remote:
            verdicts[axis] = bullet_oracle().recovers_from_tilt(obj, support, X_SO, axis, tilt_deg)
            if not remote and not verdicts[axis]:
                return verdicts
    verdicts.update({axis: bool(pending.result()) for axis, pending in remote.items()})
    return {axis: verdicts[axis] for axis in axes}


def _serve() -> None:
    """The worker's loop: a numbered request (method, object, support or None, X_SO, *args; the models
    as `_Worker.carried` carries them) in, the numbered answer out."""
    replies = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # PyBullet prints to stdout: keep it off the replies
    requests = sys.stdin.buffer
    bullet_oracle()
    replies.write(_READY)
    replies.flush()
    while True:
        try:
            number, request = pickle.load(requests)
        except EOFError:
            return
        method, obj, support, X_SO, *args = request
        pickle.dump((number, _run(method, _received(obj), _received(support), X_SO, *args)), replies)
        replies.flush()


if __name__ == "__main__":
    _serve()


__all__ = ["Pending", "in_worker", "start_worker", "tilt_verdicts"]
