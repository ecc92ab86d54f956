"""Plots of a trajectory in the style of the paper's figures; needs matplotlib (pip install 'omnitraj[plot]').

plot_path draws Figures 2 and 5 (the path among the obstacles, and the rest of the world: moving
obstacles at a few times, walls with their clearance, the bounds), plot_states Figures 1 and 4 (x, y,
vx, vy, ax, ay over time), plot_limits Figures 3 and 6 (|v| and |a| against vmax and amax). Each
takes an optional published trajectory (an omnitraj.Trajectory), drawn dashed beside ours. animate
writes the plan as an animated GIF: the robot, other robots and every obstacle where they are at t.
matplotlib is imported only when a function here is called; pick a backend (e.g. Agg) before.
"""

import numpy as np

SAMPLES = 600
SNAPSHOTS = 4  # times a moving obstacle is drawn at in plot_path: 0, tf/3, 2 tf/3, tf
HEADING_ARROWS = 9  # arrows of a planned heading along the path in plot_path: at 0, tf/8, ..., tf
GIF_DPI = 80
_OURS = {"linewidth": 2.0}
_PUBLISHED = {"linewidth": 1.5, "linestyle": "--"}
_FORBIDDEN = {"facecolor": "0.85", "edgecolor": "0.35"}
_GROWN = {"fill": False, "edgecolor": "0.35", "linestyle": "--", "linewidth": 0.8}


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ImportError("omnitraj.plot needs matplotlib: pip install 'omnitraj[plot]'") from error
    return plt


def _times(trajectory):
    return np.linspace(0.0, trajectory.duration, SAMPLES)


def _moves(obstacle):
    return obstacle.path is not None or (obstacle.vx, obstacle.vy, obstacle.growth) != (0.0, 0.0, 0.0)


def _obstacle_at(obstacle, t):
    """Centres (rows x, y) [m] and radii [m] of an obstacle at the times t [s] of a 1-D array."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if obstacle.path is not None:
        centres = np.asarray(obstacle.path.position(t)).reshape(-1, 2)
    else:
        centres = np.column_stack((obstacle.x + obstacle.vx * t, obstacle.y + obstacle.vy * t))
    until = np.inf if obstacle.growth_until is None else obstacle.growth_until
    return centres, obstacle.radius + obstacle.growth * np.minimum(t, until)


def _capsule(wall, distance, points=25):
    """Vertices of the region within distance [m] of a wall's segment: two half circles joined."""
    angle = np.arctan2(wall.y2 - wall.y1, wall.x2 - wall.x1)
    half = angle + np.linspace(-np.pi / 2, np.pi / 2, points)
    return np.vstack(
        (
            np.column_stack((wall.x2 + distance * np.cos(half), wall.y2 + distance * np.sin(half))),
            np.column_stack((wall.x1 - distance * np.cos(half), wall.y1 - distance * np.sin(half))),
        )
    )


def _time_colors(times, tf):
    """A colour per time [s]: dark at 0, light at tf (viridis, short of its faint yellow end)."""
    from matplotlib import colormaps

    return colormaps["viridis"](0.85 * np.asarray(times) / tf if tf > 0 else np.zeros(len(times)))


def _draw_world(ax, problem):
    """What does not change with t: static obstacles, walls with their clearance bands, the bounds.

    A robot_radius > 0 adds dashed outlines where the robot's centre may not go (each shape grown by
    it). Returns the moving obstacles as (index, obstacle) pairs, left for the caller to draw.
    """
    from matplotlib.patches import Circle, Polygon, Rectangle

    rr = problem.robot_radius
    grown = []

    def outline(patch):
        patch.set(zorder=1, label=None if grown else "+ robot radius", **_GROWN)
        grown.append(ax.add_patch(patch))

    moving = [(i, o) for i, o in enumerate(problem.obstacles) if _moves(o)]
    static = [(i, o) for i, o in enumerate(problem.obstacles) if not _moves(o)]
    for k, (i, o) in enumerate(static):
        ax.add_patch(
            Circle((o.x, o.y), o.radius, zorder=1, label="obstacles" if k == 0 else None, **_FORBIDDEN)
        )
        if rr > 0:
            outline(Circle((o.x, o.y), o.radius + rr))
        ax.annotate(str(i), (o.x, o.y), ha="center", va="center", fontsize=9, color="0.35")
    for i, w in enumerate(problem.walls):
        if w.clearance > 0:
            label = "walls, clearance" if i == 0 else None
            ax.add_patch(Polygon(_capsule(w, w.clearance), zorder=1, alpha=0.7, label=label, **_FORBIDDEN))
        if rr > 0:
            outline(Polygon(_capsule(w, w.clearance + rr)))
        ax.plot((w.x1, w.x2), (w.y1, w.y2), color="0.2", linewidth=3, solid_capstyle="round", zorder=1.5)
        # Named past the second end, as in the certificate ("wall i"), where it hides nothing.
        length = np.hypot(w.x2 - w.x1, w.y2 - w.y1)
        ux, uy = ((w.x2 - w.x1) / length, (w.y2 - w.y1) / length) if length > 0 else (1.0, 0.0)
        reach = w.clearance + rr
        ax.annotate(
            f"w{i}",
            (w.x2 + reach * ux, w.y2 + reach * uy),
            xytext=(3 * ux, 3 * uy),
            textcoords="offset points",
            fontsize=8,
            color="0.35",
            ha="left" if ux > 0.3 else "right" if ux < -0.3 else "center",
            va="bottom" if uy > 0.3 else "top" if uy < -0.3 else "center",
        )
    if problem.bounds is not None:
        xmin, ymin, xmax, ymax = problem.bounds
        ax.add_patch(
            Rectangle(
                (xmin, ymin),
                xmax - xmin,
                ymax - ymin,
                fill=False,
                edgecolor="k",
                linewidth=1.2,
                zorder=1,
                label="bounds",
            )
        )
        if rr > 0 and xmax - xmin > 2 * rr and ymax - ymin > 2 * rr:
            outline(Rectangle((xmin + rr, ymin + rr), xmax - xmin - 2 * rr, ymax - ymin - 2 * rr))
    return moving


def _draw_tracks(ax, problem, moving):
    """The track of each moving obstacle's centre over [0, tf], a thin line."""
    t = np.linspace(0.0, problem.tf, SAMPLES)
    for k, (_, o) in enumerate(moving):
        centres, _ = _obstacle_at(o, t)
        ax.plot(
            centres[:, 0],
            centres[:, 1],
            color="0.45",
            linewidth=0.8,
            zorder=1,
            label="obstacle tracks" if k == 0 else None,
        )


def plot_path(problem, trajectory, published=None, ax=None, label="omnitraj", published_label="published"):
    """The path (x(t), y(t)) [m] among the obstacles, start and goal marked (Figures 2 and 5).

    Obstacles are the problem's circles, numbered as in the certificate ("obstacle 0", ...); one
    that moves or grows is drawn at t = 0, tf/3, 2 tf/3 and tf in colours from dark to light, its
    time written on it, the robot marked on its path at the same times in the same colours, with
    the track of its centre. Walls are thick segments in their clearance band, the bounds a
    rectangle; a robot_radius > 0 adds dashed outlines of where the robot's centre may not go. A
    route's knots are marked where its pieces meet; a planned heading, arrows along the path. The
    published trajectory, if given, is dashed.
    Draws into ax (a new figure if None) with equal aspect, and returns ax.
    """
    plt = _pyplot()
    from matplotlib.patches import Circle

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6), layout="constrained")
    moving = _draw_world(ax, problem)
    if moving:
        _draw_tracks(ax, problem, moving)
        times = np.linspace(0.0, problem.tf, SNAPSHOTS)
        colors = _time_colors(times, problem.tf)
        for k, (i, o) in enumerate(moving):
            centres, radii = _obstacle_at(o, times)
            for j, (t, centre, radius, color) in enumerate(zip(times, centres, radii, colors)):
                circle = Circle(
                    centre,
                    radius,
                    facecolor=(*color[:3], 0.22),
                    edgecolor=color,
                    linewidth=1.2,
                    zorder=1.2,
                    label="moving obstacles at t" if k == j == 0 else None,
                )
                ax.add_patch(circle)
                ax.annotate(
                    f"{t:.3g} s",
                    (centre[0], centre[1] + radius),
                    xytext=(0, 1),
                    textcoords="offset points",
                    ha="center",
                    va="bottom",
                    fontsize=7,
                    color=color,
                    bbox={
                        "boxstyle": "round,pad=0.1",
                        "facecolor": "white",
                        "edgecolor": "none",
                        "alpha": 0.75,
                    },
                )
            ax.annotate(str(i), centres[0], ha="center", va="center", fontsize=9, color="0.35")
        robot = trajectory.position(times)
        ax.scatter(
            robot[:, 0],
            robot[:, 1],
            s=70,
            c=colors,
            edgecolors="C0",
            linewidths=1.2,
            zorder=3.5,
            label="path at the same t",
        )
    xy = trajectory.position(_times(trajectory))
    ax.plot(xy[:, 0], xy[:, 1], color="C0", label=label, zorder=3, **_OURS)
    if trajectory.piece_count > 1:
        joins = trajectory.position(trajectory.knots[1:-1])
        ax.plot(joins[:, 0], joins[:, 1], "|", color="C0", markersize=9, markeredgewidth=2, zorder=3.5,
                label=f"where its {trajectory.piece_count} pieces meet")
    if trajectory.heading_trajectory is not None:
        t = np.linspace(0.0, trajectory.duration, HEADING_ARROWS)
        at, theta = trajectory.position(t), trajectory.heading(t)
        ax.quiver(at[:, 0], at[:, 1], np.cos(theta), np.sin(theta), color="C2", angles="xy", pivot="tail", width=0.006,
                  zorder=3.6, label="heading")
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


def animate(problem, trajectory, path, fps=20, seconds=None, others=()):
    """Writes the plan as an animated GIF to path and returns path.

    Each frame shows, at its time t, the robot (a disc of robot_radius [m], a dot if 0; a planned
    heading as a line from its centre) with its path so far, every obstacle where it is and as large as it is, the walls and the bounds; others are
    (Trajectory, radius [m], label) triples of other robots, drawn moving likewise. The GIF plays
    the trajectory's duration in seconds [s] of playback (None: real time) at fps frames per second.
    """
    plt = _pyplot()
    from matplotlib.animation import PillowWriter
    from matplotlib.colors import to_rgb
    from matplotlib.patches import Circle

    tf = trajectory.duration
    seconds = tf if seconds is None else float(seconds)
    if not (fps > 0 and seconds > 0):
        raise ValueError(f"animate: fps and seconds must be > 0 (got {fps}, {seconds})")
    times = np.linspace(0.0, tf, max(2, round(fps * seconds) + 1))
    # A fixed layout, not a layout engine: with one, every frame would be drawn twice.
    figure, ax = plt.subplots(figsize=(7.5, 5.5), dpi=GIF_DPI)
    figure.subplots_adjust(left=0.09, right=0.72, bottom=0.09, top=0.93)
    moving = _draw_world(ax, problem)
    _draw_tracks(ax, problem, moving)
    ax.plot(*problem.start[:2], "o", color="k", markersize=7, label="start", zorder=4)
    ax.plot(*problem.goal[:2], "*", color="k", markersize=12, label="goal", zorder=4)

    robots = [(trajectory, problem.robot_radius, "robot", "C0")]
    robots += [(traj, radius, name, f"C{k + 1}") for k, (traj, radius, name) in enumerate(others)]
    extent = []  # every point any frame draws, so that the view holds still
    movers = []
    for traj, radius, name, color in robots:
        t = _times(traj)
        xy = traj.position(t)
        ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=1.0, linestyle=":", alpha=0.6, zorder=2)
        so_far = ax.plot([], [], color=color, zorder=3, **_OURS)[0]
        if radius > 0:
            body = Circle(
                xy[0],
                radius,
                facecolor=(*to_rgb(color), 0.45),
                edgecolor=color,
                linewidth=1.5,
                zorder=5,
                label=name,
            )
            ax.add_patch(body)
        else:
            body = ax.plot(*xy[0], "o", color=color, markersize=8, zorder=5, label=name)[0]
        # A planned heading: a line from the centre to the rim (or 5 % of the view's width, for a dot).
        facing = ax.plot([], [], color="k", linewidth=1.5, zorder=6)[0] if traj.heading_trajectory is not None else None
        movers.append((traj, t, xy, so_far, body, facing, radius))
        extent += [xy - radius, xy + radius]
    obstacles = []
    for i, o in moving:
        centres, radii = _obstacle_at(o, times)
        label = "moving obstacles" if not obstacles else None
        circle = Circle(centres[0], radii[0], zorder=1.2, alpha=0.8, label=label, **_FORBIDDEN)
        ax.add_patch(circle)
        number = ax.text(*centres[0], str(i), ha="center", va="center", fontsize=9, color="0.35")
        obstacles.append((centres, radii, circle, number))
        extent += [centres - radii[:, None], centres + radii[:, None]]
    ax.update_datalim(np.vstack(extent))
    ax.autoscale_view()
    ax.set_autoscale_on(False)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.03, 1.0), borderaxespad=0.0, fontsize=9)
    title = ax.set_title(" ")

    def frame(k):
        t = times[k]
        for traj, samples, xy, so_far, body, facing, radius in movers:
            here = traj.position(t)
            if facing is not None:
                reach = radius if radius > 0 else 0.05 * np.ptp(ax.get_xlim())
                tip = here + reach * np.array([np.cos(traj.heading(t)), np.sin(traj.heading(t))])
                facing.set_data([here[0], tip[0]], [here[1], tip[1]])
            shown = np.vstack((xy[samples < t], here))
            so_far.set_data(shown[:, 0], shown[:, 1])
            if isinstance(body, Circle):
                body.set_center(here)
            else:
                body.set_data([here[0]], [here[1]])
        for centres, radii, circle, number in obstacles:
            circle.set_center(centres[k])
            circle.set_radius(radii[k])
            number.set_position(centres[k])
        title.set_text(f"t = {t:.2f} s of {tf:g} s")

    writer = PillowWriter(fps=fps)
    try:
        with writer.saving(figure, path, dpi=GIF_DPI):
            for k in range(len(times)):
                frame(k)
                writer.grab_frame()
    finally:
        plt.close(figure)
    return path
