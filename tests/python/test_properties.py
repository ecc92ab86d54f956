"""Property tests over random problems (hypothesis): every solve returns a status, and every success
is a true solution by an independent high-precision check (reference.py).

Problems: start and goal anywhere (at the origin, near it, up to 1e3 m away), at rest or moving;
start-goal distances 1e-3..1e3 m; tf 1e-2..1e3 s; 0..32 obstacles of radius 1e-3..10 m on the path,
overlapping each other, touching the start or the goal (radius = the distance), covering one (an
outcome: proven infeasible), or far away; vmax, amax unset (None) or at
a random multiple of the problem's natural speed and acceleration (active, inactive, or too tight);
degree 4..24; Q a random PSD matrix (full, low rank, zero or identity), R a random PD matrix.

For every case:
* no exception and no crash; a Status; Result.iterations within the iteration limit (the
  library tries at most four starting points, each limited to Options.max_iterations);
* success: Certificate.feasible(), and an independent mpmath check of every constraint over
  [0, tf] (relative 1e-9 of r^2, vmax^2, amax^2) and of the eight boundary conditions (1e-9 of
  the problem size), each with the allowance for the rounding of the output coefficients
  documented in reference.py; Result.x_coeffs agree with the library's own r.trajectory to
  their rounding; where they agree to 1e-12 of the problem size, the certificate's margins match
  the reference minima (1e-9 relative, plus 1e-10 of the margin itself);
* failure: a certificate with an entry per constraint, and (Options.diagnose, the default) at
  least one well-formed hint: a "violated_constraint" hint for every violated constraint, the
  limit that stopped a max_iterations or time_limit status, and "no_plain_reason" (counted) where
  nothing else can be shown; the status is "infeasible" exactly where a hint is a proof.

Environment: OMNITRAJ_CASES (default 20) examples of the main test (a quarter and an eighth of
that for the other two); OMNITRAJ_SEED (default: derandomized) seeds hypothesis;
OMNITRAJ_MAX_ITERATIONS (60) and OMNITRAJ_MAX_TIME (3 s, Options.max_time) bound each solve;
OMNITRAJ_ENGINE (auto) chooses its engine;
OMNITRAJ_REPORT=path writes the statistics as JSON; OMNITRAJ_SWEEP=1 records failing cases and goes
on instead of stopping at the first; OMNITRAJ_PROGRESS=path logs every case before it is solved
(a crash leaves its case behind); OMNITRAJ_SHRINK=1 lets hypothesis shrink a failure (slow).
A long sweep (1000 cases: about a minute, two with OMNITRAJ_ENGINE=ipopt):

    OMNITRAJ_SWEEP=1 OMNITRAJ_CASES=1000 OMNITRAJ_SEED=20261213 OMNITRAJ_REPORT=/tmp/sweep.json \
        pytest tests/python/test_properties.py -k cleanly -s
"""

from __future__ import annotations

import collections
import json
import math
import os
import time
import warnings

import numpy as np
import omnitraj as ot
import pytest
import reference as ref
from conftest import problem_like
from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis import strategies as st

# hypothesis's pytest plugin imports its patch writer (and libcst, which warns about
# mypy_extensions.TypedDict) only when a test fails, which the project's filterwarnings = error
# turns into an INTERNALERROR hiding the failure: import it here, quietly, once.
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    try:
        import hypothesis.extra._patching  # noqa: F401
    except ImportError:
        pass

CASES = int(os.environ.get("OMNITRAJ_CASES", "20"))
SEED = os.environ.get("OMNITRAJ_SEED")
# Shrinking re-solves a failing case hundreds of times (minutes); each failure message carries a
# reproducer (reference.describe_problem) instead. OMNITRAJ_SHRINK=1 turns it on.
SHRINK = os.environ.get("OMNITRAJ_SHRINK") == "1"
# OMNITRAJ_SWEEP=1: record failing cases (in the report) and go on, instead of stopping at the first.
SWEEP = os.environ.get("OMNITRAJ_SWEEP") == "1"
MAX_ITERATIONS = int(os.environ.get("OMNITRAJ_MAX_ITERATIONS", "60"))
# A wall-time bound per solve (Options.max_time), so that one hard case
# cannot stall the suite; a solve stopped by it has Status.time_limit and is checked as a failure.
MAX_TIME = float(os.environ.get("OMNITRAJ_MAX_TIME", "3"))
MAX_STARTS = 4  # StartingPoints: pushed, straight, bent left, bent right
# OMNITRAJ_ENGINE: the local NLP engine of every solve (Options.engine; default "auto").
ENGINE = os.environ.get("OMNITRAJ_ENGINE", "auto")
HINT_CODES = set(ot.HintCode.__members__)
STATUS_HINTS = {"max_iterations": "iteration_limit", "time_limit": "time_limit"}
STATS = collections.Counter()
FAILURES: list[str] = []  # false "solved": reproducers
FAILED_CASES: list[dict] = []  # OMNITRAJ_SWEEP: every case that failed a property
TIMES: list[float] = []


def progress(line):
    """OMNITRAJ_PROGRESS=path: append a line and sync it (a crash then leaves its case behind)."""
    path = os.environ.get("OMNITRAJ_PROGRESS")
    if path:
        with open(path, "a") as f:
            f.write(line + "\n")
            f.flush()
            os.fsync(f.fileno())


def hypothesis_settings(examples):
    def wrap(test):
        test = settings(
            max_examples=examples,
            deadline=None,
            derandomize=SEED is None,
            database=None,
            phases=list(Phase) if SHRINK else [p for p in Phase if p != Phase.shrink],
            suppress_health_check=[
                HealthCheck.too_slow,
                HealthCheck.data_too_large,
                HealthCheck.filter_too_much,
            ],
        )(test)
        if SEED is not None:
            test = seed(int(SEED))(test)
        return test

    return wrap


def log_uniform(lo, hi):
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: 10.0**e)


unit = st.floats(0.0, 1.0)
angle = st.floats(0.0, 2.0 * math.pi)


@st.composite
def psd(draw, size, definite):
    kind = draw(
        st.sampled_from(["identity", "diagonal", "full", "low_rank"] + ([] if definite else ["zero"]))
    )
    scale = draw(log_uniform(1e-3, 1e2))
    if kind == "zero":
        return np.zeros((size, size))
    if kind == "identity":
        return scale * np.eye(size)
    if kind == "diagonal":
        diag = [draw(log_uniform(1e-3, 1.0)) * scale for _ in range(size)]
        if not definite:
            diag = [d if draw(st.booleans()) else 0.0 for d in diag]
        return np.diag(diag)
    rank = size if kind == "full" else draw(st.integers(1, size - 1))
    a = np.array([[draw(st.floats(-1.0, 1.0)) for _ in range(rank)] for _ in range(size)])
    m = a @ a.T
    m = 0.5 * (m + m.T) * scale
    if definite:
        m = m + draw(log_uniform(1e-3, 1.0)) * scale * np.eye(size)
    return m


@st.composite
def problems(draw, max_obstacles=32, max_degree=24):
    distance = draw(log_uniform(1e-3, 1e3))
    tf = draw(log_uniform(1e-2, 1e3))
    where = draw(st.sampled_from(["origin", "near", "far"]))
    if where == "origin":
        start = np.zeros(2)
    elif where == "near":
        start = distance * np.array([draw(st.floats(-1, 1)), draw(st.floats(-1, 1))])
    else:
        start = np.array([draw(st.floats(-1e3, 1e3)), draw(st.floats(-1e3, 1e3))])
    heading = draw(angle)
    goal = start + distance * np.array([math.cos(heading), math.sin(heading)])
    speed = distance / tf
    velocities = []
    for _ in range(2):
        if draw(st.booleans()):
            velocities.append(np.zeros(2))
        else:
            v, a = speed * draw(log_uniform(1e-2, 10.0)), draw(angle)
            velocities.append(v * np.array([math.cos(a), math.sin(a)]))

    chord = goal - start
    normal = np.array([-chord[1], chord[0]]) / distance
    obstacles = []
    count = draw(st.one_of(st.integers(0, 4), st.integers(0, max_obstacles)))
    for _ in range(count):
        kind = draw(st.sampled_from(["path", "path", "big", "overlap", "touch_start", "touch_goal", "far", "cover_end"]))
        radius = draw(log_uniform(1e-3, 10.0))
        if kind in ("path", "big"):
            centre = start + draw(unit) * chord + draw(st.floats(-0.5, 0.5)) * distance * normal
            if kind == "path":  # small beside the distance: a detour exists
                radius = min(radius, distance * draw(log_uniform(0.01, 0.3)))
        elif kind == "overlap" and obstacles:
            x, y, r = obstacles[draw(st.integers(0, len(obstacles) - 1))]
            a = draw(angle)
            centre = np.array([x, y]) + r * draw(unit) * np.array([math.cos(a), math.sin(a)])
        elif kind == "cover_end":  # an end inside: an outcome (proven infeasible), not misuse
            end = start if draw(st.booleans()) else goal
            a = draw(angle)
            centre = end + 0.5 * radius * np.array([math.cos(a), math.sin(a)])
            obstacles.append((float(centre[0]), float(centre[1]), float(radius)))
            continue
        elif kind in ("touch_start", "touch_goal"):
            end = start if kind == "touch_start" else goal
            a = draw(angle)
            centre = end + min(radius, distance * draw(log_uniform(1e-2, 1.0))) * np.array(
                [math.cos(a), math.sin(a)]
            )
            radius = math.inf  # shrunk to the distance below: touching the end exactly
        else:
            a = draw(angle)
            centre = start + distance * draw(log_uniform(3.0, 1e3)) * np.array([math.cos(a), math.sin(a)])
        clearance = min(math.hypot(*(centre - start)), math.hypot(*(centre - goal)))
        radius = min(radius, clearance)
        if not 1e-3 <= radius <= 10.0:  # the radii under test; smaller ones are in test_hostile.py
            continue
        obstacles.append((float(centre[0]), float(centre[1]), float(radius)))

    # Limits at a multiple of what the boundary data need (below 1: often infeasible).
    end_speed = max(math.hypot(*velocities[0]), math.hypot(*velocities[1]))
    need_v = max(speed, end_speed)
    need_a = max(4.0 * distance / tf**2, 6.0 * end_speed / tf)
    factor = st.one_of(log_uniform(2.0, 30.0), log_uniform(0.9, 2.0))  # usually ample, sometimes tight
    vmax = None if draw(st.booleans()) else need_v * draw(factor)
    amax = None if draw(st.booleans()) else need_a * draw(factor)
    return ot.Problem(
        start=(*start, *velocities[0]),
        goal=(*goal, *velocities[1]),
        tf=tf,
        obstacles=obstacles,
        vmax=vmax,
        amax=amax,
        Q=draw(psd(4, definite=False)),
        R=draw(psd(2, definite=True)),
        degree=draw(st.integers(4, max_degree)),
    )


def expected_names(problem):
    return [s.name for s in ref.constraint_specs(problem)]


def check_result(problem, r, options):
    """Every property a Result of a valid problem must have; returns its status name."""
    status = str(r.status)
    assert r.status in ot.Status.__members__.values()
    assert r.success == (r.status == ot.Status.solved)
    # Each start's run of the SQP and, where it fails numerically, Ipopt's from the same start; once
    # Ipopt's last resort (Engine.auto).
    assert 0 <= r.iterations <= (2 * MAX_STARTS + 1) * options.max_iterations, (
        r.iterations,
        ref.describe_problem(problem),
    )
    assert r.trajectory.degree == problem.degree
    assert [c.name for c in r.certificate] == expected_names(problem)
    assert math.isfinite(r.certificate.boundary_error)
    assert all(math.isfinite(c.margin) and math.isfinite(c.time) for c in r.certificate), r.certificate
    if r.success:
        assert not r.hints
        assert r.certificate.feasible(), r.certificate
        assert math.isfinite(r.cost) and r.cost >= -1e-12 * max(1.0, abs(r.cost)), r.cost
        try:
            ref.assert_solution_valid(problem, r.x_coeffs, r.y_coeffs)
        except AssertionError:  # a false "solved": the trajectory returned violates the problem
            FAILURES.append(ref.describe_problem(problem))
            raise
        # The monomial coefficients represent the certified trajectory to their rounding. The
        # library evaluates its Chebyshev series, whose rounding is relative to the series' whole
        # size, sum_k |c_k| <= sum_m |a_m| tf^m (the magnitude at tau = 1), not to the monomial
        # terms at tau: at tau = 0 those are a_0 alone. (Found with seed 777: a path bending away
        # from an obstacle touching the start, a_2 ~ 6e4 in a 5 mm problem, x(0) off by 1.2e-13.)
        e = ref.Reference(r.x_coeffs, r.y_coeffs, problem.tf)
        size = ref.problem_size(problem)
        deviation = 0.0
        for tau in np.linspace(0.0, 1.0, 41):
            lib = r.trajectory.position(tau * problem.tf)
            for axis in (0, 1):
                exact = float(e.derivative_mp(axis, tau, 0))
                bound = ref.ALLOWANCE_FACTOR * ref.EPS * e.magnitude(axis, 1.0, 0) + 1e-12 * size
                assert abs(lib[axis] - exact) <= bound, (tau, axis, lib[axis], exact, bound)
                deviation = max(deviation, abs(lib[axis] - exact) / size)
        checks = {c.name: c for c in ref.check_constraints(problem, r.x_coeffs, r.y_coeffs)}
        STATS["solved, verdict resting on the allowance (allowance > 1e-9)"] += any(
            c.allowance > 1e-9 for c in checks.values()
        )
        # The certificate's margins are the exact minima of the trajectory, where x_coeffs carry it
        # (the certificate is of the library's own Chebyshev form; where the monomials deviate from
        # it, the two are different polynomials and only feasibility above can be compared).
        if deviation > 1e-12:
            STATS["solved, x_coeffs deviate from r.trajectory by > 1e-12 of the size"] += 1
            return status
        for c in r.certificate:
            reference = checks[c.name]
            STATS["certificate entries compared"] += 1
            # Rounding in both evaluations grows with the size of the values, so a margin far
            # from zero (180 at 405 m from the origin) also gets 1e-10 of itself; margins near
            # zero, where feasibility is decided, are held to the absolute bound.
            assert c.relative_margin == pytest.approx(
                reference.value, rel=1e-10, abs=1e-9 + reference.allowance
            ), (c, str(reference))
        return status
    # Failure: a certificate of the trajectory returned, and hints where they can be shown;
    # "infeasible" exactly where the problem's data prove it, a proof among the hints.
    assert status != "solved"
    assert (status == "infeasible") == any(h.code.is_proof for h in r.hints), list(r.hints)
    if status == "uncertified":
        assert not r.certificate.feasible()
    if options.diagnose:
        for h in r.hints:
            assert h.code in HINT_CODES, h
            assert isinstance(h.message, str) and h.message
            assert isinstance(h.value, float)
        violated = {c.name for c in r.certificate if not c.relative_margin >= -1e-9}
        hinted = sum(h.code == "violated_constraint" for h in r.hints)
        assert hinted == len(violated), (violated, list(r.hints))
        assert r.hints, "a failure without a hint"
        if status in STATUS_HINTS:
            assert STATUS_HINTS[status] in {h.code for h in r.hints}, list(r.hints)
        STATS["failures with only no_plain_reason"] += [h.code for h in r.hints] == ["no_plain_reason"]
    return status


@pytest.fixture(scope="module", autouse=True)
def sweep_report():
    started = time.perf_counter()
    yield
    report = {
        "cases": int(sum(v for k, v in STATS.items() if k.startswith("status "))),
        "statuses": {k[7:]: v for k, v in sorted(STATS.items()) if k.startswith("status ")},
        "other": {k: v for k, v in sorted(STATS.items()) if not k.startswith("status ")},
        "false_solved": len(FAILURES),
        "property_failures": len(FAILED_CASES),
        "wall_time_s": round(time.perf_counter() - started, 2),
        "solve_time_max_s": round(max(TIMES, default=0.0), 3),
        "solve_time_mean_s": round(float(np.mean(TIMES)) if TIMES else 0.0, 4),
        "seed": SEED,
    }
    print("\nomnitraj property sweep:", json.dumps(report))
    if os.environ.get("OMNITRAJ_REPORT"):
        with open(os.environ["OMNITRAJ_REPORT"], "w") as f:
            json.dump({**report, "false_solved_cases": FAILURES, "failed_cases": FAILED_CASES}, f, indent=1)


def options(**changes):
    return ot.Options(max_iterations=MAX_ITERATIONS, max_time=MAX_TIME, engine=ENGINE, **changes)


OPTIONS = options()


@hypothesis_settings(CASES)
@given(problems())
def test_random_problem_solves_or_fails_cleanly(problem):
    progress(f"case {len(TIMES) + 1}: {ref.describe_problem(problem)}")
    started = time.perf_counter()
    r = ot.solve(problem, options=OPTIONS)
    progress(f"  -> {r.status} in {time.perf_counter() - started:.2f} s")
    TIMES.append(time.perf_counter() - started)
    if os.environ.get("OMNITRAJ_VERBOSE"):
        print(
            f"{TIMES[-1]:7.2f} s {r.status!s:15} it {r.iterations:4} {[h.code for h in r.hints]} {problem!r}"
        )
    try:
        status = check_result(problem, r, OPTIONS)
    except AssertionError as e:
        if SWEEP:
            STATS[f"status {r.status}"] += 1
            STATS["property failures"] += 1
            FAILED_CASES.append(
                {"status": str(r.status), "error": str(e)[:2000], "problem": ref.describe_problem(problem)}
            )
            return
        raise AssertionError(
            f"{e}\nstatus {r.status}; reproducer:\n{ref.describe_problem(problem)}"
        ) from None
    STATS[f"status {status}"] += 1
    STATS[
        f"degree {'4-8' if problem.degree <= 8 else '9-16' if problem.degree <= 16 else '17-24'} {status}"
    ] += 1


@hypothesis_settings(max(4, CASES // 4))
@given(problems(max_obstacles=6, max_degree=10))
def test_random_problem_without_diagnosis_has_no_hints(problem):
    opts = options(diagnose=False)
    r = ot.solve(problem, options=opts)
    check_result(problem, r, opts)
    # Only a proof of infeasibility (with what it shows violated) comes without the diagnosis.
    assert not r.hints or r.status == ot.Status.infeasible


@hypothesis_settings(max(4, CASES // 8))
@given(problems(max_obstacles=4, max_degree=8), st.sampled_from(["vmax", "amax", "both"]))
def test_minimum_time_is_certified_and_not_longer_than_a_solving_tf(problem, limits):
    # Give the problem the limits minimum_time needs.
    speed = math.hypot(*(np.asarray(problem.goal)[:2] - np.asarray(problem.start)[:2])) / problem.tf
    speed = max(speed, math.hypot(*np.asarray(problem.start)[2:]), math.hypot(*np.asarray(problem.goal)[2:]))
    vmax = problem.vmax if math.isfinite(problem.vmax) else 2.0 * speed
    amax = problem.amax if math.isfinite(problem.amax) else 20.0 * speed / problem.tf
    p = problem_like(problem, vmax=None if limits == "amax" else vmax, amax=None if limits == "vmax" else amax)
    opts = options(diagnose=False)
    at_tf = ot.solve(p, options=opts)
    m = ot.minimum_time(p, options=opts, tf_tolerance=1e-2)
    if str(m.result.status) == "time_limit":
        STATS["minimum_time stopped by max_time"] += 1
        return
    if math.isnan(m.tf):
        assert not m.result.success
        assert not at_tf.success, "minimum_time found nothing, yet the problem solves at its own tf"
        return
    assert m.solves >= 1
    assert m.result.success and m.tf > 0
    assert m.result.trajectory.duration == pytest.approx(m.tf, rel=1e-15)
    if at_tf.success:
        assert m.tf <= p.tf * (1 + 1e-12)
    shortest = ot.Problem(
        start=p.start,
        goal=p.goal,
        tf=m.tf,
        obstacles=[(o.x, o.y, o.radius) for o in p.obstacles],
        vmax=None if not math.isfinite(p.vmax) else p.vmax,
        amax=None if not math.isfinite(p.amax) else p.amax,
        Q=p.Q,
        R=p.R,
        degree=p.degree,
    )
    ref.assert_solution_valid(shortest, m.result.x_coeffs, m.result.y_coeffs)


@pytest.mark.xfail(
    strict=True,
    reason="limitation: at degree 17, tf = 452 s and positions ~700 m the monomial "
    "coefficients in t reach sum |a_m tf^m| = 3e15; Result.x_coeffs then deviate 6 cm from the "
    "certified r.trajectory and, evaluated exactly, enter obstacle 2 (radius 3 mm)",
)
def test_x_coeffs_carry_the_certified_trajectory_at_high_degree():
    Q = np.array(
        [
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 1.1847311836669046, 1.2849253051556604, -0.062362972021019134],
            [0.0, 1.2849253051556604, 1.393592962345428, -0.06763708253757886],
            [0.0, -0.062362972021019134, -0.06763708253757886, 0.003282719601637391],
        ]
    )
    p = ot.Problem(
        start=(402.15153438234574, 674.0501596124964, 4.268589449523775e-07, 5.42882050401835e-05),
        goal=(402.05514074896024, 674.5524191300307, 0.0, 0.0),
        tf=451.67194219935715,
        obstacles=[
            (387.60892102136756, 661.7237614379401, 2.0452085416444),
            (401.97601570276385, 674.0777002246377, 0.004722379832817872),
            (401.902046613514, 674.3688774211041, 0.00311059227566921),
        ],
        Q=Q,
        R=0.015538502121335285 * np.eye(2),
        degree=17,
    )
    r = ot.solve(p)
    assert r.success
    e = ref.Reference(r.x_coeffs, r.y_coeffs, p.tf)
    taus = np.linspace(0.0, 1.0, 41)
    deviation = max(
        abs(r.trajectory.position(tau * p.tf)[axis] - float(e.derivative_mp(axis, tau, 0)))
        for tau in taus
        for axis in (0, 1)
    )
    assert deviation <= 1e-9 * ref.problem_size(p), deviation
    assert ot.certify(p, ot.Trajectory(r.x_coeffs, r.y_coeffs, p.tf)).feasible()
