"""benchmarks/scene_speed.py's pure parts: from the rows measured to the ``--json`` figures
(the measuring itself starts JupyterLab and a browser: it is the benchmark's business)."""

import pytest

from benchmarks import scene_speed as ss


def row(name: str, latencies: list[float], received: list[float] = (),
        targets: list[float] = ()) -> ss.Row:
    """A row of `name` with these key -> on screen (and key -> received) times, ms."""
    return ss.Row(name, "data-keys at rAF", list(latencies), [30.0], [60.0],
                  received=list(received), targets=list(targets))


ELEVEN = [float(v) for v in range(10, 21)]  # 10 … 20 ms: median 15, p90 19


def test_the_floors_and_the_chains_way_are_their_own_medians_and_p90():
    rows = [row("minimal floor", ELEVEN, received=[v - 8 for v in ELEVEN]),
            row("ChainScene2D", [v + 2 for v in ELEVEN], received=[v - 4 for v in ELEVEN],
                targets=[8.0] * 11),
            row("ipympl baseline", [v * 5 for v in ELEVEN])]
    out = ss.summary(rows)
    assert (out["floor_median_ms"], out["floor_p90_ms"]) == (15.0, 19.0)
    assert out["floor_way"] == {"received_median_ms": 7.0, "received_p90_ms": 11.0}
    assert out["chain_way"] == {"received_median_ms": 11.0, "received_p90_ms": 15.0}
    assert (out["chain_median_ms"], out["chain_p90_ms"]) == (17.0, 21.0)
    assert out["ipympl_p90_ms"] == pytest.approx(95.0)


def test_a_floor_with_no_frame_received_says_so_with_nan():
    way = ss.message_way(row("minimal floor", ELEVEN))
    assert all(value != value for value in way.values())  # NaN: nothing to say


def test_the_90th_percentile_is_the_nearest_rank():
    assert ss.percentile_90(ELEVEN) == 19.0
    assert ss.percentile_90([3.0]) == 3.0
