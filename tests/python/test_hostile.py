"""Hostile input to every field of Problem, Options, solve, solve_many, minimum_time, Trajectory and
the free functions: wrong types, wrong shapes, NaN, +-inf, negative, empty and huge values.

Contract tested: misuse raises TypeError for a wrong type, ValueError for a wrong shape, size or
value, and never crashes; a valid but extreme input returns a Result with a Status. Calls that may
hang or exhaust memory run in a subprocess with a timeout.

Messages: every error reads "field: reason", the library's own ValueErrors and the bindings'
TypeErrors alike (a missing, unknown or positional argument is named the same way); nanobind's
generic "incompatible function arguments" message, which lists the whole signature, is a failure.
Anything numpy.asarray(value, dtype=float) takes from real numbers is accepted wherever an array
is, in constructors and setters alike (test_array_likes_are_accepted_everywhere).
"""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap
import time

import numpy as np
import omnitraj as ot
import pytest

NAN, INF = float("nan"), float("inf")
BASE = {"goal": (1.0, 1.0), "tf": 3.0, "obstacles": [(0.3, 0.4, 0.1)], "vmax": 1.0, "amax": 1.5}


def problem(**changes):
    return ot.Problem(**{**BASE, **changes})


def with_attr(obj, **attrs):
    for k, v in attrs.items():
        setattr(obj, k, v)
    return obj


def solve_with(**options):
    return ot.solve(problem(), options=ot.Options(**options))


def line(x0=0.0, v=1.0, n=2, tf=1.0):
    c = np.zeros(n)
    c[0], c[1] = x0, v
    return ot.Trajectory(c, np.zeros(n), tf)


# (id, call, exception, field): the call must raise `exception` with a message "field: ...".
MISUSE = [
    # ---- Problem(start=...) and goal ----
    ("start-str", lambda: problem(start="abc"), TypeError, "start"),
    ("start-None", lambda: problem(start=None), TypeError, "start"),
    ("start-dict", lambda: problem(start={"x": 1.0}), TypeError, "start"),
    ("start-len3", lambda: problem(start=(0.0, 0.0, 0.0)), ValueError, "start"),
    ("start-len5", lambda: problem(start=(0.0,) * 5), ValueError, "start"),
    ("start-empty", lambda: problem(start=()), ValueError, "start"),
    ("start-2d", lambda: problem(start=np.zeros((2, 2))), ValueError, "start"),
    ("start-mixed-types", lambda: problem(start=("a", 0.0)), TypeError, "start"),
    ("start-nan", lambda: problem(start=(NAN, 0.0)), ValueError, "start"),
    ("start-inf", lambda: problem(start=(0.0, 0.0, INF, 0.0)), ValueError, "start"),
    ("start-minus-inf", lambda: problem(start=(-INF, 0.0)), ValueError, "start"),
    ("goal-missing", lambda: ot.Problem(tf=3.0), TypeError, "goal"),
    ("goal-str", lambda: problem(goal="1,1"), TypeError, "goal"),
    ("goal-len1", lambda: problem(goal=(1.0,)), ValueError, "goal"),
    ("goal-nan", lambda: problem(goal=(1.0, NAN)), ValueError, "goal"),
    ("goal-inf-velocity", lambda: problem(goal=(1.0, 1.0, 0.0, -INF)), ValueError, "goal"),
    # ---- tf ----
    ("tf-str", lambda: problem(tf="3"), TypeError, "tf"),
    ("tf-None", lambda: problem(tf=None), TypeError, "tf"),
    ("tf-dict", lambda: problem(tf={}), TypeError, "tf"),
    ("tf-zero", lambda: problem(tf=0.0), ValueError, "tf"),
    ("tf-negative", lambda: problem(tf=-1.0), ValueError, "tf"),
    ("tf-nan", lambda: problem(tf=NAN), ValueError, "tf"),
    ("tf-inf", lambda: problem(tf=INF), ValueError, "tf"),
    ("tf-minus-inf", lambda: problem(tf=-INF), ValueError, "tf"),
    # ---- obstacles ----
    ("obstacles-str", lambda: problem(obstacles="abc"), TypeError, "obstacles"),
    ("obstacles-None", lambda: problem(obstacles=None), TypeError, "obstacles"),
    ("obstacles-dict", lambda: problem(obstacles={"x": 1.0}), TypeError, "obstacles"),
    ("obstacles-flat", lambda: problem(obstacles=[0.5, 0.5, 0.1]), TypeError, "obstacles[0]"),
    ("obstacles-flat-array", lambda: problem(obstacles=np.array([0.5, 0.5, 0.1])), ValueError, "obstacles"),
    ("obstacles-row-len2", lambda: problem(obstacles=[(0.5, 0.5)]), ValueError, "obstacles[0]"),
    ("obstacles-row-len4", lambda: problem(obstacles=[(0.5, 0.5, 0.1, 1.0)]), ValueError, "obstacles[0]"),
    ("obstacles-row-empty", lambda: problem(obstacles=[()]), ValueError, "obstacles[0]"),
    ("obstacles-array-3x2", lambda: problem(obstacles=np.zeros((3, 2))), ValueError, "obstacles"),
    (
        "obstacles-object-array",
        lambda: problem(obstacles=np.array([(0.5, 0.5), (1, 1, 1)], dtype=object)),
        TypeError,
        "obstacles",
    ),
    (
        "obstacles-second-bad",
        lambda: problem(obstacles=[(2, 2, 0.1), (0.5, 0.5)]),
        ValueError,
        "obstacles[1]",
    ),
    (
        "obstacles-None-entry",
        lambda: problem(obstacles=[ot.Obstacle(2, 2, 0.1), None]),
        TypeError,
        "obstacles[1]",
    ),
    ("obstacle-centre-nan", lambda: problem(obstacles=[(NAN, 0.5, 0.1)]), ValueError, "obstacles[0]"),
    ("obstacle-centre-inf", lambda: problem(obstacles=[(0.5, INF, 0.1)]), ValueError, "obstacles[0]"),
    ("obstacle-radius-nan", lambda: problem(obstacles=[(0.5, 0.5, NAN)]), ValueError, "obstacles[0].radius"),
    ("obstacle-radius-inf", lambda: problem(obstacles=[(0.5, 0.5, INF)]), ValueError, "obstacles[0].radius"),
    ("obstacle-radius-zero", lambda: problem(obstacles=[(0.5, 0.5, 0.0)]), ValueError, "obstacles[0].radius"),
    (
        "obstacle-radius-negative",
        lambda: problem(obstacles=[(0.5, 0.5, -0.1)]),
        ValueError,
        "obstacles[0].radius",
    ),
    ("obstacle-str-entry", lambda: problem(obstacles=[("a", 0.5, 0.1)]), TypeError, "obstacles[0]"),
    # ---- vmax, amax ----
    ("vmax-str", lambda: problem(vmax="1"), TypeError, "vmax"),
    ("vmax-dict", lambda: problem(vmax={}), TypeError, "vmax"),
    ("vmax-bool", lambda: problem(vmax=True), TypeError, "vmax"),
    ("vmax-array", lambda: problem(vmax=np.ones(2)), TypeError, "vmax"),
    ("vmax-nan", lambda: problem(vmax=NAN), ValueError, "vmax"),
    ("vmax-zero", lambda: problem(vmax=0.0), ValueError, "vmax"),
    ("vmax-negative", lambda: problem(vmax=-1.0), ValueError, "vmax"),
    ("vmax-minus-inf", lambda: problem(vmax=-INF), ValueError, "vmax"),
    ("amax-str", lambda: problem(amax="1.5"), TypeError, "amax"),
    ("amax-nan", lambda: problem(amax=NAN), ValueError, "amax"),
    ("amax-zero", lambda: problem(amax=0.0), ValueError, "amax"),
    ("amax-negative", lambda: problem(amax=-1.5), ValueError, "amax"),
    ("amax-minus-inf", lambda: problem(amax=-INF), ValueError, "amax"),
    # ---- Q, R ----
    ("Q-str", lambda: problem(Q="I"), TypeError, "Q"),
    ("Q-dict", lambda: problem(Q={}), TypeError, "Q"),
    ("Q-3x3", lambda: problem(Q=np.eye(3)), ValueError, "Q"),
    ("Q-5x5", lambda: problem(Q=np.eye(5)), ValueError, "Q"),
    ("Q-flat16", lambda: problem(Q=np.ones(16)), ValueError, "Q"),
    ("Q-ragged", lambda: problem(Q=[[1.0, 0.0], [0.0, 1.0, 0.0]]), ValueError, "Q"),
    ("Q-complex", lambda: problem(Q=np.eye(4, dtype=complex)), TypeError, "Q"),
    ("Q-nan", lambda: problem(Q=np.full((4, 4), NAN)), ValueError, "Q"),
    ("Q-inf", lambda: problem(Q=np.diag([INF, 1.0, 1.0, 1.0])), ValueError, "Q"),
    ("Q-not-symmetric", lambda: problem(Q=np.eye(4) + np.triu(np.full((4, 4), 0.1), 1)), ValueError, "Q"),
    ("Q-not-psd", lambda: problem(Q=np.diag([1.0, 1.0, 1.0, -0.1])), ValueError, "Q"),
    ("Q-negative", lambda: problem(Q=-np.eye(4)), ValueError, "Q"),
    ("R-str", lambda: problem(R="I"), TypeError, "R"),
    ("R-1x1", lambda: problem(R=np.eye(1)), ValueError, "R"),
    ("R-3x3", lambda: problem(R=np.eye(3)), ValueError, "R"),
    ("R-nan", lambda: problem(R=np.full((2, 2), NAN)), ValueError, "R"),
    ("R-inf", lambda: problem(R=np.diag([INF, 1.0])), ValueError, "R"),
    ("R-singular", lambda: problem(R=np.diag([1.0, 0.0])), ValueError, "R"),
    ("R-zero", lambda: problem(R=np.zeros((2, 2))), ValueError, "R"),
    ("R-negative", lambda: problem(R=-np.eye(2)), ValueError, "R"),
    ("R-not-symmetric", lambda: problem(R=np.array([[1.0, 0.5], [0.0, 1.0]])), ValueError, "R"),
    # ---- degree ----
    ("degree-0", lambda: problem(degree=0), ValueError, "degree"),
    ("degree-3", lambda: problem(degree=3), ValueError, "degree"),
    ("degree-33", lambda: problem(degree=33), ValueError, "degree"),
    ("degree-1e6", lambda: problem(degree=10**6), ValueError, "degree"),
    ("degree-minus-1", lambda: problem(degree=-1), ValueError, "degree"),
    ("degree-2**40", lambda: problem(degree=2**40), ValueError, "degree"),
    ("degree-float", lambda: problem(degree=4.5), TypeError, "degree"),
    ("degree-float-integral", lambda: problem(degree=5.0), TypeError, "degree"),
    ("degree-str", lambda: problem(degree="4"), TypeError, "degree"),
    ("degree-None", lambda: problem(degree=None), TypeError, "degree"),
    ("degree-bool", lambda: problem(degree=True), TypeError, "degree"),
    ("tf-huge-int", lambda: problem(tf=10**400), ValueError, "tf"),
    ("problem-unknown-keyword", lambda: problem(speed=1.0), TypeError, "speed"),
    ("problem-positional", lambda: ot.Problem((0, 0), (1, 1), 3.0), TypeError, "start"),
    # ---- Problem fields set after construction: solve() validates again ----
    ("set-tf-negative", lambda: ot.solve(with_attr(problem(), tf=-1.0)), ValueError, "tf"),
    ("set-tf-nan", lambda: ot.solve(with_attr(problem(), tf=NAN)), ValueError, "tf"),
    ("set-degree-1e6", lambda: ot.solve(with_attr(problem(), degree=10**6)), ValueError, "degree"),
    ("set-degree-3", lambda: ot.solve(with_attr(problem(), degree=3)), ValueError, "degree"),
    (
        "set-start-nan",
        lambda: ot.solve(with_attr(problem(), start=np.array([NAN, 0, 0, 0.0]))),
        ValueError,
        "start",
    ),
    ("set-start-len3", lambda: with_attr(problem(), start=np.zeros(3)), ValueError, "start"),
    ("set-start-str", lambda: with_attr(problem(), start="00"), TypeError, "start"),
    ("set-tf-str", lambda: with_attr(problem(), tf="3"), TypeError, "tf"),
    ("set-vmax-str", lambda: with_attr(problem(), vmax="1"), TypeError, "vmax"),
    ("set-Q-3x3", lambda: with_attr(problem(), Q=np.eye(3)), ValueError, "Q"),
    ("set-degree-float", lambda: with_attr(problem(), degree=5.0), TypeError, "degree"),
    (
        "set-goal-inf",
        lambda: ot.solve(with_attr(problem(), goal=np.array([1, 1, INF, 0.0]))),
        ValueError,
        "goal",
    ),
    ("set-vmax-nan", lambda: ot.solve(with_attr(problem(), vmax=NAN)), ValueError, "vmax"),
    ("set-vmax-negative", lambda: ot.solve(with_attr(problem(), vmax=-1.0)), ValueError, "vmax"),
    ("set-amax-zero", lambda: ot.solve(with_attr(problem(), amax=0.0)), ValueError, "amax"),
    ("set-Q-not-psd", lambda: ot.solve(with_attr(problem(), Q=-np.eye(4))), ValueError, "Q"),
    ("set-R-singular", lambda: ot.solve(with_attr(problem(), R=np.zeros((2, 2)))), ValueError, "R"),
    ("set-obstacles-None", lambda: with_attr(problem(), obstacles=None), TypeError, "obstacles"),
    (
        "set-obstacle-row-len2",
        lambda: with_attr(problem(), obstacles=[(0.5, 0.5)]),
        ValueError,
        "obstacles[0]",
    ),
    (
        "set-obstacle-radius-negative",
        lambda: ot.solve(with_attr(problem(), obstacles=[ot.Obstacle(5, 5, -1.0)])),
        ValueError,
        "obstacles[0].radius",
    ),
    ("obstacle-ctor-str", lambda: ot.Obstacle("a", 0.0, 1.0), TypeError, "x"),
    ("obstacle-ctor-None", lambda: ot.Obstacle(0.0, 0.0, None), TypeError, "radius"),
    ("obstacle-ctor-keyword-str", lambda: ot.Obstacle(x=0.0, y="1", radius=1.0), TypeError, "y"),
    ("obstacle-ctor-missing", lambda: ot.Obstacle(0.0, 0.0), TypeError, "radius"),
    ("obstacle-ctor-twice", lambda: ot.Obstacle(0.0, 0.0, 1.0, x=1.0), TypeError, "x"),
    # ---- Options (checked against the problem when solving) ----
    ("options-tolerance-str", lambda: ot.Options(tolerance="x"), TypeError, "tolerance"),
    ("options-tolerance-zero", lambda: solve_with(tolerance=0.0), ValueError, "tolerance"),
    ("options-tolerance-negative", lambda: solve_with(tolerance=-1e-8), ValueError, "tolerance"),
    ("options-tolerance-nan", lambda: solve_with(tolerance=NAN), ValueError, "tolerance"),
    ("options-tolerance-inf", lambda: solve_with(tolerance=INF), ValueError, "tolerance"),
    ("options-max-iterations-negative", lambda: solve_with(max_iterations=-1), ValueError, "max_iterations"),
    ("options-max-iterations-float", lambda: ot.Options(max_iterations=1.5), TypeError, "max_iterations"),
    ("options-max-iterations-2**31", lambda: ot.Options(max_iterations=2**31), ValueError, "max_iterations"),
    ("options-max-iterations-None", lambda: ot.Options(max_iterations=None), TypeError, "max_iterations"),
    ("options-verbosity-13", lambda: solve_with(verbosity=13), ValueError, "verbosity"),
    ("options-verbosity-negative", lambda: solve_with(verbosity=-1), ValueError, "verbosity"),
    ("options-minima-zero", lambda: solve_with(minima_per_constraint=0), ValueError, "minima_per_constraint"),
    (
        "options-minima-negative",
        lambda: solve_with(minima_per_constraint=-3),
        ValueError,
        "minima_per_constraint",
    ),
    ("options-linear-solver-unknown", lambda: ot.Options(linear_solver="ma57"), ValueError, "linear_solver"),
    ("options-linear-solver-float", lambda: ot.Options(linear_solver=0.5), TypeError, "linear_solver"),
    ("options-linear-solver-int", lambda: ot.Options(linear_solver=0), TypeError, "linear_solver"),
    ("options-search-str", lambda: ot.Options(search="everywhere"), ValueError, "search"),
    ("options-search-int", lambda: ot.Options(search=1), TypeError, "search"),
    ("options-search-threads-negative", lambda: solve_with(search_threads=-1), ValueError, "search_threads"),
    ("options-auto-degree-str", lambda: ot.Options(auto_degree="yes"), TypeError, "auto_degree"),
    ("options-auto-degree-int", lambda: ot.Options(auto_degree=1), TypeError, "auto_degree"),
    ("options-positional", lambda: ot.Options(1e-8), TypeError, "engine"),
    ("options-set-verbosity-str", lambda: with_attr(ot.Options(), verbosity="5"), TypeError, "verbosity"),
    ("options-set-search-str", lambda: with_attr(ot.Options(), search="both"), ValueError, "search"),
    (
        "options-degree-tolerance-zero",
        lambda: solve_with(degree_tolerance=0.0),
        ValueError,
        "degree_tolerance",
    ),
    (
        "options-degree-tolerance-nan",
        lambda: solve_with(degree_tolerance=NAN),
        ValueError,
        "degree_tolerance",
    ),
    (
        "options-degree-tolerance-negative",
        lambda: solve_with(degree_tolerance=-1.0),
        ValueError,
        "degree_tolerance",
    ),
    (
        "options-max-auto-degree-3",
        lambda: solve_with(auto_degree=True, max_auto_degree=3),
        ValueError,
        "max_auto_degree",
    ),
    (
        "options-max-auto-degree-33",
        lambda: solve_with(auto_degree=True, max_auto_degree=33),
        ValueError,
        "max_auto_degree",
    ),
    (
        "options-max-auto-degree-1e6",
        lambda: solve_with(auto_degree=True, max_auto_degree=10**6),
        ValueError,
        "max_auto_degree",
    ),
    ("options-diagnose-str", lambda: ot.Options(diagnose="x"), TypeError, "diagnose"),
    ("options-unknown-keyword", lambda: ot.Options(tol=1e-8), TypeError, "tol"),
    # ---- solve() ----
    ("solve-problem-str", lambda: ot.solve("problem"), TypeError, "problem"),
    ("solve-problem-None", lambda: ot.solve(None), TypeError, "problem"),
    ("solve-problem-dict", lambda: ot.solve(dict(BASE)), TypeError, "problem"),
    (
        "solve-guess-one-array",
        lambda: ot.solve(problem(), initial_guess=(np.zeros(5),)),
        ValueError,
        "initial_guess",
    ),
    ("solve-guess-str", lambda: ot.solve(problem(), initial_guess="ab"), TypeError, "initial_guess"),
    (
        "solve-guess-2d",
        lambda: ot.solve(problem(), initial_guess=(np.zeros((5, 1)), np.zeros((5, 1)))),
        ValueError,
        "initial_x",
    ),
    (
        "solve-guess-nan",
        lambda: ot.solve(problem(), initial_guess=(np.full(5, NAN), np.zeros(5))),
        ValueError,
        "initial_x",
    ),
    (
        "solve-guess-inf",
        lambda: ot.solve(problem(), initial_guess=(np.zeros(5), np.full(5, INF))),
        ValueError,
        "initial_y",
    ),
    (
        "solve-guess-too-long",
        lambda: ot.solve(problem(), initial_guess=(np.zeros(6), np.zeros(5))),
        ValueError,
        "initial_x",
    ),
    (
        "solve-guess-y-too-long",
        lambda: ot.solve(problem(), initial_guess=(np.zeros(5), np.zeros(9))),
        ValueError,
        "initial_y",
    ),
    (
        "solve-guess-lengths-differ",
        lambda: ot.solve(problem(), initial_guess=(np.zeros(5), np.zeros(3))),
        ValueError,
        "initial_y",
    ),
    ("solve-guess-x-str", lambda: ot.solve(problem(), initial_guess=("abc", np.zeros(5))), TypeError, "initial_x"),
    ("solve-guess-int", lambda: ot.solve(problem(), initial_guess=5), TypeError, "initial_guess"),
    ("solve-options-str", lambda: ot.solve(problem(), options="fast"), TypeError, "options"),
    ("solve-search-bad", lambda: ot.solve(problem(), search="Global"), ValueError, "search"),
    ("solve-search-int", lambda: ot.solve(problem(), search=1), TypeError, "search"),
    ("solve-degree-bad", lambda: ot.solve(problem(), degree="max"), ValueError, "degree"),
    ("solve-degree-float", lambda: ot.solve(problem(), degree=5.0), TypeError, "degree"),
    ("solve-degree-bool", lambda: ot.solve(problem(), degree=True), TypeError, "degree"),
    ("solve-degree-3", lambda: ot.solve(problem(), degree=3), ValueError, "degree"),
    ("solve-unknown-keyword", lambda: ot.solve(problem(), tolerance=1e-8), TypeError, "tolerance"),
    ("solve-missing-problem", lambda: ot.solve(), TypeError, "problem"),
    ("solve-problem-twice", lambda: ot.solve(problem(), problem=problem()), TypeError, "problem"),
    ("solve-four-positional", lambda: ot.solve(problem(), None, None, "global"), TypeError, "search"),
    # ---- solve_many() ----
    ("solve-many-str", lambda: ot.solve_many("problems"), TypeError, "problems"),
    ("solve-many-None", lambda: ot.solve_many(None), TypeError, "problems"),
    ("solve-many-None-item", lambda: ot.solve_many([problem(), None]), TypeError, "problems[1]"),
    ("solve-many-options-str", lambda: ot.solve_many([problem()], options="x"), TypeError, "options"),
    ("solve-many-threads-negative", lambda: ot.solve_many([problem()], threads=-1), ValueError, "threads"),
    ("solve-many-threads-str", lambda: ot.solve_many([problem()], threads="4"), TypeError, "threads"),
    (
        "solve-many-bad-options",
        lambda: ot.solve_many([problem()] * 2, options=ot.Options(tolerance=-1.0)),
        ValueError,
        "problems[0].tolerance",
    ),
    (
        "solve-many-bad-second-problem",
        lambda: ot.solve_many([problem(), with_attr(problem(), tf=NAN)]),
        ValueError,
        "problems[1].tf",
    ),
    # ---- minimum_time() ----
    ("minimum-time-no-limits", lambda: ot.minimum_time(problem(vmax=None, amax=None)), ValueError, "vmax"),
    (
        "minimum-time-tolerance-zero",
        lambda: ot.minimum_time(problem(), tf_tolerance=0.0),
        ValueError,
        "tf_tolerance",
    ),
    (
        "minimum-time-tolerance-one",
        lambda: ot.minimum_time(problem(), tf_tolerance=1.0),
        ValueError,
        "tf_tolerance",
    ),
    (
        "minimum-time-tolerance-negative",
        lambda: ot.minimum_time(problem(), tf_tolerance=-0.1),
        ValueError,
        "tf_tolerance",
    ),
    (
        "minimum-time-tolerance-nan",
        lambda: ot.minimum_time(problem(), tf_tolerance=NAN),
        ValueError,
        "tf_tolerance",
    ),
    ("minimum-time-tolerance-str", lambda: ot.minimum_time(problem(), tf_tolerance="x"), TypeError, "tf_tolerance"),
    ("minimum-time-unknown-keyword", lambda: ot.minimum_time(problem(), tol=1e-3), TypeError, "tol"),
    (
        "minimum-time-bad-options",
        lambda: ot.minimum_time(problem(), options=ot.Options(verbosity=99)),
        ValueError,
        "verbosity",
    ),
    (
        "minimum-time-bad-problem",
        lambda: ot.minimum_time(with_attr(problem(), degree=2)),
        ValueError,
        "degree",
    ),
    # ---- Trajectory ----
    ("trajectory-str", lambda: ot.Trajectory("abc", "abc", 1.0), TypeError, "x_coeffs"),
    ("trajectory-None", lambda: ot.Trajectory(None, None, 1.0), TypeError, "x_coeffs"),
    ("trajectory-2d", lambda: ot.Trajectory(np.zeros((2, 2)), np.zeros((2, 2)), 1.0), ValueError, "x_coeffs"),
    ("trajectory-y-str", lambda: ot.Trajectory([0.0, 1.0], "ab", 1.0), TypeError, "y_coeffs"),
    (
        "trajectory-length-mismatch",
        lambda: ot.Trajectory(np.zeros(3), np.zeros(4), 1.0),
        ValueError,
        "y_coeffs",
    ),
    ("trajectory-empty", lambda: ot.Trajectory(np.zeros(0), np.zeros(0), 1.0), ValueError, "y_coeffs"),
    (
        "trajectory-nan",
        lambda: ot.Trajectory(np.full(3, NAN), np.zeros(3), 1.0),
        ValueError,
        "x_coeffs, y_coeffs",
    ),
    (
        "trajectory-inf",
        lambda: ot.Trajectory(np.zeros(3), np.full(3, -INF), 1.0),
        ValueError,
        "x_coeffs, y_coeffs",
    ),
    ("trajectory-tf-zero", lambda: ot.Trajectory(np.zeros(3), np.zeros(3), 0.0), ValueError, "tf"),
    ("trajectory-tf-negative", lambda: ot.Trajectory(np.zeros(3), np.zeros(3), -1.0), ValueError, "tf"),
    ("trajectory-tf-nan", lambda: ot.Trajectory(np.zeros(3), np.zeros(3), NAN), ValueError, "tf"),
    ("trajectory-tf-inf", lambda: ot.Trajectory(np.zeros(3), np.zeros(3), INF), ValueError, "tf"),
    ("trajectory-tf-str", lambda: ot.Trajectory(np.zeros(3), np.zeros(3), "1"), TypeError, "tf"),
    ("trajectory-position-str", lambda: line().position("x"), TypeError, "t"),
    ("trajectory-position-2d", lambda: line().position(np.zeros((2, 2))), ValueError, "t"),
    ("trajectory-velocity-None", lambda: line().velocity(None), TypeError, "t"),
    ("trajectory-acceleration-bool", lambda: line().acceleration(True), TypeError, "t"),
    ("certificate-index-str", lambda: ot.certify(problem(), line())["0"], TypeError, "index"),
    ("certificate-feasible-str", lambda: ot.certify(problem(), line()).feasible("0"), TypeError, "tolerance"),
    # ---- free functions ----
    ("certify-str", lambda: ot.certify(problem(), "trajectory"), TypeError, "trajectory"),
    ("certify-problem-None", lambda: ot.certify(None, line()), TypeError, "problem"),
    ("trajectory-cost-str", lambda: ot.trajectory_cost("problem", line()), TypeError, "problem"),
    ("peak-norm-k-str", lambda: ot.peak_norm(line(), "1"), TypeError, "k"),
    ("paper-scenario-0", lambda: ot.paper_scenario(0), ValueError, "number"),
    ("paper-scenario-3", lambda: ot.paper_scenario(3), ValueError, "number"),
    ("paper-scenario-negative", lambda: ot.paper_scenario(-1), ValueError, "number"),
    ("paper-scenario-str", lambda: ot.paper_scenario("1"), TypeError, "number"),
    ("options-max-time-zero", lambda: solve_with(max_time=0.0), ValueError, "max_time"),
    ("options-max-time-negative", lambda: solve_with(max_time=-1.0), ValueError, "max_time"),
    ("options-max-time-nan", lambda: solve_with(max_time=NAN), ValueError, "max_time"),
    ("options-max-time-str", lambda: ot.Options(max_time="1s"), TypeError, "max_time"),
]


@pytest.mark.parametrize("call, exception, field", [pytest.param(*c[1:], id=c[0]) for c in MISUSE])
def test_misuse_raises_naming_the_field(call, exception, field):
    with pytest.raises(exception) as info:
        call()
    assert re.match(rf"^{re.escape(field)}: ", str(info.value)), str(info.value)


# Valid inputs, some unusual: accepted, and a solve returns a status (most solve).
ACCEPTED = [
    ("start-at-rest-2-values", lambda: problem(start=(0.0, 0.0))),
    ("start-int-array", lambda: problem(start=np.array([0, 0]))),
    ("start-numpy-float32", lambda: problem(start=np.zeros(4, dtype=np.float32))),
    ("obstacles-empty-list", lambda: problem(obstacles=[])),
    ("obstacles-numpy-array", lambda: problem(obstacles=np.array([[0.3, 0.4, 0.1]]))),
    ("obstacles-empty-array", lambda: problem(obstacles=np.zeros((0, 3)))),
    ("obstacles-Obstacle-objects", lambda: problem(obstacles=[ot.Obstacle(0.3, 0.4, 0.1)])),
    (
        "obstacles-mixed",
        lambda: problem(obstacles=[ot.Obstacle(0.3, 0.4, 0.1), [5, 5, 0.1], np.array([6, 6, 0.1])]),
    ),
    ("obstacles-tuple-of-tuples", lambda: problem(obstacles=((0.3, 0.4, 0.1),))),
    ("obstacle-touching-start", lambda: problem(obstacles=[(0.1, 0.0, 0.1)])),
    ("obstacle-touching-goal", lambda: problem(obstacles=[(1.0, 1.2, 0.2)])),
    ("obstacles-identical", lambda: problem(obstacles=[(0.3, 0.4, 0.1)] * 5)),
    ("vmax-inf", lambda: problem(vmax=INF)),
    ("limits-None", lambda: problem(vmax=None, amax=None)),
    ("Q-int-array", lambda: problem(Q=np.eye(4, dtype=int))),
    ("Q-nested-list", lambda: problem(Q=np.eye(4).tolist())),
    ("Q-float32", lambda: problem(Q=np.eye(4, dtype=np.float32))),
    ("R-nested-tuple", lambda: problem(R=((1, 0), (0, 2)))),
    ("tf-numpy-scalars", lambda: problem(tf=np.float32(3.0), vmax=np.int64(1), amax=np.array(1.5))),
    ("degree-numpy-int", lambda: problem(degree=np.int64(5))),
    ("Q-fortran-order", lambda: problem(Q=np.asfortranarray(np.diag([1.0, 2.0, 3.0, 4.0])))),
    ("Q-zero", lambda: problem(Q=np.zeros((4, 4)))),
    ("Q-rounding-asymmetry", lambda: problem(Q=np.eye(4) + np.triu(np.full((4, 4), 1e-17), 1))),
    ("R-int-array", lambda: problem(R=np.eye(2, dtype=int))),
    ("degree-4", lambda: problem(degree=4)),
    ("degree-32", lambda: problem(degree=32, obstacles=[])),
]


@pytest.mark.parametrize("make", [pytest.param(c[1], id=c[0]) for c in ACCEPTED])
def test_unusual_valid_problem_is_accepted_and_solves(make):
    p = make()
    r = ot.solve(p)
    assert r.success, (r.status, r.message, list(r.certificate))


def test_array_likes_are_accepted_everywhere():
    # A setter converts as the constructor does: lists, tuples, int arrays, 2 or 4 state values.
    p = problem()
    p.start, p.goal = (0, 0.5), [1, 1, 0, 0]
    p.Q, p.R = np.diag([1, 2, 3, 4]).tolist(), ((2, 0), (0, 2))
    p.obstacles = [(0.3, 0.4, 0.1), ot.Obstacle(5, 5, 0.1)]
    p.vmax, p.amax, p.tf, p.degree = None, None, 3, np.int32(6)
    q = ot.Problem(
        start=(0, 0.5),
        goal=[1, 1, 0, 0],
        Q=np.diag([1, 2, 3, 4]).tolist(),
        R=((2, 0), (0, 2)),
        obstacles=np.array([[0.3, 0.4, 0.1], [5, 5, 0.1]]),
        tf=3,
        degree=6,
    )
    assert p.to_json() == q.to_json()
    np.testing.assert_array_equal(p.start, [0, 0.5, 0, 0])
    assert p.vmax == p.amax == INF
    p.obstacles = np.zeros((0, 3))
    assert p.obstacles == ()
    assert ot.solve(p, initial_guess=([0, 1, 0, 0, 0], (0, 0, 0, 0, 0))).success
    # Obstacles as dicts, as scenario files write them; a bad entry is named by its path.
    p.obstacles = [{"x": 0.3, "y": 0.4, "radius": 0.1}, (5, 5, 0.1)]
    assert p.obstacles == (ot.Obstacle(0.3, 0.4, 0.1), ot.Obstacle(5, 5, 0.1))
    with pytest.raises(TypeError, match=r"^obstacles\[0\]\.radius: "):
        p.obstacles = [{"x": 0.3, "y": 0.4, "radius": "big"}]
    with pytest.raises(TypeError, match=r"^obstacles\[0\]\.r: "):
        p.obstacles = [{"x": 0.3, "y": 0.4, "r": 0.1}]


def test_getters_are_copies_that_refuse_edits_in_place():
    # Fields are values: what a getter returns is a copy, and an edit that would only change the
    # copy raises instead of being lost. A field changes by assignment.
    p = problem()
    with pytest.raises(ValueError, match="read-only"):
        p.start[0] = 0.5
    with pytest.raises(ValueError, match="read-only"):
        p.Q[0, 0] = 2.0
    with pytest.raises(AttributeError):
        p.obstacles.append((2, 2, 0.1))
    with pytest.raises(AttributeError):
        p.obstacles[0].radius = 0.2
    assert p.start[0] == 0.0 and p.Q[0, 0] == 1.0 and p.obstacles == (ot.Obstacle(0.3, 0.4, 0.1),)
    p.obstacles = [*p.obstacles, (2, 2, 0.1)]
    p.start = (0.5, 0.0)
    assert len(p.obstacles) == 2 and p.start[0] == 0.5
    # Obstacles are frozen values: equal by their fields, hashable.
    assert ot.Obstacle(1, 2, 3) == ot.Obstacle(x=1.0, y=2.0, radius=3.0) != ot.Obstacle(1, 2, 4)
    assert len({ot.Obstacle(1, 2, 3), ot.Obstacle(1, 2, 3)}) == 1


def test_solve_takes_search_as_str_or_enum_and_a_fixed_degree():
    p = problem()
    assert ot.solve(p, search=ot.Search.local).cost == ot.solve(p, search="local").cost
    r = ot.solve(p, degree=6)
    assert r.success and r.trajectory.degree == 6 and p.degree == 4  # the problem is not changed
    assert ot.solve(p, None, None, degree=np.int64(5)).trajectory.degree == 5
    # Options.search takes the same strings, in the constructor and the setter.
    assert ot.Options(search="global").search == ot.Search.global_
    assert with_attr(ot.Options(), search="local").search == ot.Search.local


def test_trajectory_takes_sequences_and_times_of_any_real_type():
    t = ot.Trajectory([0, 1], (0.0, 2.0), 2)
    np.testing.assert_array_equal(t.x_coeffs, [0.0, 1.0])
    for at in (1, 1.0, np.float32(1.0), np.array(1.0)):
        np.testing.assert_allclose(t.position(at), [1.0, 2.0])
    np.testing.assert_allclose(t.velocity([0, 1]), [[1.0, 2.0], [1.0, 2.0]])
    c = ot.certify(ot.Problem(start=(0, 0, 1, 2), goal=(2, 4, 1, 2), tf=2.0, vmax=3.0), t)
    assert c[-1].name == c[len(c) - 1].name and c.feasible(np.float64(1e-9))


# Valid but extreme: no exception, no crash, a Status; the certificate has an entry per constraint.
EXTREME = [
    # At the bounds of the documented magnitudes (Problem: 1e-9..1e9 SI, tf 1e-3..1e6 s).
    ("tf-1e6", lambda: ot.solve(problem(tf=1e6, vmax=None, amax=None))),
    ("tf-1e-3", lambda: ot.solve(problem(tf=1e-3, vmax=None, amax=None))),
    ("Q-1e9", lambda: ot.solve(problem(Q=np.eye(4) * 1e9))),
    ("R-1e9", lambda: ot.solve(problem(R=np.eye(2) * 1e9))),
    ("R-1e-300", lambda: ot.solve(problem(R=np.eye(2) * 1e-300))),
    ("start-1e9-from-origin", lambda: ot.solve(problem(start=(1e9, 0.0), goal=(1e9, 1.0), obstacles=[]))),
    ("goal-1e9-away", lambda: ot.solve(problem(goal=(1e9, 0.0), obstacles=[], vmax=None, amax=None))),
    ("vmax-1e-9", lambda: ot.solve(problem(vmax=1e-9))),
    ("radius-1e-9", lambda: ot.solve(problem(obstacles=[(5.0, 5.0, 1e-9)]))),
    ("centre-1e9", lambda: ot.solve(problem(obstacles=[(1e9, 0.0, 1.0)]))),
    ("max-iterations-0", lambda: solve_with(max_iterations=0)),
    ("minima-30", lambda: solve_with(minima_per_constraint=30)),
    ("max-auto-degree-1e6-without-auto", lambda: solve_with(max_auto_degree=10**6)),
    ("threads-1e6", lambda: ot.solve_many([problem(), problem()], threads=10**6)[1]),
    ("solve-many-empty", lambda: (ot.solve_many([]) == []) and ot.solve(problem())),
    (
        "guess-shorter-than-degree",
        lambda: ot.solve(problem(degree=8), initial_guess=(np.zeros(2), np.zeros(2))),
    ),
    ("guess-empty", lambda: ot.solve(problem(), initial_guess=(np.zeros(0), np.zeros(0)))),
    ("guess-1e10", lambda: ot.solve(problem(), initial_guess=(np.full(5, 1e10), np.zeros(5)))),
    ("verbosity-0-and-12", lambda: solve_with(verbosity=0)),
    ("global-search-no-obstacles", lambda: ot.solve(problem(obstacles=[]), search="global")),
    (
        "auto-degree-max-degree-32",
        lambda: ot.solve(problem(), options=ot.Options(auto_degree=True, max_auto_degree=32)),
    ),
]


@pytest.mark.parametrize("call", [pytest.param(c[1], id=c[0]) for c in EXTREME])
def test_extreme_valid_input_returns_a_status(call):
    r = call()
    assert r.status in ot.Status.__members__.values()
    assert r.success == (r.status == ot.Status.solved)
    if r.success:
        assert r.certificate.feasible()


def test_trajectory_edge_cases():
    t = line(v=2.0, n=2, tf=3.0)
    assert np.isnan(t.position(NAN)).all()  # a polynomial: NaN in, NaN out
    np.testing.assert_allclose(t.position(10.0), [20.0, 0.0])  # defined outside [0, tf]
    assert ot.peak_norm(t, 1) == pytest.approx(2.0)
    assert ot.peak_norm(t, 100) == 0.0
    one = ot.Trajectory(np.ones(1), np.ones(1), 3.0)  # degree 0 is a valid trajectory
    assert one.degree == 0
    assert ot.trajectory_cost(ot.Problem(goal=(1, 1), tf=3.0), one) == pytest.approx(3.0)


def test_trajectory_of_degree_1000_is_fine():
    started = time.perf_counter()
    t = ot.Trajectory(np.r_[0.0, 1.0, np.zeros(999)], np.zeros(1001), 2.0)
    assert t.degree == 1000
    np.testing.assert_allclose(t.velocity(1.0), [1.0, 0.0], atol=1e-12)
    assert time.perf_counter() - started < 5.0


def test_200_far_obstacles_solve_quickly():
    rng = np.random.default_rng(0)
    obstacles = np.c_[rng.uniform(5, 50, 200), rng.uniform(5, 50, 200), np.full(200, 0.01)]
    started = time.perf_counter()
    r = ot.solve(ot.Problem(goal=(1, 1), tf=3.0, obstacles=obstacles))
    elapsed = time.perf_counter() - started
    assert r.success and len(r.certificate) == 200
    assert elapsed < 20.0, elapsed


# ---- effort and overflow: inputs that once hung, exhausted memory or overflowed, each now bounded ------


def in_subprocess(code, timeout):
    """(returncode or None on timeout, stdout+stderr, seconds) of `code` run by this Python."""
    started = time.perf_counter()
    try:
        out = subprocess.run(
            [sys.executable, "-c", textwrap.dedent(code)],
            capture_output=True,
            text=True,
            timeout=timeout,
            check=False,
        )
        return out.returncode, out.stdout + out.stderr, time.perf_counter() - started
    except subprocess.TimeoutExpired:
        return None, "", time.perf_counter() - started


def test_ten_thousand_obstacles_solve_or_fail_clearly():
    code = """
        import time, numpy as np, omnitraj as ot
        rng = np.random.default_rng(0)
        n = 10_000
        obs = np.c_[rng.uniform(5, 50, n), rng.uniform(5, 50, n), np.full(n, 0.01)]
        t = time.perf_counter()
        try:
            r = ot.solve(ot.Problem(goal=(1, 1), tf=3.0, obstacles=obs), options=ot.Options(diagnose=False))
            print("STATUS", r.status, "|", r.message, "|", round(time.perf_counter() - t, 1))
        except ValueError as e:
            print("VALUEERROR", e)
    """
    # Once numerical_error (the dense KKT factorization of 2 * 10^4 constraints ran out of memory);
    # LinearSolver.automatic hands it to MUMPS: about 3 s.
    rc, out, seconds = in_subprocess(code, timeout=60)
    assert rc == 0, f"no answer in {seconds:.0f} s (rc {rc}): {out[-500:]}"
    assert "STATUS solved" in out, out


def test_minimum_time_with_tolerance_below_rounding_returns():
    code = """
        import omnitraj as ot
        p = ot.Problem(goal=(1.0, 1.0), tf=3.0, obstacles=[(0.3, 0.4, 0.1)], vmax=1.0, amax=1.5)
        try:
            m = ot.minimum_time(p, tf_tolerance=1e-16)
            print("TF", m.tf)
        except ValueError as e:
            print("VALUEERROR", e)
    """
    # A check that it ends, not a timing: about 1 s on a quiet machine (tolerance=1e-15 too), but
    # 2.6 s and once more than 3 s on a loaded 2-core one, so the bound is 15 s, which a bisection
    # that never ends still exceeds.
    rc, out, seconds = in_subprocess(code, timeout=15)
    assert rc == 0, f"no answer in {seconds:.0f} s"
    assert "TF" in out or "VALUEERROR tf_tolerance" in out, out


def test_trajectory_with_a_million_coefficients_fails_fast():
    code = """
        import numpy as np, omnitraj as ot
        try:
            ot.Trajectory(np.zeros(10**6), np.zeros(10**6), 1.0)
            print("BUILT")
        except (ValueError, MemoryError) as e:
            print("ERROR", type(e).__name__, e)
    """
    rc, _, seconds = in_subprocess(code, timeout=3)  # 10^3 coefficients take 0.01 s
    assert rc == 0, f"no answer in {seconds:.0f} s"


BEYOND_RANGE = [
    # Finite and of the right sign, but their squares (or powers of tf) over- or underflow: rejected
    # by validation, naming the field, where they once came back as numerical_error.
    ("vmax-1e300", {"vmax": 1e300}, "vmax"),
    ("amax-1e300", {"amax": 1e300}, "amax"),
    ("vmax-1e-300", {"vmax": 1e-300}, "vmax"),
    ("radius-1e-200", {"obstacles": [(5.0, 5.0, 1e-200)]}, "obstacles[0].radius"),
    ("radius-1e10", {"obstacles": [(5.0, 5.0, 1e10)]}, "obstacles[0].radius"),
    ("centre-1e300", {"obstacles": [(1e300, 1e300, 1.0)]}, "obstacles[0]"),
    ("centre-1e10", {"obstacles": [(1e10, 0.0, 1.0)]}, "obstacles[0]"),
    ("tf-1e-300", {"tf": 1e-300, "vmax": None, "amax": None}, "tf"),
    ("tf-1e308", {"tf": 1e308, "vmax": None, "amax": None}, "tf"),
    ("tf-1e200", {"tf": 1e200}, "tf"),
    ("Q-1e300", {"Q": np.eye(4) * 1e300}, "Q"),
    ("R-1e300", {"R": np.eye(2) * 1e300}, "R"),
    ("start-1e15", {"start": (1e15, 0.0), "goal": (1e15, 1.0), "obstacles": []}, "start"),
    ("goal-1e100", {"goal": (1e100, 0.0), "obstacles": []}, "goal"),
    ("goal-speed-1e10", {"goal": (1.0, 1.0, 1e10, 0.0)}, "goal"),
]


@pytest.mark.parametrize("changes, field", [pytest.param(c[1], c[2], id=c[0]) for c in BEYOND_RANGE])
def test_magnitudes_beyond_the_documented_range_name_the_field(changes, field):
    with pytest.raises(ValueError, match="^" + re.escape(field) + ": "):
        problem(**changes)


@pytest.mark.parametrize(
    "call, field",
    [
        pytest.param(
            lambda: ot.solve(problem(), initial_guess=(np.full(5, 1e300), np.zeros(5))), "initial_x", id="guess-1e300"
        ),
        pytest.param(
            lambda: ot.solve(problem(start=(1e300, 0.0), goal=(1e300, 1.0), obstacles=[])), "start", id="start-1e300"
        ),
    ],
)
def test_inputs_whose_squares_overflow_name_the_field(call, field):
    # These once let "colleague matrix eigenvalues did not converge" (a RuntimeError) escape.
    with pytest.raises(ValueError, match="^" + field + ": "):
        call()


def test_certificate_of_an_overflowing_trajectory_proves_nothing():
    # Squares of 1e200 overflow: no extremum can be computed, the margins are NaN, never feasible.
    t = ot.Trajectory(np.array([0.0, 0.0, 1e200, -1e200, 1e180]), np.zeros(5), 1.0)
    c = ot.certify(problem(goal=(1e-200, 0.0), vmax=None, amax=None), t)
    assert not c.feasible()
    assert np.isnan(c.worst().relative_margin)
    assert np.isnan(ot.peak_norm(t, 1))


def test_huge_minima_per_constraint_solves_promptly_or_is_rejected():
    code = """
        import omnitraj as ot
        p = ot.Problem(goal=(1.0, 1.0), tf=3.0, obstacles=[(0.3, 0.4, 0.1)], vmax=1.0, amax=1.5)
        try:
            print("STATUS", ot.solve(p, options=ot.Options(minima_per_constraint=10**6)).status)
        except ValueError as e:
            print("VALUEERROR", e)
    """
    rc, out, seconds = in_subprocess(code, timeout=3)
    assert rc == 0, f"no answer in {seconds:.0f} s"
    assert "STATUS solved" in out or "VALUEERROR minima_per_constraint" in out, out


def test_peak_norm_negative_order_raises():
    with pytest.raises(ValueError, match="^k: "):
        ot.peak_norm(line(), -1)


def test_certify_with_a_trajectory_of_another_duration():
    p = ot.Problem(goal=(2.0, 0.0), tf=1.0, vmax=1.5)
    t = line(v=1.0, tf=2.0)  # x = t, speed 1 for 2 s
    try:
        c = ot.certify(p, t)
    except ValueError as e:
        assert str(e).startswith("tf"), e
        return
    assert c[0].name == "velocity"
    assert c[0].relative_margin == pytest.approx(1.0 - 1.0 / 1.5**2, abs=1e-12)


@pytest.mark.parametrize("limit", [None, INF], ids=["none", "inf"])
def test_no_limit_is_none_or_infinity(limit):
    p = problem(vmax=limit, amax=limit)
    assert (p.vmax, p.amax) == (INF, INF)
    r = ot.solve(p)
    assert r.success
    assert [c.name for c in r.certificate] == ["obstacle 0"]


def test_invalid_input_is_a_value_error_that_names_its_field():
    with pytest.raises(ot.InvalidInput) as info:
        problem(obstacles=[(0.5, 0.5, 0.1), (0.7, 0.7, -1.0)])
    assert isinstance(info.value, ValueError)
    assert info.value.field == "obstacles[1].radius"
    assert str(info.value) == f"{info.value.field}: {info.value.reason}"
    with pytest.raises(ot.InvalidInput) as info:
        ot.peak_norm(line(), -1)  # the light layer's functions raise it too
    assert info.value.field == "k"


@pytest.mark.parametrize(
    "call, old, new",
    [
        (lambda: ot.Options(threads=2), "threads", "search_threads"),
        (lambda: ot.Options(max_degree=20), "max_degree", "max_auto_degree"),
        (lambda: ot.minimum_time(problem(), tolerance=1e-2), "tolerance", "tf_tolerance"),
    ],
    ids=["threads", "max_degree", "minimum_time-tolerance"],
)
def test_renamed_keywords_still_work_with_a_deprecation_warning(call, old, new):
    with pytest.warns(DeprecationWarning, match=rf"{old}=\.\.\.\) is deprecated: use {new}"):
        value = call()
    if isinstance(value, ot.Options):
        assert getattr(value, new) in (2, 20)
        with pytest.warns(DeprecationWarning, match=f"{old} is deprecated: use {new}"):
            assert getattr(value, old) == getattr(value, new)


def test_renamed_keyword_given_with_its_new_name_is_refused():
    with pytest.warns(DeprecationWarning), pytest.raises(TypeError, match="^search_threads: given twice"):
        ot.Options(threads=2, search_threads=3)


@pytest.mark.parametrize(
    "make, code, index",
    [
        (lambda: problem(obstacles=[(0.05, 0.0, 0.1)]), "start_inside_obstacle", 0),
        (lambda: problem(obstacles=[(2, 2, 0.1), (1.0, 1.05, 0.1)]), "goal_inside_obstacle", 1),
        (lambda: with_attr(problem(), obstacles=[ot.Obstacle(0, 0, 0.1)]), "start_inside_obstacle", 0),
        (lambda: problem(obstacles=[(0.25, 0.0, 0.1)], robot_radius=0.2), "start_inside_obstacle", 0),
    ],
    ids=["start", "goal", "set-after-construction", "grown-by-the-robot"],
)
def test_an_end_inside_an_obstacle_is_an_outcome_not_misuse(make, code, index):
    # In a control loop an obstacle that moves onto the robot must not throw: the problem is valid
    # input, proven infeasible at once, the hint naming the obstacle.
    r = ot.solve(make())
    assert r.status == "infeasible" and r.iterations == 0
    (proof,) = [h for h in r.hints if h.code == code]
    assert proof.code.is_proof and proof.value == index and f"obstacle {index}" in proof.message
