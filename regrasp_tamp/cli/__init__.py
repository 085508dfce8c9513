"""The `regrasp` command (`regrasp --help`). Nothing of the library imports it."""

from regrasp_tamp.cli.app import build_parser, main

__all__ = ["build_parser", "main"]
