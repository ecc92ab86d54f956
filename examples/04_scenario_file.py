"""Loads scenario files (format: omnitraj.scenario), solves each and prints its certificate.

The command line does the same, with a plot if matplotlib is installed:
    omnitraj solve examples/moving_start.json --json solution.json --plot solution.png
"""

import pathlib

import omnitraj

HERE = pathlib.Path(__file__).resolve().parent


def report(path):
    problem, options, extras = omnitraj.load_scenario(path)
    result = omnitraj.solve(problem, options=options)
    print(
        f"{extras.get('name', path.name)}: {result.status}, J = {result.cost:.5f} (eq. 2), "
        f"{result.iterations} iterations"
    )
    for c in result.certificate.constraints:  # exact worst margin over [0, tf], and when
        print(f"  {c.name:<14} relative margin {c.relative_margin:10.3e} at t = {c.time:.3f} s")
    if "published" in extras:
        published = omnitraj.Trajectory(*extras["published"], problem.tf)
        print(f"  published: J = {omnitraj.trajectory_cost(problem, published):.5f} (eq. 2)")
    # A problem written out and read back is the same problem.
    assert omnitraj.Problem.from_json(problem.to_json()).to_json() == problem.to_json()
    return result.success


if __name__ == "__main__":
    ok = [report(HERE / name) for name in ("paper_scenario_2.json", "moving_start.json")]
    raise SystemExit(0 if all(ok) else 1)
