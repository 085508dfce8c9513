"""Procedural shapes of the object and support categories, built from convex parts.

Every shape is a list of `Part`s: a convex trimesh and the density of its material. Building a
concave object (a bowl, a mug, a spoon's scoop) from convex pieces gives its exact convex
decomposition for collision, so point contact and hydroelastic contact see the real cavity
instead of the convex hull. Sizes are in metres, drawn from realistic ranges by `rng`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import trimesh

STEEL, WOOD, PLASTIC, CERAMIC, CARDBOARD = 7850.0, 650.0, 1100.0, 2300.0, 700.0


@dataclass(frozen=True)
class Part:
    mesh: trimesh.Trimesh
    density_kg_m3: float


def hull(points: np.ndarray, density: float) -> Part:
    return Part(trimesh.convex.convex_hull(np.asarray(points, dtype=float)), density)


def box(size, center, density: float, rpy=(0.0, 0.0, 0.0)) -> Part:
    X = trimesh.transformations.euler_matrix(*rpy, axes="sxyz")
    X[:3, 3] = center
    return Part(trimesh.creation.box(extents=size, transform=X), density)


def cylinder(radius: float, p0, p1, density: float, sections: int = 16) -> Part:
    mesh = trimesh.creation.cylinder(radius=radius, segment=np.array([p0, p1], dtype=float), sections=sections)
    return Part(mesh, density)


def bar(p0, p1, width0: float, width1: float, thickness: float, density: float) -> Part:
    """A tapered flat bar from p0 to p1 (in the xz plane), width along y, thickness along the normal."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    axis = (p1 - p0) / np.linalg.norm(p1 - p0)
    normal = np.cross(axis, [0.0, 1.0, 0.0])
    normal = -normal / np.linalg.norm(normal) if normal[2] < 0 else normal / np.linalg.norm(normal)
    corners = []
    for p, w in ((p0, width0), (p1, width1)):
        for sy in (-0.5, 0.5):
            for sn in (0.0, 1.0):
                corners.append(p + np.array([0.0, sy * w, 0.0]) + sn * thickness * normal)
    return hull(np.array(corners), density)


def revolved_shell(profile_rz: np.ndarray, thickness: float, sectors: int, density: float) -> list[Part]:
    """A thin shell of revolution about z: one convex piece per (profile segment, sector)."""
    parts = []
    phis = np.linspace(0.0, 2 * np.pi, sectors + 1)
    for (r0, z0), (r1, z1) in zip(profile_rz[:-1], profile_rz[1:]):
        for a, b in zip(phis[:-1], phis[1:]):
            pts = []
            for r, z in ((r0, z0), (r1, z1)):
                for phi in (a, b):
                    for rr in (r, max(r - thickness, 1e-4)):
                        pts.append([rr * np.cos(phi), rr * np.sin(phi), z])
            parts.append(hull(np.array(pts), density))
    return parts


def ring(r_in: float, r_out: float, z0: float, z1: float, sectors: int, density: float,
         center=(0.0, 0.0), phi_range=(0.0, 2 * np.pi)) -> list[Part]:
    """An annulus (or an arc of one) about a vertical axis through `center`."""
    parts = []
    phis = np.linspace(*phi_range, sectors + 1)
    for a, b in zip(phis[:-1], phis[1:]):
        pts = [
            [center[0] + r * np.cos(phi), center[1] + r * np.sin(phi), z]
            for r in (r_in, r_out)
            for phi in (a, b)
            for z in (z0, z1)
        ]
        parts.append(hull(np.array(pts), density))
    return parts


def scoop(length: float, width: float, depth: float, thickness: float, density: float) -> list[Part]:
    """A paraboloid scoop (concave up, bottom at the origin), one convex patch per cell."""
    parts = []
    us = np.linspace(0.0, 1.0, 4)
    phis = np.linspace(0.0, 2 * np.pi, 11)

    def surface(u: float, phi: float) -> np.ndarray:
        return np.array([0.5 * length * u * np.cos(phi), 0.5 * width * u * np.sin(phi), depth * u * u])

    for u0, u1 in zip(us[:-1], us[1:]):
        for a, b in zip(phis[:-1], phis[1:]):
            pts = [surface(u, phi) + [0, 0, dz] for u in (u0, u1) for phi in (a, b) for dz in (0.0, thickness)]
            parts.append(hull(np.array(pts), density))
    return parts


# ---- objects (canonical pose: long axis along x, lying on the table) ----


def spoon(rng: np.random.Generator) -> list[Part]:
    L, W = rng.uniform(0.040, 0.060), rng.uniform(0.026, 0.040)
    depth, t = rng.uniform(0.008, 0.013), 0.0035
    handle = rng.uniform(0.10, 0.14)
    parts = scoop(L, W, depth, t, STEEL)
    x0 = 0.45 * L
    parts.append(bar([x0, 0, depth * 0.85], [x0 + handle, 0, depth + rng.uniform(0.004, 0.012)],
                     rng.uniform(0.006, 0.009), rng.uniform(0.010, 0.015), rng.uniform(0.0035, 0.0045), STEEL))
    return parts


def fork(rng: np.random.Generator) -> list[Part]:
    t = rng.uniform(0.0035, 0.0045)
    head_l, head_w = rng.uniform(0.020, 0.030), rng.uniform(0.022, 0.030)
    tine_l, n_tines = rng.uniform(0.025, 0.035), int(rng.integers(3, 5))
    handle = rng.uniform(0.10, 0.13)
    parts = [box([head_l, head_w, t], [0, 0, t / 2], STEEL)]
    tine_w = head_w / (2 * n_tines - 1)
    for i in range(n_tines):
        y = -head_w / 2 + tine_w / 2 + 2 * i * tine_w
        parts.append(box([tine_l, tine_w, t], [-(head_l + tine_l) / 2 + 1e-4, y, t / 2], STEEL))
    parts.append(bar([head_l / 2 - 0.002, 0, 0], [head_l / 2 + handle, 0, rng.uniform(0.010, 0.018)],
                     rng.uniform(0.007, 0.010), rng.uniform(0.011, 0.015), t, STEEL))
    return parts


def knife(rng: np.random.Generator) -> list[Part]:
    blade_l, blade_w, t = rng.uniform(0.08, 0.11), rng.uniform(0.016, 0.024), 0.003
    handle_l = rng.uniform(0.08, 0.10)
    blade = np.array([[0, -blade_w / 2], [blade_l * 0.8, -blade_w / 2], [blade_l, blade_w / 2],
                      [0, blade_w / 2]])
    pts = [[x, y, z] for x, y in blade for z in (0.0, t)]
    hw, ht = rng.uniform(0.014, 0.018), rng.uniform(0.010, 0.014)
    return [
        hull(np.array(pts), STEEL),
        box([handle_l, hw, ht], [-handle_l / 2 + 0.002, 0, ht / 2], PLASTIC),
    ]


def hammer(rng: np.random.Generator) -> list[Part]:
    handle_l, hw, ht = rng.uniform(0.22, 0.30), rng.uniform(0.022, 0.030), rng.uniform(0.016, 0.022)
    head_l, head_s = rng.uniform(0.09, 0.12), rng.uniform(0.022, 0.030)
    return [
        box([handle_l, hw, ht], [handle_l / 2, 0, head_s / 2], WOOD),
        box([head_s, head_l, head_s], [handle_l + head_s / 2 - 0.004, 0, head_s / 2], STEEL),
    ]


def wrench(rng: np.random.Generator) -> list[Part]:
    handle_l, hw, t = rng.uniform(0.12, 0.20), rng.uniform(0.014, 0.020), rng.uniform(0.005, 0.007)
    gap = rng.uniform(0.010, 0.018)
    jaw_l, jaw_w = rng.uniform(0.014, 0.020), rng.uniform(0.007, 0.010)
    parts = [box([handle_l, hw, t], [0, 0, t / 2], STEEL)]
    back = handle_l / 2
    parts.append(box([0.008, gap + 2 * jaw_w, t], [back + 0.004, 0, t / 2], STEEL))
    for s in (-1, 1):
        parts.append(box([jaw_l, jaw_w, t], [back + 0.008 + jaw_l / 2, s * (gap + jaw_w) / 2, t / 2], STEEL))
    if rng.uniform() < 0.5:  # combination wrench: a closed ring at the other end
        r_in = rng.uniform(0.006, 0.009)
        parts += ring(r_in, r_in + 0.006, 0.0, t, 10, STEEL, center=(-back - r_in, 0.0))
    return parts


def spatula(rng: np.random.Generator) -> list[Part]:
    blade_l, blade_w, t = rng.uniform(0.06, 0.09), rng.uniform(0.06, 0.10), 0.003
    handle = rng.uniform(0.14, 0.20)
    parts = [box([blade_l, blade_w, t], [0, 0, t / 2], PLASTIC)]
    parts.append(bar([blade_l / 2 - 0.004, 0, 0], [blade_l / 2 + handle, 0, rng.uniform(0.025, 0.045)],
                     rng.uniform(0.012, 0.018), rng.uniform(0.016, 0.024), rng.uniform(0.006, 0.009), PLASTIC))
    return parts


def corkscrew(rng: np.random.Generator) -> list[Part]:
    bar_l, bar_r = rng.uniform(0.08, 0.11), rng.uniform(0.009, 0.013)
    shaft_l, worm_l = rng.uniform(0.015, 0.025), rng.uniform(0.045, 0.060)
    worm_R, pitch, wire = rng.uniform(0.004, 0.006), rng.uniform(0.007, 0.010), 0.0022
    z = bar_r  # the T-bar lies along y, the shaft along +x
    parts = [cylinder(bar_r, [0, -bar_l / 2, z], [0, bar_l / 2, z], WOOD)]
    parts.append(cylinder(0.004, [0, 0, z], [bar_r + shaft_l, 0, z], STEEL, sections=10))
    s = np.linspace(0.0, worm_l, int(worm_l / pitch * 8) + 1)
    helix = np.stack([bar_r + shaft_l + s, worm_R * np.cos(2 * np.pi * s / pitch),
                      z + worm_R * np.sin(2 * np.pi * s / pitch)], axis=1)
    for a, b in zip(helix[:-1], helix[1:]):
        parts.append(cylinder(wire, a, b, STEEL, sections=6))
    return parts


def screwdriver(rng: np.random.Generator) -> list[Part]:
    handle_l, handle_r = rng.uniform(0.08, 0.11), rng.uniform(0.012, 0.016)
    shaft_l, shaft_r = rng.uniform(0.06, 0.12), rng.uniform(0.0025, 0.0035)
    z = handle_r
    return [
        cylinder(handle_r, [0, 0, z], [handle_l, 0, z], PLASTIC, sections=8),
        cylinder(shaft_r, [handle_l - 0.005, 0, z], [handle_l + shaft_l, 0, z], STEEL, sections=10),
        box([0.008, 2.4 * shaft_r, 0.0012], [handle_l + shaft_l + 0.004, 0, z], STEEL),
    ]


# ---- supports (canonical pose: standing upright) ----


def mug(rng: np.random.Generator) -> list[Part]:
    R, H = rng.uniform(0.035, 0.048), rng.uniform(0.08, 0.11)
    wall, bottom = rng.uniform(0.004, 0.006), 0.008
    parts = [cylinder(R, [0, 0, 0], [0, 0, bottom], CERAMIC, sections=24)]
    parts += ring(R - wall, R, bottom - 0.001, H, 16, CERAMIC)
    # Handle: a half ring in the xz plane on the +x side, built from short convex segments.
    hr, hz, ht = rng.uniform(0.022, 0.030), H * rng.uniform(0.45, 0.6), 0.008
    for a, b in zip(np.linspace(-np.pi / 2, np.pi / 2, 6)[:-1], np.linspace(-np.pi / 2, np.pi / 2, 6)[1:]):
        ends = [[R - 0.003 + hr * np.cos(phi) * 0.9, 0.0, hz + hr * np.sin(phi)] for phi in (a, b)]
        parts.append(cylinder(ht / 2, ends[0], ends[1], CERAMIC, sections=8))
    return parts


def bowl(rng: np.random.Generator) -> list[Part]:
    r_foot, r_rim, H = rng.uniform(0.030, 0.045), rng.uniform(0.065, 0.095), rng.uniform(0.040, 0.070)
    t = rng.uniform(0.004, 0.006)
    k = np.linspace(0.0, 1.0, 4)
    profile = np.stack([r_foot + (r_rim - r_foot) * np.sin(0.5 * np.pi * k), H * k], axis=1)
    parts = [cylinder(r_foot, [0, 0, 0], [0, 0, t], CERAMIC, sections=24)]
    parts += revolved_shell(profile, t, 16, CERAMIC)
    return parts


def storage_box(rng: np.random.Generator) -> list[Part]:
    L, W, H = rng.uniform(0.14, 0.25), rng.uniform(0.10, 0.18), rng.uniform(0.04, 0.10)
    if rng.uniform() < 0.3:  # a closed carton
        return [box([L, W, H], [0, 0, H / 2], CARDBOARD * 0.3)]
    t = rng.uniform(0.005, 0.008)
    return [
        box([L, W, t], [0, 0, t / 2], CARDBOARD),
        box([t, W, H], [(L - t) / 2, 0, H / 2], CARDBOARD),
        box([t, W, H], [-(L - t) / 2, 0, H / 2], CARDBOARD),
        box([L, t, H], [0, (W - t) / 2, H / 2], CARDBOARD),
        box([L, t, H], [0, -(W - t) / 2, H / 2], CARDBOARD),
    ]


ShapeFn = Callable[[np.random.Generator], list[Part]]
OBJECT_SHAPES: dict[str, ShapeFn] = {
    "spoon": spoon, "fork": fork, "knife": knife, "hammer": hammer, "wrench": wrench,
    "spatula": spatula, "corkscrew": corkscrew, "screwdriver": screwdriver,
}
SUPPORT_SHAPES: dict[str, ShapeFn] = {"mug": mug, "bowl": bowl, "box": storage_box}
