"""The exported MeshCat HTML renders the scene, robot included, in a real headless Chromium.

Every screenshot is compared with one of an empty MeshCat page (the same viewer: background,
grid and axes, no scene), rendered by the same browser, so the checks do not depend on the
viewer's exact colours. The checks are shown to reject a blank page, an empty MeshCat page and a
scene whose robot was deleted.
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
from regrasp_tamp.sim.visualization import export_html, start_meshcat

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
# Skipped without Chromium, except in CI (`.ci/run` sets REGRASP_CI=1 and installs it), where that fails.
if CHROMIUM is None and os.environ.get("REGRASP_CI") == "1":
    raise RuntimeError("headless Chromium is missing in CI (.ci/run installs it with apt-get install chromium)")
pytestmark = pytest.mark.skipif(
    CHROMIUM is None, reason="headless Chromium is not installed (`apt-get install chromium`; .ci/run does it)")

WINDOW = (800, 600)  # width, height in pixels
# Where the UR5's upper arm appears in MeshCat's default view of the station (fractions of the
# image: rows, columns); it lies above the table top, so the table and the objects are outside it.
ROBOT_BOX = ((0.36, 0.465), (0.45, 0.58))
CHANGED = 16  # a pixel differs from the empty viewer by more than this in some channel (0-255)
MIN_SCENE_PIXELS = 5000  # the tabletop scene changes ~9900 pixels of 480000
MIN_ROBOT_PIXELS = 300  # in ROBOT_BOX: ~1300 with the robot, 0 without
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


@pytest.fixture(scope="module")
def shots(tmp_path_factory) -> dict[str, np.ndarray]:
    """Screenshots of: the `regrasp scene --html` export, the same station without its robot, that
    MeshCat emptied, a fresh MeshCat's export and a blank page."""
    out = tmp_path_factory.mktemp("browser")
    assert regrasp(["scene", str(SCENES_DIR / "tabletop.yaml"), "--html", str(out / "scene.html")]) == 0

    meshcat = start_meshcat(None)
    station = build_station(Scene.from_yaml(SCENES_DIR / "tabletop.yaml"), StationConfig(cameras=False),
                            meshcat=meshcat)
    station.diagram.ForcedPublish(station.diagram.CreateDefaultContext())
    for model in ("ur5", "gripper"):
        assert meshcat.HasPath(f"station/{model}")
        meshcat.Delete(f"station/{model}")
    export_html(meshcat, out / "no_robot.html")
    meshcat.Delete()  # everything the station drew; the viewer's background, grid and axes stay
    export_html(meshcat, out / "empty.html")
    export_html(Meshcat(), out / "fresh.html")
    (out / "blank.html").write_text("<!DOCTYPE html><html><body></body></html>\n")
    return {name: screenshot(out / f"{name}.html") for name in ("scene", "no_robot", "empty", "fresh", "blank")}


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


def test_step_label_panel_is_drawn(shots, tmp_path):
    from regrasp_tamp.sim.visualization import show_step_label

    meshcat = start_meshcat(None)
    show_step_label(meshcat, "2/5 place spoon on mug", tmp_path / "labels")
    shot = screenshot(export_html(meshcat, tmp_path / "label.html"))
    changed = np.abs(shot.astype(int) - shots["empty"].astype(int)).max(axis=-1) > CHANGED
    rows, cols = np.nonzero(changed)
    assert changed.sum() > 800, "the label panel is not in the default view"
    assert cols.max() - cols.min() > 4 * (rows.max() - rows.min()) > 0  # a wide panel, as a line of text is
    value = shot.max(axis=-1).astype(int)
    letters = changed & (value < np.median(value[changed]) - 30)  # darker than the panel around them
    assert letters.sum() > 50
