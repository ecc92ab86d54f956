"""Solves the paper's two scenarios and prints our solution beside the published one."""

import numpy as np

import omnitraj


def clearance(problem, trajectory):
    """Smallest distance to an obstacle's boundary, d - r [m], and which obstacle, exact."""
    cert = omnitraj.certify(problem, trajectory)
    rows = [(np.sqrt(c.margin + c.scale) - np.sqrt(c.scale), c.name) for c in cert.constraints if c.index >= 0]
    return min(rows)


def report(number):
    scenario = omnitraj.paper_scenario(number)
    problem = scenario.problem
    result = omnitraj.solve(problem)
    ours = result.trajectory
    published = omnitraj.Trajectory(scenario.published_x, scenario.published_y, problem.tf)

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
    return result.success


if __name__ == "__main__":
    ok = [report(number) for number in (1, 2)]
    raise SystemExit(0 if all(ok) else 1)
