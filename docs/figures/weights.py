"""Draws docs/figures/weights.png: one room planned with the paper's weights Q = I4, R = I2 beside
velocity-only weights Q = diag(0, 0, 1, 1), R = I2 (path and speed over time).

    python docs/figures/weights.py [OUT.png]
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "python"))
import omnitraj
from generators import room
from omnitraj import plot

WEIGHTS = {
    "Q = I4, R = I2 (the paper's)": (np.eye(4), np.eye(2)),
    "Q = diag(0, 0, 1, 1), R = I2 (velocity only)": (np.diag([0.0, 0.0, 1.0, 1.0]), np.eye(2)),
}


def main(out):
    figure, axes = plt.subplots(1, 3, figsize=(15, 4.6), layout="constrained", width_ratios=(1.2, 1.2, 1))
    for (label, (Q, R)), ax, color in zip(WEIGHTS.items(), axes[:2], ("C0", "C1")):
        problem = room()
        problem.Q, problem.R, problem.degree = Q, R, 8
        result = omnitraj.solve(problem)
        plot.plot_path(problem, result.trajectory, ax=ax, label=f"J = {result.cost:.3g}, {result.status}")
        ax.set_title(label, fontsize=10)
        t = np.linspace(0, problem.tf, 400)
        axes[2].plot(t, np.linalg.norm(result.trajectory.velocity(t), axis=1), color=color, label=label)
    axes[2].axhline(room().vmax, color="k", linestyle=":", label="vmax")
    axes[2].set_xlabel("t [s]")
    axes[2].set_ylabel("speed |v| [m/s]")
    axes[2].grid(alpha=0.3)
    axes[2].legend(fontsize=8)
    figure.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "weights.png"))
