"""benchmarks/solver_speed.py runs and prints one JSON object with the figures it promises
(a small run: the timings themselves are the benchmark's business, not the tests')."""

import json
import subprocess
import sys
from pathlib import Path

BENCHMARK = Path(__file__).resolve().parents[1] / "benchmarks" / "solver_speed.py"
KEYS = {"batch_seconds", "speedup_vs_scalar", "ccd_ms_per_solve", "ccd_success",
        "ikpy_ms_per_solve", "ikpy_success", "agreement_max_distance_error",
        "agreement_max_theta_error", "ikpy_version", "goals_met"}


def test_the_benchmark_prints_one_json_object_with_its_figures():
    run = subprocess.run(
        [sys.executable, str(BENCHMARK), "--json", "--targets", "300", "--sweeps", "5",
         "--sample", "20", "--repeats", "1", "--ik-targets", "8"],
        capture_output=True, text=True, timeout=120, check=True)
    figures = json.loads(run.stdout)
    assert KEYS <= figures.keys()
    assert figures["agreement_max_distance_error"] <= 1e-9
    assert figures["agreement_max_theta_error"] <= 1e-9
    assert figures["ccd_success"] == 1.0 and figures["batch_seconds"] > 0
    if figures["ikpy_version"] is not None:
        assert 0.0 <= figures["ikpy_success"] <= 1.0


def test_the_benchmark_prints_a_table_by_default():
    run = subprocess.run(
        [sys.executable, str(BENCHMARK), "--targets", "100", "--sweeps", "2", "--sample", "10",
         "--repeats", "1", "--ik-targets", "4"],
        capture_output=True, text=True, timeout=120, check=True)
    assert "speed-up" in run.stdout and "median ms/solve" in run.stdout
