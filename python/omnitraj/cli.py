"""The omnitraj command: solve a scenario file, or reproduce the paper's Table II and Figures 1-6.

    omnitraj solve FILE [--degree N] [--global] [--json OUT] [--plot OUT.png]
    omnitraj paper [--out DIR]

Exit codes: 0 solved, 1 not solved (the status and hints say why), 2 bad input (the message on
stderr names the file and the field). Results go to stdout, progress to stderr.
"""

import argparse
import json
import math
import os
import sys

from ._core import Trajectory, certify, paper_scenario, solve, trajectory_cost
from .result_json import FEASIBILITY_TOLERANCE, result_to_dict
from .scenario import load_scenario, problem_to_dict

EXIT_SOLVED, EXIT_NOT_SOLVED, EXIT_BAD_INPUT = 0, 1, 2

# Table II of the paper as printed: J_old, J_new, t_run_old [s], t_run_new [s].
TABLE_2 = {1: (7.24, 7.48, 42.66, 0.12), 2: (7.27, 7.69, 59.52, 0.10)}
# Units of ConstraintMargin.margin by ConstraintKind name.
MARGIN_UNITS = {"obstacle": "m^2", "velocity": "m^2/s^2", "acceleration": "m^2/s^4"}


class UsageError(Exception):
    """The command cannot do what was asked (a missing feature or package); exit code 2."""


def main(argv=None):
    """Runs the omnitraj command with argv (sys.argv[1:] if None) and returns its exit code."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # argparse: --help (0) or a usage error (2), already printed
        return int(stop.code or 0)
    if not hasattr(args, "run"):
        parser.print_usage(sys.stderr)
        return EXIT_BAD_INPUT
    try:
        return args.run(args)
    except (ValueError, OSError, UsageError) as error:
        print(f"omnitraj: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT


def _parser():
    parser = argparse.ArgumentParser(prog="omnitraj", description=__doc__.split("\n")[0])
    commands = parser.add_subparsers(metavar="COMMAND")

    solve_cmd = commands.add_parser("solve", help="solve a scenario file (omnitraj.scenario) and certify it")
    solve_cmd.add_argument("file", metavar="FILE", help="scenario JSON file")
    solve_cmd.add_argument(
        "--degree", type=int, metavar="N", help="polynomial degree n, overriding the file's"
    )
    solve_cmd.add_argument(
        "--global",
        dest="search_global",
        action="store_true",
        help='global search over the ways of passing the obstacles (search="global")',
    )
    solve_cmd.add_argument(
        "--json", metavar="OUT", help="write the solution (coefficients, status, cost, certificate)"
    )
    solve_cmd.add_argument(
        "--plot", metavar="OUT.png", help="draw the path, speed and acceleration (matplotlib)"
    )
    solve_cmd.set_defaults(run=run_solve)

    paper_cmd = commands.add_parser(
        "paper", help="reproduce the paper's Table II and Figures 1-6 beside ours"
    )
    paper_cmd.add_argument(
        "--out", metavar="DIR", default="paper_figures", help="folder for the six PNG files"
    )
    paper_cmd.set_defaults(run=run_paper)
    return parser


# --- omnitraj solve ----------------------------------------------------------------------------------


def run_solve(args):
    """`omnitraj solve`: loads, solves, prints the summary, writes --json and --plot; the exit code."""
    plot = _plot_module() if args.plot else None  # fail before solving if matplotlib is missing
    problem, options, extras = load_scenario(args.file)
    if args.degree is not None:
        problem.degree = args.degree
        try:
            problem.validate()
        except ValueError as error:
            raise ValueError(f"--degree: {str(error).removeprefix('degree: ')}") from None
    search = "global" if args.search_global else "local"
    print(f"solving {args.file} (degree {problem.degree}, {search} search)", file=sys.stderr)
    try:
        result = solve(problem, options=options, search=search)
    except ValueError as error:
        raise ValueError(f"{args.file}: {error}") from None

    print(format_summary(extras.get("name", os.path.basename(args.file)), problem, result))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as file:
            file.write(json.dumps(solution_to_dict(problem, result), indent=2, allow_nan=False) + "\n")
        print(f"wrote {args.json}", file=sys.stderr)
    if plot:
        published = _published_trajectory(problem, extras)
        title = f"{extras.get('name', os.path.basename(args.file))}: {result.status}, J = {result.cost:.5g}"
        _save(plot.plot_summary(problem, result.trajectory, published, title=title), args.plot)
    return EXIT_SOLVED if result.success else EXIT_NOT_SOLVED


def format_summary(name, problem, result):
    """The text `omnitraj solve` prints: status, cost J (eq. 2), iterations, solve time, the
    certificate table (exact worst margin of each constraint over [0, tf], eqs. 6, 7, 11) and hints."""
    certificate = result.certificate
    lines = [
        f"{name}: degree {problem.degree}, tf = {problem.tf:g} s, obstacles: {len(problem.obstacles)}",
        f"  status          {result.status}  ({result.message})",
        f"  cost J (eq. 2)  {result.cost:.6f}",
        f"  iterations      {result.iterations}",
        f"  solve time      {1e3 * result.solve_time:.2f} ms",
        f"  boundary error  {certificate.boundary_error:.1e}",
        "  certificate: exact worst margin of each constraint over [0, tf]",
        f"    {'constraint':<14}{'margin':>12}  {'unit':<9}{'relative':>11}{'time [s]':>10}",
    ]
    for c in certificate.constraints:
        ok = "ok" if c.relative_margin >= -FEASIBILITY_TOLERANCE else "VIOLATED"
        lines.append(
            f"    {c.name:<14}{c.margin:>12.4e}  {MARGIN_UNITS[c.kind.name]:<9}{c.relative_margin:>11.3e}"
            f"{c.time:>10.4f}  {ok}"
        )
    optima = result.optima
    if optima:
        costs = ", ".join(f"{o.cost:.5g}" for o in optima)
        lines.append(f"  local optima found: {len(optima)} (J = {costs})")
    if result.hints:
        lines.append("  hints:")
        lines.extend(f"    - {h.code}: {h.message}" for h in result.hints)
    return "\n".join(lines)


def solution_to_dict(problem, result):
    """The solution as plain data for --json: the result (Result.to_dict) and the problem solved."""
    return {**result_to_dict(result), "problem": problem_to_dict(problem)}


def _published_trajectory(problem, extras):
    if "published" not in extras:
        return None
    x, y = extras["published"]
    return Trajectory(x, y, problem.tf)


# --- omnitraj paper ----------------------------------------------------------------------------------


def run_paper(args):
    """`omnitraj paper`: solves both scenarios, prints Table II beside ours and writes Figures 1-6."""
    plot = _plot_module()
    os.makedirs(args.out, exist_ok=True)
    rows, written = {}, []
    for number in (1, 2):
        print(f"scenario {number}: solving", file=sys.stderr)
        rows[number] = _paper_row(number)
        print(f"scenario {number}: drawing Figures {3 * number - 2}-{3 * number}", file=sys.stderr)
        written += _paper_figures(plot, number, rows[number], args.out)
    print(format_table_2(rows))
    print("\nfigures: " + ", ".join(written))
    return (
        EXIT_SOLVED
        if all(row["ours"].success and row["same_class"].success for row in rows.values())
        else EXIT_NOT_SOLVED
    )


def _paper_row(number):
    scenario = paper_scenario(number)
    problem = scenario.problem
    published = Trajectory(scenario.published_x, scenario.published_y, problem.tf)
    return {
        "problem": problem,
        "ours": solve(problem),
        "same_class": solve(problem, initial_guess=(scenario.published_x, scenario.published_y)),
        "published": published,
        "published_cost": trajectory_cost(problem, published),
        "published_worst": _worst(problem, published),
    }


def _worst(problem, trajectory):
    """The constraint with the least margin, as a distance where it is an obstacle (eq. 11)."""
    worst = certify(problem, trajectory).worst()
    if worst.index < 0:
        return f"{worst.name}, relative margin {worst.relative_margin:+.3g}"
    distance = math.sqrt(max(worst.margin + worst.scale, 0.0))
    return f"comes within {distance:.4f} m of the centre of {worst.name}, r = {math.sqrt(worst.scale):g} m"


def format_table_2(rows):
    """The paper's Table II (as printed) beside ours: J by eq. 8 and run times [s], per scenario."""
    numbers = sorted(rows)
    width = 14

    def line(label, values):
        return f"  {label:<40}" + "".join(f"{v:>{width}}" for v in values)

    table = [
        "Table II of the paper beside omnitraj (degree 4, r = 0.1, vmax = 1, amax = 1.5: NOTES.md)",
        line("", [f"scenario {n}" for n in numbers]),
        line("J (eq. 8), ours", [f"{rows[n]['ours'].cost:.4f}" for n in numbers]),
        line(
            "J (eq. 8), ours from published guess (*)", [f"{rows[n]['same_class'].cost:.4f}" for n in numbers]
        ),
        line("J (eq. 8), published coefficients", [f"{rows[n]['published_cost']:.4f}" for n in numbers]),
        line("J_new as printed in Table II (**)", [f"{TABLE_2[n][1]:.2f}" for n in numbers]),
        line("J_old as printed in Table II", [f"{TABLE_2[n][0]:.2f}" for n in numbers]),
        line("run time [s], ours", [f"{rows[n]['ours'].solve_time:.4f}" for n in numbers]),
        line(
            "run time [s], ours from published guess",
            [f"{rows[n]['same_class'].solve_time:.4f}" for n in numbers],
        ),
        line("t_run_new as printed in Table II [s]", [f"{TABLE_2[n][3]:.2f}" for n in numbers]),
        line("t_run_old as printed in Table II [s]", [f"{TABLE_2[n][2]:.2f}" for n in numbers]),
        line("status, ours", [str(rows[n]["ours"].status) for n in numbers]),
        line("status, ours from published guess", [str(rows[n]["same_class"].status) for n in numbers]),
        "  worst constraint of the published coefficients, taken as printed:",
        *(f"    scenario {n}: {rows[n]['published_worst']}" for n in numbers),
        "  (*) started from the published coefficients, so it passes the obstacles on the same sides;",
        "      'ours' takes the default starting points and finds a cheaper way past them.",
        "  (**) Table II's J does not follow from eq. 8 with the printed coefficients (NOTES.md):",
        "      compare the eq. 8 rows.",
    ]
    return "\n".join(table)


def _paper_figures(plot, number, row, out):
    problem, ours, published = row["problem"], row["ours"].trajectory, row["published"]
    first = 3 * number - 2
    label = f"omnitraj (J = {row['ours'].cost:.4f})"
    published_label = f"published (J = {row['published_cost']:.4f})"
    figures = []

    fig = plot.plot_states(ours, published, label="omnitraj")
    fig.suptitle(f"Fig. {first}: position, velocity and acceleration, scenario {number}")
    figures.append((fig, f"fig{first}_scenario{number}_states.png"))

    ax = plot.plot_path(problem, ours, published, label=label, published_label=published_label)
    ax.set_title(f"Fig. {first + 1}: optimal trajectory, scenario {number}")
    figures.append((ax.figure, f"fig{first + 1}_scenario{number}_path.png"))

    fig = plot.plot_limits(problem, ours, published, label="omnitraj")
    fig.suptitle(f"Fig. {first + 2}: speed and acceleration against the limits, scenario {number}")
    figures.append((fig, f"fig{first + 2}_scenario{number}_limits.png"))

    paths = []
    for fig, name in figures:
        paths.append(os.path.join(out, name))
        _save(fig, paths[-1])
    return paths


# --- plotting ----------------------------------------------------------------------------------------


def _plot_module():
    """omnitraj.plot with matplotlib on the Agg backend (files only, no display)."""
    try:
        import matplotlib
    except ImportError:
        raise UsageError("plots need matplotlib: pip install 'omnitraj[plot]'") from None
    matplotlib.use("Agg")
    from . import plot

    return plot


def _save(figure, path):
    import matplotlib.pyplot as plt

    try:
        figure.savefig(path, dpi=150)
    finally:
        plt.close(figure)
    print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
