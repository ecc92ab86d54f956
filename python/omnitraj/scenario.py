"""Scenario files: a problem, how to solve it and what to compare with, as JSON.

The format (every length in m, speed in m/s, acceleration in m/s^2, time in s)::

    {
      "name": "paper scenario 1",            optional, any text
      "description": "...",                  optional, any text (provenance, notes)
      "start": [x, y, vx, vy] or [x, y],     optional, default [0, 0] at rest (eq. 3)
      "goal": [x, y, vx, vy] or [x, y],      required; [x, y] means at rest (eq. 4)
      "tf": 3.0,                             required, the duration, > 0
      "obstacles": [[x, y, r], ...]          optional, circles (eq. 11); [x, y, r, vx, vy] for one
                   or [{"x": .., "y": .., "radius": ..}, ...]   moving at (vx, vy) m/s; objects
                                             also take "growth" (m/s), "growth_until" (s) and "path", a trajectory
                                             {"x_coeffs": [...], "y_coeffs": [...], "tf": ..}
                                             that the centre follows, or a route's
                                             {"pieces": [{"x_coeffs": .., "y_coeffs": .., "tf": ..}, ...]}
      "walls": [[x1, y1, x2, y2, clearance], ...]
                                             optional, segments to keep clear of
      "bounds": [xmin, ymin, xmax, ymax] or null,
                                             optional, the rectangle the centre stays in
      "vmax": 1.0 or null,                   optional, speed limit (eq. 6); null or absent: none
      "amax": 1.5 or null,                   optional, acceleration limit (eq. 7); likewise
      "Q": [[...] x 4] x 4,                  optional, state weight (eq. 2); default I4 (eq. 8)
      "R": [[...] x 2] x 2,                  optional, control weight (eq. 2); default I2 (eq. 8)
      "degree": 4,                           optional, polynomial degree n (eqs. 12-13), default 4
      "robot_radius": 0.2,                   optional, the robot's radius: obstacles grow by it; default 0
      "segments": 1,                         optional, the trajectory's pieces: 1 (default), K or "auto"
      "start_acceleration": [ax, ay] or null,
      "goal_acceleration": [ax, ay] or null, optional, boundary accelerations; null or absent: free
      "options": {"tolerance": 1e-8, ...},   optional, any field of omnitraj.Options; enums by name
                                             ("linear_solver": "dense", "search": "global")
      "published": {"x": [a_0, ...], "y": [b_0, ...]}
                                             optional, a reference solution in ascending powers
                                             of t (the paper's eqs. 28-29 and 38-39)
    }

The problem's and the options' keys are their classes' fields (``Problem._fields``,
``Options._fields``: name, kind, required, default, positional), so every field of either is read and written
here without being listed: this module has one reader and one writer per kind of field.

Unknown keys are an error. Every error is an omnitraj.InvalidInput (a ValueError) whose message
starts with the path of the offending field, in the style of the library's own validation:
``obstacles[2].radius: must be a number (got "big")``, ``options.tol: unknown key (known: ...)``.
Checks of values (tf > 0, radius > 0, Q symmetric, ...) are the library's own, made when the
Problem is built.
"""

import json
import math
import os

import numpy as np

from ._core import Heading, InvalidInput, Obstacle, Options, Problem, Trajectory, Wall

_EXTRA_KEYS = ("name", "description", "published")


def problem_from_json(data):
    """The Problem of a scenario, from JSON text or a dict already parsed (format: module doc).

    Accepts a whole scenario file (options and extras are checked, then dropped). Raises
    InvalidInput naming the offending field.
    """
    return scenario_from_json(data)[0]


def problem_to_dict(problem):
    """The problem as a plain dict of the scenario format, every field written out.

    Limits that are not set (inf) become None (JSON null); states always have four entries.
    """
    return _write_fields(problem)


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
        raise _invalid("scenario", f"must be a JSON object (got {_describe(data)})")
    problem_keys = tuple(name for name, *_ in Problem._fields)
    _check_keys(data, "", ("name", "description", *problem_keys, "options", "published"))
    problem = _read_fields(Problem, {key: data[key] for key in problem_keys if key in data}, "")
    options = _options(data.get("options", {}))
    extras = {key: _text(data[key], key) for key in ("name", "description") if key in data}
    if "published" in data:
        extras["published"] = _published(data["published"])
    return problem, options, extras


def scenario_to_dict(problem, options=None, extras=None):
    """A whole scenario as a plain dict: name and description first, then the problem, the options
    (every field, if given) and the published solution (extras as scenario_from_json returns them)."""
    extras = dict(extras or {})
    unknown = sorted(set(extras) - set(_EXTRA_KEYS))
    if unknown:
        raise _invalid(f"extras.{unknown[0]}", f"unknown key (known: {', '.join(_EXTRA_KEYS)})")
    out = {key: extras[key] for key in ("name", "description") if key in extras}
    out.update(problem_to_dict(problem))
    if options is not None:
        out["options"] = _write_fields(options)
    if "published" in extras:
        x, y = extras["published"]
        out["published"] = {"x": [float(v) for v in x], "y": [float(v) for v in y]}
    return out


def load_scenario(path):
    """(Problem, Options, extras) from a scenario file (format: module doc; extras: scenario_from_json).

    Raises InvalidInput "PATH: FIELD: reason" for malformed content and OSError if the file cannot
    be read.
    """
    with open(path, encoding="utf-8") as file:
        text = file.read()
    try:
        return scenario_from_json(text)
    except InvalidInput as error:
        raise _invalid(os.fspath(path), str(error)) from None


def save_scenario(path, problem, options=None, extras=None):
    """Writes a scenario file that load_scenario reads back to an equal problem, options and extras."""
    text = json.dumps(scenario_to_dict(problem, options, extras), indent=2, allow_nan=False)
    with open(path, "w", encoding="utf-8") as file:
        file.write(text + "\n")


# --- the fields of a class, by kind ------------------------------------------------------------------


def _read_fields(cls, data, path):
    """cls(**fields) from a JSON object, each value checked by its kind's reader, then by the class."""
    fields = {}
    for name, kind, required, default, _ in cls._fields:
        if name in data:
            fields[name] = _READERS[kind](data[name], _join(path, name), default)
        elif required:
            raise _invalid(_join(path, name), "missing (required)")
    try:
        return cls(**fields)
    except (TypeError, ValueError) as error:  # the library's own checks, already "field: reason"
        raise _invalid(_join(path, str(error).split(":", 1)[0]), str(error).split(": ", 1)[1]) from None


def _write_fields(instance):
    return {name: _WRITERS[kind](getattr(instance, name)) for name, kind, *_ in type(instance)._fields}


def _read_state(value, path, default):
    return _numbers(value, path, lengths=(2, len(default)))


def _read_vector2_or_none(value, path, default):
    return None if value is None else _numbers(value, path, lengths=(2,))


def _read_matrix(value, path, default):
    size = len(default)
    if not isinstance(value, list) or len(value) != size:
        raise _invalid(path, f"expected {size} rows of {size} numbers")
    return np.array([_numbers(row, f"{path}[{i}]", lengths=(size,)) for i, row in enumerate(value)])


def _read_limit(value, path, default):
    return None if value is None else _number(value, path)


def _read_enum(value, path, default):
    names = {str(member): member for member in type(default)}
    if value not in names:
        known = " or ".join(f'"{name}"' for name in names)
        raise _invalid(path, f"must be {known} (got {_describe(value)})")
    return names[value]


def _read_items(cls, value, path):
    """A list of a frozen class's items, each as a list of its positional fields or an object."""
    if not isinstance(value, list):
        raise _invalid(path, f"must be a list (got {_describe(value)})")
    keys = tuple(name for name, *_ in cls._fields)
    required = [name for name, _, needed, _, _ in cls._fields if needed]
    positional = [name for name, *_, by_position in cls._fields if by_position]
    lengths = (len(required), len(positional))  # the required fields, or all the positional ones
    rows = []
    for i, item in enumerate(value):
        item_path = f"{path}[{i}]"
        if isinstance(item, dict):
            _check_keys(item, item_path, keys)
            rows.append(_read_fields(cls, item, item_path))
        elif isinstance(item, list):
            rows.append(cls(*_numbers(item, item_path, lengths=lengths)))
        else:
            raise _invalid(item_path, f"must be [{', '.join(required)}, ...] or an object (got {_describe(item)})")
    return rows


def _write_items(items):
    """Each item as the list of its required fields, or of all its positional ones, where the others
    keep their defaults (the two lengths _read_items takes), else an object of the fields that differ
    from their defaults (the required ones always)."""
    rows = []
    for item in items:
        fields = _write_fields(item)
        table = type(item)._fields
        shown = [name for name, _, needed, default, _ in table if needed or fields[name] != default]
        required = [name for name, _, needed, *_ in table if needed]
        positional = [name for name, *_, by_position in table if by_position]
        if set(shown) <= set(required):
            rows.append([fields[name] for name in required])
        elif set(shown) <= set(positional):
            rows.append([fields[name] for name in positional])
        else:
            rows.append({name: fields[name] for name in shown})
    return rows


def _read_bounds(value, path, default):
    return None if value is None else _numbers(value, path, lengths=(4,))


def _read_path(value, path, default):
    if value is None:
        return None
    if isinstance(value, dict) and "pieces" in value:
        _check_keys(value, path, ("pieces",))
        pieces = value["pieces"]
        if not isinstance(pieces, list) or not pieces:
            raise _invalid(f"{path}.pieces", f"must be a non-empty list of pieces (got {_describe(pieces)})")
        return _trajectory_call(path, Trajectory.from_pieces,
                                [_read_piece(piece, f"{path}.pieces[{i}]") for i, piece in enumerate(pieces)])
    return _read_piece(value, path)


def _read_piece(value, path):
    if not isinstance(value, dict):
        raise _invalid(path, f'must be {{"x_coeffs": [...], "y_coeffs": [...], "tf": ..}} (got {_describe(value)})')
    _check_keys(value, path, ("x_coeffs", "y_coeffs", "tf"), required=("x_coeffs", "y_coeffs", "tf"))
    return _trajectory_call(path, Trajectory, _numbers(value["x_coeffs"], f"{path}.x_coeffs"),
                            _numbers(value["y_coeffs"], f"{path}.y_coeffs"), _number(value["tf"], f"{path}.tf"))


def _trajectory_call(path, make, *args):
    """make(*args), its errors ("field: reason") named under path."""
    try:
        return make(*args)
    except (TypeError, ValueError) as error:
        raise _invalid(_join(path, str(error).split(":", 1)[0]), str(error).split(": ", 1)[1]) from None


def _write_path(trajectory):
    if trajectory is None:
        return None
    if trajectory.piece_count > 1:
        return {"pieces": [_write_path(piece) for piece in trajectory.pieces]}
    return {"x_coeffs": [float(v) for v in trajectory.x_coeffs], "y_coeffs": [float(v) for v in trajectory.y_coeffs],
            "tf": float(trajectory.duration)}


_READERS = {
    "number": lambda value, path, default: _number(value, path),
    "integer": lambda value, path, default: _integer(value, path),
    "bool": lambda value, path, default: _bool(value, path),
    "limit": _read_limit,
    "state": _read_state,
    "vector2_or_none": _read_vector2_or_none,
    "matrix": _read_matrix,
    "obstacles": lambda value, path, default: _read_items(Obstacle, value, path),
    "walls": lambda value, path, default: _read_items(Wall, value, path),
    "bounds": _read_bounds,
    "path": _read_path,
    "enum": _read_enum,
    "segments": lambda value, path, default: value if value == "auto" else _integer(value, path),
    "heading": lambda value, path, default: None if value is None else _read_fields(Heading, value, path),
    "numbers": lambda value, path, default: _numbers(value, path),
}

_WRITERS = {
    "number": float,
    "integer": int,
    "bool": bool,
    "limit": lambda value: float(value) if math.isfinite(value) else None,
    "state": lambda value: [float(v) for v in value],
    "vector2_or_none": lambda value: None if value is None else [float(v) for v in value],
    "matrix": lambda value: np.asarray(value, dtype=float).tolist(),
    "obstacles": _write_items,
    "walls": _write_items,
    "bounds": lambda value: None if value is None else [float(v) for v in value],
    "path": _write_path,
    "enum": str,
    "segments": lambda value: value if value == "auto" else int(value),
    "heading": lambda value: None if value is None else _write_fields(value),
    "numbers": lambda value: [float(v) for v in value],
}


# --- parsing helpers: each checks one value and names it by its path ------------------------------


def _invalid(path, reason):
    error = InvalidInput(f"{path}: {reason}")
    error.field, error.reason = path, reason
    return error


def _parse(text):
    def reject_constant(name):
        raise _invalid("invalid JSON", f"{name} is not a JSON number (leave a limit out, or null, for none)")

    def unique_keys(pairs):
        keys = [key for key, _ in pairs]
        repeated = sorted({key for key in keys if keys.count(key) > 1})
        if repeated:
            raise _invalid("invalid JSON", f'key "{repeated[0]}" given more than once in one object')
        return dict(pairs)

    try:
        return json.loads(text, parse_constant=reject_constant, object_pairs_hook=unique_keys)
    except json.JSONDecodeError as error:
        raise _invalid("invalid JSON", f"{error.msg} (line {error.lineno}, column {error.colno})") from None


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
        raise _invalid(names, f"{noun} (known: {', '.join(known)})")
    for key in required:
        if key not in obj:
            raise _invalid(_join(path, key), "missing (required)")


def _number(value, path):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _invalid(path, f"must be a number (got {_describe(value)})")
    return float(value)


def _integer(value, path):
    if isinstance(value, bool) or not isinstance(value, int):
        raise _invalid(path, f"must be an integer (got {_describe(value)})")
    return value


def _bool(value, path):
    if not isinstance(value, bool):
        raise _invalid(path, f"must be true or false (got {_describe(value)})")
    return value


def _text(value, path):
    if not isinstance(value, str):
        raise _invalid(path, f"must be a string (got {_describe(value)})")
    return value


def _numbers(value, path, lengths=None):
    if not isinstance(value, list):
        raise _invalid(path, f"must be a list of numbers (got {_describe(value)})")
    if lengths is not None and len(value) not in lengths:
        expected = " or ".join(str(n) for n in sorted(set(lengths)))
        raise _invalid(path, f"expected {expected} numbers, got {len(value)}")
    return [_number(v, f"{path}[{i}]") for i, v in enumerate(value)]


def _options(value):
    if not isinstance(value, dict):
        raise _invalid("options", f"must be an object (got {_describe(value)})")
    _check_keys(value, "options", tuple(name for name, *_ in Options._fields))
    return _read_fields(Options, value, "options")


def _published(value):
    if not isinstance(value, dict):
        raise _invalid("published", f'must be {{"x": [...], "y": [...]}} (got {_describe(value)})')
    _check_keys(value, "published", ("x", "y"), required=("x", "y"))
    x, y = (_numbers(value[key], f"published.{key}") for key in ("x", "y"))
    for key, coeffs in (("x", x), ("y", y)):
        if not coeffs:
            raise _invalid(f"published.{key}", "must not be empty")
    return np.array(x), np.array(y)
