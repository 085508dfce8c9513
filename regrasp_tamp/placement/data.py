"""The placement dataset on disk, and its loader (numpy only: training imports nothing of Drake).

Layout of a dataset folder:
    manifest.json            version, split, seed, and per pair its shard file, its SHA-256 and label counts
    clouds.npz               per asset name: (V, 1024, 3) float32 partial views in the asset frame
    shards/OBJ__SUP.npz      one (object, support) pair; SUP is "ground" for the table
A shard holds N poses X_SO (object frame in the settled support frame), their labels, and the
object-support contact points on the support (flat (M, 3) with offsets (N + 1)).
npz, not HDF5: one small self-contained file per pair is written atomically (temp file, rename),
so a killed run loses nothing already written and resumes by skipping pairs whose shard exists,
and reading needs nothing beyond numpy. Each shard's SHA-256 in the manifest tells a truncated or
corrupt shard from a good one (`PlacementDataset.check_shards`, and the resume re-makes it).
"""

from __future__ import annotations

import hashlib
import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from regrasp_tamp.errors import InputError


class DatasetError(InputError):
    """A dataset folder, manifest or shard that cannot be read, naming the file."""


FORMAT_VERSION = 1
GROUND = "ground"
REASONS = ("stable", "penetration", "fell_off", "floating", "slid", "toppled", "support_moved", "not_settled")
SOURCES = ("drop", "perturbed", "sunk", "lifted", "mined")  # mined: regrasp_tamp.learning.hard_examples


def pair_key(object_name: str, support_name: str) -> str:
    return f"{object_name}__{support_name}"


@dataclass(frozen=True, eq=False)
class PairData:
    """All labelled poses of one (object, support) pair."""

    object_name: str
    support_name: str
    X_SO: np.ndarray  # (N, 4, 4)
    stable: np.ndarray  # (N,) bool
    reason: np.ndarray  # (N,) int8 index into REASONS
    source: np.ndarray  # (N,) int8 index into SOURCES
    contacts: np.ndarray  # (M, 3) contact points on the support, support frame
    contact_offsets: np.ndarray  # (N + 1,)

    def __len__(self) -> int:
        return len(self.stable)

    def contacts_of(self, i: int) -> np.ndarray:
        return self.contacts[self.contact_offsets[i]:self.contact_offsets[i + 1]]

    def counts(self) -> dict[str, int]:
        counts = {"stable": int(self.stable.sum()), "unstable": int((~self.stable).sum())}
        for k, reason in enumerate(REASONS[1:], start=1):
            counts[reason] = int((self.reason == k).sum())
        return counts

    def save(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez_compressed(tmp, object_name=self.object_name, support_name=self.support_name,
                            X_SO=self.X_SO.astype(np.float32), stable=self.stable, reason=self.reason,
                            source=self.source, contacts=self.contacts.astype(np.float32),
                            contact_offsets=self.contact_offsets.astype(np.int32), version=FORMAT_VERSION)
        tmp.replace(path)

    @staticmethod
    def load(path: Path) -> PairData:
        """The pair's shard; a ValueError naming the file if it cannot be read."""
        try:
            with np.load(path) as f:
                if int(f["version"]) != FORMAT_VERSION:
                    raise DatasetError(f"{path}: shard format {int(f['version'])}, this code reads {FORMAT_VERSION}")
                data = PairData(str(f["object_name"]), str(f["support_name"]), f["X_SO"].astype(np.float64),
                                f["stable"], f["reason"], f["source"], f["contacts"], f["contact_offsets"])
        except (OSError, EOFError, KeyError, zipfile.BadZipFile) as err:
            raise DatasetError(f"{path}: unreadable shard ({type(err).__name__}: {err}); `regrasp datagen` with the "
                               f"same --out re-makes shards that fail their check") from None
        n = len(data.stable)
        if not (data.X_SO.shape == (n, 4, 4) and len(data.reason) == len(data.source) == n
                and len(data.contact_offsets) == n + 1 and data.contact_offsets[-1] == len(data.contacts)):
            raise DatasetError(f"{path}: inconsistent shard (its arrays disagree on the number of poses)")
        return data


def write_manifest(root: Path, manifest: dict) -> None:
    tmp = root / "manifest.json.tmp"
    tmp.write_text(json.dumps(manifest, indent=1, sort_keys=True))
    tmp.replace(root / "manifest.json")


def shard_digest(path: Path) -> str:
    """The SHA-256 of a shard file (hex)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def read_manifest(root: Path) -> dict:
    """A dataset folder's manifest; a ValueError naming the file, and how to rebuild it, if it is
    missing, truncated or not a manifest."""
    path = Path(root) / "manifest.json"
    if not path.is_file():
        raise DatasetError(f"{root}: not a placement dataset (no manifest.json)")
    rebuild = f"rebuild it from the shards with `regrasp datagen --rebuild-manifest {root} --split SPLIT`"
    try:
        manifest = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise DatasetError(f"{path}: truncated or not JSON ({err.msg} at line {err.lineno}); {rebuild}") from None
    if not isinstance(manifest, dict) or not {"version", "split", "seed", "pairs"} <= manifest.keys():
        raise DatasetError(f"{path}: not a dataset manifest (needs version, split, seed and pairs); {rebuild}")
    return manifest


def rebuild_manifest(root: str | Path, split: str, seed: int = 0) -> dict:
    """Write a dataset folder's manifest anew from its shards (each read and checked); return it."""
    root = Path(root)
    pairs = {}
    for shard in sorted((root / "shards").glob("*.npz")):
        if shard.name.endswith(".tmp.npz"):
            continue
        data = PairData.load(shard)
        key = pair_key(data.object_name, data.support_name)
        pairs[key] = {"file": f"shards/{shard.name}", "sha256": shard_digest(shard), "counts": data.counts()}
    manifest = {"version": FORMAT_VERSION, "split": split, "seed": seed, "pairs": pairs}
    write_manifest(root, manifest)
    return manifest


class PlacementDataset:
    """Read access to a generated dataset folder."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        self.manifest = read_manifest(self.root)
        with np.load(self.root / "clouds.npz") as f:
            self.clouds = {name: f[name] for name in f.files}
        self._cache: dict[str, PairData] = {}

    @property
    def split(self) -> str:
        return self.manifest["split"]

    @property
    def pairs(self) -> list[str]:
        return sorted(self.manifest["pairs"])

    def pair(self, key: str) -> PairData:
        if key not in self._cache:
            self._cache[key] = PairData.load(self.root / self.manifest["pairs"][key]["file"])
        return self._cache[key]

    def views(self, asset_name: str) -> np.ndarray:
        """(V, P, 3) partial views of the asset in its own frame (the ground: a table patch)."""
        return self.clouds[asset_name]

    def check_shards(self, full: bool = False) -> dict[str, str]:
        """Pair key -> what is wrong with its shard, for every shard that is missing, differs from the
        SHA-256 the manifest recorded, or (with `full`) cannot be read whole."""
        bad = {}
        for key, entry in sorted(self.manifest["pairs"].items()):
            path = self.root / entry["file"]
            if not path.is_file():
                bad[key] = f"{path}: missing"
            elif "sha256" in entry and shard_digest(path) != entry["sha256"]:
                bad[key] = f"{path}: differs from its recorded SHA-256 (truncated or changed)"
            elif full:
                try:
                    PairData.load(path)
                except ValueError as err:
                    bad[key] = str(err)
        return bad

    def stats(self) -> dict:
        pairs = {key: entry["counts"] for key, entry in sorted(self.manifest["pairs"].items())}
        total = {"stable": sum(c["stable"] for c in pairs.values()),
                 "unstable": sum(c["unstable"] for c in pairs.values())}
        return {"split": self.split, "num_pairs": len(pairs), "pairs": pairs, "total": total}
