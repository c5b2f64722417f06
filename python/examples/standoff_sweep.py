"""Sweeps the viewpoints' standoff (plan option asip.viewpoints.standoff_m) on one generated
scene and plots coverage against path length, one point per standoff.

    PYTHONPATH=build/python python3 python/examples/standoff_sweep.py --out out/sweep

writes out/sweep/standoff_sweep.png and prints one line per standoff.
"""
import argparse
import os

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)

import asip  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="output folder")
    ap.add_argument("--config", type=int, default=1, help="scene configuration 1-5")
    ap.add_argument("--seed", type=int, default=1, help="scene seed")
    ap.add_argument("--scale", type=float, default=1.0, help="scene area scale")
    ap.add_argument("--standoffs", type=float, nargs="+", default=[1.5, 2.0, 2.5, 3.0, 3.5],
                    help="standoffs to plan with [m]")
    args = ap.parse_args()

    scene = asip.generate(args.config, args.seed, scale=args.scale)
    rows = []
    for standoff in args.standoffs:
        plan = asip.plan(scene, config={"asip": {"viewpoints": {"standoff_m": standoff}}})
        rows.append((standoff, plan.length_m, plan.coverage, plan.n_viewpoints))
        print(f"standoff {standoff:.2f} m: length {plan.length_m:.1f} m, "
              f"coverage {100 * plan.coverage:.2f} %, {plan.n_viewpoints} viewpoints")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([r[1] for r in rows], [100 * r[2] for r in rows], "o")
    for standoff, length, coverage, _ in rows:
        ax.annotate(f"{standoff:g} m", (length, 100 * coverage), textcoords="offset points",
                    xytext=(4, 4), fontsize=8)
    ax.set_xlabel("path length [m]")
    ax.set_ylabel("coverage [%]")
    ax.set_title(f"standoff sweep, config {args.config}, seed {args.seed}")
    fig.tight_layout()
    os.makedirs(args.out, exist_ok=True)
    fig.savefig(os.path.join(args.out, "standoff_sweep.png"), dpi=120)


if __name__ == "__main__":
    main()
