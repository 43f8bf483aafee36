"""Memory of many sessions (docs/python.md, "Memory"): 10 000 sessions of 10 000 distinct
vehicles (coolant flows) leave resident memory within 20 MB of where it was, and the module's
handling maps stay within their capacity."""

import pytest

import iwdsim
from conftest import DEMO, PAPER


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS in /proc/self/status")


def session_of_flow(flow_lpm, finish):
    # The open-loop demo (no handling map: its driver needs none), its vehicle read with the
    # override, a frame stepped, and (every tenth) the run finished into its summary.
    s = iwdsim.Session(iwdsim.load_scenario(DEMO, overrides={"vehicle.cooling.flow_lpm": flow_lpm,
                                                             "output.rate_hz": 0}))
    s.step()
    if finish:
        assert s.finish().summary["duration_s"] == pytest.approx(0.01)


def test_ten_thousand_sessions_of_distinct_coolant_flows_grow_memory_by_under_20_mb():
    for i in range(300):  # the allocator's and the interpreter's own first growth
        session_of_flow(20.0 + i * 1e-3, i % 10 == 0)
    before = rss_mb()
    for i in range(10000):
        session_of_flow(30.0 + i * 1e-3, i % 10 == 0)
    grown = rss_mb() - before
    print(f"resident memory grew by {grown:.2f} MB over 10 000 sessions")
    assert grown < 20.0


def test_handling_maps_are_bounded_by_their_capacity():
    # Sessions of the automatic driver (which measures a map per distinct vehicle), more distinct
    # vehicles than the capacity: the module holds at most the capacity.
    cap = iwdsim._iwdsim._handling_maps_capacity()
    for i in range(cap + 6):
        s = iwdsim.Session(iwdsim.load_scenario(
            PAPER, overrides={"vehicle.cooling.flow_lpm": 50.0 + i, "stop.distance_m": 1}))
        s.step()
        assert iwdsim._iwdsim._handling_maps_held() <= cap
    assert iwdsim._iwdsim._handling_maps_held() == cap
