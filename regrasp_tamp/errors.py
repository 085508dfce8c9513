"""The project's own error types: the mistakes of a user's input, told apart from bugs.

`RegraspError` is their base. `InputError` (also a `ValueError`, so older `except ValueError`
code still catches it) is bad input: a file, a field of one, an option or a value that cannot be
used; its message is one line naming what is wrong. The modules that read input raise their own
subclasses (`SceneError`, `ConfigError`, `DatasetError`, `PerceptionError`, `PlanError`,
`UnknownAssetError`, `CloudError` here). The `regrasp` command reports a `RegraspError` in one
line with exit code 2; any other exception is a bug, shown with its traceback.

This module imports nothing, so that every part of the project may import it.
"""

from __future__ import annotations


class RegraspError(Exception):
    """An error of the project's own, whose message is meant for the user."""


class InputError(RegraspError, ValueError):
    """Input that cannot be used; the message names the file, field or option, and the cause."""


class CloudError(InputError):
    """A point cloud that cannot be used: its file, shape, size, values or units."""


__all__ = ["CloudError", "InputError", "RegraspError"]
