"""Draws docs/figures/world.png: two robots in a changing world. A plans first; B plans around A's
plan (an obstacle that follows A's trajectory), an obstacle moving at constant velocity and a wall.

    python docs/figures/world.py [OUT.png]
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import omnitraj
from omnitraj import plot

RA, RB = 0.25, 0.2  # the robots' radii [m]


def min_clearance(certificate):
    """(gap [m], constraint) of the obstacle or wall that B comes closest to: the distance d - r,
    from the certificate's exact worst margin d^2 - r^2 [m^2] and its scale r^2."""
    shapes = [c for c in certificate.constraints if c.kind.name in ("obstacle", "wall")]
    gaps = [np.sqrt(c.margin + c.scale) - np.sqrt(c.scale) for c in shapes]
    k = int(np.argmin(gaps))
    return gaps[k], shapes[k]


def main(out):
    a = omnitraj.solve(omnitraj.Problem(start=(0, 2), goal=(4, 2), tf=4.0, vmax=2.0, amax=2.0, degree=6))
    # B's own radius is folded into every shape it avoids, so B itself is a point (robot_radius 0).
    b_problem = omnitraj.Problem(
        start=(2, 0),
        goal=(2, 4),
        tf=4.0,
        vmax=2.0,
        amax=2.0,
        degree=8,
        obstacles=[
            omnitraj.Obstacle.following(a.trajectory, RA + RB),
            omnitraj.Obstacle(4.0, 3.2, 0.3 + RB, vx=-0.8),
        ],
        walls=[omnitraj.Wall(1.5, 1.1, 2.4, 1.1, 0.05 + RB)],
        bounds=(-0.6, -0.6, 4.6, 4.6),
    )
    b = omnitraj.solve(b_problem, search="global")
    gap, closest = min_clearance(b.certificate)

    figure, ax = plt.subplots(figsize=(7, 7), layout="constrained")
    plot.plot_path(b_problem, b.trajectory, ax=ax, label=f"B, J = {b.cost:.3g}")
    ax.set_title(
        f"robot B around robot A's plan (obstacle 0, radius rA + rB = {RA + RB:g} m),\n"
        f"an obstacle moving at 0.8 m/s (1) and a wall (w0): B {b.status},\n"
        f"certified minimum clearance {gap:.2g} m ({closest.name}, t = {closest.time:.2f} s)",
        fontsize=10,
    )
    figure.savefig(out, dpi=120)
    print(f"wrote {out}")
    return 0 if a.success and b.success else 1


if __name__ == "__main__":
    sys.exit(
        main(
            sys.argv[1]
            if len(sys.argv) > 1
            else os.path.join(os.path.dirname(os.path.abspath(__file__)), "world.png")
        )
    )
