"""The examples of examples/python, each on a short case."""

import subprocess
import sys

import numpy as np
import pytest

import iwdsim
from conftest import DEMO, PAPER, REPO

sys.path.insert(0, str(REPO / "examples" / "python"))
import operating_points  # noqa: E402
import size_coolant_flow  # noqa: E402
import torque_vectoring  # noqa: E402


def test_envelope_is_the_paper_motors():
    # The paper's motor (vehicles/paper-8x8.yaml): M_max up to the corner speed, N_max beyond.
    s = iwdsim.load_scenario(PAPER)
    w = np.array([10.0, 200.0])
    t = s.motor_torque_limit_nm(w)
    assert t[0] == pytest.approx(t.max())
    assert t[1] * 200.0 <= t[0] * 200.0


def test_operating_points_png(tmp_path):
    png = tmp_path / "op.png"
    r = subprocess.run([sys.executable, str(REPO / "examples/python/operating_points.py"),
                        str(DEMO), "-o", str(png), "--set", "stop.time_s=4"],
                       capture_output=True, text=True, check=True)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "100.0 % of the operating points within" in r.stdout


def test_coolant_flow_sized_by_brentq_meets_its_limit():
    # The open-loop demo (no handling map to measure), 5 s at full throttle.
    args = (DEMO, [1, 2], {"stop.time_s": 5})
    hot = size_coolant_flow.hottest_outlet_c(5.0, *args)
    cool = size_coolant_flow.hottest_outlet_c(120.0, *args)
    assert hot > cool  # more flow, a cooler outlet
    limit = 0.5 * (hot + cool)
    q = size_coolant_flow.size_flow(limit, *args, xtol=0.5)
    assert 5.0 < q < 120.0
    assert size_coolant_flow.hottest_outlet_c(q, *args) == pytest.approx(limit, abs=0.05 * (hot - cool))


def test_torque_vectoring_keeps_the_8x8_on_the_bend_that_the_equal_split_leaves():
    # A fixed steering-wheel angle round a 40 m bend at 30 km/h, 130 m (docs/python.md).
    rows = dict(torque_vectoring.main(["--length-m", "150"]))
    eq, tv = rows["equal split"], rows["torque vectoring"]
    assert eq["max_abs_offset_m"] > 10.0             # the equal split leaves the bend
    assert tv["max_abs_offset_m"] < 0.5 * eq["max_abs_offset_m"]
    assert tv["rms_yaw_rate_error_radps"] < 0.5 * eq["rms_yaw_rate_error_radps"]
    # Braking the inner wheels while driving the outer ones costs energy.
    assert tv["energy_kwh_per_km"] > eq["energy_kwh_per_km"]
