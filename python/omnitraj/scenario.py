"""Scenario files: a problem, how to solve it and what to compare with, as JSON.

The format (every length in m, speed in m/s, acceleration in m/s^2, time in s)::

    {
      "name": "paper scenario 1",            optional, any text
      "description": "...",                  optional, any text (provenance, notes)
      "start": [x, y, vx, vy] or [x, y],     optional, default [0, 0] at rest (eq. 3)
      "goal": [x, y, vx, vy] or [x, y],      required; [x, y] means at rest (eq. 4)
      "tf": 3.0,                             required, the duration, > 0
      "obstacles": [[x, y, r], ...]          optional, circles (eq. 11); each also as
                   or [{"x": .., "y": .., "radius": ..}, ...]
      "vmax": 1.0 or null,                   optional, speed limit (eq. 6); null or absent: none
      "amax": 1.5 or null,                   optional, acceleration limit (eq. 7); likewise
      "Q": [[...] x 4] x 4,                  optional, state weight (eq. 2); default I4 (eq. 8)
      "R": [[...] x 2] x 2,                  optional, control weight (eq. 2); default I2 (eq. 8)
      "degree": 4,                           optional, polynomial degree n (eqs. 12-13), default 4
      "options": {                           optional, omnitraj.Options; each key optional
        "tolerance": 1e-8, "max_iterations": 500, "verbosity": 0,
        "minima_per_constraint": 2, "linear_solver": "automatic", "dense" or "mumps"
      },
      "published": {"x": [a_0, ...], "y": [b_0, ...]}
                                             optional, a reference solution in ascending powers
                                             of t (the paper's eqs. 28-29 and 38-39)
    }

Unknown keys are an error. Every error is a ValueError whose message starts with the path of the
offending field, in the style of the library's own validation: ``obstacles[2].radius: must be a
number (got "big")``, ``options.tol: unknown key (known: ...)``. Checks of values (tf > 0,
radius > 0, Q symmetric, ...) are the library's own, made when the Problem is built.
"""

# Malformed input is a ValueError whatever is wrong with it, type or value: one channel for misuse,
# the library's (STYLE.md: "a Python ValueError naming the field").
# ruff: noqa: TRY004

import json
import os

import numpy as np

from ._core import LinearSolver, Options, Problem

_PROBLEM_KEYS = ("start", "goal", "tf", "obstacles", "vmax", "amax", "Q", "R", "degree")
_EXTRA_KEYS = ("name", "description", "published")
_SCENARIO_KEYS = ("name", "description", *_PROBLEM_KEYS, "options", "published")
_OBSTACLE_KEYS = ("x", "y", "radius")
_OPTION_KEYS = ("tolerance", "max_iterations", "verbosity", "minima_per_constraint", "linear_solver")


def problem_from_json(data):
    """The Problem of a scenario, from JSON text or a dict already parsed (format: module doc).

    Accepts a whole scenario file (options and extras are checked, then dropped). Raises
    ValueError naming the offending field.
    """
    return scenario_from_json(data)[0]


def problem_to_dict(problem):
    """The problem as a plain dict of the scenario format, every field written out.

    Limits that are not set (inf) become None (JSON null); states always have four entries.
    """
    return {
        "start": [float(v) for v in problem.start],
        "goal": [float(v) for v in problem.goal],
        "tf": float(problem.tf),
        "obstacles": [[float(o.x), float(o.y), float(o.radius)] for o in problem.obstacles],
        "vmax": _limit_to_json(problem.vmax),
        "amax": _limit_to_json(problem.amax),
        "Q": np.asarray(problem.Q, dtype=float).tolist(),
        "R": np.asarray(problem.R, dtype=float).tolist(),
        "degree": int(problem.degree),
    }


def problem_to_json(problem, indent=2):
    """The problem as JSON text of the scenario format; problem_from_json reads it back exactly."""
    return json.dumps(problem_to_dict(problem), indent=indent, allow_nan=False)


def scenario_from_json(data):
    """(Problem, Options, extras) from JSON text or a parsed dict (format: module doc).

    extras holds only the optional keys present: "name" and "description" (str) and
    "published", a tuple (x_coeffs, y_coeffs) of numpy arrays in ascending powers of t, the form
    omnitraj.solve takes as initial_guess. Options left out of the file keep their defaults.
    """
    if isinstance(data, (str, bytes, bytearray)):
        data = _parse(data)
    if not isinstance(data, dict):
        raise ValueError(f"scenario: must be a JSON object (got {_describe(data)})")
    _check_keys(data, "", _SCENARIO_KEYS, required=("goal", "tf"))

    fields = {"goal": _state(data["goal"], "goal"), "tf": _number(data["tf"], "tf")}
    if "start" in data:
        fields["start"] = _state(data["start"], "start")
    if "obstacles" in data:
        fields["obstacles"] = _obstacles(data["obstacles"])
    for key in ("vmax", "amax"):
        if data.get(key) is not None:
            fields[key] = _number(data[key], key)
    for key, size in (("Q", 4), ("R", 2)):
        if key in data:
            fields[key] = _matrix(data[key], key, size)
    if "degree" in data:
        fields["degree"] = _integer(data["degree"], "degree")
    problem = Problem(**fields)

    options = _options(data.get("options", {}))
    extras = {key: _text(data[key], key) for key in ("name", "description") if key in data}
    if "published" in data:
        extras["published"] = _published(data["published"])
    return problem, options, extras


def scenario_to_dict(problem, options=None, extras=None):
    """A whole scenario as a plain dict: name and description first, then the problem, the options
    (all five, if given) and the published solution (extras as scenario_from_json returns them)."""
    extras = dict(extras or {})
    unknown = sorted(set(extras) - set(_EXTRA_KEYS))
    if unknown:
        raise ValueError(f"extras.{unknown[0]}: unknown key (known: {', '.join(_EXTRA_KEYS)})")
    out = {key: extras[key] for key in ("name", "description") if key in extras}
    out.update(problem_to_dict(problem))
    if options is not None:
        out["options"] = {
            "tolerance": float(options.tolerance),
            "max_iterations": int(options.max_iterations),
            "verbosity": int(options.verbosity),
            "minima_per_constraint": int(options.minima_per_constraint),
            "linear_solver": options.linear_solver.name,
        }
    if "published" in extras:
        x, y = extras["published"]
        out["published"] = {"x": [float(v) for v in x], "y": [float(v) for v in y]}
    return out


def load_scenario(path):
    """(Problem, Options, extras) from a scenario file (format: module doc; extras: scenario_from_json).

    Raises ValueError "PATH: FIELD: reason" for malformed content and OSError if the file cannot
    be read.
    """
    with open(path, encoding="utf-8") as file:
        text = file.read()
    try:
        return scenario_from_json(text)
    except ValueError as error:
        raise ValueError(f"{os.fspath(path)}: {error}") from None


def save_scenario(path, problem, options=None, extras=None):
    """Writes a scenario file that load_scenario reads back to an equal problem, options and extras."""
    text = json.dumps(scenario_to_dict(problem, options, extras), indent=2, allow_nan=False)
    with open(path, "w", encoding="utf-8") as file:
        file.write(text + "\n")


# --- parsing helpers: each checks one value and names it by its path ------------------------------


def _parse(text):
    def reject_constant(name):
        raise ValueError(f"invalid JSON: {name} is not a JSON number (leave a limit out, or null, for none)")

    def unique_keys(pairs):
        keys = [key for key, _ in pairs]
        repeated = sorted({key for key in keys if keys.count(key) > 1})
        if repeated:
            raise ValueError(f'invalid JSON: key "{repeated[0]}" given more than once in one object')
        return dict(pairs)

    try:
        return json.loads(text, parse_constant=reject_constant, object_pairs_hook=unique_keys)
    except json.JSONDecodeError as error:
        raise ValueError(f"invalid JSON: {error.msg} (line {error.lineno}, column {error.colno})") from None


def _describe(value):
    if isinstance(value, (str, bool)) or value is None:
        return json.dumps(value)
    return {dict: "an object", list: "a list"}.get(type(value), repr(value))


def _join(path, key):
    return f"{path}.{key}" if path else key


def _check_keys(obj, path, known, required=()):
    unknown = [key for key in obj if key not in known]
    if unknown:
        names = ", ".join(_join(path, key) for key in unknown)
        noun = "unknown key" if len(unknown) == 1 else "unknown keys"
        raise ValueError(f"{names}: {noun} (known: {', '.join(known)})")
    for key in required:
        if key not in obj:
            raise ValueError(f"{_join(path, key)}: missing (required)")


def _number(value, path):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{path}: must be a number (got {_describe(value)})")
    return float(value)


def _integer(value, path):
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"{path}: must be an integer (got {_describe(value)})")
    return value


def _text(value, path):
    if not isinstance(value, str):
        raise ValueError(f"{path}: must be a string (got {_describe(value)})")
    return value


def _numbers(value, path, lengths=None):
    if not isinstance(value, list):
        raise ValueError(f"{path}: must be a list of numbers (got {_describe(value)})")
    if lengths is not None and len(value) not in lengths:
        expected = " or ".join(str(n) for n in lengths)
        raise ValueError(f"{path}: expected {expected} numbers, got {len(value)}")
    return [_number(v, f"{path}[{i}]") for i, v in enumerate(value)]


def _state(value, path):
    return _numbers(value, path, lengths=(2, 4))


def _matrix(value, path, size):
    if not isinstance(value, list) or len(value) != size:
        raise ValueError(f"{path}: expected {size} rows of {size} numbers")
    return np.array([_numbers(row, f"{path}[{i}]", lengths=(size,)) for i, row in enumerate(value)])


def _obstacles(value):
    if not isinstance(value, list):
        raise ValueError(f"obstacles: must be a list (got {_describe(value)})")
    rows = []
    for i, item in enumerate(value):
        path = f"obstacles[{i}]"
        if isinstance(item, dict):
            _check_keys(item, path, _OBSTACLE_KEYS, required=_OBSTACLE_KEYS)
            rows.append([_number(item[key], f"{path}.{key}") for key in _OBSTACLE_KEYS])
        elif isinstance(item, list):
            rows.append(_numbers(item, path, lengths=(3,)))
        else:
            raise ValueError(f'{path}: must be [x, y, r] or {{"x", "y", "radius"}} (got {_describe(item)})')
    return rows


def _options(value):
    if not isinstance(value, dict):
        raise ValueError(f"options: must be an object (got {_describe(value)})")
    _check_keys(value, "options", _OPTION_KEYS)
    fields = {}
    if "tolerance" in value:
        fields["tolerance"] = _number(value["tolerance"], "options.tolerance")
    for key in ("max_iterations", "verbosity", "minima_per_constraint"):
        if key in value:
            fields[key] = _integer(value[key], f"options.{key}")
    if "linear_solver" in value:
        name = value["linear_solver"]
        if name not in LinearSolver.__members__:
            known = " or ".join(f'"{n}"' for n in LinearSolver.__members__)
            raise ValueError(f"options.linear_solver: must be {known} (got {_describe(name)})")
        fields["linear_solver"] = LinearSolver.__members__[name]
    return Options(**fields)


def _published(value):
    if not isinstance(value, dict):
        raise ValueError(f'published: must be {{"x": [...], "y": [...]}} (got {_describe(value)})')
    _check_keys(value, "published", ("x", "y"), required=("x", "y"))
    x, y = (_numbers(value[key], f"published.{key}") for key in ("x", "y"))
    for key, coeffs in (("x", x), ("y", y)):
        if not coeffs:
            raise ValueError(f"published.{key}: must not be empty")
    return np.array(x), np.array(y)


def _limit_to_json(limit):
    return float(limit) if np.isfinite(limit) else None
