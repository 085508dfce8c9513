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
    scene = "scenes/teaser.yaml"
    assert main(["solve", scene, "--json", str(tmp_path)]) == 2
    assert f"--json {tmp_path}: is a folder" in capsys.readouterr().err
    blocker = tmp_path / "file.txt"
    blocker.write_text("")
    assert main(["solve", scene, "--html", str(blocker / "out.html")]) == 2
    assert "is a file, not a folder" in capsys.readouterr().err
    assert main(["bench", "regrasp", "--scenes", "1", "--json", str(tmp_path)]) == 2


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
    (["solve", "scenes/teaser.yaml", "--threads", "0"], "--threads"),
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
