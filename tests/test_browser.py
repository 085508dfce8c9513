"""The exported MeshCat HTML renders the scene, robot included, in a real headless Chromium.

Every screenshot is compared with one of an empty MeshCat page (the same viewer and camera:
background, grid and axes, no scene), rendered by the same browser, so the checks do not depend
on the viewer's exact colours. The checks are shown to reject a blank page, an empty MeshCat page
and a scene whose robot was deleted; the framing check (the scene fills a fair part of the view)
is shown to reject MeshCat's default camera. `regrasp place`'s page is opened too.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from pydrake.geometry import Meshcat

from regrasp_tamp.cli import main as regrasp
from regrasp_tamp.paths import SCENES_DIR
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.station import StationConfig, build_station
from regrasp_tamp.sim.visualization import export_html, frame_workspace, start_meshcat

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
# Skipped without Chromium, except in CI (`.ci/run` sets REGRASP_CI=1 and installs it), where that fails.
if CHROMIUM is None and os.environ.get("REGRASP_CI") == "1":
    raise RuntimeError("headless Chromium is missing in CI (.ci/run installs it with apt-get install chromium)")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="headless Chromium is not installed (`apt-get install chromium`; .ci/run does it)")

WINDOW = (800, 600)  # width, height in pixels
# Where the UR5's upper arm and forearm appear in the station's view (`frame_workspace`; fractions
# of the image: rows, columns); above the table top, so the table and the objects are outside it.
ROBOT_BOX = ((0.30, 0.40), (0.27, 0.50))
CHANGED = 16  # a pixel differs from the empty viewer by more than this in some channel (0-255)
# The tabletop scene changes 26.7 % of the 480000 pixels framed on the workspace, 2.1 % in
# MeshCat's default view (the arm a small figure mid-screen).
MIN_SCENE_FRACTION = 0.15
MIN_SCENE_PIXELS = int(MIN_SCENE_FRACTION * WINDOW[0] * WINDOW[1])
MIN_ROBOT_PIXELS = 2000  # in ROBOT_BOX: ~7300 with the robot, 0 without
MIN_VIEWER_MATCH = 0.95  # of the top sixth of the image (sky only) equals the empty viewer


def screenshot(html: Path) -> np.ndarray:
    """Render `html` in headless Chromium (software WebGL) and return its RGB screenshot (H, W, 3)."""
    png = html.with_suffix(".png")
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
               "--no-first-run", "--disable-component-update", "--disable-sync", "--disable-quic",
               f"--user-data-dir={html.parent / (html.stem + '_profile')}", f"--window-size={WINDOW[0]},{WINDOW[1]}",
               "--hide-scrollbars", "--virtual-time-budget=10000", f"--screenshot={png}", html.resolve().as_uri()]
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=120)
        log = result.stderr
    except subprocess.TimeoutExpired as err:  # some builds linger after writing the screenshot
        log = str(err.stderr)
    assert png.is_file(), f"chromium wrote no screenshot of {html.name}:\n{log[-3000:]}"
    return np.asarray(Image.open(png).convert("RGB"))


def render_checks(shot: np.ndarray, empty: np.ndarray) -> dict:
    """Pixel counts of `shot` that differ from the empty viewer: all, in ROBOT_BOX, and the sky's match."""
    assert shot.shape == empty.shape == (WINDOW[1], WINDOW[0], 3)
    changed = np.abs(shot.astype(int) - empty.astype(int)).max(axis=-1) > CHANGED
    h, w = changed.shape
    (r0, r1), (c0, c1) = ROBOT_BOX
    return {
        "viewer_match": float(1.0 - changed[: h // 6].mean()),
        "scene_pixels": int(changed.sum()),
        "robot_pixels": int(changed[int(r0 * h):int(r1 * h), int(c0 * w):int(c1 * w)].sum()),
    }


def warm_pixels(shot: np.ndarray) -> int:
    rgb = shot.astype(int)
    return int((rgb[..., 0] - rgb[..., 2] > 40).sum())


def shows_scene_and_robot(checks: dict) -> bool:
    return (checks["viewer_match"] >= MIN_VIEWER_MATCH and checks["scene_pixels"] >= MIN_SCENE_PIXELS
            and checks["robot_pixels"] >= MIN_ROBOT_PIXELS)


def scene_fraction(shot: np.ndarray, empty: np.ndarray) -> float:
    """The fraction of the image that differs from the empty viewer (seen with the same camera)."""
    return float((np.abs(shot.astype(int) - empty.astype(int)).max(axis=-1) > CHANGED).mean())


@pytest.fixture(scope="module")
def shots(tmp_path_factory) -> dict[str, np.ndarray]:
    """Screenshots of: the `regrasp scene --html` export, the same station without its robot, that
    MeshCat emptied, a fresh MeshCat's export (framed as the station is) and a blank page; and the
    station in MeshCat's default view, and that view emptied."""
    out = tmp_path_factory.mktemp("browser")
    assert regrasp(["scene", str(SCENES_DIR / "tabletop.yaml"), "--html", str(out / "scene.html")]) == 0

    scene = Scene.from_yaml(SCENES_DIR / "tabletop.yaml")
    for framed in (True, False):
        meshcat = start_meshcat(None)
        if framed:
            frame_workspace(meshcat, scene)
        station = build_station(scene, StationConfig(cameras=False), meshcat=meshcat)
        station.diagram.ForcedPublish(station.diagram.CreateDefaultContext())
        if framed:
            for model in ("ur5", "gripper"):
                assert meshcat.HasPath(f"station/{model}")
                meshcat.Delete(f"station/{model}")
        export_html(meshcat, out / ("no_robot.html" if framed else "default_view.html"))
        meshcat.Delete()  # everything the station drew; the viewer's background, grid and axes stay
        export_html(meshcat, out / ("empty.html" if framed else "default_view_empty.html"))
    fresh = Meshcat()
    frame_workspace(fresh, scene)
    export_html(fresh, out / "fresh.html")
    (out / "blank.html").write_text("<!DOCTYPE html><html><body></body></html>\n")
    names = ("scene", "no_robot", "empty", "fresh", "blank", "default_view", "default_view_empty")
    return {name: screenshot(out / f"{name}.html") for name in names}


def test_exported_scene_renders_with_the_robot(shots):
    checks = render_checks(shots["scene"], shots["empty"])
    assert checks["viewer_match"] >= MIN_VIEWER_MATCH, f"not MeshCat's viewer: {checks}"
    assert checks["scene_pixels"] >= MIN_SCENE_PIXELS, f"too little of the scene drawn: {checks}"
    assert checks["robot_pixels"] >= MIN_ROBOT_PIXELS, f"no robot where the UR5 should be: {checks}"
    # the table is drawn tan: many more warm-coloured pixels than the grey viewer has
    warm = warm_pixels(shots["scene"]) - warm_pixels(shots["empty"])
    assert warm > 2000, f"only {warm} more warm-coloured (table) pixels than the empty viewer"


def test_checks_reject_blank_empty_and_robotless_pages(shots):
    empty = shots["empty"]
    blank = render_checks(shots["blank"], empty)
    assert blank["viewer_match"] < 0.1 and not shows_scene_and_robot(blank), blank
    fresh = render_checks(shots["fresh"], empty)
    assert fresh["scene_pixels"] < 100 and not shows_scene_and_robot(fresh), fresh
    no_robot = render_checks(shots["no_robot"], empty)
    assert no_robot["scene_pixels"] >= MIN_SCENE_PIXELS, f"the table and objects should still show: {no_robot}"
    assert no_robot["robot_pixels"] < MIN_ROBOT_PIXELS // 3 and not shows_scene_and_robot(no_robot), no_robot
    assert shows_scene_and_robot(render_checks(shots["scene"], empty))


def test_the_view_opens_framed_on_the_workspace(shots):
    framed = scene_fraction(shots["scene"], shots["empty"])
    default = scene_fraction(shots["default_view"], shots["default_view_empty"])
    assert framed >= MIN_SCENE_FRACTION, f"the scene fills only {framed:.1%} of the view"
    assert default < MIN_SCENE_FRACTION / 3, f"MeshCat's default view: {default:.1%} (the check would not tell)"


def test_the_replay_opens_framed_on_the_workspace(shots, tmp_path):
    from regrasp_tamp.plan import Plan
    from regrasp_tamp.sim.playback import record_plan

    scene = Scene.from_yaml(SCENES_DIR / "teaser.yaml")  # the tabletop's table and robot: the same view
    meshcat = Meshcat()
    record_plan(Plan(scene.name, True), scene, meshcat)
    fraction = scene_fraction(screenshot(export_html(meshcat, tmp_path / "replay.html")), shots["empty"])
    assert fraction >= MIN_SCENE_FRACTION, f"the replay's scene fills only {fraction:.1%} of the view"


def test_step_label_panel_is_drawn(shots, tmp_path):
    from regrasp_tamp.sim.visualization import show_step_label

    meshcat = start_meshcat(None)
    frame_workspace(meshcat, Scene.from_yaml(SCENES_DIR / "tabletop.yaml"))  # the replay's view
    show_step_label(meshcat, "2/5 place spoon on mug", tmp_path / "labels")
    shot = screenshot(export_html(meshcat, tmp_path / "label.html"))
    changed = np.abs(shot.astype(int) - shots["empty"].astype(int)).max(axis=-1) > CHANGED
    rows, cols = np.nonzero(changed)
    assert changed.sum() > 800, "the label panel is not in the replay's view"
    assert cols.max() - cols.min() > 4 * (rows.max() - rows.min()) > 0  # a wide panel, as a line of text is
    value = shot.max(axis=-1).astype(int)
    letters = changed & (value < np.median(value[changed]) - 30)  # darker than the panel around them
    assert letters.sum() > 50


def test_the_place_command_page_shows_the_best_placements(tmp_path):
    """`regrasp place` on clouds sampled from two library meshes (in W: a spoon lying on the table,
    a box beside it), its page opened: every placement's object cloud (green: scored above 0.8) is
    drawn, one beside the other, where the same page without them has none."""
    import json

    import trimesh

    from regrasp_tamp.assets.library import get_asset
    from regrasp_tamp.cli.place import load_cloud, placement_view

    def sampled(name: str, p_W, seed: int) -> np.ndarray:
        points, _ = trimesh.sample.sample_surface(get_asset(name).mesh, 1500, seed=seed)
        return np.asarray(points) + np.asarray(p_W)

    np.save(tmp_path / "spoon.npy", sampled("spoon_05", [0.30, 0.25, 0.0], 0))
    np.save(tmp_path / "box.npy", sampled("box_08", [0.50, -0.10, 0.0], 1))
    html, out = tmp_path / "place.html", tmp_path / "place.json"
    shown = 4
    assert regrasp(["place", str(tmp_path / "spoon.npy"), str(tmp_path / "box.npy"), "--num", "64",
                    "--show", str(shown), "--json", str(out), "--html", str(html)]) == 0
    result = json.loads(out.read_text())
    assert result["kept"] >= shown and all(p["score"] > 0.8 for p in result["placements"])

    view = placement_view(load_cloud(str(tmp_path / "spoon.npy"), 32), load_cloud(str(tmp_path / "box.npy"), 64),
                          np.array([p["X"] for p in result["placements"][:shown]]), np.ones(shown))
    view.Delete("placements")
    empty = screenshot(export_html(view, tmp_path / "place_empty.html"))
    shot = screenshot(html)

    def green(image: np.ndarray) -> np.ndarray:
        rgb = image.astype(int)
        return (rgb[..., 1] - rgb[..., 0] > 60) & (rgb[..., 1] - rgb[..., 2] > 60)

    assert green(empty).sum() == 0
    cols = np.nonzero(green(shot).any(axis=0))[0]
    assert green(shot).sum() > 500, f"{green(shot).sum()} green pixels"
    groups = 1 + int((np.diff(cols) > 10).sum())  # column runs of green, one per support copy
    assert groups == shown, f"{groups} groups of green columns for {shown} placements"
    assert scene_fraction(shot, empty) > 0.05
