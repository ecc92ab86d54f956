"""Scenario files (omnitraj.scenario) and results as JSON: the shipped examples, exact round trips,
and malformed input that raises InvalidInput naming the field by its path."""

import copy
import json
import pathlib

import numpy as np
import omnitraj as ot
import pytest
from generators import any_problem

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"
PROBLEM_FIELDS = ("start", "goal", "tf", "vmax", "amax", "Q", "R", "degree")


def assert_same_problem(a, b):
    """Every field of two problems is identical (no tolerance: JSON floats round-trip exactly)."""
    for field in PROBLEM_FIELDS:
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=field)
    assert [(o.x, o.y, o.radius) for o in a.obstacles] == [(o.x, o.y, o.radius) for o in b.obstacles]


@pytest.mark.parametrize("number", [1, 2])
def test_paper_files_load_into_the_paper_problem(number):
    problem, options, extras = ot.load_scenario(EXAMPLES / f"paper_scenario_{number}.json")
    scenario = ot.paper_scenario(number)
    assert_same_problem(problem, scenario.problem)
    # The published coefficients are those of eqs. 28-29 / 38-39 (docs/paper-notes.md), as the library has them.
    np.testing.assert_array_equal(extras["published"][0], scenario.published_x)
    np.testing.assert_array_equal(extras["published"][1], scenario.published_y)
    assert extras["name"] == f"paper scenario {number}"
    defaults = ot.Options()
    for field in ("tolerance", "max_iterations", "verbosity", "minima_per_constraint", "linear_solver"):
        assert getattr(options, field) == getattr(defaults, field)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.json")), ids=lambda p: p.name)
def test_every_example_file_loads_and_round_trips(path, tmp_path):
    problem, options, extras = ot.load_scenario(path)
    ot.save_scenario(tmp_path / "copy.json", problem, options, extras)
    again, options_again, extras_again = ot.load_scenario(tmp_path / "copy.json")
    assert_same_problem(problem, again)
    assert ot.scenario_to_dict(problem, options, extras) == ot.scenario_to_dict(
        again, options_again, extras_again
    )


@pytest.mark.parametrize("seed", range(25))
def test_json_round_trip_is_exact(seed):
    problem = any_problem(np.random.default_rng(seed))
    text = ot.problem_to_json(problem)
    again = ot.problem_from_json(text)
    assert_same_problem(problem, again)
    assert ot.problem_to_json(again) == text
    assert_same_problem(ot.Problem.from_json(problem.to_json()), problem)
    assert_same_problem(ot.problem_from_json(json.loads(text)), problem)


def test_no_limit_is_written_as_null_and_two_number_states_mean_at_rest():
    problem = ot.problem_from_json({"goal": [1, 2], "tf": 2})
    data = ot.problem_to_dict(problem)
    assert data["vmax"] is None and data["amax"] is None
    assert data["start"] == [0, 0, 0, 0] and data["goal"] == [1, 2, 0, 0]
    assert data["obstacles"] == [] and data["degree"] == 4
    assert data["Q"] == np.eye(4).tolist() and data["R"] == np.eye(2).tolist()


def test_obstacles_as_objects_equal_obstacles_as_lists():
    as_lists = ot.problem_from_json({"goal": [1, 1], "tf": 3, "obstacles": [[0.3, 0.4, 0.1]]})
    as_objects = ot.problem_from_json(
        {"goal": [1, 1], "tf": 3, "obstacles": [{"x": 0.3, "y": 0.4, "radius": 0.1}]}
    )
    assert_same_problem(as_lists, as_objects)


@pytest.mark.parametrize("motion", [{"vx": 0.5}, {"vy": -0.5}, {"vx": 0.5, "vy": 0.25}, {"growth": 0.1}, {"growth": 0.1, "growth_until": 2.0}])
def test_moving_and_growing_obstacles_round_trip(motion):
    # A row of (x, y, radius, vx) is none the reader takes (rows carry 3 or 5 numbers): an obstacle
    # moving along x alone is written with its vy.
    problem = ot.Problem(goal=(1, 1), tf=3.0, obstacles=[ot.Obstacle(0.3, 0.4, 0.1, **motion)])
    assert ot.Problem.from_json(problem.to_json()) == problem


def test_options_are_read():
    _, options, _ = ot.scenario_from_json(
        {
            "goal": [1, 1],
            "tf": 3,
            "options": {
                "tolerance": 1e-6,
                "max_iterations": 7,
                "verbosity": 1,
                "minima_per_constraint": 3,
                "linear_solver": "mumps",
            },
        }
    )
    assert (options.tolerance, options.max_iterations, options.verbosity, options.minima_per_constraint) == (
        1e-6,
        7,
        1,
        3,
    )
    assert options.linear_solver == ot.LinearSolver.mumps


BASE = {
    "name": "base",
    "goal": [1, 1],
    "tf": 3,
    "obstacles": [[0.3, 0.4, 0.1], [0.6, 0.5, 0.1], {"x": 0.7, "y": 0.75, "radius": 0.1}],
    "vmax": 1.0,
    "amax": 1.5,
    "options": {"tolerance": 1e-8},
    "published": {"x": [0, 0, 0.0336, 0.1257, -0.0333], "y": [0, 0, 0.4836, -0.1743, 0.0167]},
}


def changed(path, value):
    """BASE with the field at path (keys and list indices) set to value, or removed if value is DELETE."""
    data = copy.deepcopy(BASE)
    *parents, last = path
    target = data
    for key in parents:
        target = target[key]
    if value is DELETE:
        del target[last]
    else:
        target[last] = value
    return data


DELETE = object()
# (change to BASE, the start of the expected message). Messages from the library's own validation
# (the C++ checks behind Problem) use the same field paths as the parser's.
MALFORMED = [
    (("start",), [0, 0, 0], "start: expected 2 or 4 numbers, got 3"),
    (("start",), "origin", 'start: must be a list of numbers (got "origin")'),
    (("goal",), DELETE, "goal: missing (required)"),
    (("goal",), [1, None], "goal[1]: must be a number (got null)"),
    (("tf",), DELETE, "tf: missing (required)"),
    (("tf",), "3", 'tf: must be a number (got "3")'),
    (("tf",), True, "tf: must be a number (got true)"),
    (("tf",), 0, "tf: must be in [0.001, 1e+06] s (got 0)"),
    (("obstacles",), {"x": 1}, "obstacles: must be a list (got an object)"),
    (("obstacles", 1), [0.6, 0.5], "obstacles[1]: expected 3 or 5 numbers, got 2"),
    (("obstacles", 1), 0.6, "obstacles[1]: must be [x, y, radius, ...] or an object (got 0.6)"),
    (("obstacles", 0, 2), "big", 'obstacles[0][2]: must be a number (got "big")'),
    (("obstacles", 2, "radius"), "big", 'obstacles[2].radius: must be a number (got "big")'),
    (("obstacles", 2, "radius"), DELETE, "obstacles[2].radius: missing (required)"),
    (("obstacles", 2, "r"), 0.1, "obstacles[2].r: unknown key (known: x, y, radius,"),
    (("obstacles", 2, "radius"), -0.1, "obstacles[2].radius: must be in [1e-09, 1e+09] m (got -0.1)"),
    (("robot_radius",), -0.1, "robot_radius: must be in [0, 1e+09] m (got -0.1)"),
    (("start_acceleration",), [1.0], "start_acceleration: expected 2 numbers, got 1"),
    (("goal_acceleration",), [1.0, 0.0], "degree: must be at least 5 with goal_acceleration given"),
    (("vmax",), "fast", 'vmax: must be a number (got "fast")'),
    (("vmax",), 0, "vmax: must be in [1e-09, 1e+09] (got 0)"),
    (("amax",), [1.5], "amax: must be a number (got a list)"),
    (("Q",), np.eye(3).tolist(), "Q: expected 4 rows of 4 numbers"),
    (("Q",), [[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "Q[1]: expected 4 numbers, got 3"),
    (
        ("Q",),
        [[1, 0, 0, 0], [0, 1, "x", 0], [0, 0, 1, 0], [0, 0, 0, 1]],
        'Q[1][2]: must be a number (got "x")',
    ),
    (("Q",), [[1, 1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "Q: must be symmetric"),
    (("R",), [[1, 0], [0, 0]], "R: must be positive definite"),
    (("degree",), 4.5, "degree: must be an integer (got 4.5)"),
    (("degree",), 3, "degree: must be in [4, 32]"),
    (("foo",), 1, "foo: unknown key (known: name, description, start, goal, tf,"),
    (("options", "tol"), 1e-6, "options.tol: unknown key (known: engine, tolerance,"),
    (("options",), [], "options: must be an object (got a list)"),
    (("options", "max_iterations"), 10.5, "options.max_iterations: must be an integer (got 10.5)"),
    (("options", "tolerance"), "small", 'options.tolerance: must be a number (got "small")'),
    (("options", "linear_solver"), "ma57", 'options.linear_solver: must be "automatic" or "dense" or "mumps" (got "ma57")'),
    (("published", "y"), DELETE, "published.y: missing (required)"),
    (("published", "x", 2), "a", 'published.x[2]: must be a number (got "a")'),
    (("published", "x"), [], "published.x: must not be empty"),
    (("published",), [1, 2], 'published: must be {"x": [...], "y": [...]} (got a list)'),
    (("name",), 5, "name: must be a string (got 5)"),
]


@pytest.mark.parametrize(
    ("path", "value", "message"),
    MALFORMED,
    ids=[f"{'.'.join(map(str, p))}:{m[:24]}" for p, _, m in MALFORMED],
)
def test_malformed_scenario_names_the_field(path, value, message):
    with pytest.raises(ValueError) as error:
        ot.scenario_from_json(changed(path, value))
    assert str(error.value).startswith(message), str(error.value)


def test_all_unknown_keys_are_named():
    with pytest.raises(ValueError, match=r"^foo, bar: unknown keys \(known: "):
        ot.problem_from_json({**BASE, "foo": 1, "bar": 2})


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[1, 2]", "scenario: must be a JSON object (got a list)"),
        (
            '{"goal": [1, 1], "tf": 3,}',
            "invalid JSON: Expecting property name enclosed in double quotes (line 1",
        ),
        ('{"goal": [1, 1], "tf": NaN}', "invalid JSON: NaN is not a JSON number"),
        ('{"goal": [1, 1], "tf": 3, "vmax": Infinity}', "invalid JSON: Infinity is not a JSON number"),
        ('{"goal": [1, 1], "tf": 3, "tf": 4}', 'invalid JSON: key "tf" given more than once'),
    ],
)
def test_malformed_text(text, message):
    with pytest.raises(ValueError) as error:
        ot.problem_from_json(text)
    assert str(error.value).startswith(message), str(error.value)


def test_load_scenario_names_the_file_then_the_field(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(changed(("obstacles", 2, "radius"), "big")))
    with pytest.raises(ValueError) as error:
        ot.load_scenario(path)
    assert str(error.value).startswith(f'{path}: obstacles[2].radius: must be a number (got "big")')
    with pytest.raises(FileNotFoundError):
        ot.load_scenario(tmp_path / "missing.json")


def test_result_to_dict_and_json():
    result = ot.solve(ot.paper_scenario(1).problem)
    data = result.to_dict()
    assert data["status"] == "solved" and data["success"] is True
    assert data["x_coeffs"] == list(result.x_coeffs)
    assert [c["name"] for c in data["certificate"]["constraints"]] == [c.name for c in result.certificate]
    assert json.loads(result.to_json()) == data


def test_failed_result_carries_its_hints():
    result = ot.solve(ot.Problem(goal=(10, 0), tf=1.0, vmax=0.1))
    codes = [h["code"] for h in result.to_dict()["hints"]]
    assert "distance_exceeds_vmax_tf" in codes
    json.loads(result.to_json())  # NaN and infinities become null, so the text is valid JSON
