"""Results as plain data and JSON: status, cost, coefficients, certificate and hints."""

import json
import math

from ._core import feasibility_tolerance


def result_to_dict(result):
    """A Result as plain data: status, cost J (eq. 2), coefficients in ascending powers of t
    (eqs. 12-13; of a route, "pieces": each piece's duration and coefficients, and "knots"; with a
    heading, "heading_coeffs": theta's), the
    certificate's worst margin and time per constraint, and the hints."""
    certificate = result.certificate
    trajectory = result.trajectory
    if trajectory.piece_count == 1:
        coefficients = {"x_coeffs": _coefficients(trajectory.x_coeffs), "y_coeffs": _coefficients(trajectory.y_coeffs)}
    else:
        coefficients = {
            "knots": [float(t) for t in trajectory.knots],
            "pieces": [
                {"tf": float(p.duration), "x_coeffs": _coefficients(p.x_coeffs), "y_coeffs": _coefficients(p.y_coeffs)}
                for p in trajectory.pieces
            ],
        }
    if trajectory.heading_trajectory is not None:  # theta(t) in ascending powers of t [rad / s^m]
        coefficients["heading_coeffs"] = _coefficients(trajectory.heading_trajectory.x_coeffs)
    return {
        "status": str(result.status),
        "success": bool(result.success),
        "cost": _finite(result.cost),
        "engine": str(result.engine),
        "start": str(result.start),
        "rung": str(result.rung),
        "iterations": int(result.iterations),
        "solve_time": float(result.solve_time),
        "message": result.message,
        **coefficients,
        "certificate": {
            "feasible": bool(certificate.feasible()),
            "boundary_error": _finite(certificate.boundary_error),
            "constraints": [
                {
                    "name": c.name,
                    "kind": str(c.kind),
                    "index": int(c.index),
                    "margin": _finite(c.margin),
                    "scale": _finite(c.scale),
                    "relative_margin": _finite(c.relative_margin),
                    "time": _finite(c.time),
                    "ok": bool(c.relative_margin >= -feasibility_tolerance),
                }
                for c in certificate.constraints
            ],
        },
        "hints": [{"code": str(h.code), "message": h.message, "value": _finite(h.value)} for h in result.hints],
    }


def result_to_json(result, indent=2):
    """result_to_dict as JSON text."""
    return json.dumps(result_to_dict(result), indent=indent)


def _coefficients(values):
    return [_finite(v) for v in values]


def _finite(value):
    """A float for JSON; None for NaN and infinities, which JSON cannot hold."""
    value = float(value)
    return value if math.isfinite(value) else None
