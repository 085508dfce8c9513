"""A dataset folder that cannot be trusted says so: shards carry a SHA-256 in the manifest, a
truncated shard is reported by `datagen --stats` and made again by the resume, a truncated manifest
gets an error naming it and how to rebuild it, and the rebuild restores it from the shards."""

import json
import logging

import pytest

from regrasp_tamp.cli import main
from regrasp_tamp.learning.datagen import DatagenConfig, generate_dataset
from regrasp_tamp.placement.data import PairData, PlacementDataset, shard_digest

SMALL = DatagenConfig(drops_per_pair=4, max_stable_kept=4)


@pytest.fixture
def dataset_dir(tmp_path):
    out = tmp_path / "ds"
    generate_dataset("test", out, workers=1, limit=2, config=SMALL, progress=False)
    return out


def test_a_truncated_shard_is_reported_and_made_again(dataset_dir, capsys, caplog):
    dataset = PlacementDataset(dataset_dir)
    key = dataset.pairs[0]
    entry = dataset.manifest["pairs"][key]
    shard = dataset_dir / entry["file"]
    assert entry["sha256"] == shard_digest(shard) and dataset.check_shards(full=True) == {}
    good = shard.read_bytes()
    shard.write_bytes(good[: len(good) // 2])
    assert list(dataset.check_shards()) == [key]
    with pytest.raises(ValueError, match=rf"{shard.name}: unreadable shard"):
        PairData.load(shard)
    assert main(["datagen", "--stats", str(dataset_dir)]) == 1
    err = capsys.readouterr().err
    assert f"bad shard: {shard}: differs from its recorded SHA-256" in err and "makes them again" in err
    with caplog.at_level(logging.WARNING):
        again = generate_dataset("test", dataset_dir, workers=1, limit=2, config=SMALL, progress=False)
    assert any(shard.name in r.getMessage() and "making it again" in r.getMessage() for r in caplog.records)
    assert shard.read_bytes() == good and again.check_shards(full=True) == {}


def test_a_truncated_manifest_names_itself_and_is_rebuilt_from_the_shards(dataset_dir, capsys):
    manifest = dataset_dir / "manifest.json"
    before = json.loads(manifest.read_text())
    manifest.write_text(manifest.read_text()[:40])
    with pytest.raises(ValueError, match=r"manifest\.json: truncated or not JSON .*--rebuild-manifest"):
        PlacementDataset(dataset_dir)
    assert main(["datagen", "--stats", str(dataset_dir)]) == 2
    assert "manifest.json: truncated" in capsys.readouterr().err
    assert main(["datagen", "--rebuild-manifest", str(dataset_dir), "--split", "test"]) == 0
    rebuilt = PlacementDataset(dataset_dir)
    assert rebuilt.manifest["pairs"] == before["pairs"] and rebuilt.check_shards(full=True) == {}
