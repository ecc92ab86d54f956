"""Solves the paper's two scenarios and prints our solution beside the published one.

    python examples/01_paper_scenario.py [--figures DIR]

With --figures, also prints the paper's Table II beside ours and draws its Figures 1-6 (our
trajectory solid, the published one dashed) into DIR; that needs matplotlib. The radii and limits
the paper leaves out, and what its printed numbers imply, are in docs/paper-notes.md.
"""

import argparse
import math
import os

import numpy as np
import omnitraj

# Table II of the paper as printed: J_old, J_new, t_run_old [s], t_run_new [s].
TABLE_2 = {1: (7.24, 7.48, 42.66, 0.12), 2: (7.27, 7.69, 59.52, 0.10)}


def clearance(problem, trajectory):
    """Smallest distance to an obstacle's boundary, d - r [m], and which obstacle, exact."""
    cert = omnitraj.certify(problem, trajectory)
    rows = [(np.sqrt(c.margin + c.scale) - np.sqrt(c.scale), c.name) for c in cert.constraints if c.index >= 0]
    return min(rows)


def solve_scenario(number):
    """Ours from the default starting points and from the published coefficients, and the published one."""
    scenario = omnitraj.paper_scenario(number)
    problem = scenario.problem
    published = omnitraj.Trajectory(scenario.published_x, scenario.published_y, problem.tf)
    return {
        "problem": problem,
        "ours": omnitraj.solve(problem),
        "same_class": omnitraj.solve(problem, initial_guess=published),
        "published": published,
    }


def report(number, row):
    problem, result, published = row["problem"], row["ours"], row["published"]
    ours = result.trajectory
    print(f"Scenario {number}: {result.status}, {result.iterations} iterations, {1e3 * result.solve_time:.2f} ms")
    print(f"  {'':24}{'ours':>12}{'published':>12}")
    for m in range(2, 5):
        print(f"  a_{m}{'':21}{ours.x_coeffs[m]:12.5f}{published.x_coeffs[m]:12.4f}")
        print(f"  b_{m}{'':21}{ours.y_coeffs[m]:12.5f}{published.y_coeffs[m]:12.4f}")
    cost_published = omnitraj.trajectory_cost(problem, published)
    print(f"  {'J (eq. 8)':24}{result.cost:12.5f}{cost_published:12.5f}")
    (ours_gap, ours_at), (pub_gap, pub_at) = clearance(problem, ours), clearance(problem, published)
    print(f"  {'min clearance d - r [m]':24}{ours_gap:12.2e}{pub_gap:12.2e}   ({ours_at} / {pub_at})")
    print(f"  {'peak |v| [m/s]':24}{omnitraj.peak_norm(ours, 1):12.4f}{omnitraj.peak_norm(published, 1):12.4f}")
    print(f"  {'peak |a| [m/s^2]':24}{omnitraj.peak_norm(ours, 2):12.4f}{omnitraj.peak_norm(published, 2):12.4f}")
    print(f"  certified feasible: ours {result.certificate.feasible()}, "
          f"published {omnitraj.certify(problem, published).feasible()}")
    return result.success and row["same_class"].success


def worst(problem, trajectory):
    """The constraint with the least margin, as a distance where it is an obstacle (eq. 11)."""
    c = omnitraj.certify(problem, trajectory).worst()
    if c.index < 0:
        return f"{c.name}, relative margin {c.relative_margin:+.3g}"
    return f"comes within {math.sqrt(max(c.margin + c.scale, 0.0)):.4f} m of the centre of {c.name}, r = {math.sqrt(c.scale):g} m"


def table_2(rows):
    """The paper's Table II (as printed) beside ours: J by eq. 8 and run times [s], per scenario."""
    numbers = sorted(rows)

    def line(label, values):
        return f"  {label:<40}" + "".join(f"{v:>14}" for v in values)

    published_cost = {n: omnitraj.trajectory_cost(rows[n]["problem"], rows[n]["published"]) for n in numbers}
    return "\n".join([
        "Table II of the paper beside omnitraj (degree 4, r = 0.1, vmax = 1, amax = 1.5)",
        line("", [f"scenario {n}" for n in numbers]),
        line("J (eq. 8), ours", [f"{rows[n]['ours'].cost:.4f}" for n in numbers]),
        line("J (eq. 8), ours from published guess (*)", [f"{rows[n]['same_class'].cost:.4f}" for n in numbers]),
        line("J (eq. 8), published coefficients", [f"{published_cost[n]:.4f}" for n in numbers]),
        line("J_new as printed in Table II (**)", [f"{TABLE_2[n][1]:.2f}" for n in numbers]),
        line("J_old as printed in Table II", [f"{TABLE_2[n][0]:.2f}" for n in numbers]),
        line("run time [s], ours", [f"{rows[n]['ours'].solve_time:.4f}" for n in numbers]),
        line("run time [s], ours from published guess", [f"{rows[n]['same_class'].solve_time:.4f}" for n in numbers]),
        line("t_run_new as printed in Table II [s]", [f"{TABLE_2[n][3]:.2f}" for n in numbers]),
        line("t_run_old as printed in Table II [s]", [f"{TABLE_2[n][2]:.2f}" for n in numbers]),
        "  worst constraint of the published coefficients, taken as printed:",
        *(f"    scenario {n}: {worst(rows[n]['problem'], rows[n]['published'])}" for n in numbers),
        "  (*) started from the published coefficients, so it passes the obstacles on the same sides;",
        "      'ours' takes the default starting points and finds a cheaper way past them.",
        "  (**) Table II's J does not follow from eq. 8 with the printed coefficients: compare the eq. 8 rows.",
    ])


def figures(number, row, out):
    """Figures 3n-2 (states), 3n-1 (path) and 3n (limits) of scenario n, ours beside the published."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from omnitraj import plot

    problem, ours, published = row["problem"], row["ours"].trajectory, row["published"]
    cost = omnitraj.trajectory_cost(problem, published)
    first = 3 * number - 2
    fig = plot.plot_states(ours, published, label="omnitraj")
    fig.suptitle(f"Fig. {first}: position, velocity and acceleration, scenario {number}")
    ax = plot.plot_path(problem, ours, published, label=f"omnitraj (J = {row['ours'].cost:.4f})",
                        published_label=f"published (J = {cost:.4f})")
    ax.set_title(f"Fig. {first + 1}: optimal trajectory, scenario {number}")
    limits = plot.plot_limits(problem, ours, published, label="omnitraj")
    limits.suptitle(f"Fig. {first + 2}: speed and acceleration against the limits, scenario {number}")
    written = []
    for figure, name in ((fig, "states"), (ax.figure, "path"), (limits, "limits")):
        written.append(os.path.join(out, f"fig{first + len(written)}_scenario{number}_{name}.png"))
        figure.savefig(written[-1], dpi=150)
        plt.close(figure)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--figures", metavar="DIR", help="also print Table II and draw Figures 1-6 into DIR")
    args = parser.parse_args()
    rows = {number: solve_scenario(number) for number in (1, 2)}
    ok = [report(number, row) for number, row in rows.items()]
    if args.figures:
        os.makedirs(args.figures, exist_ok=True)
        print("\n" + table_2(rows))
        written = [path for number, row in rows.items() for path in figures(number, row, args.figures)]
        print("\nfigures: " + ", ".join(written))
    return 0 if all(ok) else 1


if __name__ == "__main__":
    raise SystemExit(main())
