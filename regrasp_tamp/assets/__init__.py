"""Object and support library: procedural shapes, convex parts, SDF models."""

from regrasp_tamp.assets.library import Asset, UnknownAssetError, asset_library, asset_sdf, get_asset

__all__ = ["Asset", "UnknownAssetError", "asset_library", "asset_sdf", "get_asset"]
