"""omnitraj: optimal, collision-free polynomial trajectories for omni-directional robots."""

from ._core import (
    Certificate,
    ConstraintKind,
    ConstraintMargin,
    Hint,
    LinearSolver,
    LocalOptimum,
    MinimumTime,
    Obstacle,
    Options,
    PaperScenario,
    Problem,
    Result,
    Search,
    Status,
    Trajectory,
    __version__,
    certify,
    minimum_time,
    paper_scenario,
    peak_norm,
    solve,
    solve_many,
    trajectory_cost,
)
from .result_json import result_to_dict, result_to_json
from .scenario import (
    load_scenario,
    problem_from_json,
    problem_to_dict,
    problem_to_json,
    save_scenario,
    scenario_from_json,
    scenario_to_dict,
)

# Problem is a nanobind class, which takes new attributes from Python: Problem.from_json(text or
# dict) and problem.to_json() are the module-level functions of omnitraj.scenario.
Problem.from_json = staticmethod(problem_from_json)
Problem.to_json = problem_to_json
Result.to_dict = result_to_dict
Result.to_json = result_to_json

__all__ = [
    "Certificate",
    "ConstraintKind",
    "ConstraintMargin",
    "Hint",
    "LinearSolver",
    "LocalOptimum",
    "MinimumTime",
    "Obstacle",
    "Options",
    "PaperScenario",
    "Problem",
    "Result",
    "Search",
    "Status",
    "Trajectory",
    "__version__",
    "certify",
    "load_scenario",
    "minimum_time",
    "paper_scenario",
    "peak_norm",
    "problem_from_json",
    "problem_to_dict",
    "problem_to_json",
    "save_scenario",
    "scenario_from_json",
    "scenario_to_dict",
    "solve",
    "solve_many",
    "trajectory_cost",
]
