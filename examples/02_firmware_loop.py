"""Firmware style: plan once at set-up, then follow the plan in a 1 kHz control loop.

The Python twin of 02_firmware_loop.cpp: one solve, then position, velocity and acceleration at
every tick (t = i / 1000 s, simulated), with the peaks the loop tracked against the exact ones.
"""

import numpy as np
import omnitraj

RATE = 1000.0  # control rate [Hz]

problem = omnitraj.paper_scenario(1).problem
result = omnitraj.solve(problem)
print(f"set-up: paper scenario 1, degree {problem.degree}, tf = {problem.tf:g} s: "
      f"{result.status} in {1e3 * result.solve_time:.2f} ms")
if not result.success:
    raise SystemExit(1)

reference = result.trajectory
ticks = np.minimum(np.arange(int(np.ceil(problem.tf * RATE - 1e-9)) + 1) / RATE, problem.tf)
peak_speed = peak_acceleration = 0.0
nearest = np.inf
for t in ticks:  # one tick at a time, as a controller would
    p, v, a = reference.position(t), reference.velocity(t), reference.acceleration(t)
    peak_speed = max(peak_speed, np.hypot(*v))
    peak_acceleration = max(peak_acceleration, np.hypot(*a))
    nearest = min(nearest, min(np.hypot(*(p - (o.x, o.y))) - o.radius for o in problem.obstacles))

print(f"loop: {ticks.size} ticks at {RATE:g} Hz")
for t in np.linspace(0.0, problem.tf, 5):
    p, v, a = reference.position(t), reference.velocity(t), reference.acceleration(t)
    print(f"  t = {t:5.3f} s  p = ({p[0]:8.5f}, {p[1]:8.5f})  v = ({v[0]:8.5f}, {v[1]:8.5f})  "
          f"a = ({a[0]:8.5f}, {a[1]:8.5f})")
print(f"  max |v| {peak_speed:.5f} m/s (exact {omnitraj.peak_norm(reference, 1):.5f}, limit {problem.vmax:g})")
print(f"  max |a| {peak_acceleration:.5f} m/s^2 (exact {omnitraj.peak_norm(reference, 2):.5f}, "
      f"limit {problem.amax:g})")
print(f"  nearest obstacle d - r = {nearest:.3e} m")
