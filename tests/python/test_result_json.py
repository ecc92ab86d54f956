"""Results convert to plain data and JSON with every field a user reads."""

import json

import omnitraj


def test_result_to_dict_and_json():
    result = omnitraj.solve(omnitraj.paper_scenario(1).problem)
    data = result.to_dict()
    assert data["status"] == "solved" and data["success"] is True
    assert data["x_coeffs"] == list(result.x_coeffs)
    assert [c["name"] for c in data["certificate"]["constraints"]] == [c.name for c in result.certificate]
    assert json.loads(result.to_json()) == data


def test_failed_result_carries_its_hints():
    result = omnitraj.solve(omnitraj.Problem(goal=(10, 0), tf=1.0, vmax=0.1))
    codes = [h["code"] for h in result.to_dict()["hints"]]
    assert "distance_exceeds_vmax_tf" in codes
    json.loads(result.to_json())  # NaN and infinities become null, so the text is valid JSON
