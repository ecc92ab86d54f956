"""Draws docs/figures/replan.png: one scene of tests/benchmarks/bench_replan.py (seed 0, degree 6): the
path the robot executed, a certified 20 ms piece at a time, among the other robots as they really
moved (turning now and then), and each replan's latency.

    python docs/figures/replan.py [OUT.png]
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import omnitraj

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "benchmarks"))
import bench_replan as scene


def main(out):
    plans, pieces, arrived = scene.omnitraj_loop(0, 6, omnitraj.Planner.default_options())
    figure, (path_ax, time_ax) = plt.subplots(1, 2, figsize=(12, 4.6), width_ratios=[1.6, 1], layout="constrained")
    colours = plt.get_cmap("viridis")
    marks = np.arange(0, len(pieces), 50)  # every second
    for k, piece in enumerate(pieces):
        others = piece["others"]
        if k + 1 < len(pieces):  # the others' true tracks, piece by piece
            after = pieces[k + 1]["others"]
            for a, b in zip(others, after):
                path_ax.plot([a[0], b[0]], [a[1], b[1]], color="0.6", lw=0.8)
        t = np.linspace(0.0, piece["path"].duration, 5)
        xy = piece["path"].position(t)
        path_ax.plot(xy[:, 0], xy[:, 1], color=colours(k / len(pieces)), lw=2.2)
    for k in marks:
        colour = colours(k / len(pieces))
        x, y = pieces[k]["path"].position(0.0)
        path_ax.add_patch(plt.Circle((x, y), scene.RADIUS, fill=False, color=colour, lw=1.5))
        for o in pieces[k]["others"]:
            path_ax.add_patch(plt.Circle((o[0], o[1]), scene.RADIUS, color=colour, alpha=0.35))
        path_ax.annotate(f"{k * scene.PERIOD:.0f} s", (x, y), xytext=(6, -12), textcoords="offset points", fontsize=8)
    xmin, ymin, xmax, ymax = scene.FIELD
    path_ax.add_patch(plt.Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=False, color="k"))
    path_ax.set(xlim=(xmin - 0.3, xmax + 0.3), ylim=(ymin - 0.3, ymax + 0.3), aspect="equal", xlabel="x [m]",
                ylabel="y [m]")
    clearance = min(p["clearance"] for p in pieces)
    path_ax.set_title(f"executed path (colour: time) among 8 robots, every second marked;\n"
                      f"{'arrived' if arrived else 'not arrived'}, least certified clearance {clearance:.1g} m",
                      fontsize=10)
    warm = [1e3 * p["warm_time"] for p in plans[1:]]
    cold = [1e3 * p["cold_time"] for p in plans[1:]]
    t = scene.PERIOD * np.arange(1, len(plans))
    time_ax.plot(t, cold, ".", ms=3, color="0.6", label=f"cold solve, median {np.median(cold):.2f} ms")
    time_ax.plot(t, warm, ".", ms=3, color="C0", label=f"Planner.plan, median {np.median(warm):.2f} ms")
    time_ax.set(yscale="log", xlabel="t [s]", ylabel="latency [ms]", title="each replan, from Python")
    time_ax.legend(fontsize=9)
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0 if arrived else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "replan.png")))
