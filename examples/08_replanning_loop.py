"""A control loop: the robot plans again every 20 ms from the state its plan gives, among three robots
crossing its route, and follows each new plan; omnitraj.Planner warm-starts each replan from the
plan it follows advanced by the time since, and fills in the robot's acceleration so that the
command does not step.

Each executed 20 ms piece is certified exactly against the others' motion over it; where a plan to
the goal fails, the Planner falls back to a certified one (a later arrival, a stop) and the robot
follows that (Planner.following, Result.rung says which).
"""

import time

import numpy as np
import omnitraj

PERIOD, TF = 0.02, 6.0  # a replan every 20 ms; the arrival fixed at 6 s (tf shrinks by PERIOD)
OTHERS = [(2.0, -1.0, 0.1, 0.6), (3.5, 3.5, -0.2, -0.7), (5.0, -0.5, -0.3, 0.5)]  # x, y, vx, vy at t = 0


def problem(state, t):
    """What the robot knows at time t: its state, and the others predicted at constant velocity."""
    others = [omnitraj.Obstacle(x + vx * t, y + vy * t, 0.2, vx, vy) for x, y, vx, vy in OTHERS]
    return omnitraj.Problem(start=state, goal=(6.0, 2.0), tf=TF - t, degree=6, vmax=2.0, amax=2.5,
                            obstacles=others, robot_radius=0.15, Q=np.diag([0.0, 0.0, 1.0, 1.0]))


planner = omnitraj.Planner()
state, t, latencies, clearance, elapsed = np.zeros(4), 0.0, [], np.inf, None
while TF - t > 0.1:
    p = problem(state, t)
    begin = time.perf_counter()
    result = planner.plan(p, elapsed)
    latencies.append(time.perf_counter() - begin)
    plan, age = planner.following.trajectory, planner.age  # the plan to follow
    # The executed piece, certified against the others' motion over it.
    piece = omnitraj.Trajectory(plan.tail(age).x_coeffs, plan.tail(age).y_coeffs, PERIOD)
    check = omnitraj.Problem(start=piece.state(0.0), goal=piece.state(PERIOD), tf=PERIOD, obstacles=p.obstacles,
                             robot_radius=p.robot_radius, vmax=p.vmax, amax=p.amax)
    certificate = omnitraj.certify(check, piece)
    assert certificate.feasible(), certificate.worst()
    clearance = min([clearance] + [np.sqrt(c.margin + c.scale) - np.sqrt(c.scale) for c in certificate
                                   if c.kind == omnitraj.ConstraintKind.obstacle])
    state, t, elapsed = plan.state(age + PERIOD), t + PERIOD, PERIOD

final = planner.following.trajectory
arrival = final.state(final.duration)  # where the robot ends, following it to its end
warm = np.array(latencies[1:])
print(f"{len(latencies)} plans; warm replans: median {1e3 * np.median(warm):.2f} ms, "
      f"p99 {1e3 * np.percentile(warm, 99):.2f} ms (the first, cold: {1e3 * latencies[0]:.2f} ms)")
print(f"least clearance of the executed path to the others: {clearance:.3g} m; "
      f"last plan ends at {np.round(arrival, 9)}")
raise SystemExit(0 if np.allclose(arrival, [6.0, 2.0, 0.0, 0.0], atol=1e-6) and clearance >= -1e-9 else 1)
