"""omnitraj: optimal, collision-free polynomial trajectories for omni-directional robots."""

from ._core import (
    Certificate,
    ConstraintKind,
    ConstraintMargin,
    Obstacle,
    Options,
    PaperScenario,
    Problem,
    Result,
    Status,
    Trajectory,
    __version__,
    certify,
    paper_scenario,
    peak_norm,
    solve,
    trajectory_cost,
)

__all__ = [
    "Certificate",
    "ConstraintKind",
    "ConstraintMargin",
    "Obstacle",
    "Options",
    "PaperScenario",
    "Problem",
    "Result",
    "Status",
    "Trajectory",
    "__version__",
    "certify",
    "paper_scenario",
    "peak_norm",
    "solve",
    "trajectory_cost",
]
