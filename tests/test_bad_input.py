"""Bad input at the command line: one line on standard error naming the option, file or field,
exit code 2, and nothing planned or written first."""

import pytest

from regrasp_tamp.cli import main


def test_the_command_line_refuses_bad_settings_before_planning(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("placements: {per_support: 0}\n")
    args = ["bench", "regrasp", "--scenes", "1", "--methods", "random"]
    assert main([*args, "--config", str(bad)]) == 2
    assert "bad.yaml" in capsys.readouterr().err
    for option, value in (("--time-limit", "nan"), ("--time-limit", "-1"), ("--seed", "-3"), ("--scenes", "0")):
        with pytest.raises(SystemExit) as exit_:
            main([*args, option, value])
        assert exit_.value.code == 2
        assert f"argument {option}: must be" in capsys.readouterr().err


def test_outputs_that_cannot_be_written_are_refused_before_planning(tmp_path, capsys):
    scene = "teaser"  # a shipped scene, by name
    assert main(["solve", scene, "--json", str(tmp_path)]) == 2
    assert f"--json {tmp_path}: is a folder" in capsys.readouterr().err
    blocker = tmp_path / "file.txt"
    blocker.write_text("")
    assert main(["solve", scene, "--html", str(blocker / "out.html")]) == 2
    assert "is a file, not a folder" in capsys.readouterr().err
    assert main(["bench", "regrasp", "--scenes", "1", "--json", str(tmp_path)]) == 2


def test_a_scene_is_a_yaml_path_or_a_shipped_scenes_name(tmp_path, capsys):
    assert main(["scene", "tabletop", "--json", str(tmp_path / "tabletop.json")]) == 0
    assert main(["scene", "tabeltop"]) == 2
    assert capsys.readouterr().err.strip().endswith("tabeltop: no such scene file, and no shipped scene of that name "
                                                    "(teaser, tabletop, bench_00 ... bench_29)")
    assert main(["scene", str(tmp_path / "mine.yaml")]) == 2
    assert "mine.yaml: scene file not found" in capsys.readouterr().err


def test_an_interrupted_command_says_so_in_one_line(monkeypatch, capsys):
    from regrasp_tamp.cli import app

    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(app, "cmd_datagen", interrupted)
    assert main(["datagen", "--out", "unused"]) == 130
    assert capsys.readouterr().err.strip() == ("regrasp datagen: interrupted (it resumes where it stopped: run the "
                                               "same command again)")


@pytest.mark.parametrize("argv, option", [
    (["datagen", "--out", "unused", "--limit", "-1"], "--limit"),
    (["datagen", "--out", "unused", "--stride", "0"], "--stride"),
    (["datagen", "--out", "unused", "--workers", "0"], "--workers"),
    (["mine", "--data", "unused", "--out", "unused", "--rounds", "0"], "--rounds"),
    (["solve", "teaser", "--threads", "0"], "--threads"),
    (["demo", "--time-limit", "inf"], "--time-limit"),
])
def test_counts_and_times_out_of_range_are_refused(argv, option, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    assert f"argument {option}: must be" in capsys.readouterr().err


def test_a_cloud_in_millimetres_is_refused_and_a_stray_point_does_not_blow_up_the_heightmap():
    import numpy as np
    import torch

    from regrasp_tamp.placement.clearance import MAX_CELLS, SupportHeightmap
    from regrasp_tamp.placement.sampler import check_cloud

    rng = np.random.default_rng(0)
    support = np.c_[rng.uniform(-0.1, 0.1, (500, 2)), np.zeros(500)]
    with pytest.raises(ValueError, match=r"support cloud: spans 19\d units across.*millimetres"):
        check_cloud(support * 1000.0, "support cloud", 64)
    with pytest.raises(ValueError, match="are the points in metres"):
        SupportHeightmap(torch.from_numpy((support * 1000.0).astype(np.float32)), 0.0025)
    stray = np.vstack([support, [[50.0, 3.0, 0.0]]])  # one point 50 m away
    assert check_cloud(stray, "support cloud", 64).shape == (501, 3)
    heightmap = SupportHeightmap(torch.from_numpy(stray.astype(np.float32)), 0.0025)
    clean = SupportHeightmap(torch.from_numpy(support.astype(np.float32)), 0.0025)
    assert heightmap.shape == clean.shape and heightmap.shape[0] * heightmap.shape[1] < MAX_CELLS
    assert torch.equal(heightmap.top, clean.top)


def _cloud_files(folder):
    """A good object cloud and support cloud (NPY, metres: a 6 cm x 3 cm slab and a 30 cm square)."""
    import numpy as np

    rng = np.random.default_rng(0)
    good_object = folder / "object.npy"
    np.save(good_object, np.c_[rng.uniform(-0.03, 0.03, 400), rng.uniform(-0.015, 0.015, 400),
                               rng.uniform(0.0, 0.01, 400)])
    good_support = folder / "support.npy"
    np.save(good_support, np.c_[rng.uniform(-0.15, 0.15, (800, 2)), np.zeros(800)])
    return good_object, good_support


@pytest.mark.parametrize("case, message", [
    ("missing.npy", "point cloud file not found"),
    ("folder.npy", "not a file"),
    ("garbage.ply", "not a PLY file (it does not start with 'ply')"),
    ("empty.pcd", "no points read (an empty or unreadable .pcd file)"),
    ("corrupt.npy", "unreadable .npy file"),
    ("words.npy", "holds <U5 values, not numbers"),
    ("flat.npy", "expected an (N, 3) array, got shape (400, 2)"),
    ("none.npy", "has 0 points"),
    ("few.npy", "has 10 points, needs at least 32"),
    ("nan.npy", "contains 1 NaN or infinite points"),
    ("millimetres.npy", "are the points in millimetres?"),
    ("cloud.txt", "unsupported point cloud format '.txt'"),
])
def test_place_names_the_bad_cloud_file(case, message, tmp_path, capsys):
    import numpy as np

    good_object, good_support = _cloud_files(tmp_path)
    points = np.load(good_object)
    bad = tmp_path / case
    makers = {
        "folder.npy": lambda: bad.mkdir(),
        "garbage.ply": lambda: bad.write_text("not a ply file\n"),
        "empty.pcd": lambda: bad.write_text(""),
        "corrupt.npy": lambda: bad.write_bytes(good_object.read_bytes()[:60]),
        "words.npy": lambda: np.save(bad, np.array(["a", "bb", "ccccc"])),
        "flat.npy": lambda: np.save(bad, points[:, :2]),
        "none.npy": lambda: np.save(bad, np.zeros((0, 3))),
        "few.npy": lambda: np.save(bad, points[:10]),
        "nan.npy": lambda: np.save(bad, np.vstack([points[:-1], [[np.nan, 0.0, 0.0]]])),
        "millimetres.npy": lambda: np.save(bad, points * 1000.0),
        "cloud.txt": lambda: bad.write_text("0 0 0\n"),
    }
    makers.get(case, lambda: None)()
    json_out = tmp_path / "out.json"
    assert main(["place", str(bad), str(good_support), "--json", str(json_out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"regrasp place: error: {bad}: " in err and message in err, err
    assert not json_out.exists()  # nothing written


def test_place_checks_the_support_cloud_and_its_options(tmp_path, capsys):
    import numpy as np

    good_object, good_support = _cloud_files(tmp_path)
    small = tmp_path / "small_support.npy"
    np.save(small, np.load(good_support)[:50])
    assert main(["place", str(good_object), str(small)]) == 2
    assert f"{small}: has 50 points, needs at least 64" in capsys.readouterr().err
    for option, value in (("--threshold", "1.5"), ("--threshold", "nan"), ("--num", "0"), ("--num", "2.5"),
                          ("--seed", "-1"), ("--turns", "0")):
        with pytest.raises(SystemExit) as exit_:
            main(["place", str(good_object), str(good_support), option, value])
        assert exit_.value.code == 2
        assert f"argument {option}: must be" in capsys.readouterr().err


def test_an_own_object_in_millimetres_and_a_floating_object_are_refused_in_one_line(tmp_path, capsys):
    """Issue #38's mesh in the wrong units and #41's floating object: exit 2, one line naming the field."""
    import yaml

    from regrasp_tamp.paths import REPO_ROOT

    base = yaml.safe_load((REPO_ROOT / "examples" / "mallet.yaml").read_text())
    base["objects"][0]["mesh"] = str(REPO_ROOT / "examples" / "mallet.stl")
    for change, words in (({"scale": 1000.0}, "objects[0].mesh: 'mallet.stl' is 150 m across"),
                          ({"grasp": None, "X_WO": {"translation": [0.45, 0.0, 0.05]}},
                           "objects[0] 'mallet': floats 50.0 mm above the table top")):
        data = yaml.safe_load(yaml.safe_dump(base))
        data["objects"][0].update(change)
        data["objects"][0] = {k: v for k, v in data["objects"][0].items() if v is not None}
        path = tmp_path / "own.yaml"
        path.write_text(yaml.safe_dump(data))
        assert main(["-q", "scene", str(path)]) == 2  # -q: no INFO line of a first decomposition (a fresh cache)
        err = capsys.readouterr().err.strip()
        assert words in err and str(path) in err and "\n" not in err, err
