"""`regrasp place`: the learned placement sampler on a user's own point clouds, with an HTML view.

Both clouds are in one world frame W (z up, metres), as a calibrated RGB-D camera sees them; each
pose X is a 4x4 transform in W applied to the object as observed: X @ p moves an observed object
point p to where it rests on the support.
"""

from __future__ import annotations

import logging
import time

import numpy as np

from regrasp_tamp.cli.common import check_output, json_to_stdout, print_json

_log = logging.getLogger("regrasp_tamp.cli")
VIEW_GAP_M = 0.08  # between the support's copies in the HTML view


def load_cloud(path: str, min_points: int) -> np.ndarray:
    """The (N, 3) cloud in the file `path` (PLY, PCD, XYZ or NPY), checked as the sampler checks its
    inputs (shape, size, finite values, an extent plausible in metres); a CloudError naming the file."""
    from regrasp_tamp.placement.sampler import check_cloud
    from regrasp_tamp.sim.perception import load_point_cloud

    return check_cloud(load_point_cloud(path), path, min_points)


def placement_rows(poses: np.ndarray, scores: np.ndarray) -> list[dict]:
    """JSON rows of poses (K, 4, 4) in W with their scores: the matrix, and its translation (m) and
    extrinsic x-y-z roll, pitch, yaw (deg) for reading."""
    from scipy.spatial.transform import Rotation

    rows = []
    for rank, (X, score) in enumerate(zip(poses, scores), start=1):
        rpy = Rotation.from_matrix(X[:3, :3]).as_euler("xyz", degrees=True)
        rows.append({"rank": rank, "score": round(float(score), 4), "X": np.round(X, 6).tolist(),
                     "translation_m": np.round(X[:3, 3], 5).tolist(), "rpy_deg": np.round(rpy, 2).tolist()})
    return rows


def placement_view(object_points_W: np.ndarray, support_points_W: np.ndarray, poses: np.ndarray,
                   scores: np.ndarray):
    """A MeshCat scene of placements (poses (K, 4, 4) in W, `scores` (K,)): under `placements/`, one
    copy of the support cloud per placement, side by side along x_W (copy k shifted by k times the
    support's width plus `VIEW_GAP_M`), each with the object cloud moved by its pose (coloured by
    score, red 0 to green 1) and a label "k: score"; the camera framed on the row, the axes hidden."""
    from pydrake.geometry import Meshcat, Rgba
    from pydrake.math import RigidTransform

    from regrasp_tamp.paths import cache_dir
    from regrasp_tamp.sim.visualization import X_WL, label_mesh, score_colour, show_point_cloud

    meshcat = Meshcat()
    lo, hi = support_points_W.min(axis=0), support_points_W.max(axis=0)
    step = float(hi[0] - lo[0]) + VIEW_GAP_M
    size = float(max(hi[0] - lo[0], hi[1] - lo[1], 0.05))
    top = max(float(hi[2]), max((float((object_points_W @ X[:3, :3].T + X[:3, 3])[:, 2].max()) for X in poses),
                                default=float(hi[2])))
    for k, (X, score) in enumerate(zip(poses, scores)):
        shift = np.array([k * step, 0.0, 0.0])
        show_point_cloud(meshcat, f"placements/{k + 1:02d}/support", support_points_W + shift,
                         Rgba(0.55, 0.55, 0.6, 1.0), point_size=0.004)
        show_point_cloud(meshcat, f"placements/{k + 1:02d}/object",
                         object_points_W @ X[:3, :3].T + X[:3, 3] + shift, score_colour(score), point_size=0.004)
        label = f"placements/{k + 1:02d}/label"
        meshcat.SetObject(label, label_mesh(f"{k + 1}: {score:.2f}", cache_dir() / "labels", height_m=0.25 * size))
        X_label = X_WL.copy()
        X_label[:3, 3] = [0.5 * (lo[0] + hi[0]) + k * step, 0.5 * (lo[1] + hi[1]), top + 0.2 * size]
        meshcat.SetTransform(label, RigidTransform(X_label))
    row_width = step * max(len(poses) - 1, 0) + float(hi[0] - lo[0])
    centre = np.array([lo[0] + 0.5 * row_width, 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + top)])
    distance = max(0.5 * row_width, 1.5 * size, 0.3)  # the row spans ~80 % of an 800 x 600 view
    meshcat.SetCameraPose(centre + np.array([0.0, -distance, 0.7 * distance]), centre)
    meshcat.SetProperty("/Axes", "visible", False)
    return meshcat


def cmd_place(args) -> int:
    """Sample placements of OBJECT_CLOUD on SUPPORT_CLOUD; exit 1 where none scores above the threshold."""
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.placement.cem import CEMConfig
    from regrasp_tamp.placement.clearance import ClearanceConfig
    from regrasp_tamp.placement.sampler import MIN_OBJECT_POINTS, MIN_SUPPORT_POINTS

    check_output(args.json, "--json")
    check_output(args.html, "--html")
    object_points = load_cloud(args.object_cloud, MIN_OBJECT_POINTS)
    support_points = load_cloud(args.support_cloud, MIN_SUPPORT_POINTS)
    # The learned sampler as evaluated on held-out pairs (docs/placement.md): the default CEM (the 32
    # best proposals) and the clearance check, which the planner's variant (CEM on 8, no check)
    # leaves to its own settling; `--turns` shows the object in more orientations (the planner's 6).
    sampler = (make_sampler("learned", models_dir=args.models, threads=args.threads)
               .with_cem(CEMConfig()).with_clearance(ClearanceConfig()).with_input_turns(args.turns))
    start = time.perf_counter()
    out = sampler.sample(object_points, support_points, num_samples=args.num, threshold=args.threshold,
                         seed=args.seed)
    seconds = time.perf_counter() - start
    best = float(out.all_scores.max()) if len(out.all_scores) else 0.0
    result = {"object_cloud": args.object_cloud, "support_cloud": args.support_cloud,
              "points": {"object": len(object_points), "support": len(support_points)},
              "num_samples": args.num, "threshold": args.threshold, "seed": args.seed, "turns": args.turns,
              "frame": "W, the clouds' frame: X @ p moves an observed object point p onto the support",
              "kept": len(out.poses), "best_score": round(best, 4), "time_s": round(seconds, 3),
              "placements": placement_rows(out.poses, out.scores)}
    if args.json:
        print_json(result, args.json)
    if not json_to_stdout(args):
        print(f"{len(out.poses)} of {len(out.all_scores)} placements scored above {args.threshold} "
              f"(best {best:.2f}) in {seconds:.1f} s")
        for row in result["placements"][:args.show]:
            print(f"  {row['rank']:3d} score {row['score']:.3f}  translation {row['translation_m']} m  "
                  f"rpy {row['rpy_deg']} deg")
    if args.html:
        shown = out.poses[:args.show] if len(out.poses) else out.all_poses[np.argsort(-out.all_scores)][:args.show]
        shown_scores = out.scores[:args.show] if len(out.poses) else np.sort(out.all_scores)[::-1][:args.show]
        from regrasp_tamp.sim.visualization import export_html

        export_html(placement_view(object_points, support_points, shown, shown_scores), args.html)
        _log.info("wrote %s (%d placements)", args.html, len(shown))
    return 0 if len(out.poses) else 1
