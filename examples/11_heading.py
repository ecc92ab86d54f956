"""Crosses the paper's field (scenario 1) and arrives facing a given direction: the heading theta(t)
is planned with x(t) and y(t), its turn rate and acceleration limited, and every wheel of the base
(on a circle of radius rho) kept within its rim speed: |v(t)| + rho |omega(t)| <= s for every t,
exactly, from (s - rho omega)^2 - |v|^2 >= 0 and (s + rho omega)^2 - |v|^2 >= 0.

With --figure PATH: the speed profile under the wheels' limit beside the one under |v| <= vmax alone
(needs matplotlib)."""

import argparse
import math

import numpy as np
import omnitraj

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--figure", help="write the speed profiles to this PNG")
args = parser.parse_args()

plain = omnitraj.paper_scenario(1).problem  # (0, 0) to (1, 1) in 3 s, vmax 1 m/s, amax 1.5 m/s^2
plain.degree = 8  # at the paper's degree 4 one coefficient per axis is free: too few to slow down where it turns
turning = omnitraj.Problem.from_json(plain.to_json())
turning.heading = omnitraj.Heading(start=0.0, goal=math.pi / 2 + 1.0, omega_max=2.0, alpha_max=3.0,
                                   wheel_speed_max=1.0, base_radius=0.25)
results = {"|v| <= vmax": omnitraj.solve(plain), "wheels too": omnitraj.solve(turning)}
for name, result in results.items():
    print(f"{name}: {result.status}, J = {result.cost:.5f}, {1e3 * result.solve_time:.2f} ms, "
          f"peak |v| {omnitraj.peak_norm(result.trajectory, 1):.4f} m/s")
trajectory = results["wheels too"].trajectory
h = turning.heading
print(f"heading {trajectory.heading(0.0):.4f} -> {trajectory.heading(turning.tf):.4f} rad "
      f"(asked {h.goal:.4f}), peak |omega| {np.abs(trajectory.heading_rate(np.linspace(0, 3, 3001))).max():.4f} rad/s")
for c in results["wheels too"].certificate:
    if c.kind in (omnitraj.ConstraintKind.heading_rate, omnitraj.ConstraintKind.heading_acceleration,
                  omnitraj.ConstraintKind.wheel_speed):
        print(f"  {c.name}: least relative margin {c.relative_margin:+.2e} at t = {c.time:.3f} s")

# The rim speed by sampling every millisecond, beside the exact certificate.
t = np.linspace(0.0, turning.tf, 3001)
rim = np.hypot(*trajectory.velocity(t).T) + h.base_radius * np.abs(trajectory.heading_rate(t))
print(f"sampled peak rim speed {rim.max():.6f} m/s (limit {h.wheel_speed_max} m/s)")
ok = results["wheels too"].success and rim.max() <= h.wheel_speed_max * (1 + 1e-9)

if args.figure:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    for name, result in results.items():
        ax.plot(t, np.hypot(*result.trajectory.velocity(t).T), label=f"|v|, {name}")
    ax.plot(t, rim, "--", label="|v| + rho |omega|, wheels too")
    ax.axhline(h.wheel_speed_max, color="k", lw=0.8, label="wheel_speed_max")
    ax.set(xlabel="t [s]", ylabel="[m/s]", title="Scenario 1 (degree 8), arriving turned by 2.57 rad")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
raise SystemExit(0 if ok else 1)
