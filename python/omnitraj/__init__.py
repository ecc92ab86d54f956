"""omnitraj: optimal, collision-free polynomial trajectories for omni-directional robots."""

import copyreg
import importlib

from . import _core
from ._core import (
    Certificate,
    ConstraintKind,
    ConstraintMargin,
    Engine,
    Heading,
    Hint,
    HintCode,
    InvalidInput,
    LinearSolver,
    LocalOptimum,
    MinimumTime,
    Obstacle,
    Options,
    PaperScenario,
    Planner,
    Problem,
    Result,
    Rung,
    Search,
    Start,
    Status,
    Trajectory,
    Wall,
    __version__,
    automatic_sqp_iterations,
    certify,
    dense_size_limit,
    feasibility_tolerance,
    minimum_time,
    paper_scenario,
    peak_norm,
    solve,
    solve_many,
    sqp_size_limit,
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


def _function_named(module, qualname):
    """The function a pickle names: omnitraj.solve is sent as ("omnitraj._core", "solve")."""
    value = importlib.import_module(module)
    for part in qualname.split("."):
        value = getattr(value, part)
    return value


def _reduce_function(function):
    # nanobind's functions do not pickle; a process pool or a cluster (client.map(omnitraj.solve,
    # problems)) must send them, so this package's are sent by name, as Python's own functions are.
    module = getattr(function, "__module__", "") or ""
    if module.split(".")[0] != __name__:
        raise TypeError(f"cannot pickle {function!r}")
    return _function_named, (module, function.__qualname__)


copyreg.pickle(type(_core.solve), _reduce_function)

__all__ = [
    "Certificate",
    "ConstraintKind",
    "ConstraintMargin",
    "Engine",
    "Heading",
    "Hint",
    "HintCode",
    "InvalidInput",
    "LinearSolver",
    "LocalOptimum",
    "MinimumTime",
    "Obstacle",
    "Options",
    "PaperScenario",
    "Planner",
    "Problem",
    "Result",
    "Rung",
    "Search",
    "Start",
    "Status",
    "Trajectory",
    "Wall",
    "__version__",
    "automatic_sqp_iterations",
    "certify",
    "dense_size_limit",
    "feasibility_tolerance",
    "load_scenario",
    "minimum_time",
    "paper_scenario",
    "peak_norm",
    "problem_from_json",
    "problem_to_dict",
    "problem_to_json",
    "result_to_dict",
    "result_to_json",
    "save_scenario",
    "scenario_from_json",
    "scenario_to_dict",
    "solve",
    "solve_many",
    "sqp_size_limit",
    "trajectory_cost",
]
