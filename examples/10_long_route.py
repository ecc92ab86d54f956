"""Across a floor of racks: a route of polynomial pieces (segments="auto"), each certified in its
own time window, joined with position, velocity and acceleration continuous.

The route first: the exact shortest path round the racks gives the way, the pieces' count and their
first durations; the pieces' NLP then solves with every constraint's exact minimum per piece. A
floor too large for one polynomial, and a wall of circles too long to go round in tf, which the
shortest path proves infeasible before any solve.
"""

import numpy as np
import omnitraj

# Three racks 1 m deep and 6 m long (four walls each) between aisles 2.5 m wide, the floor's bounds.
racks = [(2.5 + 3.5 * k, 3.0) for k in range(3)]
walls = []
for x, y in racks:
    corners = [(x, y), (x + 1, y), (x + 1, y + 6), (x, y + 6)]
    walls += [(*a, *b, 0.05) for a, b in zip(corners, corners[1:] + corners[:1])]
problem = omnitraj.Problem(
    start=(1.25, 8.0), goal=(11.75, 4.0), tf=30.0, walls=walls, bounds=(0, 0, 13, 12), robot_radius=0.3,
    vmax=1.0, amax=1.0, degree=6, segments="auto", Q=np.diag([0.0, 0.0, 1.0, 1.0]),
)
result = omnitraj.solve(problem)
route = result.trajectory
print(f"{result.status}, J = {result.cost:.4f}, {route.piece_count} pieces, {result.iterations} iterations, "
      f"{1e3 * result.solve_time:.0f} ms")
worst = result.certificate.worst()
print(f"  worst margin: {worst.name} {worst.relative_margin:.3e} at t = {worst.time:.2f} s")
for k, (piece, t0) in enumerate(zip(route.pieces, route.knots)):
    print(f"  piece {k}: t = {t0:6.2f} s for {piece.duration:5.2f} s, from {np.round(piece.position(0.0), 2)}")
jumps = max(np.max(np.abs(a.acceleration(a.duration) - b.acceleration(0.0)))
            for a, b in zip(route.pieces[:-1], route.pieces[1:]))
print(f"  largest jump of acceleration where pieces meet: {jumps:.1e} m/s^2")

# A wall of circles from the floor to 4.6 m across a 10 m x 6 m room: the way round is ~8 m, so
# 7 s at 1 m/s cannot do it, and the shortest path says so.
circles = [(5.0, y, 0.4) for y in np.arange(0.0, 4.5, 0.6)]
closed = omnitraj.Problem(start=(2, 2), goal=(8, 2), tf=7.0, obstacles=circles, bounds=(0, 0, 10, 6),
                          vmax=1.0, amax=1.0, degree=6, segments="auto")
proof = omnitraj.solve(closed)
print(f"wall of circles in 7 s: {proof.status} in {1e3 * proof.solve_time:.1f} ms: {proof.hints[0].message}")
raise SystemExit(0 if result.success and proof.status == "infeasible" else 1)
