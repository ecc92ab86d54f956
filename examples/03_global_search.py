"""Global search: every way of passing the obstacles, and the cheapest certified one.

The paper's scenario 2 has one local optimum per way of passing its obstacles; a local solve from
the published coefficients stays in the published class, the global search finds the cheaper one.
"""

import omnitraj

scenario = omnitraj.paper_scenario(2)
local = omnitraj.solve(scenario.problem, initial_guess=(scenario.published_x, scenario.published_y))
best = omnitraj.solve(scenario.problem, search="global")
print(f"local from the published coefficients: {local.status}, J = {local.cost:.5f}")
print(f"global: {best.status}, J = {best.cost:.5f}, {best.iterations} iterations, "
      f"{1e3 * best.solve_time:.1f} ms")
for optimum in best.optima:
    sides = " ".join("L" if s > 0 else "R" for s in optimum.sides)
    print(f"  local optimum J = {optimum.cost:.5f}, obstacles on the {sides} of the motion")
raise SystemExit(0 if best.success and best.cost <= local.cost else 1)
