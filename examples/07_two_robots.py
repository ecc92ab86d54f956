"""Two robots: A plans first; B plans around A's plan, which it takes as an obstacle that follows
A's trajectory (past A's arrival, A stands at its goal). B's certificate proves the two never come
closer than the sum of their radii, for all t; sampling both trajectories confirms it.
"""

import numpy as np
import omnitraj

ra, rb = 0.25, 0.2
weights = np.diag([0.0, 0.0, 1.0, 1.0])  # velocity only: both cross the middle, (2, 2), at t = 2 s
a = omnitraj.solve(omnitraj.Problem(start=(0, 2), goal=(4, 2), tf=4.0, vmax=2.0, amax=2.0, degree=6, Q=weights))
b_problem = omnitraj.Problem(
    start=(2, 0), goal=(2, 4), tf=4.0, vmax=2.0, amax=2.0, degree=8, Q=weights,
    obstacles=[omnitraj.Obstacle.following(a.trajectory, ra + rb)],  # B's own radius folded into A's
)
alone = omnitraj.solve(omnitraj.Problem(start=(2, 0), goal=(2, 4), tf=4.0, degree=8, Q=weights))
print(f"B without A would pass {np.hypot(*(a.trajectory.position(2.0) - alone.trajectory.position(2.0))):.3f} m from A at t = 2 s")
b = omnitraj.solve(b_problem, search="global")
margin = b.certificate[0]
closest = np.sqrt(margin.margin + margin.scale)
print(f"A: {a.status}, {1e3 * a.solve_time:.1f} ms; B: {b.status}, {1e3 * b.solve_time:.1f} ms")
print(f"certified: the centres never come closer than {closest:.4f} m (at t = {margin.time:.3f} s); "
      f"the radii sum to {ra + rb} m")
t = np.linspace(0, b_problem.tf, 50001)
sampled = np.hypot(*(a.trajectory.position(t) - b.trajectory.position(t)).T).min()
print(f"sampled every 0.1 ms: {sampled:.4f} m")
raise SystemExit(0 if a.success and b.success and sampled >= ra + rb - 1e-9 else 1)
