"""Make docs/images/replay.png: a frame of the teaser plan's MeshCat replay, as the README shows it.

    .venv/bin/python docs/images/make_replay_png.py [--out docs/images/replay.png] [--keep DIR]

Plans the teaser with the true object models (`regrasp solve ... --knowledge models --html`,
10-40 s), opens the replay in headless Chromium at 2000 x 1200 and takes the frame at 8 s of
virtual time (step 2/2: the arm takes the spoon off the mug in the target grasp), cropped to the
workspace and scaled to 1000 x 600 (about 100 KB).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

from regrasp_tamp.paths import SCENES_DIR

WINDOW = (2000, 1200)
CROP = (420, 170, 1580, 866)  # left, top, right, bottom in the window: the arm, the mug and the label
SIZE = (1000, 600)
VIRTUAL_TIME_MS = 8000


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(Path(__file__).with_name("replay.png")))
    parser.add_argument("--keep", default=None, help="folder for the replay HTML and plan (default: a temporary one)")
    args = parser.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        sys.exit("headless Chromium is needed (apt-get install chromium)")
    work = Path(args.keep or tempfile.mkdtemp(prefix="replay_png_"))
    work.mkdir(parents=True, exist_ok=True)
    html, shot = work / "replay.html", work / "replay_full.png"
    subprocess.run([sys.executable, "-m", "regrasp_tamp.cli", "solve", str(SCENES_DIR / "teaser.yaml"),
                    "--knowledge", "models", "--html", str(html), "--json", str(work / "plan.json")], check=True)
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                    "--disable-background-networking", "--disable-component-update", "--disable-sync",
                    f"--user-data-dir={work / 'profile'}", f"--window-size={WINDOW[0]},{WINDOW[1]}",
                    "--hide-scrollbars", f"--virtual-time-budget={VIRTUAL_TIME_MS}", f"--screenshot={shot}",
                    html.resolve().as_uri()], check=True, capture_output=True, timeout=300)
    Image.open(shot).convert("RGB").crop(CROP).resize(SIZE, Image.LANCZOS).save(args.out, optimize=True)
    print(f"wrote {args.out} ({Path(args.out).stat().st_size // 1024} KiB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
