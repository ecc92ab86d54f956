"""The omnitraj command (omnitraj.cli): exit codes 0 solved / 1 not solved / 2 bad input, the printed
summary, the --json solution and the paper's figures."""

import importlib.util
import json
import pathlib
import subprocess
import sys
import types

import numpy as np
import omnitraj as ot
import pytest
from omnitraj import cli

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"
PAPER_1 = str(EXAMPLES / "paper_scenario_1.json")
# 10 m in 1 s at 0.1 m/s: no trajectory can make it (eq. 6), so the solve ends infeasible.
INFEASIBLE = {"name": "too far", "goal": [10, 0], "tf": 1, "vmax": 0.1}
# A changing world: an obstacle crosses the straight path at 1 m/s, under a wall, all in bounds.
WORLD = {
    "name": "crossing",
    "goal": [3, 0],
    "tf": 2,
    "vmax": 3,
    "robot_radius": 0.1,
    "obstacles": [[1.5, -1.2, 0.3, 0, 1.0]],
    "walls": [[1, 0.8, 2, 0.8, 0.1]],
    "bounds": [-0.5, -1.5, 3.5, 1.5],
}


def run(capsys, *argv):
    """(exit code, stdout, stderr) of main(argv)."""
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def write(tmp_path, data, name="scenario.json"):
    path = tmp_path / name
    path.write_text(json.dumps(data) if isinstance(data, dict) else data)
    return str(path)


def test_solve_paper_scenario_exits_0_and_prints_the_certificate(capsys):
    code, out, err = run(capsys, "solve", PAPER_1)
    assert code == 0, err
    assert "paper scenario 1: degree 4" in out
    assert "status          solved" in out
    for name in ("obstacle 0", "obstacle 1", "obstacle 2", "velocity", "acceleration"):
        assert name in out
    assert "VIOLATED" not in out
    assert "solving" in err


def test_solve_runs_as_a_module():
    completed = subprocess.run(
        [sys.executable, "-m", "omnitraj.cli", "solve", PAPER_1],
        check=False,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert completed.returncode == 0, completed.stderr
    assert "solved" in completed.stdout


def test_infeasible_scenario_exits_1(capsys, tmp_path):
    code, out, err = run(capsys, "solve", write(tmp_path, INFEASIBLE))
    assert code == 1, err
    assert "infeasible" in out
    assert "velocity" in out and "VIOLATED" in out
    assert "hints:" in out


def test_unsolved_but_unproven_scenario_exits_3(capsys, tmp_path):
    # 1 m from rest to rest in 1.2 s with |a| <= 3 is possible (1.15 s suffice), not at degree 4.
    code, out, err = run(capsys, "solve", write(tmp_path, {"goal": [1, 0], "tf": 1.2, "amax": 3.0}))
    assert code == 3, err
    assert "no_solution_found" in out and "longer_tf_solves" in out


def test_hints_are_printed_when_the_result_has_them(capsys, monkeypatch):
    class WithHints:
        """A real (solved) result with a hint added, to check how hints are printed."""

        hints = (types.SimpleNamespace(code="longer_tf_solves", message="a longer tf solves", value=4.5),)

        def __init__(self, result):
            self._result = result

        def __getattr__(self, name):
            return getattr(self._result, name)

    monkeypatch.setattr(cli, "solve", lambda *args, **kwargs: WithHints(ot.solve(*args, **kwargs)))
    code, out, _ = run(capsys, "solve", PAPER_1)
    assert code == 0
    assert "hints:\n    - longer_tf_solves: a longer tf solves" in out


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (
            {**INFEASIBLE, "obstacles": [[1, 1, 0.1], [2, 2, 0.1], [3, 3, "big"]]},
            "obstacles[2][2]: must be a number",
        ),
        (
            {**INFEASIBLE, "obstacles": [{"x": 1, "y": 1, "radius": "big"}]},
            "obstacles[0].radius: must be a number",
        ),
        ({**INFEASIBLE, "colour": "red"}, "colour: unknown key"),
        ({"goal": [1, 1, 0], "tf": 1}, "goal: expected 2 or 4 numbers"),
        ({**INFEASIBLE, "options": {"tolerance": 0}}, "tolerance: must be finite and > 0"),
        ("{not json", "invalid JSON"),
    ],
)
def test_malformed_file_exits_2_naming_file_and_field(capsys, tmp_path, data, message):
    path = write(tmp_path, data)
    code, out, err = run(capsys, "solve", path)
    assert code == 2
    assert f"omnitraj: error: {path}: " in err
    assert message in err
    assert out == ""


def test_bad_arguments_exit_2(capsys, tmp_path):
    code, _, err = run(capsys, "solve", str(tmp_path / "missing.json"))
    assert code == 2 and "missing.json" in err
    code, _, err = run(capsys, "solve", PAPER_1, "--degree", "3")
    assert code == 2 and "--degree: must be in [4, 32]" in err
    assert run(capsys, "solve")[0] == 2  # no FILE: argparse's usage error
    assert run(capsys)[0] == 2  # no command
    assert run(capsys, "--help")[0] == 0


def test_json_output_holds_the_solution(capsys, tmp_path):
    out_path = tmp_path / "solution.json"
    code, _, _ = run(capsys, "solve", PAPER_1, "--json", str(out_path))
    assert code == 0
    solution = json.loads(out_path.read_text())
    problem, options, _ = ot.load_scenario(PAPER_1)
    expected = ot.solve(problem, options=options)
    assert (solution["status"], solution["success"]) == ("solved", True)
    assert solution["cost"] == pytest.approx(expected.cost, rel=1e-12)
    np.testing.assert_allclose(solution["x_coeffs"], expected.x_coeffs, rtol=0, atol=1e-12)
    np.testing.assert_allclose(solution["y_coeffs"], expected.y_coeffs, rtol=0, atol=1e-12)
    certificate = solution["certificate"]
    assert certificate["feasible"] is True
    assert [c["name"] for c in certificate["constraints"]] == [c.name for c in expected.certificate]
    assert all(c["ok"] for c in certificate["constraints"])
    assert solution["iterations"] == expected.iterations
    assert solution["problem"] == ot.problem_to_dict(problem)
    # The problem in the solution is a scenario itself: it solves again to the same coefficients.
    again = ot.solve(ot.problem_from_json(solution["problem"]))
    np.testing.assert_allclose(again.x_coeffs, solution["x_coeffs"], rtol=0, atol=1e-12)


def test_json_output_of_an_infeasible_solve(capsys, tmp_path):
    out_path = tmp_path / "solution.json"
    code, _, _ = run(capsys, "solve", write(tmp_path, INFEASIBLE), "--json", str(out_path))
    assert code == 1
    solution = json.loads(out_path.read_text())
    assert (solution["status"], solution["success"]) == ("infeasible", False)
    assert solution["certificate"]["feasible"] is False
    velocity = [c for c in solution["certificate"]["constraints"] if c["kind"] == "velocity"]
    assert velocity and not any(c["ok"] for c in velocity)


def test_degree_overrides_the_file(capsys, tmp_path):
    out_path = tmp_path / "solution.json"
    code, out, _ = run(capsys, "solve", PAPER_1, "--degree", "6", "--json", str(out_path))
    assert code == 0
    assert "degree 6" in out
    solution = json.loads(out_path.read_text())
    assert len(solution["x_coeffs"]) == len(solution["y_coeffs"]) == 7
    assert solution["problem"]["degree"] == 6


def test_segments_override_the_file_and_a_route_writes_its_pieces(capsys, tmp_path):
    out_path, png = tmp_path / "route.json", tmp_path / "route.png"
    world = write(tmp_path, {**WORLD, "degree": 6})
    argv = ["solve", world, "--segments", "auto", "--json", str(out_path)]
    if importlib.util.find_spec("matplotlib"):
        argv += ["--plot", str(png)]
    code, out, err = run(capsys, *argv)
    assert code == 0, err
    assert "segments auto" in err and "pieces: " in out
    solution = json.loads(out_path.read_text())
    assert solution["problem"]["segments"] == "auto" and len(solution["pieces"]) >= 2
    assert solution["knots"][-1] == pytest.approx(WORLD["tf"], rel=1e-12)
    if importlib.util.find_spec("matplotlib"):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    code, _, err = run(capsys, "solve", world, "--segments", "two")
    assert code == 2 and "--segments: must be 'auto' or an int >= 1" in err
    code, _, err = run(capsys, "solve", PAPER_1, "--segments", "2")
    assert code == 2 and "--segments: degree: must be at least 5 for a route" in err


def test_global_search(capsys):
    code, out, err = run(capsys, "solve", PAPER_1, "--global")
    assert code == 0, err
    local = ot.solve(ot.load_scenario(PAPER_1)[0])
    cost = float(out.split("cost J (eq. 2)")[1].split()[0])
    assert cost <= local.cost + 1e-6


@pytest.mark.parametrize(("flag", "name"), [("--plot", "path.png"), ("--animate", "path.gif")])
def test_missing_matplotlib_exits_2_before_solving(capsys, monkeypatch, tmp_path, flag, name):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # makes `import matplotlib` raise ImportError
    code, out, err = run(capsys, "solve", PAPER_1, flag, str(tmp_path / name))
    assert code == 2
    assert "pip install 'omnitraj[plot]'" in err
    assert out == ""


def test_plot_writes_a_png(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    out_path = tmp_path / "path.png"
    code, _, _ = run(capsys, "solve", PAPER_1, "--plot", str(out_path))
    assert code == 0
    assert out_path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_world_scenario_prints_the_walls_and_bounds_margins(capsys, tmp_path):
    code, out, err = run(capsys, "solve", write(tmp_path, WORLD))
    assert code == 0, err
    assert "obstacles: 1, walls: 1" in out
    lines = {line.split()[0] + " " + line.split()[1]: line for line in out.splitlines() if "  ok" in line}
    assert lines.keys() >= {"obstacle 0", "wall 0", "bound xmin", "bound ymax"}
    assert lines["wall 0"].split()[3] == "m^2"
    assert lines["bound xmin"].split()[3] == "m"


def test_plot_of_a_changing_world_writes_a_png(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    out_path = tmp_path / "world.png"
    code, _, err = run(capsys, "solve", write(tmp_path, WORLD), "--plot", str(out_path))
    assert code == 0, err
    assert out_path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_animate_writes_a_gif_of_a_changing_world(capsys, monkeypatch, tmp_path):
    pytest.importorskip("matplotlib")
    from PIL import Image

    monkeypatch.setattr(cli, "ANIMATION_FPS", 5)  # the 2 s plan in 11 frames, to keep the test short
    out_path = tmp_path / "world.gif"
    code, _, err = run(capsys, "solve", write(tmp_path, WORLD), "--animate", str(out_path))
    assert code == 0, err
    assert f"wrote {out_path}" in err
    assert out_path.read_bytes()[:4] == b"GIF8"
    with Image.open(out_path) as gif:
        assert gif.n_frames == 11


def test_animate_of_an_unsolved_scenario_writes_the_least_violating_trajectory(capsys, monkeypatch, tmp_path):
    pytest.importorskip("matplotlib")
    monkeypatch.setattr(cli, "ANIMATION_FPS", 5)
    out_path = tmp_path / "infeasible.gif"
    code, _, _ = run(capsys, "solve", write(tmp_path, INFEASIBLE), "--animate", str(out_path))
    assert code == 1
    assert out_path.read_bytes()[:4] == b"GIF8"


@pytest.mark.parametrize("engine", ["sqp", "ipopt"])
def test_engine_flag(capsys, tmp_path, engine):
    out_path = tmp_path / "solution.json"
    code, out, err = run(capsys, "solve", PAPER_1, "--engine", engine, "--json", str(out_path))
    assert code == 0, err
    assert f"engine {engine}" in err and f"(engine {engine}, from the " in out
    assert json.loads(out_path.read_text())["engine"] == engine


def test_a_scenario_with_a_heading_prints_its_margins_and_draws_it(capsys, monkeypatch, tmp_path):
    problem = ot.paper_scenario(1).problem
    problem.degree = 8
    problem.heading = ot.Heading(0.0, 2.5, omega_max=2.0, wheel_speed_max=1.0, base_radius=0.25)
    path = write(tmp_path, problem.to_json())
    code, out, err = run(capsys, "solve", path, "--json", str(tmp_path / "out.json"))
    assert code == 0, err
    lines = {" ".join(line.split()[:2]): line.split() for line in out.splitlines() if "  ok" in line}
    assert lines["heading rate"][3] == "rad^2/s^2" and lines["wheel speed"][3] == "m^2/s^2"
    assert len(json.loads((tmp_path / "out.json").read_text())["heading_coeffs"]) == 9
    pytest.importorskip("matplotlib")
    monkeypatch.setattr(cli, "ANIMATION_FPS", 2)
    code, _, err = run(capsys, "solve", path, "--plot", str(tmp_path / "h.png"), "--animate", str(tmp_path / "h.gif"))
    assert code == 0, err
    assert (tmp_path / "h.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and (tmp_path / "h.gif").read_bytes()[:4] == b"GIF8"
