"""The data classes behave like Python values: every field of Problem, Options and Obstacle round-trips
through its property, the constructor, pickle, copy and scenario JSON; results pickle and copy;
statuses and hint codes compare equal to their names."""

import copy
import json
import pickle

import numpy as np
import omnitraj as ot
import pytest


def other_value(cls, name, kind, default):
    """A value of a field unlike its default, chosen by its kind, so a new field needs no new case here."""
    if kind == "state":  # a different one per field, so that start and goal differ
        return (0.25 * len(name), -0.5, 0.125, 0.0625)
    if kind == "number":
        return 2.5 if default in (0.0, None) else 1.5 * default + 0.25
    if kind == "limit":
        return 1.75
    if kind == "integer":
        return 7 if name == "degree" else default + 3
    if kind == "bool":
        return not default
    if kind == "segments":
        return "auto" if default == 1 else 1
    if kind == "vector2_or_none":
        return (0.125, -0.25)
    if kind == "matrix":
        return (2.0 * np.eye(len(default))).tolist()
    if kind == "enum":
        return next(member for member in type(default) if member != default)
    if kind == "obstacles":
        path = ot.Trajectory([4.0, 0.5, 0.0], [4.0, 0.0, 0.1], 2.0)
        return [(5.0, 5.0, 0.25), {"x": -3.0, "y": 2.0, "radius": 0.5, "vx": 0.1, "growth": 0.05},
                (9.0, -9.0, 0.5, 0.25, -0.125), ot.Obstacle.following(path, 0.2)]
    if kind == "walls":
        return [(-5.0, -5.0, 5.0, -5.0, 0.1), {"x1": 6.0, "y1": 6.0, "x2": 6.0, "y2": 6.0, "clearance": 0.25}]
    if kind == "bounds":
        return (-20.0, -20.0, 20.0, 20.0)
    if kind == "heading":
        return ot.Heading(0.5, -2.0, start_rate=0.25, winding=1, omega_max=3.0, wheel_speed_max=2.0, base_radius=0.2)
    raise AssertionError(f"{cls.__name__}.{name}: no test value for kind {kind!r}")


# Fields that exclude each other's values unlike their defaults (a free goal position and a heading
# need one segment): each is tested unlike its default with the others at their own.
EXCLUSIVE = {"free_goal_position": {"segments"}, "heading": {"segments"}, "segments": {"free_goal_position", "heading"}}


def fields_unlike_defaults(cls, base=None, keep=()):
    """Every field unlike its default, but `keep` (left out: its default) and where a field excludes
    another's, the first of the two."""
    out = {}
    for name, kind, _, default, _ in cls._fields:
        if name not in keep and not EXCLUSIVE.get(name, set()) & out.keys():
            out[name] = other_value(cls, name, kind, default)
    return out | (base or {})


def assert_same(a, b):
    assert type(a) is type(b) and a == b
    for name, *_ in type(a)._fields:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


@pytest.mark.parametrize("cls, keep", [(ot.Problem, ()), (ot.Problem, ("free_goal_position", "heading")), (ot.Options, ())],
                         ids=["Problem", "Problem-segments", "Options"])
def test_every_field_round_trips(cls, keep):
    values = fields_unlike_defaults(cls, keep=keep)
    made = cls(**values)
    # Each field took its value, unlike the default's.
    defaults = cls(**{name: values[name] for name, _, required, *_ in cls._fields if required})
    for name, _, required, *_ in cls._fields:
        if name in values:
            assert required or not np.array_equal(np.asarray(getattr(made, name), dtype=object),
                                                  np.asarray(getattr(defaults, name), dtype=object)), name
    # Properties: set one by one on the defaults, they make the same object.
    built = copy.copy(defaults)
    for name, value in values.items():
        setattr(built, name, value)
    assert_same(built, made)
    # The constructor from the properties, pickle, copy and deepcopy.
    assert_same(cls(**{name: getattr(made, name) for name, *_ in cls._fields}), made)
    assert_same(pickle.loads(pickle.dumps(made)), made)
    assert_same(copy.deepcopy(made), made)


@pytest.mark.parametrize("keep", [(), ("free_goal_position", "heading")])
def test_every_problem_and_option_field_round_trips_through_json(keep):
    problem = ot.Problem(**fields_unlike_defaults(ot.Problem, keep=keep))
    options = ot.Options(**fields_unlike_defaults(ot.Options))
    data = json.loads(json.dumps(ot.scenario_to_dict(problem, options)))
    assert set(data) == {name for name, *_ in ot.Problem._fields} | {"options"}
    assert set(data["options"]) == {name for name, *_ in ot.Options._fields}
    problem_again, options_again, _ = ot.scenario_from_json(data)
    assert_same(problem_again, problem)
    assert_same(options_again, options)
    assert_same(ot.Problem.from_json(problem.to_json()), problem)


def test_repr_shows_the_fields_that_differ_and_evaluates_back():
    p = ot.Problem(goal=(1, 1), tf=3.0, obstacles=[(0.3, 0.4, 0.1)], vmax=1.0)
    assert repr(p) == (
        "Problem(goal=(1.0, 1.0, 0.0, 0.0), tf=3.0, obstacles=(Obstacle(x=0.3, y=0.4, radius=0.1),), vmax=1.0)"
    )
    assert_same(eval(repr(p), {"Problem": ot.Problem, "Obstacle": ot.Obstacle}), p)
    assert repr(ot.Options(search="global")) == "Options(search=Search.global_)"


def test_equality_with_anything_is_false_not_an_error():
    trajectory = ot.Trajectory([0, 1, 0, 0, 0], [0, 0, 0, 0, 0], 1.0)
    follower = ot.Obstacle.following(trajectory, 0.3)
    assert "path=Trajectory(degree=4, tf=1.0)" in repr(follower)
    for value in (trajectory, follower, ot.Options(), ot.Problem(goal=(1, 0), tf=1.0), ot.Status.solved):
        assert value != None  # the comparison itself is what is tested
        assert value != 3


def test_results_pickle_and_copy_whole():
    result = ot.solve(ot.paper_scenario(1).problem, search="global")
    for again in (pickle.loads(pickle.dumps(result)), copy.deepcopy(result), copy.copy(result)):
        assert again.to_dict() == result.to_dict()
        assert again.trajectory == result.trajectory
        assert [o.cost for o in again.optima] == [o.cost for o in result.optima]
    failed = ot.solve(ot.Problem(goal=(10, 0), tf=1.0, vmax=0.1))
    assert pickle.loads(pickle.dumps(failed)).to_dict() == failed.to_dict()
    shortest = ot.minimum_time(ot.paper_scenario(1).problem)
    assert pickle.loads(pickle.dumps(shortest)).result.to_dict() == shortest.result.to_dict()


def test_trajectory_pickles_its_chebyshev_series_exactly():
    result = ot.solve(ot.paper_scenario(2).problem, degree=16)
    t = result.trajectory
    again = pickle.loads(pickle.dumps(t))
    assert again == t
    times = np.linspace(0, t.duration, 101)
    np.testing.assert_array_equal(again.position(times), t.position(times))


def test_statuses_and_hint_codes_equal_their_names():
    r = ot.solve(ot.paper_scenario(1).problem)
    assert r.status == "solved" and str(r.status) == "solved" and r.status != "infeasible"
    assert r.status == ot.Status.solved and {r.status: 1}["solved"] == 1
    failed = ot.solve(ot.Problem(goal=(10, 0), tf=1.0, vmax=0.1))
    assert "distance_exceeds_vmax_tf" in [h.code for h in failed.hints]
    assert all(isinstance(h.code, ot.HintCode) and str(h.code) == h.code.name for h in failed.hints)
    assert ot.Search.global_ == "global" and str(ot.Search.global_) == "global"


def test_solve_takes_a_trajectory_or_a_result_as_initial_guess():
    scenario = ot.paper_scenario(1)
    problem = scenario.problem
    published = ot.Trajectory(scenario.published_x, scenario.published_y, problem.tf)
    from_tuple = ot.solve(problem, initial_guess=(scenario.published_x, scenario.published_y))
    from_trajectory = ot.solve(problem, initial_guess=published)
    assert from_trajectory.x_coeffs.tolist() == from_tuple.x_coeffs.tolist()
    warm = ot.solve(problem, initial_guess=from_tuple)  # a Result: its trajectory
    # Back at the same local optimum, to Ipopt's tolerance (1e-8, on J scaled to about 1).
    assert warm.success and warm.cost == pytest.approx(from_tuple.cost, rel=1e-9)
