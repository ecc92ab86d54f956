"""Every Python example runs to completion and reports success through its exit code."""

import pathlib
import subprocess
import sys

import pytest

EXAMPLES = sorted((pathlib.Path(__file__).resolve().parents[2] / "examples").glob("*.py"))


def run(example, *args):
    completed = subprocess.run([sys.executable, str(example), *args], capture_output=True, text=True, timeout=300, check=False)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    return completed.stdout


@pytest.mark.parametrize("example", EXAMPLES, ids=[e.name for e in EXAMPLES])
def test_example_runs(example):
    run(example)


def test_paper_example_writes_table_2_and_six_figures(tmp_path):
    pytest.importorskip("matplotlib")
    out = run(EXAMPLES[0], "--figures", str(tmp_path))
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert pngs == [
        "fig1_scenario1_states.png",
        "fig2_scenario1_path.png",
        "fig3_scenario1_limits.png",
        "fig4_scenario2_states.png",
        "fig5_scenario2_path.png",
        "fig6_scenario2_limits.png",
    ]
    assert all((tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for name in pngs)
    assert "Table II" in out
    # Table II as printed (J_new 7.48 / 7.69, t_run_new 0.12 / 0.10) and J by eq. 8 of the published
    # coefficients taken as printed (2.0753 / 2.2089, docs/paper-notes.md).
    for value in ("7.48", "7.69", "0.12", "0.10", "2.0753", "2.2089"):
        assert value in out
