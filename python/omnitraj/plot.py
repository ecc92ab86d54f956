"""Plots of a trajectory in the style of the paper's figures; needs matplotlib (pip install 'omnitraj[plot]').

plot_path draws Figures 2 and 5 (the path among the obstacles), plot_states Figures 1 and 4 (x, y,
vx, vy, ax, ay over time), plot_limits Figures 3 and 6 (|v| and |a| against vmax and amax). Each
takes an optional published trajectory (an omnitraj.Trajectory), drawn dashed beside ours.
matplotlib is imported only when a function here is called; pick a backend (e.g. Agg) before.
"""

import numpy as np

SAMPLES = 600
_OURS = {"linewidth": 2.0}
_PUBLISHED = {"linewidth": 1.5, "linestyle": "--"}


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ImportError("omnitraj.plot needs matplotlib: pip install 'omnitraj[plot]'") from error
    return plt


def _times(trajectory):
    return np.linspace(0.0, trajectory.duration, SAMPLES)


def plot_path(problem, trajectory, published=None, ax=None, label="omnitraj", published_label="published"):
    """The path (x(t), y(t)) [m] among the obstacles, start and goal marked (Figures 2 and 5).

    Obstacles are the problem's circles, numbered as in the certificate ("obstacle 0", ...); the
    published trajectory, if given, is dashed. Draws into ax (a new figure if None) with equal
    aspect, and returns ax.
    """
    plt = _pyplot()
    from matplotlib.patches import Circle

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6), layout="constrained")
    for i, o in enumerate(problem.obstacles):
        circle = Circle((o.x, o.y), o.radius, facecolor="0.85", edgecolor="0.35", zorder=1)
        circle.set_label("obstacles" if i == 0 else None)
        ax.add_patch(circle)
        ax.annotate(str(i), (o.x, o.y), ha="center", va="center", fontsize=9, color="0.35")
    xy = trajectory.position(_times(trajectory))
    ax.plot(xy[:, 0], xy[:, 1], color="C0", label=label, zorder=3, **_OURS)
    if published is not None:
        xy = published.position(_times(published))
        ax.plot(xy[:, 0], xy[:, 1], color="C3", label=published_label, zorder=2, **_PUBLISHED)
    ax.plot(*problem.start[:2], "o", color="k", markersize=7, label="start", zorder=4)
    ax.plot(*problem.goal[:2], "*", color="k", markersize=12, label="goal", zorder=4)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    return ax


def plot_states(trajectory, published=None, axes=None, label="omnitraj", published_label="published"):
    """x, y [m], vx, vy [m/s] and ax, ay [m/s^2] over t [s] (eqs. 12-17; Figures 1 and 4).

    A 3 x 2 grid: rows position, velocity, acceleration; columns the x and the y axis. Ours solid,
    the published trajectory (if given) dashed. Draws into a 3 x 2 array of axes (a new figure if
    None) and returns the figure.
    """
    plt = _pyplot()
    if axes is None:
        _, axes = plt.subplots(3, 2, figsize=(10, 7.5), sharex=True, layout="constrained")
    axes = np.asarray(axes).reshape(3, 2)
    rows = (("position", "{} [m]", ""), ("velocity", "{} [m/s]", "v"), ("acceleration", "{} [m/s²]", "a"))
    for row, (method, unit, prefix) in zip(axes, rows):
        for column, (ax, axis) in enumerate(zip(row, "xy")):
            for traj, name, color, style in (
                (trajectory, label, "C0", _OURS),
                (published, published_label, "C3", _PUBLISHED),
            ):
                if traj is not None:
                    t = _times(traj)
                    ax.plot(t, getattr(traj, method)(t)[:, column], color=color, label=name, **style)
            ax.set_ylabel(unit.format(prefix + axis))
            ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
        ax.set_xlim(0.0, trajectory.duration)
    return axes[0, 0].figure


def plot_limits(
    problem, trajectory, published=None, axes=None, label="omnitraj", published_label="published"
):
    """Speed |v| [m/s] and acceleration |a| [m/s^2] over t [s] against vmax and amax (eqs. 6-7;
    Figures 3 and 6).

    A limit that is not set (inf) has no line. Draws into two axes (a new figure if None) and
    returns the figure.
    """
    plt = _pyplot()
    if axes is None:
        _, axes = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True, layout="constrained")
    rows = (
        ("velocity", "speed |v| [m/s]", problem.vmax, "vmax", "m/s"),
        ("acceleration", "acceleration |a| [m/s²]", problem.amax, "amax", "m/s²"),
    )
    for ax, (method, ylabel, limit, limit_name, unit) in zip(axes, rows):
        for traj, name, color, style in (
            (trajectory, label, "C0", _OURS),
            (published, published_label, "C3", _PUBLISHED),
        ):
            if traj is not None:
                t = _times(traj)
                ax.plot(t, np.linalg.norm(getattr(traj, method)(t), axis=1), color=color, label=name, **style)
        if np.isfinite(limit):
            ax.axhline(
                limit, color="k", linestyle=":", linewidth=1.5, label=f"{limit_name} = {limit:g} {unit}"
            )
        ax.set_ylim(0.0, 1.12 * max(ax.get_ylim()[1], limit if np.isfinite(limit) else 0.0))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(0.0, trajectory.duration)
    return axes[0].figure


def plot_summary(
    problem, trajectory, published=None, title=None, label="omnitraj", published_label="published"
):
    """One figure for a solve: the path (plot_path) beside |v| and |a| against the limits
    (plot_limits), with an optional title. Returns the figure."""
    plt = _pyplot()
    figure = plt.figure(figsize=(12, 6), layout="constrained")
    grid = figure.add_gridspec(2, 2, width_ratios=(1.1, 1))
    limits = [figure.add_subplot(grid[0, 1])]
    limits.append(figure.add_subplot(grid[1, 1], sharex=limits[0]))
    names = {"label": label, "published_label": published_label}
    plot_path(problem, trajectory, published, ax=figure.add_subplot(grid[:, 0]), **names)
    plot_limits(problem, trajectory, published, axes=limits, **names)
    if title:
        figure.suptitle(title)
    return figure
