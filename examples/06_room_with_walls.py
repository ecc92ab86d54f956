"""Leaves a room through its door: the room a polygon of walls, furniture as circles, the field's
bounds around it; the robot's radius grows every shape.

The squared distance to a wall's segment is a piecewise polynomial in t (its line between the
ends, its end circles beyond), so its minimum over [0, tf] is exact too.
"""

import numpy as np
import omnitraj

walls = [  # a 5 m x 4 m room, its door 1 m wide in the right-hand wall at y in [1.5, 2.5]
    (0, 0, 5, 0, 0.05), (5, 0, 5, 1.5, 0.05), (5, 2.5, 5, 4, 0.05), (5, 4, 0, 4, 0.05), (0, 4, 0, 0, 0.05),
    (2.5, 0, 2.5, 2.2, 0.05),  # a partition from the bottom wall
]
furniture = [(1.2, 2.8, 0.35), (3.6, 1.0, 0.4), (3.8, 3.1, 0.3)]
problem = omnitraj.Problem(
    start=(1.0, 1.0), goal=(7.0, 2.0), tf=9.0, degree=12, vmax=1.2, amax=1.0, robot_radius=0.2,
    walls=walls, obstacles=furniture, bounds=(-0.5, -0.5, 8.0, 4.5), Q=np.diag([0.0, 0.0, 1.0, 1.0]),
)
result = omnitraj.solve(problem)
print(f"{result.status}, J = {result.cost:.4f}, {result.iterations} iterations, {1e3 * result.solve_time:.1f} ms")
for c in result.certificate:
    print(f"  {c.name:<12} relative margin {c.relative_margin:10.3e} at t = {c.time:.3f} s")
x_door = np.linspace(0, problem.tf, 9001)
crossing = x_door[np.argmin(np.abs(result.trajectory.position(x_door)[:, 0] - 5.0))]
y = result.trajectory.position(crossing)[1]
print(f"through the door at t = {crossing:.2f} s, y = {y:.3f} m (the door spans 1.5-2.5 m)")
raise SystemExit(0 if result.success and 1.5 < y < 2.5 else 1)
