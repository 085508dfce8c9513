"""The table's SDFormat model for a given top size, written into the cache (`table_sdf`).

Frame T (the body `table_top`) sits at the centre of the top surface, z up; the top is a box
`size_m[0]` x `size_m[1]` x `TABLE_THICKNESS_M` below T, as in resources/sdf/table.sdf (1.4 x 1.0 m).
"""

from __future__ import annotations

from pathlib import Path

from regrasp_tamp.assets.library import _write_atomic
from regrasp_tamp.paths import CACHE_PACKAGE, cache_dir

TABLE_THICKNESS_M = 0.05
TABLE_DENSITY_KG_M3 = 285.7  # 20 kg for the 1.4 x 1.0 x 0.05 m top


def _folder(size_m: tuple[float, float]) -> str:
    return f"tables/table_{size_m[0]:.4f}x{size_m[1]:.4f}"


def table_sdf(size_m: tuple[float, float]) -> Path:
    """Write (once) the table model whose top is `size_m` (x_T, y_T) in metres; return its path."""
    x, y = (float(v) for v in size_m)
    out = cache_dir() / _folder((x, y))
    path = out / "table.sdf"
    if path.exists():
        return path
    out.mkdir(parents=True, exist_ok=True)
    z = TABLE_THICKNESS_M
    mass = TABLE_DENSITY_KG_M3 * x * y * z
    ixx, iyy, izz = (mass / 12 * (b * b + c * c) for b, c in ((y, z), (x, z), (x, y)))
    box = f"<geometry><box><size>{x:.4f} {y:.4f} {z:.4f}</size></box></geometry>"
    _write_atomic(path, f"""<?xml version="1.0"?>
<!-- Table: the body frame T sits at the centre of the top surface, z up (written by assets/table.py). -->
<sdf version="1.9">
  <model name="table">
    <link name="table_top">
      <inertial>
        <mass>{mass:.4f}</mass>
        <pose>0 0 {-z / 2} 0 0 0</pose>
        <inertia><ixx>{ixx:.6g}</ixx><iyy>{iyy:.6g}</iyy><izz>{izz:.6g}</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia>
      </inertial>
      <visual name="visual">
        <pose>0 0 {-z / 2} 0 0 0</pose>
        {box}
        <material><diffuse>0.62 0.52 0.42 1</diffuse></material>
      </visual>
      <collision name="collision">
        <pose>0 0 {-z / 2} 0 0 0</pose>
        {box}
        <drake:proximity_properties>
          <drake:rigid_hydroelastic/>
          <drake:mu_dynamic>0.5</drake:mu_dynamic>
          <drake:mu_static>0.5</drake:mu_static>
        </drake:proximity_properties>
      </collision>
    </link>
  </model>
</sdf>
""")
    return path


def table_package_uri(size_m: tuple[float, float]) -> str:
    """`package://` URI of `table_sdf(size_m)` (the cache is registered as a package by the station)."""
    table_sdf(size_m)
    return f"package://{CACHE_PACKAGE}/{_folder(size_m)}/table.sdf"


__all__ = ["TABLE_THICKNESS_M", "table_package_uri", "table_sdf"]
