"""The omnitraj command: solve a scenario file and certify the result.

    omnitraj solve FILE [--degree N] [--segments K|auto] [--global] [--json OUT] [--plot OUT.png]
                        [--animate OUT.gif]

Exit codes: 0 solved; 1 infeasible, proven (a hint carries the proof); 3 not solved otherwise
(no_solution_found, max_iterations, time_limit, uncertified, numerical_error: the hints say what to
try); 2 bad input (the message on stderr names the file and the field). Results go to stdout,
progress to stderr.
"""

import argparse
import json
import os
import sys

from ._core import Trajectory, feasibility_tolerance, solve
from .result_json import result_to_dict
from .scenario import load_scenario, problem_to_dict

EXIT_SOLVED, EXIT_INFEASIBLE, EXIT_BAD_INPUT, EXIT_NOT_SOLVED = 0, 1, 2, 3
# Units of ConstraintMargin.margin by ConstraintKind name.
MARGIN_UNITS = {
    "obstacle": "m^2",
    "wall": "m^2",
    "bound": "m",
    "velocity": "m^2/s^2",
    "acceleration": "m^2/s^4",
    "heading_rate": "rad^2/s^2",
    "heading_acceleration": "rad^2/s^4",
    "wheel_speed": "m^2/s^2",
}
# --animate: frames per second, and the longest playback [s]; a longer plan plays faster, so that
# the GIF stays small.
ANIMATION_FPS = 10
ANIMATION_SECONDS = 10.0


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
        "--segments",
        metavar="K",
        help="the trajectory's pieces, overriding the file's: 1, K >= 2 (a route, degree >= 5) or auto",
    )
    solve_cmd.add_argument(
        "--global",
        dest="search_global",
        action="store_true",
        help='global search over the ways of passing the obstacles (search="global")',
    )
    solve_cmd.add_argument(
        "--engine",
        choices=["auto", "sqp", "ipopt"],
        help="the local NLP engine, overriding the file's options (default: auto, the SQP and Ipopt where it "
        "does not solve)",
    )
    solve_cmd.add_argument(
        "--json", metavar="OUT", help="write the solution (coefficients, status, cost, certificate)"
    )
    solve_cmd.add_argument(
        "--plot", metavar="OUT.png", help="draw the path, speed and acceleration (matplotlib)"
    )
    solve_cmd.add_argument(
        "--animate", metavar="OUT.gif", help="write an animated GIF of the robot in its world (matplotlib)"
    )
    solve_cmd.set_defaults(run=run_solve)

    return parser


# --- omnitraj solve ----------------------------------------------------------------------------------


def run_solve(args):
    """`omnitraj solve`: loads, solves, prints the summary, writes --json, --plot and --animate; the exit
    code."""
    # Fail before solving if matplotlib is missing.
    plot = _plot_module() if args.plot or args.animate else None
    problem, options, extras = load_scenario(args.file)
    overrides = (("--degree", "degree", args.degree), ("--segments", "segments", _segments(args.segments)))
    for flag, name, value in overrides:
        if value is None:
            continue
        try:
            setattr(problem, name, value)
            problem.validate()
        except ValueError as error:
            raise ValueError(f"{flag}: {str(error).removeprefix(name + ': ')}") from None
    search = "global" if args.search_global else "local"
    engine = args.engine or str(options.engine if options is not None else "auto")
    pieces = "" if problem.segments == 1 else f", segments {problem.segments}"
    print(f"solving {args.file} (degree {problem.degree}{pieces}, {search} search, engine {engine})",
          file=sys.stderr)
    try:
        result = solve(problem, options=options, search=search, engine=engine)
    except ValueError as error:
        raise ValueError(f"{args.file}: {error}") from None

    print(format_summary(extras.get("name", os.path.basename(args.file)), problem, result))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as file:
            file.write(json.dumps(solution_to_dict(problem, result), indent=2, allow_nan=False) + "\n")
        print(f"wrote {args.json}", file=sys.stderr)
    if args.plot:
        published = _published_trajectory(problem, extras)
        title = f"{extras.get('name', os.path.basename(args.file))}: {result.status}, J = {result.cost:.5g}"
        _save(plot.plot_summary(problem, result.trajectory, published, title=title), args.plot)
    if args.animate:
        seconds = min(problem.tf, ANIMATION_SECONDS)
        plot.animate(problem, result.trajectory, args.animate, fps=ANIMATION_FPS, seconds=seconds)
        print(f"wrote {args.animate}", file=sys.stderr)
    if result.success:
        return EXIT_SOLVED
    return EXIT_INFEASIBLE if result.status == "infeasible" else EXIT_NOT_SOLVED


def format_summary(name, problem, result):
    """The text `omnitraj solve` prints: status, cost J (eq. 2), iterations, solve time, the
    certificate table (exact worst margin of each constraint over [0, tf], eqs. 6, 7, 11) and hints."""
    certificate = result.certificate
    lines = [
        f"{name}: degree {problem.degree}, tf = {problem.tf:g} s, obstacles: {len(problem.obstacles)}"
        + (f", walls: {len(problem.walls)}" if problem.walls else "")
        + (f", pieces: {result.trajectory.piece_count}" if result.trajectory.piece_count > 1 else ""),
        f"  status          {result.status}  ({result.message})",
        f"  cost J (eq. 2)  {result.cost:.6f}",
        f"  iterations      {result.iterations} (engine {result.engine}, from the {result.start} start)",
        f"  solve time      {1e3 * result.solve_time:.2f} ms",
        f"  boundary error  {certificate.boundary_error:.1e}",
        "  certificate: exact worst margin of each constraint over [0, tf]",
        f"    {'constraint':<20}{'margin':>12}  {'unit':<10}{'relative':>11}{'time [s]':>10}",
    ]
    for c in certificate.constraints:
        ok = "ok" if c.relative_margin >= -feasibility_tolerance else "VIOLATED"
        lines.append(
            f"    {c.name:<20}{c.margin:>12.4e}  {MARGIN_UNITS[c.kind.name]:<10}{c.relative_margin:>11.3e}"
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


def _segments(value):
    """--segments: None (the file's), "auto" or an int."""
    if value is None or value == "auto":
        return value
    try:
        return int(value)
    except ValueError:
        raise ValueError(f"--segments: must be 'auto' or an int >= 1, got {value!r}") from None


def _published_trajectory(problem, extras):
    if "published" not in extras:
        return None
    x, y = extras["published"]
    return Trajectory(x, y, problem.tf)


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
