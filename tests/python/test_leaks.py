"""Nothing of the module outlives the interpreter. nanobind checks at exit, after Python has shut
down, that no instance of a bound type is still alive, and reports any that is ("nanobind: leaked
1 instances!"), with every type and function still held then; a process that uses every bound type
must exit without that report."""

import subprocess
import sys
import textwrap

EVERY_TYPE = """
    import copy
    import pickle
    import warnings

    import numpy as np
    import omnitraj as ot

    def round_trip(value):
        for other in (pickle.loads(pickle.dumps(value)), copy.copy(value), copy.deepcopy(value)):
            assert type(other) is type(value)

    lead = ot.solve(ot.paper_scenario(1).problem)
    obstacles = [
        ot.Obstacle(0.3, 0.4, 0.1),
        ot.Obstacle(1.5, 0.2, 0.1, vx=0.0, vy=0.02, growth=0.005),
        ot.Obstacle.following(ot.Trajectory([1.2, -0.1], [-0.3, 0.0], 3.0), 0.05),
        (0.7, 0.75, 0.1),
        {"x": -0.3, "y": 0.8, "radius": 0.05, "vx": 0.01},
    ]
    walls = [ot.Wall(-0.5, 1.6, 1.6, 1.6, 0.05), (1.6, -0.5, 1.6, 1.6, 0.05)]
    problem = ot.Problem(goal=(1, 1), tf=3.0, obstacles=obstacles, walls=walls, bounds=(-1, -1, 2, 2),
                         vmax=1.0, amax=1.5, Q=np.eye(4), R=np.eye(2), robot_radius=0.01,
                         start_acceleration=(0, 0), degree=6)
    options = ot.Options(linear_solver="dense", search="local", max_time=10.0)
    result = ot.solve(problem, options=options, initial_guess=lead)
    found = ot.solve(ot.paper_scenario(2).problem, search="global", degree=5)
    infeasible = ot.solve(ot.Problem(goal=(10, 0), tf=1.0, vmax=1.0))
    failed = ot.solve(problem, options=ot.Options(max_iterations=1, diagnose=True))
    many = ot.solve_many([problem, ot.paper_scenario(1).problem], options=ot.Options(linear_solver=ot.LinearSolver.mumps),
                         threads=2)
    shortest = ot.minimum_time(ot.paper_scenario(1).problem, tf_tolerance=1e-2)
    certificate = ot.certify(problem, result.trajectory)
    assert result.status == ot.Status.solved and found.optima and failed.hints and len(many) == 2
    assert certificate.worst() is not None and certificate[0].kind in ot.ConstraintKind.__members__.values()
    assert ot.trajectory_cost(problem, result.trajectory) > 0 and ot.peak_norm(result.trajectory, 1) > 0
    assert any(h.code.is_proof for h in infeasible.hints)

    planner = ot.Planner(ot.Planner.default_options())
    first = planner.plan(problem)
    fields = {name: getattr(problem, name) for name, *_ in ot.Problem._fields}
    replan = planner.plan(ot.Problem(**{**fields, "start": first.trajectory.state(0.1)}), elapsed=0.1)
    planner.options = ot.Options(max_time=0.1)
    assert replan.certificate is not None and planner.last_success is not None and planner.age >= 0
    planner.reset()

    for value in [obstacles[0], obstacles[2], walls[0], problem, options, result, found, found.optima[0],
                  certificate, certificate[0], infeasible.hints[0], shortest, ot.paper_scenario(2),
                  result.trajectory, ot.Status.solved, ot.Search.global_, ot.LinearSolver.dense, ot.solve]:
        round_trip(value)
    assert ot.Problem.from_json(problem.to_json()) == problem and result.to_dict()

    for call in (lambda: ot.Problem(goal=(1, 1), tf=-1.0), lambda: ot.Problem(goal="far", tf=1.0),
                 lambda: ot.solve(problem, search="sideways"), lambda: ot.Trajectory([1], [1, 2], 0.0)):
        try:
            call()
        except (ot.InvalidInput, TypeError) as error:
            assert str(error)
        else:
            raise AssertionError("no error")
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        assert ot.Options(threads=2).search_threads == 2
    print("done")
"""


def run(code, tmp_path):
    # From an empty folder, so that the installed package is the one imported.
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=tmp_path, capture_output=True,
                          text=True, timeout=300, check=False)


def test_a_process_using_every_bound_type_exits_without_a_leak_report(tmp_path):
    completed = run(EVERY_TYPE, tmp_path)
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.strip() == "done"
    assert "nanobind" not in completed.stderr, completed.stderr


def test_a_leaked_instance_is_reported_with_its_type_alone(tmp_path):
    # The check above can fail: an Obstacle whose count is raised by hand outlives the interpreter
    # and is reported. Its type is the only one reported: no other type (an enum member kept as a
    # default argument would keep its enum) is held past the interpreter's end.
    completed = run(
        """
        import ctypes
        import omnitraj as ot
        ctypes.pythonapi.Py_IncRef(ctypes.py_object(ot.Obstacle(0.3, 0.4, 0.1)))
        ot.solve(ot.Problem(goal=(1, 1), tf=3.0), options=ot.Options(search="local", linear_solver="dense"))
        """,
        tmp_path,
    )
    assert completed.returncode == 0, completed.stderr
    assert "nanobind: leaked 1 instances!" in completed.stderr, completed.stderr
    types = [line for line in completed.stderr.splitlines() if line.startswith(" - leaked type")]
    assert types == [' - leaked type "omnitraj._core.Obstacle"'], completed.stderr
