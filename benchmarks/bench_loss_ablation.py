"""The classifier loss ablation (paper, Table A1): stable only / + contact / + contact + offset / all.

    .venv/bin/python benchmarks/bench_loss_ablation.py [--minutes 15] [--limit 48] [--out out/ablation]
        [--json docs/results/loss_ablation.json]

Each variant's classifier is trained from scratch with the same seed, data and wall-time budget
(`regrasp train classifier --losses ...`; resumable: a killed run picks up from its checkpoint),
then the learned sampler (the shipped proposal network + that classifier, default CEM) is
evaluated on the first `--limit` test pairs exactly as `regrasp eval placement` does. The budget
is a fraction of the shipped classifier's, so compare the variants with each other, not with it.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from regrasp_tamp.learning.placement_eval import evaluate_placement  # noqa: E402
from regrasp_tamp.placement.sampler import MODELS_DIR  # noqa: E402
from regrasp_tamp.placement.train import TrainConfig, classifier_loss_weights, train  # noqa: E402

VARIANTS = ("stable", "stable+contact", "stable+contact+offset", "all")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=15.0, help="training budget per variant")
    parser.add_argument("--limit", type=int, default=48, help="test pairs evaluated")
    parser.add_argument("--data", default="data/train")
    parser.add_argument("--test-data", default="data/test")
    parser.add_argument("--out", default="out/ablation")
    parser.add_argument("--json", default="docs/results/loss_ablation.json")
    args = parser.parse_args()
    results = {}
    for variant in VARIANTS:
        folder = Path(args.out) / variant.replace("+", "_")
        folder.mkdir(parents=True, exist_ok=True)
        shutil.copy(MODELS_DIR / "proposal.pt", folder / "proposal.pt")
        info = train("classifier", args.data, folder / "classifier.pt",
                     TrainConfig(steps=100000, minutes=args.minutes, batch=32),
                     model_config={"loss_weights": classifier_loss_weights(variant)}, test_data=args.test_data)
        evaluation = evaluate_placement(args.test_data, ["learned"], limit=args.limit, models_dir=str(folder))
        results[variant] = {"train_steps": info["steps"], "classifier_test_metrics": info["metrics"],
                            **evaluation["summary"]["learned"]}
        print(variant, results[variant], flush=True)
    out = {"minutes_per_variant": args.minutes, "test_pairs": args.limit, "variants": results}
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps(out, indent=1))
    print(f"{'losses':24s} accuracy diversity kept")
    for variant, r in results.items():
        print(f"{variant:24s} {r['accuracy']:8.3f} {r['diversity']:9.1f} {r['kept']:5.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
