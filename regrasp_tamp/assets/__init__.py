"""Object and support library: procedural shapes, convex parts, SDF models; a user's own objects."""

from regrasp_tamp.assets.library import Asset, UnknownAssetError, asset_library, asset_sdf, get_asset
from regrasp_tamp.assets.user import scene_asset

__all__ = ["Asset", "UnknownAssetError", "asset_library", "asset_sdf", "get_asset", "scene_asset"]
