"""The local NLP engines (Options.engine): omnitraj's own SQP and Ipopt reach the same optima, every
strategy runs with either, the result says which produced it, and the engine is an option like the
others (by name, in scenario files, on the command line, refused by name when unknown)."""

import json

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense, problem_like
from generators import planted_problem, random_problem

ENGINES = ["auto", "sqp", "ipopt"]


@pytest.mark.parametrize("number", [1, 2])
@pytest.mark.parametrize("degree", [4, 8, 12])
def test_engines_reach_the_same_optimum_on_the_paper(number, degree):
    problem = problem_like(ot.paper_scenario(number).problem, degree=degree)
    results = {e: ot.solve(problem, engine=e) for e in ENGINES}
    for e, r in results.items():
        assert r.success, (e, r.status, r.message)
        assert_certificate_matches_dense(problem, r.x_coeffs, r.y_coeffs, r.certificate)
    assert results["sqp"].engine == "sqp" and results["ipopt"].engine == "ipopt"
    assert results["auto"].engine == "sqp"  # within the size limit the SQP solves it alone
    # Both stop within the same tolerance in the same scaled units: the same local optimum.
    assert results["sqp"].cost == pytest.approx(results["ipopt"].cost, rel=1e-7)
    assert results["auto"].cost == results["sqp"].cost


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("strategy", ["global", "auto_degree", "minimum_time"])
def test_every_strategy_runs_with_either_engine(engine, strategy):
    problem = ot.paper_scenario(1).problem
    options = ot.Options(engine=engine)
    if strategy == "global":
        r = ot.solve(problem, options=options, search="global")
        assert r.success and len(r.optima) >= 2
    elif strategy == "auto_degree":
        r = ot.solve(problem, options=options, degree="auto")
        assert r.success and r.trajectory.degree > 4
    else:
        m = ot.minimum_time(problem, options=options, tf_tolerance=1e-3)
        assert m.result.success and m.tf < problem.tf
        problem.tf = m.tf * (1 - 3e-3)
        assert not ot.solve(problem, options=options).success


def test_random_problems_are_truthful_with_the_sqp():
    # Every success of the SQP alone is certified and agrees with an independent dense evaluation;
    # a failure carries its certificate. (Seeded: the same draws as bench_engine.py's random row.)
    for k in range(40):
        problem = random_problem(np.random.default_rng([20261217, k]))
        r = ot.solve(problem, engine="sqp", options=ot.Options(diagnose=False))
        assert r.engine in ("sqp", "auto")  # auto: proven before any engine ran
        assert len(list(r.certificate)) > 0
        if r.success:
            assert r.certificate.feasible()
            assert_certificate_matches_dense(problem, r.x_coeffs, r.y_coeffs, r.certificate, samples=20_001)
        elif str(r.status) == "infeasible":
            assert r.engine == "auto" and any(h.code.is_proof for h in r.hints)


def test_planted_clutter_is_never_infeasible_with_the_sqp():
    for seed in range(4):
        problem, _ = planted_problem(seed, 32, 8)
        r = ot.solve(problem, engine="sqp", options=ot.Options(max_time=2.0))
        assert str(r.status) != "infeasible"
        if r.success:
            assert_certificate_matches_dense(problem, r.x_coeffs, r.y_coeffs, r.certificate, samples=20_001)


def test_engine_by_name_and_by_enum():
    assert ot.Options(engine="sqp").engine == ot.Engine.sqp == "sqp"
    assert ot.Options().engine == "auto"
    assert str(ot.Options(engine=ot.Engine.ipopt).engine) == "ipopt"
    options = ot.Options()
    options.engine = "ipopt"
    assert options.engine == "ipopt"
    with pytest.raises(ot.InvalidInput) as error:
        ot.Options(engine="snopt")
    assert error.value.field == "engine" and "'auto', 'sqp', 'ipopt'" in str(error.value)
    with pytest.raises(TypeError, match="engine"):
        ot.Options(engine=1)
    with pytest.raises(ot.InvalidInput) as error:
        ot.solve(ot.paper_scenario(1).problem, engine="snopt")
    assert error.value.field == "engine"


def test_engine_in_scenario_files_and_results(tmp_path):
    problem = ot.paper_scenario(1).problem
    path = tmp_path / "scenario.json"
    ot.save_scenario(path, problem, ot.Options(engine="ipopt"))
    assert json.loads(path.read_text())["options"]["engine"] == "ipopt"
    loaded, options, _ = ot.load_scenario(path)
    assert options.engine == "ipopt"
    result = ot.solve(loaded, options=options)
    assert result.engine == "ipopt" and result.to_dict()["engine"] == "ipopt"
    assert "engine=ipopt" in repr(result)


def test_proven_infeasible_names_no_engine():
    r = ot.solve(ot.Problem(goal=(10, 0), tf=1.0, vmax=0.1))
    assert r.status == "infeasible" and r.engine == "auto" and r.iterations == 0
