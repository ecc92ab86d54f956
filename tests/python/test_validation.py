"""Invalid input raises ValueError, and its message starts with the offending field's name."""

import re

import numpy as np
import omnitraj as ot
import pytest

NAN, INF = float("nan"), float("inf")
BASE = {
    "goal": (1.0, 1.0),
    "tf": 3.0,
    "obstacles": [(0.3, 0.4, 0.1), (0.7, 0.75, 0.1)],
    "vmax": 1.0,
    "amax": 1.5,
}
# Options take any values; they are checked against the problem when solving.
ZERO_TOLERANCE = ot.Options(tolerance=0)
NEGATIVE_ITERATIONS = ot.Options(max_iterations=-1)


def problem(**changes):
    return ot.Problem(**{**BASE, **changes})


def solve(**kwargs):
    return ot.solve(problem(), **kwargs)


INVALID = [
    pytest.param("tf", lambda: problem(tf=0.0), id="tf-zero"),
    pytest.param("tf", lambda: problem(tf=-1.0), id="tf-negative"),
    pytest.param("tf", lambda: problem(tf=NAN), id="tf-nan"),
    pytest.param("tf", lambda: problem(tf=INF), id="tf-inf"),
    pytest.param("degree", lambda: problem(degree=3), id="degree-3"),
    pytest.param("degree", lambda: problem(degree=33), id="degree-33"),
    pytest.param("obstacles[0].radius", lambda: problem(obstacles=[(0.5, 0.5, 0.0)]), id="radius-zero"),
    pytest.param("obstacles[0].radius", lambda: problem(obstacles=[(0.5, 0.5, -0.1)]), id="radius-negative"),
    pytest.param("vmax", lambda: problem(vmax=0.0), id="vmax-zero"),
    pytest.param("vmax", lambda: problem(vmax=-1.0), id="vmax-negative"),
    pytest.param("vmax", lambda: problem(vmax=NAN), id="vmax-nan"),
    pytest.param("amax", lambda: problem(amax=0.0), id="amax-zero"),
    pytest.param("amax", lambda: problem(amax=-1.0), id="amax-negative"),
    pytest.param("amax", lambda: problem(amax=NAN), id="amax-nan"),
    pytest.param("Q", lambda: problem(Q=np.eye(4) + np.triu(np.full((4, 4), 0.1), 1)), id="Q-not-symmetric"),
    pytest.param("Q", lambda: problem(Q=np.diag([1.0, 1.0, 1.0, -0.1])), id="Q-not-psd"),
    pytest.param("R", lambda: problem(R=np.diag([1.0, 0.0])), id="R-singular"),
    pytest.param("R", lambda: problem(R=-np.eye(2)), id="R-negative"),
    pytest.param("obstacles[0]", lambda: problem(obstacles=[(0.05, 0.0, 0.1)]), id="start-inside-obstacle"),
    pytest.param(
        "obstacles[1]",
        lambda: problem(obstacles=[(0.5, 0.5, 0.1), (1.0, 1.05, 0.1)]),
        id="goal-inside-obstacle",
    ),
    pytest.param("start", lambda: problem(start=(NAN, 0.0)), id="start-nan"),
    pytest.param("start", lambda: problem(start=(0.0, 0.0, INF, 0.0)), id="start-inf"),
    pytest.param("goal", lambda: problem(goal=(1.0, NAN)), id="goal-nan"),
    pytest.param("goal", lambda: problem(goal=(1.0, 1.0, 0.0, -INF)), id="goal-inf"),
    pytest.param(
        "obstacles[1]", lambda: problem(obstacles=[(0.5, 0.5, 0.1), (NAN, 0.5, 0.1)]), id="obstacle-nan"
    ),
    pytest.param("obstacles[0]", lambda: problem(obstacles=[(0.5, INF, 0.1)]), id="obstacle-inf"),
    pytest.param(
        "obstacles[0].radius", lambda: problem(obstacles=[(0.5, 0.5, NAN)]), id="obstacle-radius-nan"
    ),
    pytest.param(
        "obstacles[0].radius", lambda: problem(obstacles=[(0.5, 0.5, INF)]), id="obstacle-radius-inf"
    ),
    pytest.param("start", lambda: problem(start=(0.0, 0.0, 0.0)), id="start-3-values"),
    pytest.param("obstacles[0]", lambda: problem(obstacles=[(0.5, 0.5)]), id="obstacle-2-values"),
    pytest.param(
        "initial_x", lambda: solve(initial_guess=(np.zeros(6), np.zeros(5))), id="initial-x-too-long"
    ),
    pytest.param(
        "initial_y", lambda: solve(initial_guess=(np.zeros(5), np.zeros(6))), id="initial-y-too-long"
    ),
    pytest.param("tolerance", lambda: solve(options=ZERO_TOLERANCE), id="options-tolerance-zero"),
    pytest.param(
        "max_iterations", lambda: solve(options=NEGATIVE_ITERATIONS), id="options-max-iterations-negative"
    ),
    pytest.param("number", lambda: ot.paper_scenario(3), id="paper-scenario-3"),
]


@pytest.mark.parametrize("field, call", INVALID)
def test_invalid_input_raises_value_error_naming_the_field(field, call):
    with pytest.raises(ValueError, match=rf"^{re.escape(field)}: "):
        call()


@pytest.mark.parametrize("limit", [None, INF], ids=["none", "inf"])
def test_no_limit_is_none_or_infinity(limit):
    p = problem(vmax=limit, amax=limit)
    assert (p.vmax, p.amax) == (INF, INF)
    r = ot.solve(p)
    assert r.success
    assert [c.name for c in r.certificate] == ["obstacle 0", "obstacle 1"]
