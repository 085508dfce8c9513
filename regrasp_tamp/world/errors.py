"""The one error type of the perceived world model."""

from __future__ import annotations

from regrasp_tamp.errors import InputError


class PerceptionError(InputError):
    """The cameras' view of an object cannot support an estimate; the message names the object and the cause."""


__all__ = ["PerceptionError"]
