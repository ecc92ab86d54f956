"""Crosses a field among obstacles that move: at constant velocity, and one whose predicted
position grows more uncertain (its radius grows), each kept for every t, exactly.

The clearance to a circle moving at constant velocity, (x(t) - xc - vx t)^2 + (y(t) - yc - vy t)^2
- (r + g t)^2, is a polynomial in t like a static one's: its minimum over [0, tf] is exact.
"""

import numpy as np
import omnitraj

problem = omnitraj.Problem(
    start=(0.0, 0.0), goal=(6.0, 0.0), tf=6.0, degree=8, vmax=2.0, amax=2.0, robot_radius=0.1,
    Q=np.diag([0.0, 0.0, 1.0, 1.0]),
    obstacles=[
        (3.0, -3.0, 0.3, 0.0, 1.0),                      # crossing the route from below at 1 m/s
        (2.0, 2.0, 0.25, 0.2, -0.6),                     # from above, slanting
        {"x": 5.5, "y": 1.0, "radius": 0.2, "vx": -0.3, "growth": 0.05},  # uncertain: grows 5 cm/s
    ],
)
result = omnitraj.solve(problem)
print(f"{result.status}, J = {result.cost:.4f}, {result.iterations} iterations, {1e3 * result.solve_time:.1f} ms")
for c, o in zip(result.certificate, problem.obstacles):
    gap = np.sqrt(c.margin + c.scale) - np.sqrt(c.scale)  # d - r at the time of the least margin
    print(f"  {c.name}: least relative margin {c.relative_margin:.2e} at t = {c.time:.3f} s, "
          f"centre then ({o.x + o.vx * c.time:.3f}, {o.y + o.vy * c.time:.3f})")

# The same check by sampling the motion of both, every millisecond.
t = np.linspace(0.0, problem.tf, 6001)
robot = result.trajectory.position(t)
worst = min(
    (np.hypot(robot[:, 0] - o.x - o.vx * t, robot[:, 1] - o.y - o.vy * t) - (o.radius + o.growth * t + problem.robot_radius)).min()
    for o in problem.obstacles
)
print(f"sampled every ms: the least clearance to a moving obstacle is {worst:.3e} m")
raise SystemExit(0 if result.success and worst >= -1e-9 else 1)
