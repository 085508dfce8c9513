"""Writes examples/mallet.stl: a toy mallet (a 40 x 56 x 44 mm head on a 110 x 22 x 22 mm handle) as one
watertight mesh, in metres, its bounding box centred on the origin in x and y, its base at z = 0.

    .venv/bin/python examples/make_mallet.py
"""

from pathlib import Path

import trimesh

head = trimesh.creation.box((0.040, 0.056, 0.044))
head.apply_translation((0.055, 0.0, 0.022))
handle = trimesh.creation.box((0.110, 0.022, 0.022))
handle.apply_translation((-0.020, 0.0, 0.011))
mallet = trimesh.boolean.union([head, handle])
assert mallet.is_watertight
out = Path(__file__).with_name("mallet.stl")
mallet.export(out)
print(f"wrote {out}: {len(mallet.faces)} faces, {mallet.volume * 1e6:.1f} cm^3, extents {mallet.extents} m")
