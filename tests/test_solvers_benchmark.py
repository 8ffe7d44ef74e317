"""benchmarks/solver_speed.py runs and prints one JSON object with the figures it promises
(a small run: the timings themselves are the benchmark's business, not the tests'), or by
default a table of them. One run from the shell gives the figures both tests read."""

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARK = Path(__file__).resolve().parents[1] / "benchmarks" / "solver_speed.py"
KEYS = {"batch_seconds", "speedup_vs_scalar", "ccd_ms_per_solve", "ccd_success",
        "ikpy_ms_per_solve", "ikpy_success", "agreement_max_distance_error",
        "agreement_max_theta_error", "ikpy_version", "goals_met"}


@pytest.fixture(scope="module")
def figures() -> dict:
    """What ``python benchmarks/solver_speed.py --json`` prints on a small run."""
    run = subprocess.run(
        [sys.executable, str(BENCHMARK), "--json", "--targets", "300", "--sweeps", "5",
         "--sample", "20", "--repeats", "1", "--ik-targets", "8"],
        capture_output=True, text=True, timeout=120, check=True)
    return json.loads(run.stdout)


def test_the_benchmark_prints_one_json_object_with_its_figures(figures):
    assert KEYS <= figures.keys()
    assert figures["agreement_max_distance_error"] <= 1e-9
    assert figures["agreement_max_theta_error"] <= 1e-9
    assert figures["ccd_success"] == 1.0 and figures["batch_seconds"] > 0
    if figures["ikpy_version"] is not None:
        assert 0.0 <= figures["ikpy_success"] <= 1.0


def test_the_benchmark_prints_a_table_by_default(figures, monkeypatch, capsys):
    """Without ``--json`` the same figures are printed as a table (measured once, above)."""
    spec = importlib.util.spec_from_file_location("solver_speed", BENCHMARK)
    benchmark = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(benchmark)
    monkeypatch.setattr(benchmark, "measure", lambda args: figures)
    assert benchmark.main([]) == 0
    shown = capsys.readouterr().out
    assert "speed-up" in shown and "median ms/solve" in shown
